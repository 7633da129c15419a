"""VegetableCutting (asym): the left hand holds a carrot down on a board, the right cuts two slices.

Scene: a cutting board; the carrot (a body of the left gripper, pinched from above near its +y end)
lying along y on it; a knife (handle pinched from above by the right gripper, blade in the x-z
plane) above it. The chunk: the blade goes down through the carrot to 3 mm above the board, up,
along, and down again. Success: two through-cuts (the edge within 6 mm of the board over the
carrot) at least 1.5 cm apart, 2.5 cm from the holding hand and 1 cm from the carrot's end, no
contact but the blade's with the carrot, the holding hand still.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from bisail.core.errors import TaskError
from bisail.tasks.base import Keyframe, KitchenTask, Layout, TaskKind
from bisail.tasks.carry import object_in_hand
from bisail.tasks.execution import Execution
from bisail.tasks.intents import Cuts
from bisail.tasks.layout import DOWN, add_obstacles, held_point
from bisail.tasks.predicates import Outcome, holder_still, intent_holds
from bisail.tasks.scene import Scene, SceneObject

WOOD, CARROT, STEEL = (0.75, 0.6, 0.4, 1.0), (0.95, 0.5, 0.1, 1.0), (0.8, 0.8, 0.85, 1.0)
BOARD_TOP = 0.01
BLADE_HALF = (0.03, 0.002, 0.045)
HANDLE_HALF = (0.01, 0.008, 0.02)
EDGE_BELOW_SITE = 0.03 + 2 * BLADE_HALF[2]  # the blade hangs below the handle, clear of the fingertips
CUTS = (-0.08, -0.11)  # nominal cut positions along the carrot, from the holding hand (m)
TWO_CUTS = Cuts(count=2, spacing=(0.015, 1.0))  # the task: two through-cuts at least 1.5 cm apart


class VegetableCutting(KitchenTask):
    name: ClassVar[str] = "vegetable_cutting"
    category: ClassVar[TaskKind] = "asym"
    coordination: ClassVar[str] = "asym_l"
    description: ClassVar[str] = "the left hand holds a carrot on a board, the right cuts two slices"
    allowed_contacts: ClassVar[tuple[tuple[str, str], ...]] = (("knife.blade", "carrot"),)
    observation_keypoints: ClassVar[tuple[str, ...]] = ("carrot.center",)
    layout_offsets: ClassVar[dict[str, tuple[float, float]]] = {"dual_panda": (0.2, 0.0)}
    layout_changes: ClassVar[dict[str, dict[str, Any]]] = {"dual_panda": {"holder_tilt": 45.0}}
    # A cut must end within 6 mm of the board (3 mm of slack either side of the skill's). The prior, trained
    # on free-space motions, blurs a cut by more at the fine levels, and the reward's gradient drags the
    # edge into the board (README, Session 38): the policy alone denoises below t = 20, and the reward
    # selects among what the two experts propose, as in the paper.
    modulation: ClassVar[dict[str, Any]] = {"prior_min_t": 20, "reward_guidance": 0.0}

    def layout(self, rng: np.random.Generator, changes: dict[str, Any]) -> Layout:
        length, height = changes.get("carrot_half_length", 0.09), changes.get("carrot_half_height", 0.02)
        board = np.array([0.2, -0.04, 0.0]) + rng.uniform(-1.0, 1.0, 3) * [0.015, 0.015, 0.0]
        hand_y = board[1] + 0.06  # the hand holds the carrot 3 cm from its end, whatever its length
        c = np.array([board[0], hand_y + 0.03 - length, BOARD_TOP + height + 0.001])
        top = c[2] + height
        hand = np.array([c[0], hand_y, top - 0.005])
        site = np.array([c[0], hand_y + CUTS[0], top + 0.02 + EDGE_BELOW_SITE])
        handle = site - np.array([0.0, 0.0, 0.01])
        blade = site - np.array([0.0, 0.0, 0.03 + BLADE_HALF[2]])
        # the holding hand pinches the carrot from above, its approach tilted back by ``holder_tilt`` degrees
        # (about x, the wrist leaning to +y, away from the knife): a robot whose wrists are wider than ALOHA's
        # (the Panda's) cannot hold it straight from above 8 cm from the knife's hand
        tilt = np.radians(changes.get("holder_tilt", 0.0))
        c_t, s_t = np.cos(tilt), np.sin(tilt)
        holder = np.array([[1.0, 0.0, 0.0], [0.0, c_t, s_t], [0.0, -s_t, c_t]]) @ DOWN[0]
        pos, rot = np.stack([hand, site]), np.stack([holder, DOWN[1]])
        objects = {
            "board": SceneObject("board", "box", (0.12, 0.16, BOARD_TOP / 2), np.array([*board[:2], BOARD_TOP / 2]),
                                 rgba=WOOD),
            "carrot": SceneObject("carrot", "box", (0.015, length, height), c, rgba=CARROT, role="held", holder=0,
                                  grasp=object_in_hand(hand, holder, c)),
            "knife.handle": SceneObject("knife.handle", "box", HANDLE_HALF, handle, rgba=(0.2, 0.2, 0.2, 1.0),
                                        role="held", holder=1, grasp=object_in_hand(site, DOWN[1], handle)),
            "knife.blade": SceneObject("knife.blade", "box", BLADE_HALF, blade, rgba=STEEL, role="held", holder=1,
                                       grasp=object_in_hand(site, DOWN[1], blade)),
        }  # fmt: skip
        keypoints = {
            "carrot.center": np.array([c[0], c[1], top]),
            "carrot.tip": np.array([c[0], c[1] - length, top]),
            "board.top": np.array([board[0], board[1], BOARD_TOP]),
            "hand.left": hand.copy(),
        }
        regions = {
            "carrot.body": np.array([[c[0] - 0.015, c[1] - length, BOARD_TOP], [c[0] + 0.015, c[1] + length, top]]),
            # where a slice may be cut: 1 cm from the tip, 2.5 cm from the holding hand
            "carrot.cuttable": np.array(
                [[c[0] - 0.015, c[1] - length + 0.01, BOARD_TOP], [c[0] + 0.015, hand[1] - 0.025, top + 0.03]]
            ),
        }
        held = {"knife.edge": held_point(1, site, DOWN[1], site - np.array([0.0, 0.0, EDGE_BELOW_SITE]))}
        layout = Layout(objects, keypoints, regions, held, pos, rot, np.array([0.0, 0.0]))
        layout.meta.update(half_length=length, top=top)
        add_obstacles(layout, changes.get("obstacles", []))
        return layout

    def keyframes(self, scene: Scene, rng: np.random.Generator, noise: float, plan: dict[str, Any]) -> list[Keyframe]:
        c, top = scene.keypoints["carrot.center"], scene.meta.size("top")
        hand_y = scene.keypoints["hand.left"][1]
        cuts = plan.get("cuts", CUTS)
        dx = plan.get("x", 0.0)
        down = BOARD_TOP + 0.003 + EDGE_BELOW_SITE  # the site when the edge is 3 mm above the board
        up = top + 0.02 + EDGE_BELOW_SITE
        a, b = cuts
        path = [(0.3, a, down, dx), (0.5, a, up, dx), (0.65, b, up, dx), (0.85, b, down, dx), (1.0, b, up, dx)]
        if dx or a != CUTS[0]:  # move over the new first cut at the start height, then cut
            # down at a state of the 16 (s = 5 / 15): a cut between two states, after the shorter descent,
            # comes out shallower (measured: 6.4 mm above the board on an 8 cm carrot, where 6 mm counts)
            path = [(0.15, a, up, dx), (1 / 3, a, down, dx), *path[1:]]
        frames = []
        for s, y, z, x in path:
            pos = scene.start.pos.copy()
            pos[1] = [c[0] + x, hand_y + y, z]
            pos[1] += noise * rng.normal(0.0, 0.002, 3) * [1, 1, 0]
            frames.append(Keyframe(s, pos, scene.start.rot, scene.start.grip))
        return frames

    def broad_plan(self, scene: Scene, rng: np.random.Generator) -> dict[str, Any]:
        """Two cuts anywhere in the cuttable part of the carrot, 2 mm of blade clear of its ends, the first
        nearer the hand but no nearer than the skill's 8 cm (nearer, the knife's fingers meet the holding
        wrist: measured, 4% of plans cutting 6-7 cm from the hand do the task, none nearer); a slice of any
        thickness from the task's 1.5 cm to what the part holds (log-uniform: as likely 1.5-3 cm as 3-6
        cm); the blade up to 1.3 cm either side of the carrot's axis (the 6 cm blade still spans its 3 cm)."""
        hand_y = scene.keypoints["hand.left"][1]
        lo, hi = scene.regions["carrot.cuttable"][:, 1] - hand_y + [0.002, -0.002]
        hi = min(hi, CUTS[0])
        if hi - lo < TWO_CUTS.spacing[0]:
            raise TaskError(f"vegetable_cutting: a carrot of {scene.meta.size('half_length') * 200:.1f} cm has no room "
                            "for two slices 1.5 cm apart where a cut may go")  # fmt: skip
        gap = float(np.exp(rng.uniform(np.log(0.015), np.log(hi - lo))))
        a = float(rng.uniform(lo + gap, hi))
        return {"cuts": [a, a - gap], "x": float(rng.uniform(-0.013, 0.013))}

    def shape_changes(self, rng: np.random.Generator) -> dict[str, Any]:
        """Any carrot a hand can pinch above the board (thinner, the fingers touch it) with room for two
        slices: 2.8 to 8 cm thick, 14 to 22 cm long (held 3 cm from its end whatever its length)."""
        return {"carrot_half_height": float(rng.uniform(0.014, 0.04)),
                "carrot_half_length": float(rng.uniform(0.07, 0.11))}  # fmt: skip

    def goal_reached(self, execution: Execution, scene: Scene) -> Outcome:
        cut = intent_holds(TWO_CUTS, execution, scene)
        return Outcome.combine(
            Outcome.check(cut, "fewer than two clean cuts through the carrot"), holder_still(execution, scene)
        )
