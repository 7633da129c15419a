"""Back-projection of a depth image to world points with an OpenGL-style camera (perception's geometry,
for the simulator's renderer and a real RGB-D camera alike)."""

from __future__ import annotations

from typing import Any

import numpy as np


def back_project(depth: np.ndarray, camera: Any) -> np.ndarray:
    """Depth ``(H, W)`` (metres along the view axis) and a GL camera (an ``MjvGLCamera`` or anything with
    its ``pos``, ``forward``, ``up`` and ``frustum_*`` fields) -> world points ``(H, W, 3)``."""
    h, w = depth.shape
    # normalised image coordinates on the near plane (pixel centres), from the GL frustum
    u = (np.arange(w) + 0.5) / w * 2 - 1
    v = 1 - (np.arange(h) + 0.5) / h * 2
    half_height = (camera.frustum_top - camera.frustum_bottom) / 2
    half_width = camera.frustum_width or half_height * w / h  # 0: MuJoCo fits it to the viewport's aspect
    x = camera.frustum_center + u * half_width
    y = (camera.frustum_bottom + camera.frustum_top) / 2 + v * half_height
    forward, up = np.asarray(camera.forward), np.asarray(camera.up)
    right = np.cross(forward, up)
    rays = forward[None, None] + (x[None, :, None] * right + y[:, None, None] * up) / camera.frustum_near
    return np.asarray(camera.pos)[None, None] + depth[..., None] * rays
