"""The BMP denoiser: an unconditional transformer encoder over the 16 motion steps (MDM-style).

The diffusion step enters as a token prepended to the sequence (sinusoidal embedding, then an MLP);
positions are learned embeddings; layers are pre-LN. ``eps(x_t, t)`` maps ``(B, N, D)``, ``(B,)`` to
``(B, N, D)``.
"""

from __future__ import annotations

import math
from typing import Any, ClassVar

import torch
from torch import nn

from bisail.diffusion.denoiser import DenoisingNetwork


def timestep_embedding(t: torch.Tensor, width: int, max_period: float = 10_000.0) -> torch.Tensor:
    """Sinusoidal embedding ``(B,) -> (B, width)`` of integer diffusion steps."""
    half = width // 2
    freqs = torch.exp(-math.log(max_period) * torch.arange(half, dtype=torch.float32, device=t.device) / half)
    args = t.float()[:, None] * freqs[None]
    emb = torch.cat([torch.cos(args), torch.sin(args)], dim=-1)
    return emb if width % 2 == 0 else torch.cat([emb, torch.zeros_like(emb[:, :1])], dim=-1)


def encoder_stack(width: int, heads: int, ff_mult: int, dropout: float, layers: int) -> nn.TransformerEncoder:
    """Pre-LN transformer encoder layers (GELU, batch first)."""
    layer = nn.TransformerEncoderLayer(
        width, heads, ff_mult * width, dropout, activation="gelu", batch_first=True, norm_first=True
    )
    return nn.TransformerEncoder(layer, layers, enable_nested_tensor=False)


class TimestepMLP(nn.Module):
    def __init__(self, width: int) -> None:
        super().__init__()
        self.width = width
        self.net = nn.Sequential(nn.Linear(width, width), nn.SiLU(), nn.Linear(width, width))

    def forward(self, t: torch.Tensor) -> torch.Tensor:
        return self.net(timestep_embedding(t, self.width))


class BMPTransformer(DenoisingNetwork):
    """Transformer-encoder denoiser (the paper's BMP), and the backbone the task policies extend:
    ``HEAD`` condition tokens (here the diffusion step alone) before the motion tokens, learned
    positions over both, and the motion tokens' outputs as the noise estimate. A subclass adds its
    condition modules (``add_conditions``, made before the positions so a seed initialises what it
    did) and says how its tokens are made (``head``); the parameter names are the checkpoints'."""

    HEAD: ClassVar[int] = 1  # condition tokens before the motion: time

    def __init__(self, config: Any) -> None:
        super().__init__()
        self.config = config.validate()
        w = config.width
        self.input = nn.Linear(config.dim, w)
        self.time = TimestepMLP(w)
        self.add_conditions(w)
        self.position = nn.Parameter(torch.randn(1, config.horizon + self.HEAD, w) * 0.02)
        self.encoder = encoder_stack(w, config.heads, config.ff_mult, config.dropout, config.layers)
        self.norm = nn.LayerNorm(w)
        self.output = nn.Linear(w, config.dim)

    def add_conditions(self, width: int) -> None:
        """The modules of the condition tokens besides the step's (none for the unconditional prior)."""

    def head(self, t: torch.Tensor, cond: torch.Tensor | None) -> torch.Tensor:
        """The condition tokens ``(B, HEAD, width)``."""
        return self.time(t)[:, None]

    def eps(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        tokens = torch.cat([self.head(t, cond), self.input(x_t)], dim=1) + self.position[:, : x_t.shape[1] + self.HEAD]
        return self.output(self.norm(self.encoder(tokens)[:, self.HEAD :]))

    def forward(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        return self.eps(x_t, t, cond)
