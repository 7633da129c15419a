"""The simulator's perception: named keypoints from MuJoCo's rendered RGB-D and segmentation images.

``RenderedPerception`` implements ``bisail.reasoning.perception.Perception``: it renders the task
scene from a free camera (MuJoCo offscreen), back-projects every pixel with the camera's intrinsics
(the GL frustum) and pose (``back_project``), groups the points by the object the segmentation
names, and returns per object its visible centroid (``<object>.visible``), its highest point
(``<object>.highest``) and the centroid of its top layer (``<object>.top``: points within ``layer``
of the highest, which is the top face's centre for a solid seen from above).
"""

from __future__ import annotations

from typing import Any

import mujoco
import numpy as np

from bisail.core.camera import back_project
from bisail.core.errors import BisailError
from bisail.core.scene import Scene
from bisail.embodiment import DualArm


def _mono_camera(scene: mujoco.MjvScene) -> Any:
    """The camera a mono image is rendered from: MuJoCo's two eye cameras sit ``ipd / 2`` either side of
    it (3.4 cm by default), so its position is their mean."""
    left, right = scene.camera[0], scene.camera[1]
    fields: dict[str, Any] = {k: float(getattr(left, k)) for k in ("frustum_center", "frustum_width", "frustum_bottom",
                                                   "frustum_top", "frustum_near")}  # fmt: skip
    fields.update(pos=(np.array(left.pos) + np.array(right.pos)) / 2, forward=np.array(left.forward),
                  up=np.array(left.up))  # fmt: skip
    return type("MonoCamera", (), fields)()


class RenderedPerception:
    """Keypoints from the simulator's rendered RGB-D and segmentation images (module docstring)."""

    def __init__(self, width: int = 640, height: int = 480, azimuth: float = 0.0, elevation: float = -89.0,
                 distance: float = 1.2, layer: float = 0.004) -> None:  # fmt: skip
        self.width, self.height, self.layer = width, height, layer
        self.azimuth, self.elevation, self.distance = azimuth, elevation, distance

    def images(self, scene: Scene, robot: DualArm) -> tuple[np.ndarray, np.ndarray, np.ndarray, Any]:
        """RGB ``(H, W, 3)``, depth ``(H, W)``, geom ids ``(H, W)`` (-1: none) and the GL camera."""
        robot.set_state(scene.start.q, scene.start.grip)
        mujoco.mj_forward(robot.model, robot.data)
        robot.model.vis.global_.offwidth = max(robot.model.vis.global_.offwidth, self.width)
        robot.model.vis.global_.offheight = max(robot.model.vis.global_.offheight, self.height)
        camera = mujoco.MjvCamera()
        camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        camera.lookat[:] = np.mean([o.pos for o in scene.objects.values()], axis=0)
        camera.distance, camera.azimuth, camera.elevation = self.distance, self.azimuth, self.elevation
        try:
            with mujoco.Renderer(robot.model, self.height, self.width) as renderer:
                renderer.update_scene(robot.data, camera=camera)
                rgb = renderer.render().copy()
                gl_camera = _mono_camera(renderer.scene)
                renderer.enable_depth_rendering()
                depth = renderer.render().copy()
                renderer.disable_depth_rendering()
                renderer.enable_segmentation_rendering()
                seg = renderer.render().copy()
        except Exception as exc:  # GL context creation fails with several exception types
            raise BisailError(f"perception: offscreen rendering failed ({exc}); set MUJOCO_GL=egl") from None
        ids = np.where(seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM), seg[..., 0], -1)
        return rgb, depth, ids, gl_camera

    def keypoints(self, scene: Scene, robot: DualArm | None = None) -> dict[str, np.ndarray]:
        from bisail.tasks import get_task

        robot = robot or get_task(scene.task, scene.embodiment).robot_for(scene)
        _, depth, ids, camera = self.images(scene, robot)
        points = back_project(depth, camera)
        out: dict[str, np.ndarray] = {}
        for name in scene.objects:
            gid = mujoco.mj_name2id(robot.model, mujoco.mjtObj.mjOBJ_GEOM, name)
            mask = ids == gid
            if gid < 0 or mask.sum() < 5:
                continue  # not visible from this camera
            p = points[mask]
            top = p[:, 2].max()
            out[f"{name}.visible"] = p.mean(axis=0)
            out[f"{name}.highest"] = p[p[:, 2].argmax()]
            out[f"{name}.top"] = p[p[:, 2] >= top - self.layer].mean(axis=0)
        return out
