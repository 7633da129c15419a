"""``MotionPrior``: the BMP network with its noise schedule and normaliser, sampling and checkpoints."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch

from bisail.core.errors import CheckpointError, ConfigError
from bisail.core.normalizer import MotionNormalizer
from bisail.diffusion.checkpoint import (
    build_for_weights,
    check_motion_shape,
    load_checkpoint,
    read_shared,
    save_checkpoint,
    write_shared,
)
from bisail.diffusion.configuration_bmp import BMPConfig
from bisail.diffusion.denoiser import DenoisingNetwork
from bisail.diffusion.networks import build_network
from bisail.diffusion.schedule import NoiseSchedule

KIND = "bisail.motion_prior"


@dataclass
class PriorSample:
    """Samples in both forms: ``normalized (n, N, D)`` (the model's space) and ``motion (n, N, D)``
    (relative Motion layout, metres)."""

    normalized: torch.Tensor
    motion: torch.Tensor


class MotionPrior:
    """An unconditional diffusion model over bimanual motions (a ``Denoiser``)."""

    def __init__(
        self,
        network: DenoisingNetwork,
        config: BMPConfig,
        schedule: NoiseSchedule,
        normalizer: MotionNormalizer,
        embodiment: str,
        meta: dict[str, Any] | None = None,
    ) -> None:
        self.network, self.config, self.schedule, self.normalizer = network, config, schedule, normalizer
        self.embodiment, self.meta = embodiment, meta or {}
        self.network.eval()

    @classmethod
    def create(
        cls, config: BMPConfig, schedule: NoiseSchedule, normalizer: MotionNormalizer, embodiment: str
    ) -> MotionPrior:
        return cls(build_network(config), config, schedule, normalizer, embodiment)

    @property
    def device(self) -> torch.device:
        return next(self.network.parameters()).device

    def eps(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        """Noise prediction in the normalised space, ``(B, N, D)``, ``(B,)`` -> ``(B, N, D)``."""
        return self.network.eps(x_t, t)

    @torch.inference_mode()
    def sample(self, n: int, steps: int | None = None, generator: torch.Generator | None = None) -> PriorSample:
        """``n`` motions by DDIM (``steps`` default 10) from ``N(0, I)``."""
        shape = (n, self.config.horizon, self.config.dim)
        noise = torch.randn(shape, generator=generator, device=self.device)
        x0 = self.schedule.sample(self.eps, noise, steps)
        return PriorSample(x0, self.normalizer.inverse(x0))

    def save(self, directory: str | Path) -> Path:
        return save_checkpoint(
            directory,
            self.network.state_dict(),
            {"kind": KIND, **write_shared(self)},
        )

    @classmethod
    def load(cls, directory: str | Path, device: str | torch.device = "cpu") -> MotionPrior:
        weights, cfg = load_checkpoint(directory, KIND)
        schedule, normalizer, embodiment = read_shared(cfg, directory)
        if "network" not in cfg:
            raise CheckpointError(f"{directory}: config.json lacks 'network'")
        try:
            config = BMPConfig.from_dict(cfg["network"])
        except ConfigError as exc:
            raise CheckpointError(f"{directory}: {exc}") from None
        check_motion_shape(config, Path(directory))
        network = build_for_weights(lambda: build_network(config), weights, Path(directory))
        return cls(network.to(device), config, schedule, normalizer, embodiment, cfg.get("meta", {}))
