"""Sizes of the Bimanual Motion Prior network (an MDM-style transformer encoder)."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

from bisail.core.errors import ConfigError
from bisail.core.motion import HORIZON, MOTION_DIM

ARCHITECTURES = ("transformer_encoder", "transformer_decoder", "transformer_encoder_decoder", "unet1d")


@dataclass(frozen=True)
class BMPConfig:
    """``architecture`` names the denoiser family (Table II's rows); the default is BMP's encoder."""

    architecture: str = "transformer_encoder"
    width: int = 128
    layers: int = 4
    heads: int = 4
    ff_mult: int = 2
    dropout: float = 0.1
    horizon: int = HORIZON
    dim: int = MOTION_DIM

    def validate(self) -> BMPConfig:
        if self.architecture not in ARCHITECTURES:
            raise ConfigError(f"architecture '{self.architecture}': expected one of {', '.join(ARCHITECTURES)}")
        if self.width % self.heads:
            raise ConfigError(f"width {self.width} must be divisible by heads {self.heads}")
        if self.layers < 1 or self.width < 8:
            raise ConfigError("BMP: expected at least 1 layer and width >= 8")
        return self

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> BMPConfig:
        try:
            return cls(**data).validate()
        except TypeError as exc:
            raise ConfigError(f"BMP config: {exc}") from None
