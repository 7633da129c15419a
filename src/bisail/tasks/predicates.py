"""Ground-truth predicates on an executed trajectory: the parts of a task's success every task shares
(``Outcome``, no collisions, the holding hand still, the grasp kept), and the intent predicates (for
Intent Alignment).

Written independently of the reward primitives (``bisail.reasoning.rewards``): they read the
*executed* trajectory (tracked joints, achieved poses, MuJoCo contacts), in numpy, and say yes or no.
A predicate is data: ``{"kind": ..., args}``, typed by ``bisail.tasks.intents`` (one model per kind;
``all`` combines several).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar

import numpy as np

from bisail.core.errors import TaskError
from bisail.tasks import intents as spec
from bisail.tasks.execution import Execution
from bisail.tasks.intents import Intent, parse_intent
from bisail.tasks.scene import Scene


@dataclass(frozen=True)
class Outcome:
    """A predicate's verdict per motion: ``ok (B,)`` and, per motion, the reasons it failed."""

    ok: np.ndarray
    reasons: list[list[str]]

    @classmethod
    def combine(cls, *parts: Outcome) -> Outcome:
        ok = np.logical_and.reduce([p.ok for p in parts])
        reasons = [[r for p in parts for r in p.reasons[i]] for i in range(len(ok))]
        return cls(ok, reasons)

    @classmethod
    def check(cls, ok: np.ndarray, reason: str) -> Outcome:
        ok = np.asarray(ok, dtype=bool)
        return cls(ok, [[] if o else [reason] for o in ok])


def no_collisions(execution: Execution) -> Outcome:
    """No penetrating contact of any class (self, inter-arm, with the scene) at any tracked state."""
    reasons = []
    for found in execution.contacts:
        reasons.append([f"{kind} contact {a} - {b} at state {t}" for t, kind, a, b, _ in found[:1]])
    return Outcome(np.array([not r for r in reasons]), reasons)


def holder_still(execution: Execution, scene: Scene, tol: float = 0.01) -> Outcome:
    """Asym tasks: the holding (left) hand stays within ``tol`` of its start."""
    moved = np.linalg.norm(execution.pos[:, :, 0] - scene.start.pos[0], axis=-1).max(axis=1)
    return Outcome.check(moved < tol, "the holding hand moved")


def grasp_kept(execution: Execution, scene: Scene, pos_tol: float = 0.01, rot_tol: float = 0.05) -> Outcome:
    """Sym tasks: the right gripper's pose seen from the left stays the start's (1 cm, 0.05 rad)."""
    rel0_rot = scene.start.rot[0].T @ scene.start.rot[1]
    rel0_pos = scene.start.rot[0].T @ (scene.start.pos[1] - scene.start.pos[0])
    rot_l, rot_r = execution.rot[:, :, 0], execution.rot[:, :, 1]
    rel_pos = np.einsum("btji,btj->bti", rot_l, execution.pos[:, :, 1] - execution.pos[:, :, 0])
    rel_rot = np.swapaxes(rot_l, -1, -2) @ rot_r
    pos_dev = np.linalg.norm(rel_pos - rel0_pos, axis=-1).max(axis=1)
    cos = (np.trace(rel0_rot.T @ rel_rot, axis1=-2, axis2=-1) - 1) / 2
    rot_dev = np.arccos(np.clip(cos, -1, 1)).max(axis=1)
    ok = (pos_dev <= pos_tol) & (rot_dev <= rot_tol)
    reasons = [
        [] if o else [f"dropped: grippers moved {p * 100:.1f} cm / {r:.2f} rad apart"]
        for o, p, r in zip(ok, pos_dev, rot_dev, strict=True)
    ]
    return Outcome(ok, reasons)


S = TypeVar("S")
_CHECKS: dict[type, Callable[[Execution, Scene, Any, Execution | None], np.ndarray]] = {}


def _register(kind: type[S]) -> Callable[[Callable[[Execution, Scene, S, Execution | None], np.ndarray]], Any]:
    def wrap(fn: Callable[[Execution, Scene, S, Execution | None], np.ndarray]) -> Any:
        _CHECKS[kind] = fn
        return fn

    return wrap


def _inside(p: np.ndarray, box: np.ndarray, tol: float) -> np.ndarray:
    return np.all((p >= box[0] - tol) & (p <= box[1] + tol), axis=-1)


