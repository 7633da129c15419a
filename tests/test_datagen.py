"""Data generation: sampling primitives, the dexterity map, stored motions re-checked independently,
determinism across workers and executors, kill-and-resume, and bad input."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch
from scipy.spatial import cKDTree

from bisail.core import ConfigError, decode
from bisail.core.motion import min_jerk
from bisail.datagen import DatagenConfig, DexterityConfig, MotionStore, build_dexterity_map, run_datagen
from bisail.datagen.dexterity import DexterityMap
from bisail.datagen.sampling import fibonacci_sphere, quintic_trajectory

SMALL_MAP = DexterityConfig(voxel=0.1, directions=6, rolls=2, forward_samples=4000)
SMALL = DatagenConfig(seed=3, chunk_size=40, dexterity=SMALL_MAP)


def test_quintic_matches_the_polynomial_solved_from_its_boundary_conditions():
    # Independent derivation: solve for the quintic with s(0)=0, s(1)=1 and zero velocity and
    # acceleration at both ends, from the 6x6 linear system of its coefficients.
    rows = []
    for t in (0.0, 1.0):
        rows.append([t**k for k in range(6)])
        rows.append([k * t ** (k - 1) if k >= 1 else 0.0 for k in range(6)])
        rows.append([k * (k - 1) * t ** (k - 2) if k >= 2 else 0.0 for k in range(6)])
    coeffs = np.linalg.solve(np.array(rows), np.array([0, 0, 0, 1, 0, 0.0]))
    s = np.linspace(0, 1, 101)
    np.testing.assert_allclose(min_jerk(s), np.polynomial.polynomial.polyval(s, coeffs), atol=1e-12)
    q0, q1 = np.array([[0.1, -2.0]]), np.array([[1.3, 0.5]])
    traj = quintic_trajectory(q0, q1, np.array([0.0, 1.0]))
    np.testing.assert_array_equal(traj[0, 0], q0[0])
    np.testing.assert_array_equal(traj[0, 1], q1[0])
    h = 1e-4  # one-sided differences at the ends: velocity and acceleration vanish
    for end, sign in ((0.0, 1), (1.0, -1)):
        v = (min_jerk(np.array(end + sign * h)) - min_jerk(np.array(end))) / h
        a = (
            min_jerk(np.array(end + 2 * sign * h)) - 2 * min_jerk(np.array(end + sign * h)) + min_jerk(np.array(end))
        ) / h**2
        assert abs(v) < 1e-6 and abs(a) < 1e-2


def test_fibonacci_points_are_evenly_spread():
    points = fibonacci_sphere(500)
    np.testing.assert_allclose(np.linalg.norm(points, axis=1), 1.0, atol=1e-12)
    np.testing.assert_allclose(points.mean(axis=0), 0.0, atol=5e-3)
    nearest = cKDTree(points).query(points, k=2)[0][:, 1]
    random = np.random.default_rng(0).normal(size=(500, 3))
    random /= np.linalg.norm(random, axis=1, keepdims=True)
    nearest_random = cKDTree(random).query(random, k=2)[0][:, 1]
    assert nearest.std() / nearest.mean() < 0.1  # spacing nearly uniform
    assert nearest_random.std() / nearest_random.mean() > 3 * nearest.std() / nearest.mean()


@pytest.fixture(scope="module")
def aloha_map(aloha, tmp_path_factory):
    dex = build_dexterity_map(aloha, SMALL_MAP)
    path = dex.save(tmp_path_factory.mktemp("map") / "aloha.npz")
    return path


def test_dexterity_map_entries_are_true(aloha, aloha_map):
    dex = DexterityMap.load(aloha_map)
    rng = np.random.default_rng(0)
    for side, arm_map in enumerate(dex.arms):
        assert arm_map.reach.any() and not arm_map.reach.all()
        vox, ori = np.nonzero(arm_map.reach)
        pick = rng.choice(len(vox), 40, replace=False)
        q_arm = arm_map.q[vox[pick], ori[pick]].astype(np.float64)
        q = aloha.with_arm(side, q_arm)
        # The stored solution reaches the voxel centre at that orientation (MuJoCo FK, not the solver's).
        pos, rot = aloha.fk(q)
        np.testing.assert_allclose(pos[:, side], arm_map.centers[vox[pick]], atol=2e-4)
        np.testing.assert_allclose(rot[:, side], arm_map.orientations[ori[pick]], atol=3e-3)
        # omega equals sqrt(det(J J^T)) from MuJoCo's Jacobian.
        np.testing.assert_allclose(arm_map.omega[vox[pick], ori[pick]], aloha.manipulability(q)[:, side], rtol=2e-4)
        assert not aloha.in_collision(q, inter_arm=False).any()
        # Per-voxel summaries are consistent with the entries.
        np.testing.assert_allclose(arm_map.max_omega, arm_map.omega.max(axis=1))
        assert (arm_map.reachability(arm_map.centers) == arm_map.ratio).all()


@pytest.fixture(scope="module")
def small_dataset(aloha_map, tmp_path_factory):
    out = tmp_path_factory.mktemp("ds") / "aloha.zarr"
    run_datagen("aloha", out, 120, SMALL, workers=1, map_path=aloha_map)
    return out


def test_every_stored_motion_is_valid(aloha, small_dataset):
    store = MotionStore.open(small_dataset)
    assert store.done().all() and store.embodiment == "aloha"
    motion = np.asarray(store.array("data/motion")[:])
    start = np.asarray(store.array("data/start_pose")[:])
    q = np.asarray(store.array("data/q")[:]).astype(np.float64)
    assert motion.shape == (120, 16, 20) and motion.dtype == np.float32 and q.shape == (120, 16, aloha.nq)
    # Decode the relative motion and compare with MuJoCo FK of the stored joint trajectory.
    poses = decode(
        torch.from_numpy(motion).double(),
        torch.from_numpy(start[:, :, :3, 3]).double(),
        torch.from_numpy(start[:, :, :3, :3]).double(),
    )
    pos, rot = aloha.fk(q.reshape(-1, aloha.nq))
    np.testing.assert_allclose(poses.pos.numpy().reshape(-1, 2, 3), pos, atol=1e-5)
    np.testing.assert_allclose(poses.rot.numpy().reshape(-1, 2, 3, 3), rot, atol=1e-5)
    grip = poses.grip.numpy()
    assert set(np.unique(grip)) <= {0.0, 1.0}
    # The stored trajectory is the quintic between its ends; re-check it at steps and midpoints.
    times = np.linspace(0, 1, 31)
    dense = quintic_trajectory(q[:, 0], q[:, -1], times)
    np.testing.assert_allclose(dense[:, ::2], q, atol=1e-5)
    assert aloha.within_limits(dense.reshape(-1, aloha.nq), tol=1e-6).all()
    for b in range(len(q)):
        g = np.repeat(grip[b], 2, axis=0)[: len(times)]  # gripper held through each interval
        reports = aloha.collisions(dense[b], g)
        assert not any(r.any for r in reports), f"motion {b} collides"


def test_via_point_motions_are_two_quintics_at_rest_at_a_via_pose_and_reach_further(aloha, aloha_map, tmp_path):
    cfg = replace(SMALL, via_fraction=1.0, radius_max=0.4)
    out = tmp_path / "via.zarr"
    run_datagen("aloha", out, 40, cfg, workers=1, map_path=aloha_map)
    store = MotionStore.open(out)
    assert store.config.via_fraction == 1.0
    q = np.asarray(store.array("data/q")[:]).astype(np.float64)
    # Independently of how they were made: given the via time tv, q(t) is linear in the via pose qv
    # (q0 + (qv - q0) b(t/tv) before tv, qv + (q1 - qv) b((t - tv)/(1 - tv)) after), so a least-squares
    # qv at each tv on a fine grid must fit the 16 stored steps exactly at some tv in via_time.
    t = np.linspace(0.0, 1.0, 16)
    best_fit, best_tv = [], []
    for motion in q:
        q0, q1 = motion[0], motion[-1]
        fits = []
        for tv in np.linspace(0.3, 0.7, 801):
            before = t <= tv
            a = np.where(before, min_jerk(np.clip(t / tv, 0, 1)), 1.0 - min_jerk(np.clip((t - tv) / (1 - tv), 0, 1)))
            rest = motion - np.where(before[:, None], q0 * (1 - a[:, None]), q1 * (1 - a[:, None]))
            qv = (a[:, None] * rest).sum(0) / (a * a).sum()
            fits.append((np.abs(rest - a[:, None] * qv).max(), tv))
        err, tv = min(fits)
        best_fit.append(err)
        best_tv.append(tv)
    assert max(best_fit) < 2e-3  # the grid's spacing in tv, not the motion, limits the fit
    assert np.ptp(best_tv) > 0.1  # via times spread over the range
    # Not one quintic between the ends: the via pose bends or stretches the path.
    single = quintic_trajectory(q[:, 0], q[:, -1], t)
    assert np.median(np.abs(single - q).max(axis=(1, 2))) > 0.05
    # Every stored motion is still collision-free and within limits at its steps.
    grip = np.asarray(store.array("data/motion")[:])[..., [9, 19]]
    assert aloha.within_limits(q.reshape(-1, aloha.nq)).all()
    assert not aloha.in_collision_qpos(aloha.full_qpos(q.reshape(-1, aloha.nq), grip.reshape(-1, 2))).any()


def test_a_trajectory_through_poses_rests_at_each_hand_checked(aloha, aloha_map):
    """Three poses after the start, reached at 0.25, 0.5 and 1: halfway through each segment the value
    is halfway between its ends (min_jerk(0.5) = 0.5), at each knot it is the pose; an unused via slot
    (it holds the goal, reached at 1.0) leaves the motion as it is, and with every slot unused it is
    the one quintic."""
    from bisail.datagen.pipeline import ChunkGenerator

    gen = ChunkGenerator(aloha, DexterityMap.load(aloha_map), SMALL)
    gen.times = np.array([0.0, 0.125, 0.25, 0.375, 0.5, 0.75, 1.0])
    qs = np.array([[[0.0], [1.0], [0.0], [2.0], [2.0]]])
    knots = np.array([[0.0, 0.25, 0.5, 1.0, 1.0]])
    np.testing.assert_allclose(gen._trajectory(qs, knots)[0, :, 0], [0.0, 0.5, 1.0, 0.5, 0.0, 1.0, 2.0], atol=1e-12)
    point_to_point = gen._trajectory(np.array([[[0.0], [2.0], [2.0]]]), np.array([[0.0, 1.0, 1.0]]))
    np.testing.assert_allclose(point_to_point[0, :, 0], 2.0 * min_jerk(gen.times), atol=1e-12)


def test_the_old_settings_draw_the_motions_they_drew_before_multi_via(aloha, aloha_map):
    """Attempts, rejections by reason and the motions' summed magnitude of one chunk, as the code before
    multi-via motions (commit c0283cf) gave them on this machine: no via, every motion through one via
    pose, and half of them."""
    from bisail.datagen.pipeline import ChunkGenerator

    dex = DexterityMap.load(aloha_map)
    expected = [
        (SMALL, 138, [3, 103, 11, 0, 0, 0, 1], 1788.827),
        (replace(SMALL, via_fraction=1.0, radius_max=0.4), 1488, [1, 1445, 20, 0, 0, 0, 2], 1779.189),
        (replace(SMALL, via_fraction=0.5), 394, [1, 357, 14, 0, 0, 0, 2], 1856.019),
    ]
    for cfg, attempts, rejections, magnitude in expected:
        r = ChunkGenerator(aloha, dex, cfg).generate(0, 20)
        assert r.attempts == attempts and r.rejections.tolist() == rejections
        assert float(np.abs(r.motion.astype(np.float64)).sum()) == pytest.approx(magnitude, abs=5e-3)


def _interior_rests(pos: np.ndarray) -> np.ndarray:
    """Per motion ``(M, N, 3)``: whether its hand's speed between steps dips inside the motion to less
    than half of the fastest step before and after the dip (a rest at a via pose; a quintic's speed
    rises and falls once)."""
    speed = np.linalg.norm(np.diff(pos, axis=1), axis=2)
    rests = np.zeros(len(pos), dtype=bool)
    for i in range(1, speed.shape[1] - 1):
        before, after = speed[:, :i].max(axis=1), speed[:, i + 1 :].max(axis=1)
        rests |= speed[:, i] < 0.5 * np.minimum(before, after)
    return rests


def test_multi_via_motions_pass_through_several_rests_in_short_steps(aloha, aloha_map, small_dataset, tmp_path):
    cfg = replace(SMALL, via_fraction=1.0, vias=4, via_radius=(0.02, 0.06))
    out = tmp_path / "multi.zarr"
    run_datagen("aloha", out, 40, cfg, workers=1, map_path=aloha_map)
    store = MotionStore.open(out)
    assert store.config.vias == 4 and store.config.via_radius == (0.02, 0.06)
    motion = np.asarray(store.array("data/motion")[:]).astype(np.float64)
    plain = np.asarray(MotionStore.open(small_dataset).array("data/motion")[:]).astype(np.float64)
    # positions relative to the start (channels 0-2, the left hand): rests inside the motion
    multi_rests, plain_rests = _interior_rests(motion[..., 0:3]), _interior_rests(plain[..., 0:3])
    assert multi_rests.mean() > 0.5 and plain_rests.mean() < 0.05
    # short steps: the hand stays nearer the start than the point-to-point data's goals (5-30 cm)
    reach = np.linalg.norm(motion[..., 0:3], axis=2).max(axis=1)
    assert np.median(reach) < np.median(np.linalg.norm(plain[:, -1, 0:3], axis=1))
    assert reach.max() < 5 * 0.06  # at most five steps of at most 6 cm (joint-space segments bend a little)
    q = np.asarray(store.array("data/q")[:]).astype(np.float64)
    grip = motion[..., [9, 19]]
    assert aloha.within_limits(q.reshape(-1, aloha.nq)).all()
    assert not aloha.in_collision_qpos(aloha.full_qpos(q.reshape(-1, aloha.nq), grip.reshape(-1, 2))).any()
    with pytest.raises(ConfigError, match="vias 9"):
        replace(SMALL, vias=9).validate()
    with pytest.raises(ConfigError, match="via_radius"):
        replace(SMALL, via_radius=(0.1, 0.05)).validate()


def test_fine_tuning_the_shipped_prior_keeps_its_normaliser(small_dataset, tmp_path, capsys):
    from bisail.diffusion import MotionPrior
    from clitools import assert_one_line_error, run_main

    out = tmp_path / "tuned"
    proc = run_main(
        capsys, "train", "prior", "--data", str(small_dataset), "--out", str(out), "--init", "models/aloha-prior",
        "--steps", "2", "--batch", "8", "--val-every", "1", "--checkpoint-every", "1",
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    shipped, tuned = MotionPrior.load("models/aloha-prior"), MotionPrior.load(out)
    assert tuned.normalizer.to_dict() == shipped.normalizer.to_dict() and tuned.config == shipped.config
    assert tuned.meta["init"] == str(Path("models/aloha-prior").resolve())
    # two steps at a warm-up learning rate: the weights moved, but only a little from the shipped ones
    a, b = shipped.network.state_dict(), tuned.network.state_dict()
    moved = max((a[k] - b[k]).abs().max().item() for k in a)
    assert 0 < moved < 1e-3
    # the small dataset's motions are all within the shipped normaliser's range (5-30 cm goals)
    assert "): 0 of " in proc.stdout
    assert_one_line_error(
        run_main(capsys, "train", "prior", "--data", str(small_dataset), "--out", str(tmp_path / "o"),
                 "--init", str(tmp_path / "nothing")),
        "nothing",
    )  # fmt: skip


def test_resume_after_a_failure_gives_the_uninterrupted_dataset(aloha_map, small_dataset, tmp_path):
    out = tmp_path / "interrupted.zarr"
    with pytest.raises(RuntimeError, match="injected failure"):
        run_datagen("aloha", out, 120, SMALL, workers=1, map_path=aloha_map, fail_after=1)
    store = MotionStore.open(out)
    assert store.done().sum() == 1  # the second chunk's data was written but not marked done
    # a dataset written before the multi-via settings existed holds no such keys: it resumes as their defaults
    import zarr

    group = zarr.open_group(str(out), mode="r+")
    config = dict(group.attrs["config"])
    del config["vias"], config["via_radius"]
    group.attrs["config"] = config
    summary = run_datagen("aloha", out, 120, SMALL, workers=1, resume=True)
    assert summary["new_motions"] == 80
    a, b = MotionStore.open(out), MotionStore.open(small_dataset)
    for name in ("data/motion", "data/start_pose", "data/q", "data/pairing", "data/gripper", "meta/rejections"):
        np.testing.assert_array_equal(np.asarray(a.array(name)[:]), np.asarray(b.array(name)[:]), err_msg=name)


def test_same_dataset_with_two_workers(aloha_map, small_dataset, tmp_path):
    out = tmp_path / "two.zarr"
    run_datagen("aloha", out, 120, SMALL, workers=2, map_path=aloha_map)
    a, b = MotionStore.open(out), MotionStore.open(small_dataset)
    for name in ("data/motion", "data/q", "meta/attempts"):
        np.testing.assert_array_equal(np.asarray(a.array(name)[:]), np.asarray(b.array(name)[:]), err_msg=name)


@pytest.mark.slow
def test_ray_executor_gives_the_same_dataset(aloha_map, small_dataset, tmp_path):
    pytest.importorskip("ray")
    out = tmp_path / "ray.zarr"
    run_datagen("aloha", out, 120, SMALL, workers=2, executor="ray", map_path=aloha_map)
    a, b = MotionStore.open(out), MotionStore.open(small_dataset)
    np.testing.assert_array_equal(np.asarray(a.array("data/motion")[:]), np.asarray(b.array("data/motion")[:]))


def test_stats_of_a_dataset(small_dataset, tmp_path):
    from bisail.datagen.plots import plot_dataset
    from bisail.datagen.stats import dataset_stats

    stats, samples = dataset_stats(MotionStore.open(small_dataset))
    assert stats["valid_written"] == 120 and sum(stats["pairing"].values()) == 120
    assert 0 < stats["rejection_rate"] < 1
    assert stats["attempts"] == 120 + sum(stats["rejections"].values())
    assert SMALL.radius_min - 1e-3 <= stats["goal_distance_m"]["p50"] <= SMALL.radius_max + 1e-3
    assert plot_dataset(samples, "test", tmp_path / "s.png").stat().st_size > 10_000


def test_cli_datagen_bad_input(small_dataset, tmp_path, capsys):
    from clitools import assert_one_line_error, run_main

    assert_one_line_error(
        run_main(capsys, "datagen", "run", "--robot", "r2d2", "--motions", "10", "--out", str(tmp_path / "x.zarr")),
        "unknown embodiment 'r2d2'",
    )
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    assert_one_line_error(
        run_main(capsys, "datagen", "run", "--robot", "aloha", "--motions", "10", "--out", str(blocker / "x.zarr")),
        "is a file, not a folder",
    )
    before = sorted(p.name for p in small_dataset.rglob("*"))
    assert_one_line_error(
        run_main(capsys, "datagen", "run", "--robot", "aloha", "--motions", "120", "--out", str(small_dataset)),
        "already exists",
        "--resume",
    )
    assert_one_line_error(
        run_main(
            capsys,
            "datagen",
            "run",
            "--robot",
            "dual_panda",
            "--motions",
            "120",
            "--resume",
            "--out",
            str(small_dataset),
        ),
        "'aloha', not 'dual_panda'",
        "nothing was changed",
    )
    assert sorted(p.name for p in small_dataset.rglob("*")) == before  # nothing overwritten
    assert_one_line_error(
        run_main(capsys, "datagen", "stats", str(tmp_path / "missing.zarr")),
        "missing.zarr",
        "not a bisail motion dataset",
    )
