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


def free_camera(lookat: np.ndarray, view: str, distance: float) -> mujoco.MjvCamera:
    """A free camera aimed at ``lookat (3,)`` from one of ``VIEWS`` at ``distance`` (m)."""
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.lookat[:] = lookat
    camera.distance = distance
    camera.azimuth, camera.elevation = VIEWS[view]
    return camera


def scene_centre(scene: Scene) -> np.ndarray:
    """The middle of the scene's objects and start end effectors ``(3,)``: where a still picture looks."""
    points = [o.pos for o in scene.objects.values()] + list(scene.start.pos)
    return np.mean(points, axis=0)


def gl_error(exc: Exception) -> BisailError:
    """The one-line error of a failed offscreen GL context."""
    backend = os.environ.get("MUJOCO_GL", "(default)")
    return BisailError(f"offscreen rendering failed with MUJOCO_GL={backend} ({exc}); set MUJOCO_GL=egl")


def fit_offscreen(model: mujoco.MjModel, width: int, height: int) -> None:
    """Grow the model's offscreen buffer to hold a ``width`` x ``height`` picture."""
    model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
    model.vis.global_.offheight = max(model.vis.global_.offheight, height)


def render_states(
    robot: DualArm,
    scene: Scene,
    q: np.ndarray,
    grip: np.ndarray,
    width: int = 640,
    height: int = 480,
    view: str = "front",
    distance: float = 1.5,
    lookat: np.ndarray | None = None,
) -> np.ndarray:
    """RGB frames ``(T, height, width, 3)`` uint8 of the scene model ``robot`` at joints ``q (T, nq)``
    and grippers ``grip (T, 2)``, seen from ``view`` aimed at ``lookat (3,)`` (default: the scene's
    centre)."""
    fit_offscreen(robot.model, width, height)
    camera = free_camera(scene_centre(scene) if lookat is None else lookat, view, distance)
    frames = []
    try:
        with mujoco.Renderer(robot.model, height, width) as renderer:
            for qt, gt in zip(np.atleast_2d(q), np.atleast_2d(grip), strict=True):
                robot.set_state(qt, gt)
                mujoco.mj_forward(robot.model, robot.data)
                renderer.update_scene(robot.data, camera=camera)
                frames.append(renderer.render().copy())
    except Exception as exc:  # GL context creation fails with several exception types
        raise gl_error(exc) from None
    return np.stack(frames)


def save_video(frames: np.ndarray, path: str | Path, fps: int = 20) -> Path:
    """Write frames ``(T, H, W, 3)`` as an MP4 (H.264 through imageio-ffmpeg; an odd height or width
    gets its last row or column repeated) or, for ``.gif``, a GIF; atomically."""
    import imageio.v3 as iio

    path = Path(path)
    if path.suffix != ".gif":  # H.264 in 4:2:0 needs even sides
        frames = np.pad(frames, ((0, 0), (0, frames.shape[1] % 2), (0, frames.shape[2] % 2), (0, 0)), mode="edge")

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