def _box(scene: Scene, name: str) -> np.ndarray:
    if name in scene.regions:
        return np.asarray(scene.regions[name])
    if name in scene.objects:
        return scene.objects[name].footprint()
    raise TaskError(f"intent predicate: unknown region {name!r}")


@_register(spec.EndsIn)
def _ends_in(ex: Execution, scene: Scene, a: spec.EndsIn, _: Execution | None) -> np.ndarray:
    """The point's last position lies in the region (``tol`` m of slack)."""
    return _inside(ex.point(a.point)[:, -1], _box(scene, a.region), a.tol)


@_register(spec.EndsNear)
def _ends_near(ex: Execution, scene: Scene, a: spec.EndsNear, _: Execution | None) -> np.ndarray:
    """The point ends within ``tol`` of a keypoint."""
    return np.linalg.norm(ex.point(a.point)[:, -1] - scene.keypoints[a.keypoint], axis=-1) <= a.tol


@_register(spec.ClearOf)
def _clear_of(ex: Execution, scene: Scene, a: spec.ClearOf, _: Execution | None) -> np.ndarray:
    """No contact with the object, and every listed point stays ``margin`` from its solid."""
    obj = scene.objects[a.object]
    touched = np.array([any(obj.name in (b1, b2) for _, _, b1, b2, _ in found) for found in ex.contacts])
    points = a.points if a.points is not None else ("left", "right", *scene.held_points)
    gap = np.min([obj.distance(ex.point(p)).min(axis=1) for p in points], axis=0)
    return ~touched & (gap >= a.margin)


def _floor(scene: Scene, height: float, above: str | None) -> float:
    return height + (float(scene.keypoints[above][2]) if above is not None else 0.0)


@_register(spec.MinHeight)
def _min_height(ex: Execution, scene: Scene, a: spec.MinHeight, _: Execution | None) -> np.ndarray:
    """The point reaches at least ``height`` (m, world z; above keypoint ``above`` if given) at some
    state (``at: any``) or at the end."""
    z = ex.point(a.point)[..., 2]
    return (z[:, -1] if a.at == "end" else z.max(axis=1)) >= _floor(scene, a.height, a.above)


@_register(spec.MaxHeight)
def _max_height(ex: Execution, scene: Scene, a: spec.MaxHeight, _: Execution | None) -> np.ndarray:
    """The point never goes above ``height`` (m, world z; above keypoint ``above`` if given)."""
    return ex.point(a.point)[..., 2].max(axis=1) <= _floor(scene, a.height, a.above)


@_register(spec.HeightAbove)
def _height_above(ex: Execution, scene: Scene, a: spec.HeightAbove, _: Execution | None) -> np.ndarray:
    """The point ends between ``low`` and ``high`` metres above a keypoint's height."""
    dz = ex.point(a.point)[:, -1, 2] - scene.keypoints[a.keypoint][2]
    return (dz >= a.low) & (dz <= a.high)


@_register(spec.ArmStill)
def _arm_still(ex: Execution, scene: Scene, a: spec.ArmStill, nominal: Execution | None) -> np.ndarray:
    """The arm's end effector stays within ``tol`` of where the nominal skill put it."""
    side = ("left", "right").index(a.arm)
    ref = scene.start.pos[side][None, None] if nominal is None else nominal.pos[:1, :, side]
    return np.linalg.norm(ex.pos[:, :, side] - ref, axis=-1).max(axis=1) <= a.tol


@_register(spec.Covers)
def _covers(ex: Execution, scene: Scene, a: spec.Covers, _: Execution | None) -> np.ndarray:
    """Wiping: at least ``share`` of a 10 x 10 grid over the region's x-y has the point pass within
    ``radius`` while no higher than ``height`` above the region's floor (the surface)."""
    box = _box(scene, a.region)
    u = (np.arange(10) + 0.5) / 10
    gx, gy = np.meshgrid(box[0, 0] + u * (box[1, 0] - box[0, 0]), box[0, 1] + u * (box[1, 1] - box[0, 1]))
    cells = np.stack([gx.ravel(), gy.ravel()], -1)  # (100, 2)
    p = ex.point(a.point)  # (B, T, 3)
    low = p[..., 2] <= box[0, 2] + a.height
    d = np.linalg.norm(cells[None, :, None] - p[:, None, :, :2], axis=-1)  # (B, 100, T)
    d = np.where(low[:, None], d, np.inf)
    return (d.min(axis=-1) <= a.radius).mean(axis=-1) >= a.share


