"""The prior's dataset-level figures against independent computations."""

import numpy as np
import torch
from scipy.spatial.distance import pdist

from bisail.eval.prior_metrics import coverage, mean_pairwise_distance, smoothness


def _motions(n: int, seed: int) -> torch.Tensor:
    return torch.randn(n, 16, 20, generator=torch.Generator().manual_seed(seed)) * 0.1


def test_mean_pairwise_distance_matches_scipy():
    m = _motions(40, 0)
    flat = m.reshape(40, 16, 2, 10)[..., 0:3].reshape(40, -1).numpy()  # both arms' position trajectories
    assert np.isclose(mean_pairwise_distance(m), pdist(flat).mean())


def test_smoothness_hand_checked():
    m = torch.zeros(2, 16, 20)
    n = torch.arange(16.0)
    m[..., 0] = 0.5 * n**2  # second difference 1 in x of the left arm: mean over steps and arms = 1 / 2
    assert np.isclose(smoothness(m), 0.5)
    m[..., 0] = 3 * n  # straight line: 0
    assert np.isclose(smoothness(m), 0.0)


def test_coverage_of_itself_is_one_and_of_nothing_near_is_zero():
    m = _motions(200, 1)
    assert coverage(m, m) == 1.0
    far = m.clone()
    far[..., 0] += 10.0  # the left arm's end points all move away: half the per-arm coverage remains
    assert coverage(far, m) == 0.5
    far[..., 10] += 10.0
    assert coverage(far, m) == 0.0
