"""Tiny untrained networks for tests that need a motion prior or a task policy of the right shapes
(no shipped model): a one-layer BMP on a fixed ±0.3 normaliser, and a one-layer BowlShelve policy."""

from __future__ import annotations

from pathlib import Path

import torch

from bisail.core.normalizer import MotionNormalizer
from bisail.diffusion import BMPConfig, MotionPrior, NoiseSchedule
from bisail.diffusion.configuration_policy import PolicyConfig
from bisail.diffusion.modeling_policy import PolicyTransformer
from bisail.diffusion.policy import TaskPolicy

# The shipped models, found from the repository root whatever directory pytest runs in.
MODELS = Path(__file__).resolve().parents[1] / "models"


def tiny_normalizer(half: float = 0.3) -> MotionNormalizer:
    return MotionNormalizer(torch.full((20,), -half), torch.full((20,), half))


def tiny_prior(normalizer: MotionNormalizer | None = None) -> MotionPrior:
    return MotionPrior.create(BMPConfig(width=32, layers=1, heads=2), NoiseSchedule(),
                              normalizer or tiny_normalizer(), "aloha")  # fmt: skip


def tiny_policy(prior: MotionPrior, normalizer: MotionNormalizer | None = None, obs_mean: float = 0.0) -> TaskPolicy:
    """A policy sharing ``prior``'s schedule (and its normaliser unless given), observations of 14."""
    config = PolicyConfig(obs_dim=14, width=32, layers=1, heads=2)
    return TaskPolicy(PolicyTransformer(config), config, prior.schedule, normalizer or prior.normalizer,
                      torch.full((14,), obs_mean), torch.ones(14), "bowl_shelve", "aloha")  # fmt: skip
