"""IK tracking stays on its branch (``IKSettings.continuous``, ``tasks.execution.TRACK_IK``).

Answers are independent of the solver: Cartesian paths are the forward kinematics of hand-built
joint paths, whose own joint steps are known in closed form, and the tracked states are checked with
MuJoCo's own forward kinematics (``mj_kinematics``), not with the solver's chains or residuals.
"""

import dataclasses

import mujoco
import numpy as np
import pytest

from bisail.tasks.execution import TRACK_IK

STATES = 61  # a 16-step motion densified 4x, as track() executes it
UNIFORM = dataclasses.replace(TRACK_IK, continuous=False)  # restarts drawn uniformly (the previous tracker)


def _min_jerk(n: int) -> np.ndarray:
    s = np.linspace(0.0, 1.0, n)
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def _mujoco_fk(robot, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``q (T, nq)`` -> end-effector ``pos (T, 2, 3)``, ``rot (T, 2, 3, 3)`` from MuJoCo itself."""
    pos, rot = np.empty((len(q), 2, 3)), np.empty((len(q), 2, 3, 3))
    for k, qk in enumerate(q):
        robot.set_state(qk)
        mujoco.mj_kinematics(robot.model, robot.data)
        for a, arm in enumerate(robot.arms):
            pos[k, a] = robot.data.site_xpos[arm.site_id]
            rot[k, a] = robot.data.site_xmat[arm.site_id].reshape(3, 3)
    return pos, rot


def _errors(robot, q, pos, rot):
    """Position (m) and rotation (rad) errors ``(..., 2)`` of ``q (..., nq)`` against the targets."""
    shape = q.shape[:-1]
    got_pos, got_rot = _mujoco_fk(robot, q.reshape(-1, robot.nq))
    got_pos, got_rot = got_pos.reshape(*shape, 2, 3), got_rot.reshape(*shape, 2, 3, 3)
    cos = (np.einsum("...ij,...ij->...", got_rot, rot) - 1) / 2
    return np.linalg.norm(got_pos - pos, axis=-1), np.arccos(np.clip(cos, -1, 1))


def _track(robot, pos, rot, start, settings):
    """Track targets ``(B, T, 2, ...)`` state by state from ``start (nq,)``, as ``track()`` does."""
    b, t = pos.shape[:2]
    q = np.empty((b, t, robot.nq))
    solved = np.empty((b, t), dtype=bool)
    current = np.broadcast_to(start, (b, robot.nq)).copy()
    for k in range(t):
        result = robot.ik(pos[:, k], rot[:, k], q0=current, settings=settings, seed=k)
        current = q[:, k] = result.q
        solved[:, k] = result.solved
    return q, solved


def _joint_paths(robot, start, amplitude, rng, count):
    """``count`` min-jerk joint paths from ``start`` by random offsets ``N(0, amplitude)``, kept inside
    the limits and well away from singularities (Yoshikawa's measure at least half the start's all
    along: near one, solutions of nearby poses lie far apart in joint space and no path is *the*
    answer): ``(count, T, nq)`` and their offsets ``(count, nq)``."""
    d = rng.normal(0.0, amplitude, (count * 16, robot.nq))
    paths = start + _min_jerk(STATES)[None, :, None] * d[:, None]
    inside = ((paths >= robot.lower) & (paths <= robot.upper)).all(axis=(1, 2))
    measure = robot.manipulability(paths.reshape(-1, robot.nq)).reshape(len(d), STATES, 2).min(axis=(1, 2))
    inside &= measure >= 0.5 * robot.manipulability(start).min()
    assert inside.sum() >= count
    return paths[inside][:count], d[inside][:count]


@pytest.mark.parametrize("name", ["aloha", "dual_panda"])
def test_tracking_a_joint_path_moves_the_joints_as_the_path_does(name, request):
    robot = request.getfixturevalue(name)
    rng = np.random.default_rng(4)
    start = robot.home.reshape(-1).copy()
    if name == "aloha":  # the wrists bent away from their singularity at 0
        start[[4, 10]] = -0.9
    paths, d = _joint_paths(robot, start, 0.4, rng, 10)
    pos, rot = _mujoco_fk(robot, paths.reshape(-1, robot.nq))
    pos, rot = pos.reshape(*paths.shape[:2], 2, 3), rot.reshape(*paths.shape[:2], 2, 3, 3)
    # the path's largest joint step, by hand: min-jerk's peak rate 15/8 over 60 intervals, times the offset
    # (per joint for the 6-DoF ViperX; per arm in the 2-norm for the 7-DoF Panda, whose tracker takes the
    # minimum-norm step and may move along its self-motion, away from the path)
    redundant = robot.nq != 12
    n = robot.nq // 2
    size = lambda x: np.linalg.norm(x.reshape(*x.shape[:-1], 2, n), axis=-1) if redundant else np.abs(x)  # noqa: E731
    bound = 15 / 8 * size(d).max(axis=1) / (STATES - 1)
    # at the tracker's tolerances (0.5 mm, 5 mrad) a state may sit a little off the path and catch up
    # later; at tight ones the tracked steps are the path's own
    precise = dataclasses.replace(TRACK_IK, pos_tol=1e-6, rot_tol=1e-5, max_iters=100)
    for settings, slack, off_path in ((precise, 1.1, 1e-3), (TRACK_IK, 4.0, 0.15)):
        q, solved = _track(robot, pos, rot, start, settings)
        steps = size(np.diff(q, axis=1)).max(axis=(1, 2))
        assert (steps <= slack * bound).all(), (steps / bound).round(2)
        if not redundant:  # one solution per branch near the path: the tracker stays on the path's
            assert np.abs(q - paths).max() < off_path
        pos_err, rot_err = _errors(robot, q, pos, rot)
        assert solved.all()
        assert pos_err.max() <= settings.pos_tol + 1e-9 and rot_err.max() <= settings.rot_tol + 1e-9


def _jumping_path(robot):
    """A hand-built right-arm path, found by search, on which uniformly random restarts jump: the
    forearm roll starts at its lower limit (as the kitchen tasks' right arm does), the elbow runs
    into its limit and the wrist angle comes near its singularity at 0."""
    start = np.clip(np.concatenate([robot.home.reshape(-1)[:6], [-0.3, -0.01, 0.12, -np.pi, -1.46, -0.3]]),
                    robot.lower, robot.upper)  # fmt: skip
    d = np.zeros(12)
    d[6:] = [-0.22, -0.53, -2.94, 0.12, 1.35, -1.0]
    path = np.clip(start + _min_jerk(STATES)[:, None] * d, robot.lower, robot.upper)
    return start, path


def test_a_path_that_used_to_jump_is_tracked_without_a_jump(aloha):
    start, path = _jumping_path(aloha)
    pos, rot = _mujoco_fk(aloha, path)
    jumped, _ = _track(aloha, pos[None], rot[None], start, UNIFORM)
    assert np.abs(np.diff(jumped[0], axis=0)).max() > 3.0  # the wrist flipped by pi between two states
    q, solved = _track(aloha, pos[None], rot[None], start, TRACK_IK)
    steps = np.abs(np.diff(np.concatenate([start[None], q[0]]), axis=0))
    assert steps.max() <= TRACK_IK.max_joint_step + 1e-12  # the trust region, never another branch
    # where a state is reported solved, MuJoCo's FK of it is on the target; where not, it is not
    pos_err, rot_err = _errors(aloha, q[0], pos, rot)
    on_target = ((pos_err <= TRACK_IK.pos_tol + 1e-9) & (rot_err <= TRACK_IK.rot_tol + 1e-9)).all(axis=1)
    np.testing.assert_array_equal(on_target, solved[0])
    assert solved[0, :10].all() and solved[0, -5:].all()  # unsolved only around the wrist's singular crossing


def test_a_target_only_reachable_across_the_wrap_is_not_jumped_to(aloha):
    """The forearm roll's range is exactly 2*pi: a target 0.1 rad past its lower limit is the pose at
    ``upper - 0.1 + (2*pi - range)``, reachable only by turning the forearm almost a full turn (or by
    flipping the wrist). Uniform restarts take it; continuous tracking keeps the closest state within
    its trust region and reports the target unsolved."""
    n = 9  # vx300s_right/forearm_roll
    q0 = np.concatenate([aloha.home.reshape(-1)[:6], [-0.3, -0.01, 0.12, 0.0, -1.2, -0.3]])
    q0[n] = aloha.lower[n] + 0.05
    wrapped = q0.copy()
    wrapped[n] = aloha.lower[n] - 0.05 + 2 * np.pi  # the same rotation as lower - 0.05
    assert aloha.within_limits(wrapped)
    pos, rot = _mujoco_fk(aloha, wrapped[None])
    jump = aloha.ik(pos, rot, q0=q0[None], settings=dataclasses.replace(UNIFORM, restarts=40), seed=0)
    assert jump.solved[0] and np.abs(jump.q[0] - q0).max() > 3.0  # another branch: a wrap or a wrist flip
    kept = aloha.ik(pos, rot, q0=q0[None], settings=TRACK_IK, seed=0)
    assert np.abs(kept.q[0] - q0).max() <= TRACK_IK.max_joint_step + 1e-12
    assert not kept.success[0, 1] and kept.success[0, 0]
    pos_err, _ = _errors(aloha, kept.q, pos, rot)
    np.testing.assert_allclose(pos_err[0, 1], kept.pos_error[0, 1], atol=1e-9)  # the residual is honest
    assert aloha.within_limits(kept.q).all()


def test_continuous_is_only_for_tracking(aloha):
    """Other callers (start states, data generation) keep the uniform restarts: same answers as before."""
    from bisail.embodiment.ik import IKSettings

    assert not IKSettings().continuous and TRACK_IK.continuous
    rng = np.random.default_rng(2)
    q = aloha.random_q(20, rng)
    pos, rot = aloha.fk(q)
    a = aloha.ik(pos, rot, seed=5)
    b = aloha.ik(pos, rot, seed=5, settings=dataclasses.replace(IKSettings(), max_joint_step=0.1))
    np.testing.assert_array_equal(a.q, b.q)  # max_joint_step does nothing without continuous
