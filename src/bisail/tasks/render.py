"""Pictures and videos of task scenes (MuJoCo offscreen rendering, headless through EGL)."""

from __future__ import annotations

import os
from pathlib import Path

import mujoco
import numpy as np

from bisail.core.errors import BisailError
from bisail.core.files import write_atomic
from bisail.embodiment import DualArm
from bisail.tasks.scene import Scene

VIEWS = {"front": (0.0, -30.0), "side": (300.0, -25.0), "top": (0.0, -75.0)}


def _camera(scene: Scene, view: str, distance: float) -> mujoco.MjvCamera:
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    points = [o.pos for o in scene.objects.values()] + list(scene.start.pos)
    camera.lookat[:] = np.mean(points, axis=0)
    camera.distance = distance
    camera.azimuth, camera.elevation = VIEWS[view]
    return camera


def render_states(
    robot: DualArm,
    scene: Scene,
    q: np.ndarray,
    grip: np.ndarray,
    width: int = 640,
    height: int = 480,
    view: str = "front",
    distance: float = 1.5,
) -> np.ndarray:
    """RGB frames ``(T, height, width, 3)`` uint8 of the scene model ``robot`` at joints ``q (T, nq)``
    and grippers ``grip (T, 2)``."""
    robot.model.vis.global_.offwidth = max(robot.model.vis.global_.offwidth, width)
    robot.model.vis.global_.offheight = max(robot.model.vis.global_.offheight, height)
    camera = _camera(scene, view, distance)
    frames = []
    try:
        with mujoco.Renderer(robot.model, height, width) as renderer:
            for qt, gt in zip(np.atleast_2d(q), np.atleast_2d(grip), strict=True):
                robot.set_state(qt, gt)
                mujoco.mj_forward(robot.model, robot.data)
                renderer.update_scene(robot.data, camera=camera)
                frames.append(renderer.render().copy())
    except Exception as exc:  # GL context creation fails with several exception types
        backend = os.environ.get("MUJOCO_GL", "(default)")
        raise BisailError(f"offscreen rendering failed with MUJOCO_GL={backend} ({exc}); set MUJOCO_GL=egl") from None
    return np.stack(frames)


def save_video(frames: np.ndarray, path: str | Path, fps: int = 20) -> Path:
    """Write frames ``(T, H, W, 3)`` as an MP4 (H.264 through imageio-ffmpeg) or, for ``.gif``, a GIF;
    atomically."""
    import imageio.v3 as iio

    path = Path(path)

    def write(tmp: Path) -> None:
        if path.suffix == ".gif":
            iio.imwrite(tmp, frames, extension=".gif", duration=1000 / fps, loop=0)
        else:
            iio.imwrite(tmp, frames, extension=path.suffix or ".mp4", fps=fps, codec="libx264", macro_block_size=1)

    return write_atomic(path, write, "--out")


def scene_png(scene: Scene, width: int = 640, height: int = 480) -> bytes:
    """A PNG of the scene at its start state (what an LLM backend is shown)."""
    import io

    from PIL import Image

    from bisail.tasks import get_task

    robot = get_task(scene.task, scene.embodiment).robot_for(scene)
    frame = render_states(robot, scene, scene.start.q[None], scene.start.grip[None], width, height)[0]
    buffer = io.BytesIO()
    Image.fromarray(frame).save(buffer, format="PNG")
    return buffer.getvalue()
