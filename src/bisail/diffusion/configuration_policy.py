"""Sizes of the task diffusion policy (the paper's DP p_theta(tau | o))."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

from bisail.core.errors import ConfigError
from bisail.core.motion import HORIZON, MOTION_DIM
from bisail.diffusion.configuration_bmp import check_sizes


@dataclass(frozen=True)
class PolicyConfig:
    """A transformer encoder like BMP's with one more token: the observation ``(obs_dim,)``."""

    obs_dim: int
    width: int = 64
    layers: int = 3
    heads: int = 4
    ff_mult: int = 2
    dropout: float = 0.0
    horizon: int = HORIZON
    dim: int = MOTION_DIM

    @property
    def cond_dim(self) -> int:
        """The width of the condition vector the network reads."""
        return self.obs_dim

    def validate(self) -> PolicyConfig:
        check_sizes("policy config", self)
        if self.obs_dim < 1 or self.layers < 1 or self.width < 8 or self.width % self.heads:
            raise ConfigError("policy: expected obs_dim >= 1, layers >= 1, width >= 8 divisible by heads")
        return self

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> PolicyConfig:
        try:
            return cls(**data).validate()
        except TypeError as exc:
            raise ConfigError(f"policy config: {exc}") from None
