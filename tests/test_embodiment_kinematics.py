"""Kinematics of our MuJoCo path against pinocchio (Panda URDF), finite differences (ALOHA MJCF),
and the frame conventions of DESIGN.md."""

from pathlib import Path

import numpy as np
import pinocchio as pin
import pybullet_data
import pytest
from scipy.spatial.transform import Rotation

from bisail.embodiment.describe import base_poses

PANDA_URDF = Path(pybullet_data.getDataPath()) / "franka_panda" / "panda.urdf"


@pytest.fixture(scope="module")
def panda_pin():
    model = pin.buildModelFromUrdf(str(PANDA_URDF))
    return model, model.createData(), model.getFrameId("panda_grasptarget")


def test_panda_fk_and_jacobian_match_pinocchio(dual_panda, panda_pin):
    model, data, frame = panda_pin
    rng = np.random.default_rng(0)
    qs = dual_panda.random_q(120, rng)
    pos, rot = dual_panda.fk(qs)
    jac_left, jac_right = dual_panda.jacobian(qs)
    bases = base_poses(dual_panda)
    for b, q in enumerate(qs):
        for side, (q_arm, jac) in enumerate(zip(dual_panda.split(q), (jac_left, jac_right), strict=True)):
            q_pin = np.zeros(model.nq)
            q_pin[:7] = q_arm
            pin.forwardKinematics(model, data, q_pin)
            pin.updateFramePlacements(model, data)
            placement = data.oMf[frame]
            base_r, base_p = bases[side, :3, :3], bases[side, :3, 3]
            np.testing.assert_allclose(pos[b, side], base_p + base_r @ placement.translation, atol=1e-6)
            np.testing.assert_allclose(rot[b, side], base_r @ placement.rotation, atol=1e-6)
            j_pin = pin.computeFrameJacobian(model, data, q_pin, frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
            expected = np.vstack([base_r @ j_pin[:3, :7], base_r @ j_pin[3:, :7]])
            np.testing.assert_allclose(jac[b], expected, atol=1e-6)


def test_aloha_jacobian_matches_finite_differences(aloha):
    rng = np.random.default_rng(1)
    eps = 1e-6
    for q in aloha.random_q(20, rng):
        jl, jr = aloha.jacobian(q)
        pos0, rot0 = aloha.fk(q)
        for side, jac in enumerate((jl, jr)):
            offset = 6 * side
            for k in range(6):
                dq = np.zeros(aloha.nq)
                dq[offset + k] = eps
                pos1, rot1 = aloha.fk(q + dq)
                lin = (pos1[0, side] - pos0[0, side]) / eps
                ang = Rotation.from_matrix(rot1[0, side] @ rot0[0, side].T).as_rotvec() / eps
                np.testing.assert_allclose(jac[0, :3, k], lin, atol=2e-5)
                np.testing.assert_allclose(jac[0, 3:, k], ang, atol=2e-5)


def test_manipulability_is_sqrt_det_jjt(robot):
    rng = np.random.default_rng(2)
    qs = robot.random_q(10, rng)
    jl, jr = robot.jacobian(qs)
    w = robot.manipulability(qs)
    for side, jac in enumerate((jl, jr)):
        singular = np.linalg.svd(jac, compute_uv=False)  # sqrt(det(J J^T)) = product of singular values
        np.testing.assert_allclose(w[:, side], singular.prod(axis=1), rtol=1e-6)


def test_aloha_stretched_arm_is_singular(aloha):
    # Elbow and wrist straight (all zero): shoulder, elbow and wrist pitch axes are parallel, and the
    # roll axes align: a classic singular configuration.
    q = np.zeros(aloha.nq)
    q[2] = -np.arctan2(0.05955, 0.3)  # cancel the upper arm's offset so the arm is a straight line
    assert aloha.manipulability(q)[0, 0] < 1e-3 * aloha.manipulability(aloha.home)[0, 0]


def test_world_frame_convention(robot):
    bases = base_poses(robot)[:, :3, 3]
    np.testing.assert_allclose(bases.mean(axis=0), 0.0, atol=1e-9)  # origin midway between the bases
    assert bases[0, 1] > 0 > bases[1, 1]  # left arm on +y
    np.testing.assert_allclose(bases[:, 2], 0.0, atol=1e-9)  # bases on the table top, z = 0
    pos, _ = robot.fk(robot.home)
    assert (pos[0, :, 2] > 0.1).all()  # home end effectors above the table
    assert pos[0, 0, 1] > pos[0, 1, 1]


def test_table_top_is_at_zero(robot):
    import mujoco

    m, d = robot.model, robot.data
    mujoco.mj_kinematics(m, d)
    table = [i for i in range(m.ngeom) if m.geom(i).name == "table"]
    assert table, "expected a geom named 'table'"
    top = max(d.geom_xpos[i][2] + _half_height(m, d, i) for i in table)
    assert abs(top) < 1e-6


def _half_height(m, d, i):
    import mujoco

    if m.geom_type[i] == mujoco.mjtGeom.mjGEOM_BOX:
        return float(np.abs(d.geom_xmat[i].reshape(3, 3)) @ m.geom_size[i] @ [0, 0, 1])
    mesh = m.geom_dataid[i]
    verts = m.mesh_vert[m.mesh_vertadr[mesh] : m.mesh_vertadr[mesh] + m.mesh_vertnum[mesh]]
    return float((verts @ d.geom_xmat[i].reshape(3, 3).T)[:, 2].max())


def test_gripper_mapping(robot):
    for side, arm in enumerate(robot.arms):
        np.testing.assert_allclose(robot.gripper_to_joints(side, 0.0), arm.gripper_closed)
        np.testing.assert_allclose(robot.gripper_to_joints(side, 1.0), arm.gripper_open)
        for g in (0.0, 0.3, 1.0):
            assert robot.joints_to_gripper(side, robot.gripper_to_joints(side, g)) == pytest.approx(g)


def test_batched_chain_matches_mujoco(robot):
    """The numpy ArmChain (used by IK and data generation) against MuJoCo's own kinematics."""
    rng = np.random.default_rng(7)
    qs = robot.random_q(300, rng)
    pos, rot = robot.fk(qs)
    jacs = robot.jacobian(qs)
    for side, chain in enumerate(robot.chains):
        c_pos, c_rot, c_jac = chain.fk_jacobian(robot.split(qs)[side])
        np.testing.assert_allclose(c_pos, pos[:, side], atol=1e-12)
        np.testing.assert_allclose(c_rot, rot[:, side], atol=1e-12)
        np.testing.assert_allclose(c_jac, jacs[side], atol=1e-12)


def test_manipulability_of_a_five_joint_arm_is_not_zero():
    from bisail.embodiment.chain import manipulability

    jac = np.random.default_rng(8).normal(size=(4, 6, 5))  # 5 joints: J J^T is singular, J^T J is not
    np.testing.assert_allclose(manipulability(jac), np.linalg.svd(jac, compute_uv=False).prod(axis=1), rtol=1e-9)


def test_chain_with_offset_hinges_and_a_slide_matches_mujoco():
    """The chain's two less common joints, which neither built-in arm has: a hinge whose anchor is off
    its body's origin (``pos`` on the joint) and a slide, against MuJoCo's ``mj_kinematics`` and
    ``mj_jacSite`` on random states."""
    import mujoco

    from bisail.embodiment.chain import ArmChain

    xml = """<mujoco><worldbody><body name="b0" pos="0.1 0 0.2" quat="0.9 0.1 0.3 0.2">
      <joint name="j0" type="hinge" axis="0 0 1" pos="0.05 0.02 0"/><geom size="0.02"/>
      <body name="b1" pos="0 0.3 0.1"><joint name="j1" type="slide" axis="1 1 0"/><geom size="0.02"/>
        <body name="b2" pos="0.2 0 0" euler="0.3 0 0.5">
          <joint name="j2" type="hinge" axis="0.6 0 0.8" pos="0 -0.1 0.04"/>
          <geom size="0.02"/><site name="ee" pos="0.1 0.05 0"/></body></body></body></worldbody></mujoco>"""
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    chain = ArmChain(model, [0, 1, 2], 0)
    qs = np.random.default_rng(3).uniform(-1.5, 1.5, (20, 3))
    pos, rot, jac = chain.fk_jacobian(qs)
    for b, q in enumerate(qs):
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)
        jp, jr = np.zeros((3, 3)), np.zeros((3, 3))
        mujoco.mj_jacSite(model, data, jp, jr, 0)
        np.testing.assert_allclose(pos[b], data.site_xpos[0], atol=1e-12)
        np.testing.assert_allclose(rot[b], data.site_xmat[0].reshape(3, 3), atol=1e-12)
        np.testing.assert_allclose(jac[b], np.vstack([jp, jr]), atol=1e-12)
