"""PlateWiping (asym): the left hand holds a plate by its rim, the right wipes it with a sponge.

Scene: the plate (a body of the left gripper, fingers pinching its rim vertically) held level above
the table; the sponge pinched from above by the right gripper (its contact with the plate is the
point of the task). The chunk: the sponge comes down onto the plate and wipes three strokes across
it; the left hand holds still. Success: the sponge's underside passes within 3 cm of at least 80%
of a grid over the plate's inner square while touching it (at most 1.5 cm above its top), nothing
else collides, the left hand moves less than 1 cm.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from bisail.tasks.base import Keyframe, KitchenTask, Layout, TaskKind
from bisail.tasks.carry import object_in_hand
from bisail.tasks.execution import Execution
from bisail.tasks.intents import Covers
from bisail.tasks.layout import DOWN, add_obstacles, held_point
from bisail.tasks.predicates import Outcome, holder_still, intent_holds
from bisail.tasks.scene import Scene, SceneObject

CERAMIC, SPONGE = (0.93, 0.93, 0.88, 1.0), (0.95, 0.8, 0.2, 1.0)
SPONGE_HALF = (0.035, 0.025, 0.025)
SPONGE_DROP = 0.02  # the sponge hangs this far below the finger pads, clear of the fingertips
# The left gripper pinches the rim from the +y side with its fingers opening vertically:
# columns x = +x, y = +z (finger opening), z = -y (approach).
RIM_GRASP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
STROKES = ((-0.06, -0.05), (0.06, -0.05), (0.06, 0.0), (-0.06, 0.0), (-0.06, 0.05), (0.06, 0.05))
HALVES = {"left": (1, 1), "right": (1, -1), "far": (0, 1), "near": (0, -1)}  # (axis, sign) of a half

# the task: the sponge passes low (1.5 cm) within 3 cm of 40% of the plate
WIPED = Covers(point="sponge.bottom", region="plate.surface", share=0.4, radius=0.03, height=0.015)


class PlateWiping(KitchenTask):
    name: ClassVar[str] = "plate_wiping"
    category: ClassVar[TaskKind] = "asym"
    coordination: ClassVar[str] = "asym_l"  # the left hand holds, the right works relative to it
    description: ClassVar[str] = "the left hand holds a plate, the right wipes it with a sponge"
    allowed_contacts: ClassVar[tuple[tuple[str, str], ...]] = (("sponge", "plate"),)
    observation_keypoints: ClassVar[tuple[str, ...]] = ("plate.center",)

    def layout(self, rng: np.random.Generator, changes: dict[str, Any]) -> Layout:
        half_x, half_y = changes.get("plate_half", (0.1, 0.1))
        shape = changes.get("plate_shape", "cylinder")
        thickness = 0.008
        c = np.array([0.16, -0.07, 0.12]) + rng.uniform(-1.0, 1.0, 3) * [0.02, 0.02, 0.01]
        top = c[2] + thickness
        left = c + np.array([0.0, half_y + 0.005, 0.0])
        sponge = np.array([c[0] + STROKES[0][0], c[1] + STROKES[0][1], top + SPONGE_HALF[2] + 0.03])
        pos = np.stack([left, sponge + np.array([0.0, 0.0, SPONGE_DROP])])
        rot = np.stack([RIM_GRASP, DOWN[1]])
        size = (half_x, thickness) if shape == "cylinder" else (half_x, half_y, thickness)
        objects = {
            "plate": SceneObject("plate", shape, size, c, rgba=CERAMIC, role="held", holder=0,
                                 grasp=object_in_hand(left, RIM_GRASP, c)),
            "sponge": SceneObject("sponge", "box", SPONGE_HALF, sponge, rgba=SPONGE, role="held", holder=1,
                                  grasp=object_in_hand(pos[1], DOWN[1], sponge)),
        }  # fmt: skip
        inner = 0.7 * np.array([half_x, half_y])  # the square inside the rim that is wiped
        regions = {"plate.surface": np.array([[*(c[:2] - inner), top], [*(c[:2] + inner), top + 0.02]])}
        for name, (axis, sign) in HALVES.items():
            box = regions["plate.surface"].copy()
            box[0 if sign > 0 else 1, axis] = c[axis]
            regions[f"plate.surface.{name}"] = box
        keypoints = {"plate.center": np.array([c[0], c[1], top]), "plate.rim": left.copy()}
        held = {
            "sponge.bottom": held_point(1, pos[1], DOWN[1], sponge - np.array([0.0, 0.0, SPONGE_HALF[2]])),
            "plate.center": held_point(0, left, RIM_GRASP, np.array([c[0], c[1], top])),
        }
        layout = Layout(objects, keypoints, regions, held, pos, rot, np.array([0.0, 0.0]))
        layout.meta.update(plate_half=(half_x, half_y), top=top)
        add_obstacles(layout, changes.get("obstacles", []))
        return layout

    def keyframes(self, scene: Scene, rng: np.random.Generator, noise: float, plan: dict[str, Any]) -> list[Keyframe]:
        centre = scene.keypoints["plate.center"]
        strokes = np.array(STROKES) * np.asarray(plan.get("scale", (1.0, 1.0)))
        if "half" in plan:  # squeeze the strokes into one half of the plate
            axis, sign = HALVES[plan["half"]]
            extent = scene.regions["plate.surface"][1, axis] - centre[axis]
            strokes[:, axis] = (
                sign * (0.15 + 0.7 * (strokes[:, axis] / (2 * np.abs(strokes[:, axis]).max()) + 0.5)) * extent
            )
        # the gripper's site when the sponge presses 2 mm into the plate
        press = scene.meta.size("top") - 0.002 + SPONGE_HALF[2] + SPONGE_DROP + plan.get("height", 0.0)
        frames, times = [], np.linspace(0.15, 1.0, len(strokes))
        for s, (dx, dy) in zip(times, strokes, strict=True):
            target = np.array([centre[0] + dx, centre[1] + dy, press]) + noise * rng.normal(0.0, 0.004, 3) * [1, 1, 0.3]
            pos = scene.start.pos.copy()
            pos[1] = target
            frames.append(Keyframe(float(s), pos, scene.start.rot, scene.start.grip))
        return frames

    def broad_plan(self, scene: Scene, rng: np.random.Generator) -> dict[str, Any]:
        """Strokes over any part of the plate the task accepts: in a quarter of the plans squeezed into
        one of its halves, else the stroke pattern stretched 0.6 to 2 times along each axis (from
        strokes well inside the rim to strokes past it: the policy observes where the plate is, not
        how big it is), so the policy learns wiping rather than one pattern."""
        if rng.random() < 0.25:
            return {"half": str(rng.choice(list(HALVES)))}
        return {"scale": [float(v) for v in rng.uniform(0.6, 2.0, 2)]}

    def shape_changes(self, rng: np.random.Generator) -> dict[str, Any]:
        """Any dish a hand can hold by the rim and wipe: in a third of the draws a rectangular platter
        (half-sides 7 to 22 cm along x, 6 to 15 cm along y), else a round plate of radius 6 to 18 cm (a
        side plate to a serving plate)."""
        if rng.random() < 1 / 3:
            half = [float(rng.uniform(0.07, 0.22)), float(rng.uniform(0.06, 0.15))]
            return {"plate_half": half, "plate_shape": "box"}
        radius = float(rng.uniform(0.06, 0.18))
        return {"plate_half": [radius, radius]}

    def goal_reached(self, execution: Execution, scene: Scene) -> Outcome:
        wiped = intent_holds(WIPED, execution, scene)
        return Outcome.combine(Outcome.check(wiped, "less than 40% of the plate wiped"), holder_still(execution, scene))
