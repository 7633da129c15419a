"""The transformer variants of the paper's Table II, beside BMP's encoder (``modeling_bmp.py``).

- ``transformer_decoder``: decoder-only (GPT-style): the same token layout as BMP, causal attention.
- ``transformer_encoder_decoder``: an encoder over [time token | motion tokens], and a decoder whose
  learned step queries (plus the time embedding) cross-attend to it.

Both keep the ``eps(x_t (B, N, D), t (B,), cond=None) -> (B, N, D)`` contract.
"""

from __future__ import annotations

import torch
from torch import nn

from bisail.diffusion.configuration_bmp import BMPConfig
from bisail.diffusion.denoiser import DenoisingNetwork
from bisail.diffusion.modeling_bmp import TimestepMLP


def _encoder_layer(cfg: BMPConfig) -> nn.TransformerEncoderLayer:
    return nn.TransformerEncoderLayer(
        cfg.width, cfg.heads, cfg.ff_mult * cfg.width, cfg.dropout, activation="gelu", batch_first=True, norm_first=True
    )


def _decoder_layer(cfg: BMPConfig) -> nn.TransformerDecoderLayer:
    return nn.TransformerDecoderLayer(
        cfg.width, cfg.heads, cfg.ff_mult * cfg.width, cfg.dropout, activation="gelu", batch_first=True, norm_first=True
    )


class _TokenDenoiser(DenoisingNetwork):
    """What both variants share: motion and step embeddings, learned positions, the output head."""

    def __init__(self, config: BMPConfig) -> None:
        super().__init__()
        self.config = config.validate()
        w = config.width
        self.input, self.time = nn.Linear(config.dim, w), TimestepMLP(w)
        self.position = nn.Parameter(torch.randn(1, config.horizon + 1, w) * 0.02)
        self.norm, self.output = nn.LayerNorm(w), nn.Linear(w, config.dim)

    def forward(self, x_t: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        return self.eps(x_t, t)


class DecoderOnlyTransformer(_TokenDenoiser):
    """Causal self-attention over [time token | motion tokens]: step n sees only steps <= n."""

    causal: torch.Tensor  # (N + 1, N + 1) additive mask, a buffer

    def __init__(self, config: BMPConfig) -> None:
        super().__init__(config)
        self.blocks = nn.TransformerEncoder(_encoder_layer(config), config.layers, enable_nested_tensor=False)
        mask = torch.triu(torch.full((config.horizon + 1, config.horizon + 1), float("-inf")), diagonal=1)
        self.register_buffer("causal", mask, persistent=False)

    def eps(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        n = x_t.shape[1] + 1
        tokens = torch.cat([self.time(t)[:, None], self.input(x_t)], dim=1) + self.position[:, :n]
        return self.output(self.norm(self.blocks(tokens, mask=self.causal[:n, :n])[:, 1:]))


class EncoderDecoderTransformer(_TokenDenoiser):
    """``layers`` encoder layers over the noisy motion, ``layers`` decoder layers from step queries."""

    def __init__(self, config: BMPConfig) -> None:
        super().__init__(config)
        self.queries = nn.Parameter(torch.randn(1, config.horizon, config.width) * 0.02)
        self.encoder = nn.TransformerEncoder(_encoder_layer(config), config.layers, enable_nested_tensor=False)
        self.decoder = nn.TransformerDecoder(_decoder_layer(config), config.layers)

    def eps(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        n = x_t.shape[1]
        time = self.time(t)[:, None]
        memory = self.encoder(torch.cat([time, self.input(x_t)], dim=1) + self.position[:, : n + 1])
        queries = self.queries[:, :n].expand(x_t.shape[0], -1, -1) + time
        return self.output(self.norm(self.decoder(queries, memory)))
