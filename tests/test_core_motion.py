"""Motion encode/decode round trips, the layout's hand-checked cases and the normaliser."""

import json

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from bisail.core import (
    HORIZON,
    MOTION_DIM,
    BimanualPoses,
    ConfigError,
    MotionNormalizer,
    ShapeError,
    check_motion,
    decode,
    encode,
)


def _random_poses(batch: int, dtype=torch.float64, seed: int = 0) -> BimanualPoses:
    rng = np.random.default_rng(seed)
    pos = torch.tensor(rng.normal(size=(batch, HORIZON, 2, 3)), dtype=dtype)
    rot = Rotation.random(batch * HORIZON * 2, random_state=seed).as_matrix()
    rot = torch.tensor(rot.reshape(batch, HORIZON, 2, 3, 3), dtype=dtype)
    grip = torch.tensor(rng.uniform(size=(batch, HORIZON, 2)), dtype=dtype)
    return BimanualPoses(pos, rot, grip)


@pytest.mark.parametrize(("dtype", "tol"), [(torch.float64, 1e-6), (torch.float32, 1e-5)])
def test_encode_decode_round_trip(dtype, tol):
    poses = _random_poses(64, dtype)
    motion = encode(poses)
    assert motion.shape == (64, HORIZON, MOTION_DIM) and motion.dtype == dtype
    back = decode(motion, poses.pos[:, 0], poses.rot[:, 0])
    for got, want in zip(back, poses, strict=True):
        assert (got - want).abs().max().item() <= tol


def test_layout_hand_checked():
    # Left arm translates +x by 1 cm per step and rotates about its own z; right arm holds still.
    n = torch.arange(HORIZON, dtype=torch.float64)
    pos = torch.zeros(1, HORIZON, 2, 3, dtype=torch.float64)
    pos[0, :, 0, 0] = 0.3 + 0.01 * n
    pos[0, :, 1] = torch.tensor([0.3, -0.2, 0.1], dtype=torch.float64)
    start = torch.tensor(Rotation.from_euler("x", 90, degrees=True).as_matrix())
    spin = torch.tensor(Rotation.from_euler("z", (5 * n).numpy()[:, None], degrees=True).as_matrix())
    rot = torch.eye(3, dtype=torch.float64).repeat(1, HORIZON, 2, 1, 1)
    rot[0, :, 0] = start @ spin  # R_n = R_0 @ dR_n with dR_n about the end-effector's own z
    grip = torch.zeros(1, HORIZON, 2, dtype=torch.float64)
    grip[0, 8:, 1] = 1.0
    motion = encode(BimanualPoses(pos, rot, grip))[0]
    torch.testing.assert_close(motion[:, 0], 0.01 * n)  # left dx
    torch.testing.assert_close(motion[:, 1:3], torch.zeros(HORIZON, 2, dtype=torch.float64))
    torch.testing.assert_close(motion[:, 3:9], torch.cat([spin[:, :, 0], spin[:, :, 1]], dim=-1))
    torch.testing.assert_close(motion[:, 10:13], torch.zeros(HORIZON, 3, dtype=torch.float64))
    torch.testing.assert_close(motion[:, 13:19], torch.tensor([1.0, 0, 0, 0, 1, 0]).repeat(HORIZON, 1).double())
    torch.testing.assert_close(motion[:, 19], grip[0, :, 1])


def test_bad_shapes_and_nan_raise_shape_error():
    with pytest.raises(ShapeError, match="expected shape"):
        decode(torch.zeros(2, 16, 19), torch.zeros(2, 2, 3), torch.zeros(2, 2, 3, 3))
    with pytest.raises(ShapeError, match="start pose"):
        decode(torch.zeros(2, 16, 20), torch.zeros(3, 2, 3), torch.zeros(2, 2, 3, 3))
    bad = torch.zeros(1, 16, 20)
    bad[0, 3, 4] = float("nan")
    with pytest.raises(ShapeError, match="NaN"):
        check_motion(bad)


def test_normalizer_maps_to_unit_box_and_round_trips(tmp_path):
    motions = encode(_random_poses(128, seed=1))
    norm = MotionNormalizer.fit(motions)
    z = norm.transform(motions)
    scaled = [0, 1, 2, 9, 10, 11, 12, 19]
    flat = z.reshape(-1, MOTION_DIM)
    torch.testing.assert_close(flat[:, scaled].min(0).values, -torch.ones(8, dtype=torch.float64))
    torch.testing.assert_close(flat[:, scaled].max(0).values, torch.ones(8, dtype=torch.float64))
    rot_channels = [c for c in range(MOTION_DIM) if c not in scaled]
    torch.testing.assert_close(z[..., rot_channels], motions[..., rot_channels])  # rot6d passes through
    torch.testing.assert_close(norm.inverse(z), motions)
    norm.save(tmp_path / "norm.json")
    loaded = MotionNormalizer.load(tmp_path / "norm.json")
    assert torch.equal(loaded.transform(motions), z)  # float64 bounds survive JSON exactly
    assert json.loads((tmp_path / "norm.json").read_text())["schema_version"] == 1
    torch.testing.assert_close(loaded.transform(motions.float()), z.float())


def test_normalizer_errors(tmp_path):
    with pytest.raises(ConfigError, match="not found"):
        MotionNormalizer.load(tmp_path / "missing.json")
    (tmp_path / "bad.json").write_text("{not json")
    with pytest.raises(ConfigError, match=r"bad\.json"):
        MotionNormalizer.load(tmp_path / "bad.json")
    (tmp_path / "old.json").write_text(json.dumps({"schema_version": 99, "kind": "minmax"}))
    with pytest.raises(ConfigError, match="schema_version"):
        MotionNormalizer.load(tmp_path / "old.json")


def test_the_normaliser_covers_exactly_the_motions_within_its_bounds():
    """Hand-checked: bounds on a scaled channel (0, a position) decide; an unscaled one (3, a rotation
    entry) never does."""
    from bisail.core.normalizer import MotionNormalizer

    low, high = torch.full((20,), -1.0), torch.full((20,), 1.0)
    norm = MotionNormalizer(low, high)
    x = torch.zeros(3, 16, 20)
    x[1, 5, 0] = 1.5  # a position beyond the bound
    x[2, 5, 3] = 7.0  # an unscaled channel beyond it
    assert norm.covers(x).tolist() == [True, False, True]
