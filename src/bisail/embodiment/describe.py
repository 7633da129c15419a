"""A plain-data description of a loaded robot (what ``bisail robot info`` prints and writes)."""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from bisail.embodiment.dualarm import DualArm


def describe(robot: DualArm, samples: int = 5000, seed: int = 0) -> dict[str, Any]:
    """DoF, limits, end-effector frames, base poses, home poses and a sampled workspace box."""
    bases = robot.base_poses()
    ee_pos, _ = robot.fk(robot.home)
    manip = robot.manipulability(robot.home)[0]
    workspace = robot.workspace(samples=samples, seed=seed)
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
                "workspace_min": workspace[i, 0].tolist(),
                "workspace_max": workspace[i, 1].tolist(),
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
