"""FID, the motion encoder, the Table II runner and the prior plots."""

import json

import numpy as np
import pytest
import torch

from bisail.core import CheckpointError
from bisail.diffusion import BMPConfig
from bisail.diffusion.data import MotionData
from bisail.eval.motion_encoder import (
    EncoderTrainConfig,
    MotionEncoder,
    MotionEncoderConfig,
    fid_features,
    frechet_distance,
    train_encoder,
)
from bisail.eval.prior_plots import pca_project, plot_prior
from bisail.eval.prior_variants import Budget, Variant, run_variant
from clitools import assert_one_line_error, run_main


def test_frechet_distance_hand_checked():
    rng = np.random.default_rng(0)
    a = rng.normal(size=(500, 4)) @ rng.normal(size=(4, 4))
    assert frechet_distance(a, a) == pytest.approx(0.0, abs=1e-6)
    # b = s a + c: mu_b = s mu_a + c, cov_b = s^2 cov_a, (cov_a cov_b)^(1/2) = s cov_a,
    # so FD = |(s - 1) mu_a + c|^2 + (1 - s)^2 tr(cov_a).
    c, s = np.array([1.0, -2.0, 0.5, 0.0]), 3.0
    expected = (((s - 1) * a.mean(0) + c) ** 2).sum() + (1 - s) ** 2 * np.trace(np.cov(a, rowvar=False))
    assert frechet_distance(a, s * a + c) == pytest.approx(expected, rel=1e-6)
    # 1-D: (mu_a - mu_b)^2 + (sigma_a - sigma_b)^2
    x, y = rng.normal(1.0, 2.0, size=(300, 1)), rng.normal(-1.0, 0.5, size=(400, 1))
    closed = (x.mean() - y.mean()) ** 2 + (x.std(ddof=1) - y.std(ddof=1)) ** 2
    assert frechet_distance(x, y) == pytest.approx(closed, rel=1e-6)


def _labelled(n: int, seed: int) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
    """Motions whose right arm copies (pairing 0) or mirrors in y (pairing 1) the left arm, and whose
    grippers stay open (0) or close (1)."""
    g = torch.Generator().manual_seed(seed)
    pairing = torch.randint(0, 2, (n,), generator=g)
    gripper = torch.randint(0, 2, (n,), generator=g)
    x = torch.zeros(n, 16, 20)
    ramp = torch.linspace(0, 1, 16)
    end = 0.2 * torch.randn(n, 3, generator=g)
    x[..., 0:3] = ramp[None, :, None] * end[:, None]
    x[..., 10:13] = x[..., 0:3]
    x[..., 11] = torch.where(pairing[:, None] == 1, -x[..., 1], x[..., 1])
    x[..., 3] = x[..., 7] = x[..., 13] = x[..., 17] = 1.0
    grip = torch.where(gripper[:, None] == 1, 1 - ramp[None], torch.ones(1, 16))
    x[..., 9] = x[..., 19] = grip
    return x + 0.003 * torch.randn(x.shape, generator=g), {"pairing": pairing, "gripper": gripper}


@pytest.fixture(scope="module")
def encoder():
    train, train_labels = _labelled(4000, 0)
    val, val_labels = _labelled(500, 1)
    cfg = EncoderTrainConfig(steps=300, batch=128, lr=3e-3)
    return train_encoder(train, train_labels, val, val_labels, MotionEncoderConfig(width=32, feature=16), cfg)


def test_encoder_learns_the_generating_labels(encoder):
    _, figures = encoder
    assert figures["val_pairing_accuracy"] > 0.9 and figures["val_gripper_accuracy"] > 0.95
    assert figures["val_end_rmse_m"] < 0.1  # end displacements have std 0.2 m


def test_fid_on_encoder_features_separates_distributions(encoder):
    enc, _ = encoder
    a, _ = _labelled(800, 2)
    b, _ = _labelled(800, 3)
    shifted = b.clone()
    shifted[..., 11] = -shifted[..., 11]  # every copy becomes a mirror and vice versa... and more
    shifted[..., 10:13] += torch.linspace(0, 0.3, 16)[None, :, None]
    same, other = (
        frechet_distance(fid_features(enc, a), fid_features(enc, b)),
        frechet_distance(fid_features(enc, a), fid_features(enc, shifted)),
    )
    assert other > 10 * same


def test_encoder_checkpoint_round_trip(encoder, tmp_path):
    enc, figures = encoder
    enc.save(tmp_path / "enc", "aloha", figures)
    again, cfg = MotionEncoder.load(tmp_path / "enc")
    x, _ = _labelled(64, 4)
    assert torch.equal(enc.features(x), again.features(x)) and cfg["embodiment"] == "aloha"
    with pytest.raises(CheckpointError, match=r"a 'bisail\.motion_encoder' checkpoint"):
        from bisail.diffusion import MotionPrior

        MotionPrior.load(tmp_path / "enc")


def test_table2_run_trains_scores_and_is_reused(encoder, tmp_path):
    enc, _ = encoder
    train, _ = _labelled(2000, 5)
    val, _ = _labelled(600, 6)
    data = MotionData(train, val, "aloha")
    calls = []
    variant = Variant(BMPConfig(width=32, layers=1, heads=2), 0.0, 0.0)
    budget = Budget(steps=4, batch=16, eval_samples=100)
    first = run_variant("tiny", variant, 0, data, enc, budget, tmp_path, lambda *a: calls.append(a))
    assert len(calls) == 4 and calls[-1] == ("tiny seed 0", 4, 4)
    for key in ("fid", "diversity_ratio", "coverage", "smoothness", "sample_32_ms", "val_diffusion_loss"):
        assert np.isfinite(first[key]), key
    record = json.loads((tmp_path / "tiny" / "seed0" / "metrics.json").read_text())
    assert record["figures"] == first
    again = run_variant("tiny", variant, 0, data, enc, budget, tmp_path, lambda *a: calls.append(a))
    assert again == first and len(calls) == 4  # a finished run is never trained twice


def test_pca_of_points_on_a_line_explains_everything():
    t = np.linspace(-1, 1, 50)[:, None]
    line = np.hstack([t, 2 * t, -t]) * 5
    (proj, other), ratio = pca_project(line, line[:5] * 0)
    assert ratio[0] == pytest.approx(1.0) and np.allclose(np.abs(proj[:, 0]), np.abs(proj[:, 0][::-1]))
    assert np.allclose(other, 0.0, atol=1e-9)  # the mean projects to the origin


def test_plot_prior_writes_a_png(tmp_path):
    m, _ = _labelled(50, 7)
    starts = torch.eye(4).repeat(3, 2, 1, 1)
    out = plot_prior(m, m.flip(0), starts, "test", tmp_path / "p.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bench_prior_without_a_dataset_is_one_line(tmp_path, capsys):
    result = run_main(
        capsys, "bench", "prior", "--quick", "--data", str(tmp_path / "none.zarr"), "--work", str(tmp_path)
    )
    assert_one_line_error(result, "none.zarr: no such dataset")
