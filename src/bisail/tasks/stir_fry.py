"""StirFry (asym): the left hand holds a pan by its handle, the right stirs with a spatula.

Scene: a pan (a solid cylinder standing for pan and food, with a handle along +y; both bodies of the
left gripper, which pinches the handle's end) held above the table; a spatula (handle and a flat
blade) pinched from above by the right gripper. The chunk: the blade comes down onto the food and
stirs one and a half circles around the pan's centre. Success: the blade passes within 3 cm of at
least 40% of a grid over the pan's inner square while at most 1.5 cm above the food, no contact but
the blade's with the pan, the holding hand still.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from bisail.tasks.base import Keyframe, KitchenTask, Layout, TaskKind
from bisail.tasks.execution import Execution
from bisail.tasks.intents import Covers
from bisail.tasks.layout import DOWN, SIDE_APPROACH, add_obstacles, held_point, holding
from bisail.tasks.predicates import Outcome, holder_still, intent_holds
from bisail.tasks.scene import Scene

IRON, FOOD, WOOD = (0.2, 0.2, 0.22, 1.0), (0.85, 0.65, 0.3, 1.0), (0.6, 0.45, 0.3, 1.0)
HANDLE_HALF = (0.012, 0.06, 0.008)
BLADE_HALF = (0.03, 0.025, 0.005)
STICK_HALF = (0.006, 0.006, 0.04)
TIP_BELOW_SITE = 0.02 + 2 * STICK_HALF[2] + 2 * BLADE_HALF[2]  # stick below the pads, blade at its end
SIDES = {"left": (0.0, 1.0), "right": (0.0, -1.0), "near": (-1.0, 0.0), "far": (1.0, 0.0)}

# the task: the tip passes low (1.5 cm) within 3 cm of 40% of the pan
STIRRED = Covers(point="spatula.tip", region="pan.surface", share=0.4, radius=0.03, height=0.015)


class StirFry(KitchenTask):
    name: ClassVar[str] = "stir_fry"
    category: ClassVar[TaskKind] = "asym"
    coordination: ClassVar[str] = "asym_l"
    description: ClassVar[str] = "the left hand holds a pan by its handle, the right stirs with a spatula"
    allowed_contacts: ClassVar[tuple[tuple[str, str], ...]] = (("spatula.blade", "pan"),)
    observation_keypoints: ClassVar[tuple[str, ...]] = ("pan.center",)
    # on the Franka a wider pan reaches further from the holding hand (which stays where it holds a
    # nominal pan) instead of pushing the hand toward its own base (self-contact at the start)
    layout_changes: ClassVar[dict[str, dict[str, Any]]] = {"dual_panda": {"hand_stays": True}}

    def layout(self, rng: np.random.Generator, changes: dict[str, Any]) -> Layout:
        radius, rise = changes.get("pan_radius", 0.1), changes.get("food_rise", 0.0)
        c = np.array([0.16, -0.1, 0.11]) + rng.uniform(-1.0, 1.0, 3) * [0.015, 0.015, 0.01]
        if changes.get("hand_stays", False):  # a wider pan reaches further from the holding hand, not toward its base
            c[1] -= max(radius - 0.1, 0.0)
        handle = c + np.array([0.0, radius + HANDLE_HALF[1], 0.0])
        grip = handle + np.array([0.0, HANDLE_HALF[1] - 0.02, 0.0])  # the hand pinches the handle's end
        half = 0.02 + rise / 2  # more food raises the surface; the pan's bottom stays where it was
        pan = c + np.array([0.0, 0.0, rise / 2])
        top = pan[2] + half
        site = np.array([c[0] - 0.05, c[1], top - rise + 0.03 + TIP_BELOW_SITE])  # 3 cm above the usual food
        stick = site - np.array([0.0, 0.0, 0.02 + STICK_HALF[2]])
        blade = site - np.array([0.0, 0.0, TIP_BELOW_SITE - BLADE_HALF[2]])
        pos, rot = np.stack([grip, site]), np.stack([SIDE_APPROACH[0], DOWN[1]])
        held = holding(pos, rot)
        objects = {
            "pan": held("pan", "cylinder", (radius, half), pan, 0, FOOD),
            "pan.handle": held("pan.handle", "box", HANDLE_HALF, handle, 0, IRON),
            "spatula.stick": held("spatula.stick", "box", STICK_HALF, stick, 1, WOOD),
            "spatula.blade": held("spatula.blade", "box", BLADE_HALF, blade, 1, IRON),
        }
        inner = 0.7 * radius
        surface = np.array([[c[0] - inner, c[1] - inner, top], [c[0] + inner, c[1] + inner, top + 0.02]])
        regions = {"pan.surface": surface}
        for name, (ax, ay) in SIDES.items():
            box = surface.copy()
            axis, sign = (0, ax) if ax else (1, ay)
            box[0 if sign > 0 else 1, axis] = c[axis]
            regions[f"pan.surface.{name}"] = box
        keypoints = {"pan.center": np.array([c[0], c[1], top]), "pan.handle_end": grip.copy()}
        points = {"spatula.tip": held_point(1, site, DOWN[1], site - np.array([0.0, 0.0, TIP_BELOW_SITE]))}
        layout = Layout(objects, keypoints, regions, points, pos, rot, np.array([0.0, 0.0]))
        layout.meta.update(top=top, radius=radius)
        add_obstacles(layout, changes.get("obstacles", []))
        return layout

    def keyframes(self, scene: Scene, rng: np.random.Generator, noise: float, plan: dict[str, Any]) -> list[Keyframe]:
        centre = scene.keypoints["pan.center"] + np.array([*plan.get("centre", (0.0, 0.0)), 0.0])
        if "side" in plan:  # a smaller circle in one half of the pan
            ax, ay = SIDES[plan["side"]]
            centre = centre + 0.5 * scene.meta.size("radius") * np.array([ax, ay, 0.0])
        r = plan.get("radius", 0.05)
        z = scene.meta.size("top") - 0.002 + TIP_BELOW_SITE + plan.get("height", 0.0)  # the site, blade pressing 2 mm
        angles = np.pi + np.linspace(0.0, 3 * np.pi, 10)  # from the -x side, one and a half turns
        frames = []
        for s, a in zip(np.linspace(0.12, 1.0, len(angles)), angles, strict=True):
            pos = scene.start.pos.copy()
            pos[1] = centre + np.array([r * np.cos(a), r * np.sin(a), 0.0])
            pos[1, 2] = z
            pos[1] += noise * rng.normal(0.0, 0.003, 3) * [1, 1, 0.3]
            frames.append(Keyframe(float(s), pos, scene.start.rot, scene.start.grip))
        return frames

    def broad_plan(self, scene: Scene, rng: np.random.Generator) -> dict[str, Any]:
        """Stirring anywhere the task accepts: in a third of the plans a smaller circle (radius 2.5 to
        5 cm) in one of the pan's halves, else a circle of radius 2.5 to 8 cm (past the nominal pan's
        wall: the policy observes where the pan is, not how big it is) centred up to 1 cm off the pan's
        centre along each axis; the demo set keeps the plans that still stir."""
        if rng.random() < 1 / 3:
            return {"side": str(rng.choice(list(SIDES))), "radius": float(rng.uniform(0.025, 0.05))}
        return {"radius": float(rng.uniform(0.025, 0.08)), "centre": [float(v) for v in rng.uniform(-0.01, 0.01, 2)]}

    def shape_changes(self, rng: np.random.Generator) -> dict[str, Any]:
        """Any pan a hand can hold by its handle, with any amount of food in it: a radius of 6 to 16 cm (a
        small saucepan to a wok), the food's surface 0 to 3 cm above the usual."""
        return {"pan_radius": float(rng.uniform(0.06, 0.16)), "food_rise": float(rng.uniform(0.0, 0.03))}

    def goal_reached(self, execution: Execution, scene: Scene) -> Outcome:
        stirred = intent_holds(STIRRED, execution, scene)
        return Outcome.combine(
            Outcome.check(stirred, "less than 40% of the pan stirred"), holder_still(execution, scene)
        )
