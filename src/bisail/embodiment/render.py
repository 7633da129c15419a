"""Offscreen pictures of a robot (MuJoCo's renderer; headless through EGL or OSMesa, see README)."""

from __future__ import annotations

import os
from pathlib import Path

import mujoco
import numpy as np

from bisail.core.errors import BisailError
from bisail.core.files import write_atomic
from bisail.embodiment.describe import base_poses
from bisail.embodiment.dualarm import DualArm


def render(
    robot: DualArm,
    q: np.ndarray | None = None,
    grip: np.ndarray | None = None,
    width: int = 960,
    height: int = 720,
    azimuth: float = 200.0,
    elevation: float = -28.0,
    distance: float | None = None,
) -> np.ndarray:
    """An RGB image ``(height, width, 3)`` uint8 of the robot at ``q (nq,)`` (default home), seen
    from a free camera aimed at the middle of the two end effectors."""
    robot.set_state(robot.home if q is None else q, np.ones(2) if grip is None else grip)
    mujoco.mj_forward(robot.model, robot.data)
    robot.model.vis.global_.offwidth = max(robot.model.vis.global_.offwidth, width)
    robot.model.vis.global_.offheight = max(robot.model.vis.global_.offheight, height)
    bases = base_poses(robot)[:, :3, 3]
    ee, _ = robot.ee_pose()
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.lookat[:] = (ee.mean(axis=0) + bases.mean(axis=0)) / 2
    span = float(np.linalg.norm(bases[0] - bases[1]))
    camera.distance = distance if distance is not None else 1.6 * span + 0.8
    camera.azimuth, camera.elevation = azimuth, elevation
    try:
        with mujoco.Renderer(robot.model, height, width) as renderer:
            renderer.update_scene(robot.data, camera=camera)
            return renderer.render().copy()
    except Exception as exc:  # GL context creation fails with several exception types
        backend = os.environ.get("MUJOCO_GL", "(default)")
        raise BisailError(
            f"offscreen rendering failed with MUJOCO_GL={backend} ({exc}); set MUJOCO_GL=egl (or osmesa) "
            "before anything imports mujoco"
        ) from None


def save_png(image: np.ndarray, path: str | Path) -> Path:
    """Write ``image (H, W, 3) uint8`` as a PNG, atomically; returns the path."""
    from PIL import Image

    return write_atomic(path, lambda tmp: Image.fromarray(image).save(tmp, format="PNG"), "--out")
