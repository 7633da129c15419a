"""Sizes of the language-conditioned task policy p_theta(tau | o, l) (the YAY / LATTE-style baseline)."""

from __future__ import annotations

from dataclasses import dataclass

from bisail.core.errors import ConfigError
from bisail.diffusion.configuration_policy import PolicyConfig

TEXT_DIM = 384  # all-MiniLM-L6-v2's sentence embedding


@dataclass(frozen=True)
class LangPolicyConfig(PolicyConfig):
    """The task policy's transformer with one more token: the feedback's sentence embedding
    ``(text_dim,)``, projected by an MLP. The condition is ``[observation (obs_dim) | text (text_dim)]``."""

    text_dim: int = TEXT_DIM

    @property
    def cond_dim(self) -> int:
        return self.obs_dim + self.text_dim

    def validate(self) -> LangPolicyConfig:
        super().validate()
        if self.text_dim < 1:
            raise ConfigError("language policy: expected text_dim >= 1")
        return self

    @classmethod
    def from_dict(cls, data: dict) -> LangPolicyConfig:
        try:
            return cls(**data).validate()
        except TypeError as exc:
            raise ConfigError(f"language policy config: {exc}") from None
