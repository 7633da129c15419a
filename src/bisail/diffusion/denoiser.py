"""The contract every denoiser meets, so the prior and the task policy are interchangeable to samplers."""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import torch


@runtime_checkable
class Denoiser(Protocol):
    """Predicts the noise in a noised motion: ``eps(x_t (B, N, D), t (B,) long, cond or None) -> (B, N, D)``."""

    def eps(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor: ...
