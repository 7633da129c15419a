"""BowlShelve (sym): both hands carry a bowl by its rim onto the lower board of a shelf.

Scene: a two-board shelf with a back panel in front of the robot, the bowl held between the two
grippers above the table. The chunk carries the bowl forward, over the shelf's front edge and sets it
down 5 mm above the lower board. Success: the bowl ends on a board of the shelf (its centre over the
board, its bottom 0-2 cm above it), nothing collides, and the grippers keep their grasp.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from bisail.tasks.base import Layout
from bisail.tasks.carry import CarryTask, object_in_hand
from bisail.tasks.layout import add_obstacles, held_point, side_grasp
from bisail.tasks.scene import SceneObject

WOOD, BOWL = (0.62, 0.45, 0.3, 1.0), (0.85, 0.85, 0.95, 1.0)
BOARD_HALF = (0.09, 0.2, 0.01)
LOWER_TOP, UPPER_TOP = 0.06, 0.32


class BowlShelve(CarryTask):
    name: ClassVar[str] = "bowl_shelve"
    carried: ClassVar[str] = "bowl"
    goal_keypoint: ClassVar[str] = "shelf.lower.center"
    goal_surfaces: ClassVar[tuple[str, ...]] = ("shelf.lower", "shelf.top")
    goal_keypoints: ClassVar[tuple[str, ...]] = ("shelf.lower.center", "shelf.top.center")
    description: ClassVar[str] = "both hands carry a bowl by its rim onto a shelf"
    allowed_contacts: ClassVar[tuple[tuple[str, str], ...]] = (("bowl", "right_hand"), ("ladle", "bowl"))
    observation_keypoints: ClassVar[tuple[str, ...]] = ("shelf.lower.center", "bowl.start")
    layout_offsets: ClassVar[dict[str, tuple[float, float]]] = {"dual_panda": (0.2, 0.0)}
    layout_changes: ClassVar[dict[str, dict[str, Any]]] = {"dual_panda": {"shelf_extra_depth": 0.06, "shelf_top": 0.4}}
    # the shipped broad expert was trained on broad plans without crossings (``CarryTask.broad_plan``)
    crossing_share: ClassVar[float] = 0.0

    def layout(self, rng: np.random.Generator, changes: dict[str, Any]) -> Layout:
        xs, ys = 0.35 + rng.uniform(-0.02, 0.02), rng.uniform(-0.03, 0.03)
        radius, half = changes.get("bowl_radius", 0.065), changes.get("bowl_half_height", 0.035)
        # The grippers hold the rim at a fixed height; a taller or shorter bowl hangs lower or higher.
        rim_z = 0.165 + rng.uniform(-0.01, 0.01)
        centre = np.array([0.07 + rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02), rim_z - half])
        pos, rot = side_grasp(centre, radius, half)
        # a deeper shelf (the boards and the back panel further back, the set-down place where it was) for a
        # robot whose hands are wider than ALOHA's along the carry (the Panda's, 20 cm across its fingers)
        deeper = changes.get("shelf_extra_depth", 0.0)
        upper = changes.get("shelf_top", UPPER_TOP)  # the top board's height: higher where an elbow rises into it
        board_half, bx = (BOARD_HALF[0] + deeper / 2, *BOARD_HALF[1:]), xs + deeper / 2
        objects = {
            "shelf.lower": SceneObject(
                "shelf.lower", "box", board_half, np.array([bx, ys, LOWER_TOP - 0.01]), rgba=WOOD
            ),
            "shelf.top": SceneObject("shelf.top", "box", board_half, np.array([bx, ys, upper - 0.01]), rgba=WOOD),
            "shelf.back": SceneObject(
                "shelf.back",
                "box",
                (0.01, 0.2, upper / 2),
                np.array([xs + 0.1 + deeper, ys, upper / 2]),
                rgba=WOOD,
            ),
        }
        objects["bowl"] = SceneObject(
            "bowl", "cylinder", (radius, half), centre, rgba=BOWL, role="held", holder=0,
            grasp=object_in_hand(pos[0], rot[0], centre),
        )  # fmt: skip
        if changes.get("ladle"):  # a ladle standing in the bowl, 15 cm above the rim
            ladle = centre + np.array([0.0, 0.0, half + 0.06])
            objects["ladle"] = SceneObject(
                "ladle", "box", (0.008, 0.008, 0.09), ladle, rgba=(0.3, 0.3, 0.35, 1.0), role="held", holder=0,
                grasp=object_in_hand(pos[0], rot[0], ladle),
            )  # fmt: skip
        board = lambda top: np.array([[xs - 0.09, ys - 0.2, top], [xs + 0.09, ys + 0.2, top + 0.2]])  # noqa: E731
        regions = {
            "shelf.lower.space": board(LOWER_TOP),
            "shelf.top.space": board(upper),
            "shelf.lower.left": np.array([[xs - 0.09, ys + 0.07, LOWER_TOP], [xs + 0.09, ys + 0.2, LOWER_TOP + 0.2]]),
            "shelf.lower.right": np.array([[xs - 0.09, ys - 0.2, LOWER_TOP], [xs + 0.09, ys - 0.07, LOWER_TOP + 0.2]]),
            "shelf.lower.back": np.array([[xs + 0.01, ys - 0.2, LOWER_TOP], [xs + 0.09, ys + 0.2, LOWER_TOP + 0.2]]),
        }
        keypoints = {
            "shelf.lower.center": np.array([xs, ys, LOWER_TOP]),
            "shelf.top.center": np.array([xs, ys, upper]),
            "shelf.front_edge": np.array([xs - 0.09, ys, LOWER_TOP]),
            "path.mid": np.array([(centre[0] + xs - 0.09) / 2, (centre[1] + ys) / 2, 0.0]),
            "bowl.start": centre.copy(),
        }
        held = {
            "bowl.center": held_point(0, pos[0], rot[0], centre),
            "bowl.bottom": held_point(0, pos[0], rot[0], centre - np.array([0, 0, half])),
            "bowl.rim": held_point(0, pos[0], rot[0], centre + np.array([0, 0, half])),
            "bowl.front": held_point(0, pos[0], rot[0], centre + np.array([radius, 0, 0])),
        }
        if "ladle" in objects:
            held["ladle.tip"] = held_point(0, pos[0], rot[0], centre + np.array([0, 0, half + 0.15]))
        layout = Layout(objects, keypoints, regions, held, pos, rot, np.array([0.0, 0.0]))
        layout.meta.update(radius=radius, half_height=half)
        add_obstacles(layout, changes.get("obstacles", []))
        return layout
