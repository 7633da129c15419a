"""The BMP losses on hand-checked cases, learning a 2-mode distribution, checkpoints and resume."""

import json

import pytest
import torch

from bisail.core import CheckpointError
from bisail.diffusion import BMPConfig, MotionPrior
from bisail.diffusion.losses import diversity_loss, prior_loss, smoothness_loss
from bisail.diffusion.train import DenoiserTrainer, TrainConfig
from tinymodels import MODELS


def test_diversity_loss_hand_checked():
    # Three motions of one number each: 0, 1, 3. Ordered pairs' squared distances: 1, 9, 4 (twice each).
    x = torch.tensor([0.0, 1.0, 3.0]).reshape(3, 1, 1)
    assert diversity_loss(x).item() == pytest.approx(-(2 * (1 + 9 + 4)) / (3 * 2))
    rand = torch.randn(5, 16, 20, generator=torch.Generator().manual_seed(0))
    brute = -sum(((rand[i] - rand[j]) ** 2).sum() for i in range(5) for j in range(5) if i != j) / 20
    assert diversity_loss(rand).item() == pytest.approx(brute.item(), rel=1e-5)


def test_smoothness_loss_hand_checked():
    n = torch.arange(16, dtype=torch.float32)
    linear = (2 * n - 1).reshape(1, 16, 1).repeat(2, 1, 20)
    assert smoothness_loss(linear).item() == pytest.approx(0.0, abs=1e-6)
    quadratic = (n**2).reshape(1, 16, 1).repeat(1, 1, 20)  # second difference 2 at each of 14 steps, 20 channels
    assert smoothness_loss(quadratic).item() == pytest.approx(14 * 20 * 4)
    total, info = prior_loss(torch.ones(2, 16, 20), torch.zeros(2, 16, 20), quadratic.repeat(2, 1, 1), 0.5, 0.1)
    assert info["diff"] == pytest.approx(1.0) and total.item() == pytest.approx(1.0 + 0.5 * 0 + 0.1 * 1120)


def _two_modes(n: int, seed: int) -> torch.Tensor:
    """Motions whose both arms drift either up (+) or down (-) along x, y and z, with small noise."""
    g = torch.Generator().manual_seed(seed)
    sign = torch.where(torch.rand(n, generator=g) < 0.5, 1.0, -1.0)
    steps = torch.linspace(0, 1, 16)
    x = torch.zeros(n, 16, 20)
    x[..., 3] = x[..., 7] = x[..., 13] = x[..., 17] = 1.0  # identity rot6d
    for c in (0, 1, 2, 10, 11, 12):
        x[..., c] = 0.2 * sign[:, None] * steps[None] + 0.005 * torch.randn(n, 16, generator=g)
    x[..., 9] = x[..., 19] = 1.0
    return x


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    out = tmp_path_factory.mktemp("prior")
    cfg = TrainConfig(
        steps=600,
        batch=128,
        lr=3e-3,
        warmup=30,
        val_every=200,
        checkpoint_every=600,
        seed=0,
        lambda_diversity=1e-3,
        lambda_smooth=1e-3,
    )
    net = BMPConfig(width=64, layers=2, heads=2, dropout=0.0)
    trainer = DenoiserTrainer(_two_modes(2000, 0), _two_modes(200, 1), "synthetic", out, net, cfg)
    losses = []
    trainer.fit(on_step=lambda step, info: losses.append(info["diff"]))
    return trainer, out, losses


def test_training_lowers_the_loss_and_recovers_both_modes(trained):
    trainer, out, losses = trained
    assert sum(losses[-50:]) / 50 < 0.5 * sum(losses[:50]) / 50
    assert trainer.history[-1]["val"] < trainer.history[0]["val"]
    prior = MotionPrior.load(out)
    motion = prior.sample(400, generator=torch.Generator().manual_seed(5)).motion
    end_x = motion[:, -1, 0]
    up = (end_x > 0.1).float().mean().item()
    down = (end_x < -0.1).float().mean().item()
    assert up + down > 0.75  # most samples in one of the two modes (600 steps of a 64-wide net)
    assert abs(up / (up + down) - 0.5) < 0.1  # both modes, in proportion (the data is 50/50)
    assert (end_x.abs() - 0.2).abs().median() < 0.05  # at the modes' end points


