"""The task policy's denoiser: BMP's transformer encoder over [time | observation | motion] tokens.

``eps(x_t (B, N, D), t (B,), cond (B, obs_dim)) -> (B, N, D)``: the observation (already standardised
by the policy) enters as a token made by an MLP, so every motion step attends to it.
"""

from __future__ import annotations

import torch
from torch import nn

from bisail.core.errors import ShapeError
from bisail.diffusion.configuration_policy import PolicyConfig
from bisail.diffusion.denoiser import DenoisingNetwork
from bisail.diffusion.modeling_bmp import TimestepMLP, encoder_stack


class PolicyTransformer(DenoisingNetwork):
    HEAD = 2  # condition tokens before the motion: time, observation

    def __init__(self, config: PolicyConfig) -> None:
        super().__init__()
        self.config = config.validate()
        w = config.width
        self.input = nn.Linear(config.dim, w)
        self.time = TimestepMLP(w)
        self.observation = nn.Sequential(nn.Linear(config.obs_dim, w), nn.SiLU(), nn.Linear(w, w))
        self.position = nn.Parameter(torch.randn(1, config.horizon + self.HEAD, w) * 0.02)
        self.encoder = encoder_stack(w, config.heads, config.ff_mult, config.dropout, config.layers)
        self.norm = nn.LayerNorm(w)
        self.output = nn.Linear(w, config.dim)

    def eps(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        if cond is None or cond.shape != (x_t.shape[0], self.config.cond_dim):
            got = None if cond is None else tuple(cond.shape)
            raise ShapeError(f"policy: expected a condition ({x_t.shape[0]}, {self.config.cond_dim}), got {got}")
        tokens = torch.cat([self.head(t, cond), self.input(x_t)], dim=1) + self.position[:, : x_t.shape[1] + self.HEAD]
        return self.output(self.norm(self.encoder(tokens)[:, self.HEAD :]))

    def head(self, t: torch.Tensor, cond: torch.Tensor) -> torch.Tensor:
        """The condition tokens ``(B, HEAD, width)`` from ``t (B,)`` and ``cond (B, cond_dim)``."""
        return torch.stack([self.time(t), self.observation(cond)], dim=1)

    def forward(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        return self.eps(x_t, t, cond)
