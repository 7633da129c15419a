"""IK round trips and hand-made collision cases, per class."""

import numpy as np
import pytest


def test_ik_round_trip_on_random_reachable_targets(robot):
    rng = np.random.default_rng(10)
    candidates = robot.random_q(400, rng)
    reachable = candidates[~robot.in_collision(candidates)][:200]
    assert len(reachable) == 200
    pos, rot = robot.fk(reachable)
    result = robot.ik(pos, rot, seed=3)
    # Check the solution independently of the solver's own residuals: FK of the answer.
    got_pos, got_rot = robot.fk(result.q)
    pos_err = np.linalg.norm(got_pos - pos, axis=-1)
    cos = np.clip((np.einsum("bsij,bsij->bs", got_rot, rot) - 1) / 2, -1, 1)
    rot_err = np.arccos(cos)
    ok = ((pos_err < 1e-3) & (rot_err < 1e-2)).all(axis=1)
    assert ok.mean() >= 0.99, f"{robot.name}: solved {ok.mean():.1%}"
    assert robot.within_limits(result.q).all()
    np.testing.assert_array_equal(result.solved, ok)  # the solver's success flags are honest


def test_ik_reports_unreachable_targets(aloha):
    pos, rot = aloha.fk(aloha.home)
    pos[0, 0] = [2.0, 2.0, 2.0]  # 2.8 m away: beyond a ViperX's reach
    result = aloha.ik(pos, rot, seed=0)
    assert not result.success[0, 0] and result.success[0, 1]
    assert result.pos_error[0, 0] > 1.0


def test_home_is_collision_free(robot):
    assert not robot.collisions(robot.home)[0].any
    assert not robot.collisions(robot.home, grip=np.zeros(2))[0].any  # closed grippers too


def _kinds(robot, q):
    return {c.kind for c in robot.collisions(q)[0].contacts}


def test_aloha_collision_classes(aloha):
    h = aloha.home
    zero = np.zeros(aloha.nq)  # both arms stretched straight at each other: grippers meet mid-table
    assert _kinds(aloha, zero) == {"inter_arm"}
    down = h.copy()
    down[1], down[2] = 1.2, 0.5  # left shoulder pitched down into the table
    assert _kinds(aloha, down) == {"environment"}
    fold = h.copy()
    fold[2], fold[4] = 1.6, 2.2  # left elbow and wrist folded: the gripper hits the shoulder
    contacts = aloha.collisions(fold)[0].contacts
    assert {c.kind for c in contacts} == {"self"}
    assert all(c.body1.startswith("vx300s_left") and c.body2.startswith("vx300s_left") for c in contacts)


def test_dual_panda_collision_classes(dual_panda):
    h = dual_panda.home
    turn = h.copy()
    turn[0], turn[7], turn[1], turn[8] = -1.2, 1.2, 0.6, 0.6  # both arms swing inwards and meet
    assert _kinds(dual_panda, turn) == {"inter_arm"}
    fold = h.copy()
    fold[1], fold[3], fold[5] = 0.0, -2.9, 1.0  # elbow folded shut: the left hand hits its own base
    assert _kinds(dual_panda, fold) == {"self"}
    # Fingertips 2 cm below the table top must collide with the environment; 8 cm above must not.
    pos, rot = dual_panda.fk(h)
    for z, expected in ((-0.02, {"environment"}), (0.08, set())):
        target = pos.copy()
        target[0, 0] = [0.45, 0.4, z]
        result = dual_panda.ik(target, rot, seed=0)
        assert result.solved.all()
        assert _kinds(dual_panda, result.q[0]) == expected


def test_in_collision_agrees_with_collisions(robot):
    rng = np.random.default_rng(4)
    qs = robot.random_q(100, rng)
    full = np.array([c.any for c in robot.collisions(qs)])
    np.testing.assert_array_equal(robot.in_collision(qs), full)
    assert 0 < full.mean() < 1  # random configurations: some collide, some do not


def test_bad_joint_vectors_raise(robot):
    from bisail.core import ShapeError

    with pytest.raises(ShapeError, match="expected shape"):
        robot.fk(np.zeros(robot.nq + 1))
    bad = robot.home.copy()
    bad[0] = np.nan
    with pytest.raises(ShapeError, match="NaN"):
        robot.fk(bad)


def test_the_iks_rotation_error_is_scipys_rotation_vector_over_all_angles():
    """``rotation_vector`` (the IK's orientation error) against scipy's ``as_rotvec``, from 1e-12 rad to
    pi, across the 120-degree switch to the quaternion path, and at pi itself about each axis."""
    from scipy.spatial.transform import Rotation

    from bisail.embodiment.ik import rotation_vector

    rng = np.random.default_rng(5)
    axes = rng.normal(size=(4000, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = np.concatenate([10.0 ** rng.uniform(-12, 0, 1000), rng.uniform(0, np.pi, 2000),
                             2 * np.pi / 3 + rng.uniform(-1e-3, 1e-3, 999), [np.pi]])  # fmt: skip
    rotvec = axes * angles[:, None]
    rot = Rotation.from_rotvec(rotvec).as_matrix()
    np.testing.assert_allclose(rotation_vector(rot), Rotation.from_matrix(rot).as_rotvec(), rtol=0, atol=2e-15)
    np.testing.assert_allclose(rotation_vector(rot), rotvec, rtol=0, atol=5e-15)
    half_turns = rotation_vector(Rotation.from_rotvec(np.pi * np.eye(3)).as_matrix())
    np.testing.assert_allclose(np.abs(half_turns), np.pi * np.eye(3), atol=1e-15)


def test_ik_refuses_targets_that_are_not_finite(aloha):
    """A NaN or infinite target is an error at once (no solve runs its restarts on it)."""
    from bisail.core.errors import ShapeError

    pos, rot = aloha.fk(aloha.home)
    for bad in (np.nan, np.inf):
        p, r = pos.copy(), rot.copy()
        p[0, 1, 2] = bad
        with pytest.raises(ShapeError, match="NaN or infinite"):
            aloha.ik(p, rot)
        r[0, 0, 1, 1] = bad
        with pytest.raises(ShapeError, match="NaN or infinite"):
            aloha.ik(pos, r)
    assert aloha.ik(pos, rot).solved.all()
