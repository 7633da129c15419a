"""A 1D temporal U-Net denoiser (Diffusion Policy's ``ConditionalUnet1D`` design; Table II's first row).

Residual Conv1d blocks over the time axis with GroupNorm and Mish, the diffusion step entering each
block by FiLM (scale and shift); two down-sampling levels (16 -> 8 -> 4 steps) and skip connections.
``width`` is the channel count of the first level (doubling per level); ``layers`` residual blocks
per level.
"""

from __future__ import annotations

from typing import cast

import torch
from torch import nn

from bisail.diffusion.configuration_bmp import BMPConfig
from bisail.diffusion.denoiser import DenoisingNetwork
from bisail.diffusion.modeling_bmp import TimestepMLP


def _groups(channels: int) -> int:
    return next(g for g in (8, 4, 2, 1) if channels % g == 0)


class FiLMResBlock(nn.Module):
    def __init__(self, c_in: int, c_out: int, c_time: int) -> None:
        super().__init__()
        self.conv1 = nn.Sequential(nn.Conv1d(c_in, c_out, 3, padding=1), nn.GroupNorm(_groups(c_out), c_out), nn.Mish())
        self.conv2 = nn.Sequential(
            nn.Conv1d(c_out, c_out, 3, padding=1), nn.GroupNorm(_groups(c_out), c_out), nn.Mish()
        )
        self.film = nn.Sequential(nn.Mish(), nn.Linear(c_time, 2 * c_out))
        self.skip = nn.Conv1d(c_in, c_out, 1) if c_in != c_out else nn.Identity()

    def forward(self, x: torch.Tensor, time: torch.Tensor) -> torch.Tensor:
        scale, shift = self.film(time)[..., None].chunk(2, dim=1)
        h = self.conv1(x) * (1 + scale) + shift
        return self.conv2(h) + self.skip(x)


class TemporalUNet1D(DenoisingNetwork):
    def __init__(self, config: BMPConfig) -> None:
        super().__init__()
        self.config = config.validate()
        c, c_time = config.width, config.width
        chans = [c, 2 * c, 4 * c]
        self.time = TimestepMLP(c_time)
        self.stem = nn.Conv1d(config.dim, chans[0], 3, padding=1)
        self.down = nn.ModuleList()
        for i, ch in enumerate(chans):
            blocks = nn.ModuleList(
                [FiLMResBlock(chans[max(i - 1, 0)] if j == 0 else ch, ch, c_time) for j in range(config.layers)]
            )
            pool = nn.Conv1d(ch, ch, 3, stride=2, padding=1) if i < len(chans) - 1 else nn.Identity()
            self.down.append(nn.ModuleList([blocks, pool]))
        self.up = nn.ModuleList()
        for i in reversed(range(len(chans) - 1)):
            blocks = nn.ModuleList(
                [FiLMResBlock(2 * chans[i] if j == 0 else chans[i], chans[i], c_time) for j in range(config.layers)]
            )
            self.up.append(nn.ModuleList([nn.ConvTranspose1d(chans[i + 1], chans[i], 4, stride=2, padding=1), blocks]))
        self.head = nn.Conv1d(chans[0], config.dim, 1)

    def eps(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        time = self.time(t)
        h = self.stem(x_t.transpose(1, 2))  # (B, C, N)
        skips = []
        for blocks, pool in cast("list[tuple[nn.ModuleList, nn.Module]]", self.down):
            for block in blocks:
                h = block(h, time)
            skips.append(h)
            h = pool(h)
        skips.pop()  # the bottom level feeds the up path directly
        for upsample, blocks in cast("list[tuple[nn.Module, nn.ModuleList]]", self.up):
            h = torch.cat([upsample(h), skips.pop()], dim=1)
            for block in blocks:
                h = block(h, time)
        return self.head(h).transpose(1, 2)

    def forward(self, x_t: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        return self.eps(x_t, t)
