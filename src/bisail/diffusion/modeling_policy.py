"""The task policy's denoiser: BMP's transformer encoder over [time | observation | motion] tokens.

``eps(x_t (B, N, D), t (B,), cond (B, obs_dim)) -> (B, N, D)``: the observation (already standardised
by the policy) enters as a token made by an MLP, so every motion step attends to it.
"""

from __future__ import annotations

import torch
from torch import nn

from bisail.core.errors import ShapeError
from bisail.diffusion.configuration_policy import PolicyConfig
from bisail.diffusion.modeling_bmp import TimestepMLP, encoder_stack


class PolicyTransformer(nn.Module):
    def __init__(self, config: PolicyConfig) -> None:
        super().__init__()
        self.config = config.validate()
        w = config.width
        self.input = nn.Linear(config.dim, w)
        self.time = TimestepMLP(w)
        self.observation = nn.Sequential(nn.Linear(config.obs_dim, w), nn.SiLU(), nn.Linear(w, w))
        self.position = nn.Parameter(torch.randn(1, config.horizon + 2, w) * 0.02)
        self.encoder = encoder_stack(w, config.heads, config.ff_mult, config.dropout, config.layers)
        self.norm = nn.LayerNorm(w)
        self.output = nn.Linear(w, config.dim)

    def eps(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        if cond is None or cond.shape != (x_t.shape[0], self.config.obs_dim):
            got = None if cond is None else tuple(cond.shape)
            raise ShapeError(f"policy: expected an observation ({x_t.shape[0]}, {self.config.obs_dim}), got {got}")
        head = torch.stack([self.time(t), self.observation(cond)], dim=1)
        tokens = torch.cat([head, self.input(x_t)], dim=1) + self.position[:, : x_t.shape[1] + 2]
        return self.output(self.norm(self.encoder(tokens)[:, 2:]))

    def forward(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        return self.eps(x_t, t, cond)
