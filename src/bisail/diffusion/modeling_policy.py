"""The task policy's denoiser: BMP's backbone (``BMPTransformer``) over [time | observation | motion] tokens.

``eps(x_t (B, N, D), t (B,), cond (B, obs_dim)) -> (B, N, D)``: the observation (already standardised
by the policy) enters as a token made by an MLP, so every motion step attends to it.
"""

from __future__ import annotations

import torch
from torch import nn

from bisail.core.errors import ShapeError
from bisail.diffusion.configuration_policy import PolicyConfig
from bisail.diffusion.modeling_bmp import BMPTransformer


class PolicyTransformer(BMPTransformer):
    """BMP's backbone with the observation as a second condition token."""

    HEAD = 2  # condition tokens before the motion: time, observation
    config: PolicyConfig

    def add_conditions(self, width: int) -> None:
        self.observation = nn.Sequential(nn.Linear(self.config.obs_dim, width), nn.SiLU(), nn.Linear(width, width))

    def eps(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        if cond is None or cond.shape != (x_t.shape[0], self.config.cond_dim):
            got = None if cond is None else tuple(cond.shape)
            raise ShapeError(f"policy: expected a condition ({x_t.shape[0]}, {self.config.cond_dim}), got {got}")
        return super().eps(x_t, t, cond)

    def head(self, t: torch.Tensor, cond: torch.Tensor | None) -> torch.Tensor:
        """The condition tokens ``(B, HEAD, width)`` from ``t (B,)`` and ``cond (B, cond_dim)``."""
        assert cond is not None  # eps checked it
        return torch.stack([self.time(t), self.observation(cond)], dim=1)