def test_checkpoint_round_trip_gives_identical_samples(trained, tmp_path):
    _, out, _ = trained
    prior = MotionPrior.load(out)
    prior.save(tmp_path / "copy")
    again = MotionPrior.load(tmp_path / "copy")
    a = prior.sample(16, generator=torch.Generator().manual_seed(9)).normalized
    b = again.sample(16, generator=torch.Generator().manual_seed(9)).normalized
    assert torch.equal(a, b)
    config = json.loads((tmp_path / "copy" / "config.json").read_text())
    assert config["kind"] == "bisail.motion_prior" and config["schedule"]["train_steps"] == 100
    assert config["normalizer"]["kind"] == "minmax"


def test_resume_continues_bit_for_bit(tmp_path):
    data, val = _two_modes(500, 2), _two_modes(64, 3)
    cfg = TrainConfig(steps=30, batch=32, lr=1e-3, warmup=5, val_every=10, checkpoint_every=1000, seed=4)
    straight = DenoiserTrainer(data, val, "synthetic", tmp_path / "a", BMPConfig(width=32, layers=2, heads=2), cfg)
    straight.fit()
    first = DenoiserTrainer(data, val, "synthetic", tmp_path / "b", BMPConfig(width=32, layers=2, heads=2), cfg)
    first.fit(until=13)
    first.save()
    resumed = DenoiserTrainer(data, val, "synthetic", tmp_path / "b", BMPConfig(width=32, layers=2, heads=2), cfg)
    resumed.load_state()
    assert resumed.step == 13
    resumed.fit()
    for (name, a), b in zip(straight.ema.state_dict().items(), resumed.ema.state_dict().values(), strict=True):
        assert torch.equal(a, b), name
    assert straight.history == resumed.history


def test_corrupt_or_foreign_checkpoints_are_refused(trained, tmp_path):
    _, out, _ = trained
    import shutil

    bad = tmp_path / "bad"
    shutil.copytree(out, bad, ignore=shutil.ignore_patterns("last"))
    (bad / "model.safetensors").write_bytes(b"not safetensors at all")
    with pytest.raises(CheckpointError, match="corrupt weights"):
        MotionPrior.load(bad)
    shutil.copy(out / "model.safetensors", bad / "model.safetensors")
    config = json.loads((bad / "config.json").read_text())
    (bad / "config.json").write_text(json.dumps({**config, "schema_version": 99}))
    with pytest.raises(CheckpointError, match="schema 99"):
        MotionPrior.load(bad)
    (bad / "config.json").write_text(json.dumps({**config, "network": {**config["network"], "width": 96}}))
    with pytest.raises(CheckpointError, match="do not fit"):
        MotionPrior.load(bad)
    with pytest.raises(CheckpointError, match="expected a checkpoint folder"):
        MotionPrior.load(tmp_path / "nothing")


def test_cli_train_and_sample_errors(tmp_path, capsys):
    from clitools import assert_one_line_error, run_main

    assert_one_line_error(
        run_main(capsys, "train", "prior", "--data", str(tmp_path / "none.zarr"), "--out", str(tmp_path / "p")),
        "none.zarr",
        "not a bisail motion dataset",
    )
    assert_one_line_error(
        run_main(capsys, "prior", "sample", "--checkpoint", str(tmp_path / "nothing")),
        "nothing",
        "expected a checkpoint folder",
    )


def test_resume_refuses_another_config(tmp_path):
    data, val = _two_modes(200, 2), _two_modes(32, 3)
    net = BMPConfig(width=16, layers=1, heads=2)
    cfg = TrainConfig(steps=6, batch=16, warmup=2, val_every=3, checkpoint_every=3)
    DenoiserTrainer(data, val, "synthetic", tmp_path, net, cfg).fit()
    other = DenoiserTrainer(
        data, val, "synthetic", tmp_path, net, TrainConfig(steps=9, batch=16, warmup=2, val_every=3, checkpoint_every=3)
    )
    with pytest.raises(CheckpointError, match="another train"):
        other.load_state()
    with pytest.raises(CheckpointError, match="another normalizer"):
        DenoiserTrainer(data * 2, val, "synthetic", tmp_path, net, cfg).load_state()


@pytest.mark.parametrize("robot", ["aloha", "dual_panda"])
def test_the_shipped_priors_load_and_sample(robot):
    prior = MotionPrior.load(MODELS / f"{robot}-prior")
    assert prior.embodiment == robot and prior.config.width == 64 and prior.config.layers == 2
    sample = prior.sample(8, generator=torch.Generator().manual_seed(0))
    assert sample.motion.shape == (8, 16, 20) and torch.isfinite(sample.motion).all()
    # Relative layout: step 0 is the start pose (zero displacement, identity rotation) up to model error.
    assert sample.motion[:, 0, [0, 1, 2, 10, 11, 12]].abs().max() < 0.05
