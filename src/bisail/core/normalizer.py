"""``MotionNormalizer``: min-max to [-1, 1] for positions and grippers, rot6d passed through.

One per embodiment, fitted on the prior's dataset and saved with every checkpoint trained for it
(DESIGN.md, "Normaliser"): composed scores of the prior and the task policy must live in one space.

Naming, everywhere a motion is a bare ``(B, 16, 20)`` tensor: ``x`` (``x_t``, ``x0``, ``original_x``,
``train_x``) is a normalised motion, what networks and samplers see; ``motion`` (``original``,
``candidates``, ``Adaptation.motion``) is one in the relative Motion layout, in metres, what decodes
to poses and executes. ``transform`` goes from the second to the first, ``inverse`` back.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import torch

from bisail.core.errors import ConfigError, ShapeError
from bisail.core.files import read_data, write_atomic
from bisail.core.motion import MOTION_DIM, SCALED_CHANNELS

SCHEMA_VERSION = 1
# A channel whose range is below this (e.g. step 0 of relative positions) is only centred, not scaled.
_MIN_RANGE = 1e-6


class MotionNormalizer:
    """Per-channel affine map ``x -> (x - low) / (high - low) * 2 - 1`` on ``SCALED_CHANNELS``."""

    def __init__(self, low: torch.Tensor, high: torch.Tensor) -> None:
        """``low``, ``high``: ``(20,)`` per-channel bounds; only ``SCALED_CHANNELS`` are used."""
        low = torch.as_tensor(low, dtype=torch.float64)
        high = torch.as_tensor(high, dtype=torch.float64)
        if low.shape != (MOTION_DIM,) or high.shape != (MOTION_DIM,):
            raise ShapeError(f"normaliser bounds: expected shape ({MOTION_DIM},), got {tuple(low.shape)}")
        if not (torch.isfinite(low).all() and torch.isfinite(high).all()) or (high < low).any():
            raise ConfigError("normaliser bounds: expected finite values with high >= low")
        self.low, self.high = low, high
        mask = torch.zeros(MOTION_DIM, dtype=torch.bool)
        mask[list(SCALED_CHANNELS)] = True
        span = torch.where(high - low < _MIN_RANGE, torch.full_like(low, 2.0), high - low)
        # x_norm = x * scale + offset on scaled channels, identity elsewhere.
        self._scale = torch.where(mask, 2.0 / span, torch.ones_like(low))
        self._offset = torch.where(mask, -1.0 - low * self._scale, torch.zeros_like(low))
        degenerate = mask & (high - low < _MIN_RANGE)
        self._offset = torch.where(degenerate, -(low + high) / 2 * self._scale, self._offset)

    @classmethod
    def fit(cls, motions: torch.Tensor) -> MotionNormalizer:
        """Fit on a dataset of motions ``(M, N, 20)`` (any float dtype)."""
        if motions.ndim != 3 or motions.shape[-1] != MOTION_DIM or motions.shape[0] == 0:
            raise ShapeError(f"motions: expected a non-empty (M, N, {MOTION_DIM}), got {tuple(motions.shape)}")
        flat = motions.reshape(-1, MOTION_DIM).to(torch.float64)
        return cls(flat.min(dim=0).values, flat.max(dim=0).values)

    def _affine(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        if x.shape[-1] != MOTION_DIM:
            raise ShapeError(f"motion: expected last dimension {MOTION_DIM}, got {tuple(x.shape)}")
        return self._scale.to(x), self._offset.to(x)

    def transform(self, x: torch.Tensor) -> torch.Tensor:
        """Motions ``(..., 20)`` -> normalised motions, same shape and dtype."""
        scale, offset = self._affine(x)
        return x * scale + offset

    def inverse(self, x: torch.Tensor) -> torch.Tensor:
        """Normalised motions ``(..., 20)`` -> motions, same shape and dtype."""
        scale, offset = self._affine(x)
        return (x - offset) / scale

    def covers(self, motions: torch.Tensor, tol: float = 1e-6) -> torch.Tensor:
        """Which motions ``(M, N, 20)`` lie within the bounds on every scaled channel ``(M,)`` bool: those
        a model trained with this normaliser saw the like of (its samples are clipped to that range)."""
        scaled = list(SCALED_CHANNELS)
        x = motions[..., scaled].to(torch.float64)
        return ((x >= self.low[scaled] - tol) & (x <= self.high[scaled] + tol)).flatten(1).all(dim=1)

    def to_dict(self) -> dict[str, Any]:
        return {
            "schema_version": SCHEMA_VERSION,
            "kind": "minmax",
            "scaled_channels": list(SCALED_CHANNELS),
            "low": self.low.tolist(),
            "high": self.high.tolist(),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> MotionNormalizer:
        if not isinstance(data, dict):
            raise ConfigError(f"normaliser: expected a JSON object, got {type(data).__name__}")
        try:
            if data.get("schema_version") != SCHEMA_VERSION or data.get("kind") != "minmax":
                raise ConfigError(
                    f"normaliser: expected schema_version {SCHEMA_VERSION} and kind 'minmax', got "
                    f"{data.get('schema_version')!r} and {data.get('kind')!r}"
                )
            return cls(torch.tensor(data["low"], dtype=torch.float64), torch.tensor(data["high"], dtype=torch.float64))
        except (KeyError, TypeError, ValueError) as exc:
            raise ConfigError(f"normaliser: malformed data ({exc})") from None

    def save(self, path: str | Path) -> None:
        """Write JSON atomically (a temporary file renamed over ``path``)."""
        write_atomic(path, json.dumps(self.to_dict(), indent=2, allow_nan=False))

    @classmethod
    def load(cls, path: str | Path) -> MotionNormalizer:
        return cls.from_dict(read_data(path, "normaliser file", fmt="json"))
