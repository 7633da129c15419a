"""The symmetric carrying skill shared by BowlShelve and PotPlace: both hands hold one object (it is a
body of the left gripper; the right hand's contact with it is allowed) and set it down on a surface.

The scripted chunk: lift while moving forward, approach the goal from above and behind, set the
object down ``RELEASE`` above the goal surface. A plan (a variation's hand-made adaptation) may name
another goal keypoint, offset it, change the lift, or cross an obstacle at ``via_height``.
Success: the object's centre ends over one of ``goal_surfaces`` with its bottom 0-2 cm above it.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from bisail.tasks.base import Keyframe, KitchenTask, TaskKind
from bisail.tasks.execution import Execution
from bisail.tasks.predicates import Outcome
from bisail.tasks.scene import Scene

RELEASE = 0.005  # the object is set down this far above its goal surface


def object_in_hand(pos: np.ndarray, rot: np.ndarray, centre: np.ndarray) -> np.ndarray:
    """An upright object's pose at ``centre`` in the end-effector frame ``(pos, rot)``, ``(4, 4)``."""
    g = np.eye(4)
    g[:3, :3] = rot.T
    g[:3, 3] = rot.T @ (centre - pos)
    return g


class CarryTask(KitchenTask):
    category: ClassVar[TaskKind] = "sym"
    coordination: ClassVar[str] = "sym"
    carried: ClassVar[str]  # the held object's name; held points <carried>.center / .bottom
    goal_keypoint: ClassVar[str]  # the nominal goal surface's keypoint
    goal_surfaces: ClassVar[tuple[str, ...]]  # objects whose top is a valid place to set it down
    goal_keypoints: ClassVar[tuple[str, ...]]  # the keypoint at the centre of each goal surface's top
    forward: ClassVar[float] = 0.09  # forward travel while lifting (m)
    lift: ClassVar[float] = 0.04
    crossing_share: ClassVar[float] = 0.25  # of the broad plans (``broad_plan``)

    def keyframes(self, scene: Scene, rng: np.random.Generator, noise: float, plan: dict[str, Any]) -> list[Keyframe]:
        start = scene.held_start(f"{self.carried}.center")
        half = scene.meta.size("half_height")
        offset = np.asarray(plan.get("offset", [0.0, 0.0, 0.0]))
        goal = scene.keypoints[plan.get("goal", self.goal_keypoint)] + np.array([0.0, 0.0, half + RELEASE]) + offset
        jitter = lambda s: noise * rng.normal(0.0, s, 3)  # noqa: E731
        approach = goal + np.array([-0.03, 0.0, 0.04]) + jitter(0.005)
        lifted = start + np.array([self.forward, 0.0, plan.get("lift", self.lift)]) + jitter(0.008)
        lifted[2] = max(lifted[2], approach[2])  # rise before moving in over a higher surface
        waypoints = [(0.35, lifted), (0.75, approach), (1.0, goal + jitter(0.002) * [1, 1, 0])]
        if "via_height" in plan:  # pass over something: rise in place first, cross at this height
            lifted[2] = plan["via_height"] + half
            approach[2] = max(approach[2], lifted[2])
            rise = start + np.array([0.0, 0.0, lifted[2] - start[2]])
            waypoints = [(0.25, rise), (0.5, lifted), *waypoints[1:]]
        return [
            Keyframe(s, scene.start.pos + (centre - start), scene.start.rot, scene.start.grip)
            for s, centre in waypoints
        ]

    def broad_plan(self, scene: Scene, rng: np.random.Generator) -> dict[str, Any]:
        """Any goal surface, a point over it that keeps the object's centre 2 cm inside its footprint, and
        a carry height between 2 and 12 cm above the start; in a share ``crossing_share`` of the plans
        the object instead rises in place first and crosses 8 to 25 cm above its start (``via_height``:
        over whatever may stand in the way)."""
        k = int(rng.integers(len(self.goal_surfaces)))
        box = scene.objects[self.goal_surfaces[k]].footprint()
        half = (box[1, :2] - box[0, :2]) / 2 - 0.02
        offset = np.array([*(rng.uniform(-1, 1, 2) * np.maximum(half, 0.0)), 0.0])
        plan: dict[str, Any] = {"goal": self.goal_keypoints[k], "offset": offset.tolist()}
        if self.crossing_share > 0 and rng.random() < self.crossing_share:
            bottom = scene.held_start(f"{self.carried}.center")[2] - scene.meta.size("half_height")
            return {**plan, "via_height": float(bottom + rng.uniform(0.08, 0.25))}
        return {**plan, "lift": float(rng.uniform(0.02, 0.12))}

    def goal_reached(self, execution: Execution, scene: Scene) -> Outcome:
        centre = execution.point(f"{self.carried}.center")[:, -1]
        bottom = execution.point(f"{self.carried}.bottom")[:, -1]
        on = np.zeros(len(centre), dtype=bool)
        for surface in self.goal_surfaces:
            box = scene.objects[surface].footprint()
            over = np.all((centre[:, :2] >= box[0, :2]) & (centre[:, :2] <= box[1, :2]), axis=-1)
            gap = bottom[:, 2] - box[1, 2]
            on |= over & (gap >= -0.002) & (gap <= 0.02)
        return Outcome.check(on, f"the {self.carried} is not set down on {' or '.join(self.goal_surfaces)}")