@_register(spec.StaysOver)
def _stays_over(ex: Execution, scene: Scene, a: spec.StaysOver, _: Execution | None) -> np.ndarray:
    """Whenever the point is low (at most ``height`` above the region's floor), its x-y lies inside
    the region's (``tol`` m of slack): it works only there."""
    box = _box(scene, a.region)
    p = ex.point(a.point)
    low = p[..., 2] <= box[0, 2] + a.height
    tol = a.tol
    inside = np.all((p[..., :2] >= box[0, :2] - tol) & (p[..., :2] <= box[1, :2] + tol), axis=-1)
    return np.all(inside | ~low, axis=1)


def cut_positions(ex: Execution, scene: Scene, depth: float = 0.006) -> list[np.ndarray]:
    """Per motion, the y positions (m) of the through-cuts: maximal runs of states where the knife's
    edge is within ``depth`` of the board and over the carrot."""
    edge = ex.point("knife.edge")
    body = scene.regions["carrot.body"]
    low = edge[..., 2] <= scene.keypoints["board.top"][2] + depth
    over = np.all((edge[..., :2] >= body[0, :2]) & (edge[..., :2] <= body[1, :2]), axis=-1)
    out = []
    for through, y in zip(low & over, edge[..., 1], strict=True):
        runs, current = [], []
        for k, t in enumerate(through):
            if t:
                current.append(y[k])
            elif current:
                runs.append(float(np.mean(current)))
                current = []
        if current:
            runs.append(float(np.mean(current)))
        out.append(np.array(runs))
    return out


@_register(spec.Cuts)
def _cuts(ex: Execution, scene: Scene, a: spec.Cuts, _: Execution | None) -> np.ndarray:
    """At least ``count`` through-cuts, neighbours ``spacing`` [min, max] apart, each ``hand`` (2.5 cm)
    from the holding hand and ``end`` (1 cm) from the carrot's tip, all within ``within`` [lo, hi] of
    the carrot's centre along y when given."""
    hand_y, tip_y, mid_y = (scene.keypoints[k][1] for k in ("hand.left", "carrot.tip", "carrot.center"))
    lo_sp, hi_sp = a.spacing
    ok = []
    for ys in cut_positions(ex, scene):
        ys = np.sort(ys)
        gaps = np.diff(ys)
        good = bool(len(ys) >= a.count and np.all((gaps >= lo_sp) & (gaps <= hi_sp)))
        good &= bool(np.all(hand_y - ys >= a.hand) and np.all(ys - tip_y >= a.end))
        if a.within is not None:
            good &= bool(np.all((ys - mid_y >= a.within[0]) & (ys - mid_y <= a.within[1])))
        ok.append(good)
    return np.array(ok, dtype=bool)


@_register(spec.Flipped)
def _flipped(ex: Execution, scene: Scene, a: spec.Flipped, _: Execution | None) -> np.ndarray:
    """A free object ends upside down: its top face's normal (``<object>.top - <object>.center``)
    points down by more than ``cos`` (default 0.7) at the last state."""
    up = ex.point(f"{a.object}.top")[:, -1] - ex.point(f"{a.object}.center")[:, -1]
    return up[:, 2] / np.maximum(np.linalg.norm(up, axis=-1), 1e-9) <= -a.cos


@_register(spec.Gripper)
def _gripper(ex: Execution, scene: Scene, a: spec.Gripper, _: Execution | None) -> np.ndarray:
    """The gripper ends open (>= 0.8) or closed (<= 0.2)."""
    g = ex.grip[:, -1, ("left", "right").index(a.arm)]
    return g >= 0.8 if a.state == "open" else g <= 0.2


def intent_holds(
    intent: Intent | dict[str, Any], execution: Execution, scene: Scene, nominal: Execution | None = None
) -> np.ndarray:
    """Evaluate an intent predicate (a typed spec, or its mapping, ``bisail.tasks.intents``) on
    ``execution`` -> ``(B,)`` bool. ``nominal`` is the executed unadapted skill (for predicates
    relative to it)."""
    a = parse_intent(intent)
    if isinstance(a, spec.All):
        return np.logical_and.reduce([intent_holds(s, execution, scene, nominal) for s in a.of])
    check = _CHECKS[type(a)]  # every kind of bisail.tasks.intents has its check (a KeyError here is a bug)
    try:
        return np.asarray(check(execution, scene, a, nominal), dtype=bool)
    except KeyError as exc:
        raise TaskError(f"intent predicate {a.kind!r}: unknown name {exc} in the scene") from None
