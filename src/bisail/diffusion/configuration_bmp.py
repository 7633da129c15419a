"""Sizes of the Bimanual Motion Prior network (an MDM-style transformer encoder)."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

from bisail.core.errors import ConfigError
from bisail.core.motion import HORIZON, MOTION_DIM

ARCHITECTURES = ("transformer_encoder", "transformer_decoder", "transformer_encoder_decoder", "unet1d")
# Sizes no network of this package comes near; a config beyond them (a hostile or corrupt checkpoint)
# is refused before anything is built, even on the meta device (10^6 layers take minutes to build).
SIZE_LIMITS = {"width": 16384, "layers": 256, "heads": 256, "ff_mult": 64, "horizon": 1024, "dim": 1024,
               "obs_dim": 65536, "feature": 16384}  # fmt: skip


def check_sizes(what: str, config: Any) -> None:
    """Each integer size field of ``config`` (a dataclass) is an int within ``SIZE_LIMITS``."""
    for name, limit in SIZE_LIMITS.items():
        value = getattr(config, name, None)
        if value is None:
            continue
        if not isinstance(value, int) or isinstance(value, bool):
            raise ConfigError(f"{what}: {name} {value!r} is not an integer")
        if not 1 <= value <= limit:
            raise ConfigError(f"{what}: {name} {value} outside 1..{limit}")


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
        check_sizes("BMP config", self)
        if not isinstance(self.dropout, (int, float)) or not 0 <= self.dropout < 1:
            raise ConfigError(f"BMP config: dropout {self.dropout!r} outside [0, 1)")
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
