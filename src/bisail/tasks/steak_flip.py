"""SteakFlip (asym): the left hand holds a pan by its handle, the right flips a steak with a spatula.

Scene: a pan (a flat cylinder with a handle along +y; bodies of the left gripper, which pinches the
handle's end) held above the table; a spatula (handle along +y and a flat blade) pinched at its
handle's end by the right gripper, approaching along +y, with the steak resting on the blade (it was
scooped up before this chunk). The chunk: lift the blade, roll the wrist ~150 degrees about the
handle's axis so the steak tips over the blade's edge, turns and drops back into the pan, then lift
away. The steak is a free body: its flight is simulated with MuJoCo physics (``tasks.physics``) along
the executed motion, the tools welded to the executed end-effector poses. Success: the steak ends
upside down, resting on the pan with its centre at least 2 cm inside the rim, no unintended contact,
the holding hand still.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np
import torch

from bisail.core.rotations import so3_exp
from bisail.tasks.base import Keyframe, KitchenTask, Layout, TaskKind
from bisail.tasks.execution import Execution
from bisail.tasks.intents import Flipped
from bisail.tasks.layout import SIDE_APPROACH, add_obstacles, held_point, holding
from bisail.tasks.physics import FreeObject, simulate
from bisail.tasks.predicates import Outcome, holder_still, intent_holds
from bisail.tasks.scene import Scene

IRON, WOOD, STEEL, MEAT = (0.2, 0.2, 0.22, 1.0), (0.6, 0.45, 0.3, 1.0), (0.75, 0.75, 0.78, 1.0), (0.55, 0.22, 0.18, 1.0)
PAN_HALF = 0.01
HANDLE_HALF = (0.012, 0.06, 0.008)
BLADE_HALF = (0.045, 0.04, 0.003)
STICK_HALF = (0.006, 0.07, 0.005)
STEAK_HALF = (0.035, 0.04, 0.009)
LANDING = 0.03  # m along x beyond the pan's centre where the nominal flip lands the steak (measured)
SIDES = {"left": (1, 1.0), "right": (1, -1.0), "near": (0, -1.0), "far": (0, 1.0)}

STEAK_FLIPPED = Flipped(object="steak")


class SteakFlip(KitchenTask):
    name: ClassVar[str] = "steak_flip"
    category: ClassVar[TaskKind] = "asym"
    coordination: ClassVar[str] = "asym_l"
    description: ClassVar[str] = "the left hand holds a pan by its handle, the right flips a steak with a spatula"
    allowed_contacts: ClassVar[tuple[tuple[str, str], ...]] = (
        ("spatula.blade", "pan"), ("steak", "pan"), ("steak", "left_hand"),
    )  # fmt: skip
    observation_keypoints: ClassVar[tuple[str, ...]] = ("pan.center",)
    layout_offsets: ClassVar[dict[str, tuple[float, float]]] = {"dual_panda": (0.2, 0.0)}
    # The flip is a flick of the spatula under the steak, finer than anything in the prior's data (free-space
    # quintics): with the prior at the last levels the steak turned over in 69.5% of Table III's units, with the
    # policy alone below t = 20 in 94.0%, for 61.5% all three against 49.0 (README, Session 41); VegetableCutting's
    # cut has the same default for the same reason
    modulation: ClassVar[dict[str, Any]] = {"prior_min_t": 20}

    def layout(self, rng: np.random.Generator, changes: dict[str, Any]) -> Layout:
        radius = changes.get("pan_radius", 0.11)
        steak_half = (changes.get("steak_half_length", STEAK_HALF[0]), STEAK_HALF[1],
                      changes.get("steak_half_height", STEAK_HALF[2]))  # fmt: skip
        c = np.array([0.17, 0.0, 0.1]) + rng.uniform(-1.0, 1.0, 3) * [0.015, 0.015, 0.01]
        top = c[2] + PAN_HALF
        handle = c + np.array([0.0, radius + HANDLE_HALF[1], 0.0])
        grip = handle + np.array([0.0, HANDLE_HALF[1] - 0.02, 0.0])
        blade = np.array([c[0] - 0.03, c[1], top + 0.05])
        stick = blade - np.array([0.0, BLADE_HALF[1] + STICK_HALF[1], 0.0])
        site = stick - np.array([0.0, STICK_HALF[1] - 0.02, 0.0])  # pinching the handle's end
        steak = blade + np.array([0.0, 0.0, BLADE_HALF[2] + steak_half[2] + 0.0005])
        # The right hand holds the spatula's handle turned 60 degrees about it, so that the flip's roll
        # stays inside the wrist's range.
        turned = SIDE_APPROACH[1] @ so3_exp(torch.tensor([0.0, 0.0, -np.pi / 3])).numpy()
        pos, rot = np.stack([grip, site]), np.stack([SIDE_APPROACH[0], turned])
        held = holding(pos, rot)
        objects = {
            "pan": held("pan", "cylinder", (radius, PAN_HALF), c, 0, IRON),
            "pan.handle": held("pan.handle", "box", HANDLE_HALF, handle, 0, IRON),
            "spatula.handle": held("spatula.handle", "box", STICK_HALF, stick, 1, WOOD),
            "spatula.blade": held("spatula.blade", "box", BLADE_HALF, blade, 1, STEEL),
            # In the kinematic model the steak rides on the blade (for pictures and the start state);
            # its flight after the roll is simulated by physics in ``execute``.
            "steak": held("steak", "box", steak_half, steak, 1, MEAT),
        }
        inner = radius - 0.02
        surface = np.array([[c[0] - inner, c[1] - inner, top], [c[0] + inner, c[1] + inner, top + 0.04]])
        low = surface.copy()
        low[1, 2] = top + 0.09
        regions = {"pan.surface": surface, "pan.low": low}
        for name, (axis, sign) in SIDES.items():
            box = surface.copy()
            box[0 if sign > 0 else 1, axis] = c[axis] + sign * 0.02
            regions[f"pan.{name}"] = box
        keypoints = {
            "pan.center": np.array([c[0], c[1], top]),
            "pan.above": np.array([c[0], c[1], top + 0.18]),
            "pan.handle_end": grip.copy(),
            "steak.start": steak.copy(),
        }
        points = {
            "spatula.center": held_point(1, site, rot[1], blade),
            "spatula.tip": held_point(1, site, rot[1], blade + np.array([0.0, BLADE_HALF[1], 0.0])),
            "spatula.edge": held_point(1, site, rot[1], blade + np.array([BLADE_HALF[0], 0.0, 0.0])),
            "steak.center": held_point(1, site, rot[1], steak),
            "steak.top": held_point(1, site, rot[1], steak + np.array([0.0, 0.0, steak_half[2]])),
        }
        layout = Layout(objects, keypoints, regions, points, pos, rot, np.array([0.0, 0.0]))
        layout.meta.update(top=top, radius=radius, steak_half=tuple(float(x) for x in steak_half))
        add_obstacles(layout, changes.get("obstacles", []))
        return layout

    def keyframes(self, scene: Scene, rng: np.random.Generator, noise: float, plan: dict[str, Any]) -> list[Keyframe]:
        lift = plan.get("lift", 0.06) + noise * rng.normal(0.0, 0.004)
        roll = np.radians(plan.get("roll", 150.0) + noise * rng.normal(0.0, 4.0))
        shift = np.array([plan.get("dx", 0.0), plan.get("dy", 0.0), 0.0]) + noise * rng.normal(0.0, 0.003, 3) * [
            1,
            1,
            0,
        ]
        start_pos, start_rot = scene.start.pos, scene.start.rot
        up = start_pos.copy()
        up[1] += shift + np.array([0.0, 0.0, lift])
        rolled = start_rot.copy()
        axis = np.array([0.0, 0.0, 1.0])  # the approach axis: the spatula's handle
        rolled[1] = start_rot[1] @ so3_exp(torch.as_tensor(axis * roll)).numpy()
        away = up.copy()
        away[1, 2] += plan.get("away", 0.04)
        return [
            Keyframe(0.3, up, start_rot, scene.start.grip),
            Keyframe(0.6, up, rolled, scene.start.grip),
            Keyframe(0.75, up, rolled, scene.start.grip),
            Keyframe(1.0, away, rolled, scene.start.grip),
        ]

    def broad_plan(self, scene: Scene, rng: np.random.Generator) -> dict[str, Any]:
        """A flip that lands the steak anywhere in the pan: the landing point drawn uniformly in a disc
        3.5 cm inside the rim (success asks 2 cm), the blade shifted to it (the nominal flip lands the
        steak about ``LANDING`` beyond the pan's centre, measured: 2.6 to 3.3 cm along x; the 1.2 to 1.5
        cm it lands off along y are not corrected, the disc's 1.5 cm of extra margin holds them), lifted
        2 to 12 cm before the roll and 0 to 6 cm after it."""
        r = np.sqrt(rng.random()) * max(0.0, scene.meta.size("radius") - 0.035)
        angle = rng.uniform(0.0, 2 * np.pi)
        dx, dy = r * np.cos(angle) - LANDING, r * np.sin(angle)
        return {"dx": float(dx), "dy": float(dy), "lift": float(rng.uniform(0.02, 0.12)),
                "away": float(rng.uniform(0.0, 0.06))}  # fmt: skip

    def shape_changes(self, rng: np.random.Generator) -> dict[str, Any]:
        """Any pan a hand can hold by its handle and a steak drawn apart from it: pans of radius 6.5 to
        15 cm, steaks 5 to 11 cm long along x (8 cm wide, as the nominal one) and 1 to 3.6 cm thick. A long
        steak in a small pan is drawn too (a harder flip, not a scene the task refuses)."""
        return {"pan_radius": float(rng.uniform(0.065, 0.15)), "steak_half_length": float(rng.uniform(0.025, 0.055)),
                "steak_half_height": float(rng.uniform(0.005, 0.018))}  # fmt: skip

    def execute(self, motion: Any, scene: Scene, tracked: Execution | None = None) -> Execution:
        """Kinematic tracking, then the steak's flight by physics: ``free["steak.center"]`` and
        ``free["steak.top"]`` are the simulated steak's (the last state after it has landed); ``held``
        keeps where the spatula would have carried them."""
        ex = super().execute(motion, scene, tracked)
        half = scene.meta.extents("steak_half")
        size = (float(half[0]), float(half[1]), float(half[2]))
        steak = FreeObject("steak", size, 0.2, scene.objects["steak"].pos, np.eye(3))
        traj = simulate(scene, ex, (steak,))
        ex.free["steak.center"] = traj.pos["steak"]
        ex.free["steak.top"] = traj.pos["steak"] + traj.rot["steak"][..., :, 2] * half[2]
        return ex

    def goal_reached(self, execution: Execution, scene: Scene) -> Outcome:
        flipped = intent_holds(STEAK_FLIPPED, execution, scene)
        centre = execution.point("steak.center")[:, -1]
        c, top = scene.keypoints["pan.center"], scene.meta.size("top")
        inside = np.linalg.norm(centre[:, :2] - c[:2], axis=-1) <= scene.meta.size("radius") - 0.02
        resting = np.abs(centre[:, 2] - (top + scene.meta.extents("steak_half")[2])) <= 0.01
        return Outcome.combine(
            Outcome.check(flipped, "the steak is not turned over"),
            Outcome.check(inside & resting, "the steak did not land in the pan"),
            holder_still(execution, scene),
        )
