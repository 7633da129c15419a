"""The motion encoder behind the prior's FID, and the Fréchet distance itself.

As in motion-generation work (Action2Motion, MDM on HumanAct12), FID is computed on the features of
a recognition network trained on the real data, not on raw coordinates. Ours reads a relative Motion
``(B, 16, 20)`` with a small temporal conv net and is trained, on the generated dataset, to recognise
the labels each motion was generated with (arm pairing: symmetric / mirrored / independent; gripper
pattern: open / closed / open-close / close-open) and to regress both arms' end displacements, so its
features respond to coordination, gripper timing and where the arms go. The features are the
``feature``-wide layer before the heads.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
from scipy import linalg
from torch import nn
from torch.nn import functional as F

from bisail.core.errors import CheckpointError, ConfigError, ShapeError
from bisail.core.motion import MOTION_DIM, POSITION_CHANNELS
from bisail.diffusion.checkpoint import build_for_weights, load_checkpoint, save_checkpoint
from bisail.diffusion.configuration_bmp import check_sizes

KIND = "bisail.motion_encoder"
N_PAIRINGS, N_GRIPPER_PATTERNS = 3, 4  # bisail.datagen.pipeline.PAIRINGS / GRIPPER_PATTERNS
_END = list(POSITION_CHANNELS)  # both arms' position coordinates in the Motion layout


@dataclass(frozen=True)
class MotionEncoderConfig:
    width: int = 64
    feature: int = 64
    horizon: int = 16
    dim: int = MOTION_DIM

    def validate(self) -> MotionEncoderConfig:
        check_sizes("motion encoder config", self)
        if min(self.width, self.feature, self.horizon, self.dim) < 1:
            raise ConfigError("motion encoder: expected positive width, feature, horizon and dim")
        return self


class MotionEncoder(nn.Module):
    """Relative motions ``(B, N, 20)`` (metres) -> features ``(B, feature)``; standardises its input
    with the mean and std of its training data (buffers, saved with the weights)."""

    mean: torch.Tensor  # (D,) buffers: the training data's per-channel statistics
    std: torch.Tensor

    def __init__(self, config: MotionEncoderConfig) -> None:
        super().__init__()
        self.config = config.validate()
        w = config.width
        self.register_buffer("mean", torch.zeros(config.dim))
        self.register_buffer("std", torch.ones(config.dim))
        self.convs = nn.ModuleList(
            [nn.Conv1d(config.dim, w, 3, padding=1), nn.Conv1d(w, w, 3, padding=1), nn.Conv1d(w, w, 3, padding=1)]
        )
        self.project = nn.Linear(2 * w, config.feature)
        self.pairing = nn.Linear(config.feature, N_PAIRINGS)
        self.gripper = nn.Linear(config.feature, N_GRIPPER_PATTERNS)
        self.end = nn.Linear(config.feature, len(_END))

    def features(self, motion: torch.Tensor) -> torch.Tensor:
        """``(B, N, D)`` -> ``(B, feature)``."""
        if motion.ndim != 3 or motion.shape[1:] != (self.config.horizon, self.config.dim):
            raise ShapeError(
                f"motion encoder: expected motions (B, {self.config.horizon}, {self.config.dim}), "
                f"got {tuple(motion.shape)}"
            )
        h = ((motion.float() - self.mean) / self.std).transpose(1, 2)  # (B, D, N)
        for k, conv in enumerate(self.convs):
            h = F.gelu(conv(h)) + (h if k > 0 else 0)
        pooled = torch.cat([h.mean(-1), h.amax(-1)], dim=-1)
        return torch.tanh(self.project(pooled))

    def forward(self, motion: torch.Tensor) -> dict[str, torch.Tensor]:
        f = self.features(motion)
        return {"pairing": self.pairing(f), "gripper": self.gripper(f), "end": self.end(f)}

    # -- checkpoints --------------------------------------------------------------------------

    def save(self, directory: str | Path, embodiment: str, meta: dict[str, Any]) -> Path:
        config = {"kind": KIND, "embodiment": embodiment, "network": asdict(self.config), "meta": meta}
        return save_checkpoint(directory, self.state_dict(), config)

    @classmethod
    def load(cls, directory: str | Path) -> tuple[MotionEncoder, dict[str, Any]]:
        """The encoder (in eval mode) and its config.json."""
        weights, cfg = load_checkpoint(directory, KIND)
        try:
            config = MotionEncoderConfig(**cfg["network"])
        except (KeyError, TypeError) as exc:
            raise CheckpointError(f"{directory}: config.json has no valid 'network' ({exc})") from None
        encoder = build_for_weights(lambda: cls(config), weights, Path(directory))
        return encoder.eval(), cfg


@dataclass(frozen=True)
class EncoderTrainConfig:
    steps: int = 3000
    batch: int = 512
    lr: float = 1e-3
    seed: int = 0


def _end_target(motion: torch.Tensor) -> torch.Tensor:
    return motion[:, -1, _END]


def train_encoder(
    train: torch.Tensor,
    train_labels: dict[str, torch.Tensor],
    val: torch.Tensor,
    val_labels: dict[str, torch.Tensor],
    config: MotionEncoderConfig,
    cfg: EncoderTrainConfig,
    on_step: Callable[[int, float], None] | None = None,
) -> tuple[MotionEncoder, dict[str, float]]:
    """Train on motions ``(M, N, D)`` with integer ``pairing`` and ``gripper`` labels ``(M,)``; returns
    the encoder and its validation figures (label accuracies, end-displacement RMSE in metres)."""
    for key in ("pairing", "gripper"):
        if key not in train_labels or key not in val_labels:
            raise ConfigError(f"motion encoder: training needs per-motion '{key}' labels")
    torch.manual_seed(cfg.seed)
    gen = torch.Generator().manual_seed(cfg.seed + 1)
    encoder = MotionEncoder(config)
    encoder.mean.copy_(train.reshape(-1, config.dim).mean(0))
    encoder.std.copy_(train.reshape(-1, config.dim).std(0).clamp_min(1e-6))
    end_scale = _end_target(train).std(0).clamp_min(1e-6)
    optimizer = torch.optim.AdamW(encoder.parameters(), lr=cfg.lr, weight_decay=1e-4)
    scheduler = torch.optim.lr_scheduler.LambdaLR(
        optimizer, lambda s: 0.5 * (1 + math.cos(math.pi * min(s / max(cfg.steps, 1), 1.0)))
    )
    pairing, gripper = train_labels["pairing"].long(), train_labels["gripper"].long()
    for step in range(1, cfg.steps + 1):
        idx = torch.randint(0, len(train), (cfg.batch,), generator=gen)
        out = encoder(train[idx])
        loss = (
            F.cross_entropy(out["pairing"], pairing[idx])
            + F.cross_entropy(out["gripper"], gripper[idx])
            + F.mse_loss(out["end"], _end_target(train[idx]) / end_scale)
        )
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()
        scheduler.step()
        if on_step is not None:
            on_step(step, float(loss.detach()))
    encoder.eval()
    with torch.no_grad():
        out = encoder(val)
        figures = {
            "val_pairing_accuracy": float((out["pairing"].argmax(-1) == val_labels["pairing"].long()).float().mean()),
            "val_gripper_accuracy": float((out["gripper"].argmax(-1) == val_labels["gripper"].long()).float().mean()),
            "val_end_rmse_m": float(((out["end"] * end_scale - _end_target(val)) ** 2).mean().sqrt()),
        }
    return encoder, figures


@torch.no_grad()
def fid_features(encoder: MotionEncoder, motion: torch.Tensor, batch: int = 4096) -> np.ndarray:
    """The features FID compares, ``(B, feature)`` as float64 numpy, in batches (not ``core.encode``,
    which turns poses into motions)."""
    return np.concatenate(
        [encoder.features(motion[k : k + batch]).double().numpy() for k in range(0, len(motion), batch)]
    )


def frechet_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Fréchet distance between Gaussians fitted to feature sets ``a (n, F)`` and ``b (m, F)``:
    ``|mu_a - mu_b|^2 + tr(S_a + S_b - 2 (S_a S_b)^(1/2))``."""
    if a.ndim != 2 or b.ndim != 2 or a.shape[1] != b.shape[1] or min(len(a), len(b)) < 2:
        raise ShapeError(f"FID: expected two (n, F) feature sets with n >= 2, got {a.shape} and {b.shape}")
    mu_a, mu_b = a.mean(0), b.mean(0)
    cov_a, cov_b = np.atleast_2d(np.cov(a, rowvar=False)), np.atleast_2d(np.cov(b, rowvar=False))
    with warnings.catch_warnings():  # a singular product is handled below, as the reference FID code does
        warnings.simplefilter("ignore", linalg.LinAlgWarning)
        root = linalg.sqrtm(cov_a @ cov_b)
        if not np.isfinite(root).all():
            eye = 1e-6 * np.eye(len(cov_a))
            root = linalg.sqrtm((cov_a + eye) @ (cov_b + eye))
    root = np.real(root)
    return float(((mu_a - mu_b) ** 2).sum() + np.trace(cov_a + cov_b - 2 * root))
