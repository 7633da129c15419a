"""Point sets and interpolation: Fibonacci spheres, orientation sets and perturbations, quintic trajectories."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from bisail.core.motion import min_jerk

GOLDEN_ANGLE = np.pi * (3.0 - np.sqrt(5.0))


def fibonacci_sphere(n: int) -> np.ndarray:
    """``n`` nearly evenly spread unit vectors ``(n, 3)`` (the Fibonacci lattice)."""
    i = np.arange(n) + 0.5
    z = 1.0 - 2.0 * i / n
    r = np.sqrt(np.clip(1.0 - z * z, 0.0, None))
    phi = GOLDEN_ANGLE * np.arange(n)
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def frames_from_directions(directions: np.ndarray, rolls: int) -> np.ndarray:
    """Tool orientations ``(D * rolls, 3, 3)``: z along each direction ``(D, 3)``, rolled about it."""
    frames = []
    for d in directions:
        helper = np.array([1.0, 0.0, 0.0]) if abs(d[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        x = np.cross(helper, d)
        x /= np.linalg.norm(x)
        y = np.cross(d, x)
        for k in range(rolls):
            a = 2 * np.pi * k / rolls
            xr, yr = np.cos(a) * x + np.sin(a) * y, -np.sin(a) * x + np.cos(a) * y
            frames.append(np.stack([xr, yr, d], axis=1))
    return np.asarray(frames)


def random_rotations(n: int, max_angle: float, rng: np.random.Generator) -> np.ndarray:
    """``n`` rotations ``(n, 3, 3)`` about uniform random axes by angles uniform in ``[0, max_angle]``."""
    axes = rng.normal(size=(n, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    return Rotation.from_rotvec(axes * rng.uniform(0.0, max_angle, size=(n, 1))).as_matrix()


def quintic_trajectory(q0: np.ndarray, q1: np.ndarray, times: np.ndarray) -> np.ndarray:
    """Joint-space quintic from ``q0 (B, n)`` to ``q1 (B, n)`` at normalised ``times (T,)`` -> ``(B, T, n)``."""
    blend = min_jerk(np.asarray(times))[None, :, None]
    return q0[:, None, :] + (q1 - q0)[:, None, :] * blend
