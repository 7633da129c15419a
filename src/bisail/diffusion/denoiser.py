"""The contract every denoiser meets, so the prior and the task policy are interchangeable to samplers."""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Protocol, runtime_checkable

import torch
from torch import nn


@runtime_checkable
class Denoiser(Protocol):
    """Predicts the noise in a noised motion: ``eps(x_t (B, N, D), t (B,) long, cond or None) -> (B, N, D)``."""

    def eps(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor: ...


class DenoisingNetwork(nn.Module, ABC):
    """A torch module that is a ``Denoiser``: what ``build_network`` returns and checkpoints hold (the
    BMP transformer, its Table II variants, the task policy's transformer)."""

    @abstractmethod
    def eps(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        """The predicted noise ``(B, N, D)``."""
