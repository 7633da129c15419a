"""A loaded robot described: its bases, table and workspace, and the plain-data description
``bisail robot info`` prints and writes."""

from __future__ import annotations

from typing import Any

import mujoco
import numpy as np
from scipy.spatial.transform import Rotation

from bisail.embodiment.dualarm import DualArm


def base_poses(robot: DualArm) -> np.ndarray:
    """World poses of the two arm bases (the bodies their chains hang from), ``(2, 4, 4)``."""
    mujoco.mj_kinematics(robot.model, robot.data)
    poses = np.tile(np.eye(4), (2, 1, 1))
    for i, arm in enumerate(robot.arms):
        poses[i, :3, :3] = robot.data.xmat[arm.root_body].reshape(3, 3)
        poses[i, :3, 3] = robot.data.xpos[arm.root_body]
    return poses


def table_box(robot: DualArm) -> np.ndarray | None:
    """World-frame bounding box ``(2, 3)`` [min, max] of the geoms named ``table``, or None."""
    m, d = robot.model, robot.data
    mujoco.mj_kinematics(m, d)
    boxes = []
    for i in range(m.ngeom):
        if m.geom(i).name != "table":
            continue
        rot = d.geom_xmat[i].reshape(3, 3)
        if m.geom_type[i] == mujoco.mjtGeom.mjGEOM_MESH:
            mesh = m.geom_dataid[i]
            local = m.mesh_vert[m.mesh_vertadr[mesh] : m.mesh_vertadr[mesh] + m.mesh_vertnum[mesh]]
        else:  # boxes (and, conservatively, other primitives) by their size as half-extents
            local = np.array(np.meshgrid(*[[-s, s] for s in m.geom_size[i]])).reshape(3, -1).T
        world = d.geom_xpos[i] + local @ rot.T
        boxes.append(np.stack([world.min(axis=0), world.max(axis=0)]))
    if not boxes:
        return None
    stacked = np.stack(boxes)
    return np.stack([stacked[:, 0].min(axis=0), stacked[:, 1].max(axis=0)])


def workspace(robot: DualArm, samples: int = 2000, seed: int = 0) -> np.ndarray:
    """Bounding box ``(2, 2, 3)`` [arm, min/max, xyz] of end-effector positions over random
    collision-free configurations (an estimate; more samples, a tighter one)."""
    rng = np.random.default_rng(seed)
    q = robot.random_q(samples, rng)
    free = q[~robot.in_collision(q)]
    pos, _ = robot.fk(free if len(free) else q)
    return np.stack([pos.min(axis=0), pos.max(axis=0)], axis=1)


def describe(robot: DualArm, samples: int = 5000, seed: int = 0) -> dict[str, Any]:
    """DoF, limits, end-effector frames, base poses, home poses and a sampled workspace box."""
    bases = base_poses(robot)
    ee_pos, _ = robot.fk(robot.home)
    manip = robot.manipulability(robot.home)[0]
    box = workspace(robot, samples=samples, seed=seed)
    home_l, home_r = robot.split(robot.home)
    arms = []
    for i, (arm, home) in enumerate(zip(robot.arms, (home_l, home_r), strict=True)):
        spec = robot.spec.arms[arm.side]
        gripper = "none"
        if spec.gripper is not None:
            gripper = f"{', '.join(spec.gripper.joints)} (open {spec.gripper.open}, closed {spec.gripper.closed})"
        arms.append(
            {
                "side": arm.side,
                "dof": len(arm.joint_names),
                "joints": [
                    {"name": n, "lower": float(lo), "upper": float(hi), "home": float(h)}
                    for n, lo, hi, h in zip(arm.joint_names, arm.lower, arm.upper, home, strict=True)
                ],
                "base_pos": bases[i, :3, 3].tolist(),
                "base_rpy_deg": Rotation.from_matrix(bases[i, :3, :3]).as_euler("xyz", degrees=True).tolist(),
                "ee_frame": f"{spec.ee.body} + {list(spec.ee.pos)}",
                "gripper": gripper,
                "home_ee_pos": ee_pos[0, i].tolist(),
                "home_manipulability": float(manip[i]),
                "workspace_min": box[i, 0].tolist(),
                "workspace_max": box[i, 1].tolist(),
            }
        )
    return {
        "name": robot.name,
        "source": robot.spec.model or robot.spec.arms["left"].model,
        "total_dof": robot.nq,
        "arms": arms,
        "excluded_pairs": [list(p) for p in robot.excluded_pairs],
        "workspace_samples": samples,
        "bases_distance_m": float(np.linalg.norm(bases[0, :3, 3] - bases[1, :3, 3])),
    }
