"""Building blocks of task layouts: grasp frames, held points, obstacles added by variations."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from bisail.core.errors import TaskError
from bisail.tasks.scene import HeldPoint, SceneObject

# End-effector orientations of the ALOHA-style pair (tool z = approach, y = finger opening): the
# left arm (base at +y) approaches toward -y, the right toward +y; fingers open along world x.
SIDE_APPROACH = (
    np.array([[0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [-1.0, 0.0, 0.0]]),  # columns x = -z, y = +x, z = -y
    np.array([[0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]]),  # columns x = -z, y = -x, z = +y
)
# Pointing down (approach -z) with the fingers opening along world x, for tools held from above.
DOWN = (
    np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]),
    np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]),
)


def side_grasp(
    centre: np.ndarray, radius: float, half_height: float, below_rim: float = 0.012
) -> tuple[np.ndarray, np.ndarray]:
    """Both grippers pinching a round object's wall at its left (+y) and right (-y) sides, just
    below the rim: ``pos (2, 3)``, ``rot (2, 3, 3)``."""
    z = centre[2] + half_height - below_rim
    pos = np.array([[centre[0], centre[1] + radius, z], [centre[0], centre[1] - radius, z]])
    return pos, np.stack(SIDE_APPROACH)


def held_point(arm: int, ee_pos: np.ndarray, ee_rot: np.ndarray, world: np.ndarray) -> HeldPoint:
    """The world point ``world (3,)``, fixed in arm ``arm``'s end-effector frame at ``(ee_pos, ee_rot)``."""
    return HeldPoint(arm, ee_rot.T @ (np.asarray(world, dtype=np.float64) - ee_pos))


def holding(pos: np.ndarray, rot: np.ndarray) -> Callable[..., SceneObject]:
    """A maker of held objects for the start end-effector poses ``pos (2, 3)``, ``rot (2, 3, 3)``:
    ``held(name, shape, size, at, arm, rgba)`` is an upright object at ``at`` in arm ``arm``'s hand."""
    from bisail.tasks.carry import object_in_hand

    def held(name: str, shape: str, size: tuple, at: np.ndarray, arm: int, rgba: tuple) -> SceneObject:
        grasp = object_in_hand(pos[arm], rot[arm], at)
        return SceneObject(name, shape, size, at, rgba=rgba, role="held", holder=arm, grasp=grasp)  # type: ignore[arg-type]

    return held


def add_obstacles(layout: Any, specs: list[dict[str, Any]]) -> None:
    """Add a variation's obstacles: ``{name, shape, size, at: keypoint, offset: [dx, dy, dz], rgba}``;
    the object stands on the table at the keypoint's x-y (plus offset), on the keypoint itself with
    ``on_top: true`` (lifted by the offset's z), or is centred at height ``z``. (Not ``on``: YAML
    reads that key as a boolean.)"""
    for spec in specs:
        try:
            name, shape, size = spec["name"], spec["shape"], tuple(float(v) for v in spec["size"])
            anchor = layout.keypoints[spec["at"]] if "at" in spec else np.zeros(3)
        except KeyError as exc:
            raise TaskError(f"variation obstacle {spec.get('name', '?')!r}: missing or unknown {exc}") from None
        pos = np.array(anchor, dtype=np.float64) + np.asarray(spec.get("offset", [0.0, 0.0, 0.0]))
        height = size[2] if shape == "box" else size[1]
        if "z" in spec:
            pos[2] = spec["z"]
        else:  # standing on the table, or on the keypoint itself, lifted by the offset's z
            pos[2] = (anchor[2] if spec.get("on_top") else 0.0) + height + float(spec.get("offset", [0, 0, 0])[2])
        rgba = tuple(spec.get("rgba", (0.8, 0.3, 0.3, 1.0)))
        layout.objects[name] = SceneObject(name, shape, size, pos, float(spec.get("yaw", 0.0)), rgba, "obstacle")
        layout.keypoints[f"{name}.center"] = pos.copy()
        layout.keypoints[f"{name}.top"] = pos + np.array([0.0, 0.0, height])
        layout.obstacles = (*layout.obstacles, name)
