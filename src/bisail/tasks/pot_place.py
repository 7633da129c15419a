"""PotPlace (sym): both hands carry a pot by its two handles onto the left burner of a stove.

Scene: a stove with two burners in front of the robot; the pot (and its handles, bodies of the left
gripper) held between the grippers. Success: the pot's centre ends over a burner with its bottom
0-2 cm above it, nothing collides, the grippers keep their grasp.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from bisail.tasks.base import Layout
from bisail.tasks.carry import CarryTask, object_in_hand
from bisail.tasks.layout import SIDE_APPROACH, add_obstacles, held_point
from bisail.tasks.scene import SceneObject

STEEL, DARK, RED = (0.7, 0.72, 0.75, 1.0), (0.15, 0.15, 0.17, 1.0), (0.75, 0.2, 0.15, 1.0)
STOVE_HALF = (0.14, 0.26, 0.04)
BURNER_R, BURNER_TOP = 0.08, 0.09
HANDLE = 0.035  # handle centre outside the pot wall (m)


class PotPlace(CarryTask):
    name: ClassVar[str] = "pot_place"
    carried: ClassVar[str] = "pot"
    goal_keypoint: ClassVar[str] = "burner.left"
    goal_surfaces: ClassVar[tuple[str, ...]] = ("burner.left", "burner.right")
    goal_keypoints: ClassVar[tuple[str, ...]] = ("burner.left", "burner.right")
    description: ClassVar[str] = "both hands carry a pot by its handles onto a burner"
    lift: ClassVar[float] = 0.1
    forward: ClassVar[float] = 0.12
    allowed_contacts: ClassVar[tuple[tuple[str, str], ...]] = (
        ("pot", "right_hand"),
        ("pot.handle_right", "right_hand"),
        ("pot.handle_left", "pot"),
        ("pot.handle_right", "pot"),
    )
    observation_keypoints: ClassVar[tuple[str, ...]] = ("burner.left", "pot.start")
    layout_offsets: ClassVar[dict[str, tuple[float, float]]] = {"dual_panda": (0.2, 0.0)}

    def layout(self, rng: np.random.Generator, changes: dict[str, Any]) -> Layout:
        xs, ys = 0.39 + rng.uniform(-0.01, 0.01), rng.uniform(-0.03, 0.03)
        radius, half = 0.08, changes.get("pot_half_height", 0.05)
        handle_z = 0.16 + rng.uniform(-0.01, 0.01)  # the handles sit 1 cm below the rim of the nominal pot
        centre = np.array([0.08 + rng.uniform(-0.01, 0.01), 0.1 + rng.uniform(-0.02, 0.02), handle_z + 0.01 - half])
        handles = [centre + np.array([0.0, s * (radius + HANDLE), handle_z - centre[2]]) for s in (1.0, -1.0)]
        pos, rot = np.stack(handles), np.stack(SIDE_APPROACH)
        objects = {
            "stove": SceneObject("stove", "box", STOVE_HALF, np.array([xs, ys, STOVE_HALF[2]]), rgba=DARK),
            "burner.left": SceneObject(
                "burner.left", "cylinder", (BURNER_R, 0.005), np.array([xs, ys + 0.12, BURNER_TOP - 0.005]), rgba=RED
            ),
            "burner.right": SceneObject(
                "burner.right", "cylinder", (BURNER_R, 0.005), np.array([xs, ys - 0.12, BURNER_TOP - 0.005]), rgba=RED
            ),
        }
        held_obj = lambda name, shape, size, at: SceneObject(  # noqa: E731
            name, shape, size, at, rgba=STEEL, role="held", holder=0, grasp=object_in_hand(pos[0], rot[0], at)
        )
        objects["pot"] = held_obj("pot", "cylinder", (radius, half), centre)
        objects["pot.handle_left"] = held_obj("pot.handle_left", "box", (0.012, HANDLE, 0.008), handles[0])
        objects["pot.handle_right"] = held_obj("pot.handle_right", "box", (0.012, HANDLE, 0.008), handles[1])
        burner = lambda y: np.array([xs, ys + y, BURNER_TOP])  # noqa: E731

        def space(y: float) -> np.ndarray:
            return np.array([[xs - BURNER_R, ys + y - BURNER_R, BURNER_TOP], [xs + BURNER_R, ys + y + BURNER_R, 0.3]])

        regions = {
            "burner.left.space": space(0.12),
            "burner.right.space": space(-0.12),
            "burner.left.back": np.array([[xs + 0.025, ys + 0.04, BURNER_TOP], [xs + 0.14, ys + 0.2, 0.3]]),
            "low_band": np.array([[-0.5, -0.6, 0.0], [0.8, 0.6, 0.2]]),  # 20 cm above the table
        }
        keypoints = {
            "burner.left": burner(0.12),
            "burner.right": burner(-0.12),
            "stove.top.center": np.array([xs, ys, 2 * STOVE_HALF[2]]),
            "stove.front_edge": np.array([xs - STOVE_HALF[0], ys, 2 * STOVE_HALF[2]]),
            "path.mid": np.array([(centre[0] + radius + xs - STOVE_HALF[0]) / 2, (centre[1] + ys + 0.12) / 2, 0.0]),
            "pot.start": centre.copy(),
        }
        held = {
            "pot.center": held_point(0, pos[0], rot[0], centre),
            "pot.bottom": held_point(0, pos[0], rot[0], centre - np.array([0, 0, half])),
            "pot.rim": held_point(0, pos[0], rot[0], centre + np.array([0, 0, half])),
        }
        layout = Layout(objects, keypoints, regions, held, pos, rot, np.array([0.0, 0.0]))
        layout.meta.update(radius=radius, half_height=half)
        add_obstacles(layout, changes.get("obstacles", []))
        return layout
