"""Reward primitives: an ``Objective`` evaluated on a batch of absolute bimanual motions.

``reward(objective, poses, scene, original=None) -> (B,)`` torch, higher is better, vectorised over
the batch (no Python loop over motions). ``ObjectiveReward(objective, scene)`` is the same reward as
the callable modulation takes (``bisail.modulation.Reward``), so modulation never sees an Objective.
Each primitive is a cost in metres (or a fraction for orientation, gripper and coverage) turned into
``-weight * cost`` (coverage adds ``weight * share``). Every primitive is differentiable almost
everywhere (distances to objects are signed, so a point inside an obstacle still has a gradient
out): modulation may add the reward's gradient to its score.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from bisail.core.distance import box_distance, object_distance, signed_distance  # noqa: F401  (re-exported)
from bisail.core.errors import ObjectiveError
from bisail.core.motion import BimanualPoses
from bisail.core.scene import SIDE_NAMES, Scene
from bisail.reasoning.objective import (
    NAMED_DIRECTIONS,
    Coverage,
    Gripper,
    KeepAway,
    Objective,
    Offset,
    Orientation,
    PassAbove,
    Reach,
    RewardTerm,
    StayInRegion,
)

AXES = {"x": 0, "y": 1, "z": 2}


def point_path(name: str, poses: BimanualPoses, scene: Scene) -> torch.Tensor:
    """World positions ``(B, N, 3)`` of an end effector (``left``/``right``) or a held point."""
    if name in SIDE_NAMES:
        return poses.pos[:, :, SIDE_NAMES.index(name)]
    held = scene.held_points.get(name)
    if held is None:
        raise ObjectiveError(f"objective: unknown point {name!r} (expected one of {', '.join(scene.point_names())})")
    offset = torch.as_tensor(held.offset, dtype=poses.pos.dtype, device=poses.pos.device)
    return poses.pos[:, :, held.arm] + poses.rot[:, :, held.arm] @ offset


def target_distance(name: str, p: torch.Tensor, scene: Scene) -> torch.Tensor:
    """Distance ``(...)`` from points ``(..., 3)`` to a keypoint, region or object of the scene (signed
    for objects: negative inside)."""
    if name in scene.keypoints:
        return (p - torch.as_tensor(scene.keypoints[name], dtype=p.dtype, device=p.device)).norm(dim=-1)
    if name in scene.regions:
        return box_distance(p, torch.as_tensor(scene.regions[name], dtype=p.dtype, device=p.device))
    if name in scene.objects:
        return object_distance(p, scene.objects[name])
    raise ObjectiveError(f"objective: unknown target {name!r} (expected one of {', '.join(scene.target_names())})")


def _direction(d: str | tuple[float, float, float], like: torch.Tensor) -> torch.Tensor:
    v = torch.as_tensor(NAMED_DIRECTIONS[d] if isinstance(d, str) else d, dtype=like.dtype, device=like.device)
    return v / v.norm()


def _over_time(cost: torch.Tensor, when: str) -> torch.Tensor:
    """``(B, N)`` -> ``(B,)``: at the last step, the best step, or the mean over steps."""
    return cost[:, -1] if when == "end" else cost.min(dim=1).values if when == "any" else cost.mean(dim=1)


def term_reward(
    term: RewardTerm,
    poses: BimanualPoses,
    scene: Scene,
    original: BimanualPoses | None,
    coverage_softness: float = 0.0,
) -> torch.Tensor:
    """One term's contribution ``(B,)`` (``coverage_softness``: see ``coverage_share``)."""
    if isinstance(term, Reach):
        d = target_distance(term.target, point_path(term.point, poses, scene), scene)
        return -term.weight * _over_time(torch.clamp(d - term.tolerance, min=0), term.when)
    if isinstance(term, KeepAway):
        p = point_path(term.point, poses, scene)
        obstacle = term.obstacle
        d = target_distance(obstacle, p, scene)
        return -term.weight * torch.clamp(term.margin - d, min=0).amax(dim=1)
    if isinstance(term, PassAbove):
        p = point_path(term.point, poses, scene)
        if term.height is not None:
            return -term.weight * torch.clamp(term.height - p[..., 2].amax(dim=1), min=0)  # rise that high once
        obj = scene.objects.get(term.obstacle) if term.obstacle else None
        if obj is None:
            raise ObjectiveError(f"objective: pass_above.obstacle {term.obstacle!r} is not an object of the scene")
        box = torch.as_tensor(obj.footprint(), dtype=p.dtype, device=p.device)
        over = ((p[..., :2] >= box[0, :2] - term.margin) & (p[..., :2] <= box[1, :2] + term.margin)).all(dim=-1)
        short = torch.clamp(box[1, 2] + term.margin - p[..., 2], min=0) * over
        return -term.weight * short.amax(dim=1)
    if isinstance(term, StayInRegion):
        p = point_path(term.point, poses, scene)
        box = torch.as_tensor(scene.regions[term.region], dtype=p.dtype, device=p.device)
        return -term.weight * _over_time(box_distance(p, box), term.when)
    if isinstance(term, Offset):
        if original is None:
            raise ObjectiveError("objective: an offset term needs the original motion")
        delta = point_path(term.point, poses, scene) - point_path(term.point, original, scene)
        goal = term.distance * _direction(term.direction, delta)
        return -term.weight * _over_time((delta - goal).norm(dim=-1), term.when)
    if isinstance(term, Orientation):
        arm = SIDE_NAMES.index(term.arm)
        axis = poses.rot[:, :, arm, :, AXES[term.axis]]  # (B, N, 3): a column of the rotation
        cos = (axis * _direction(term.direction, axis)).sum(-1)
        return -term.weight * _over_time(1 - cos, term.when)
    if isinstance(term, Gripper):
        g = poses.grip[:, :, SIDE_NAMES.index(term.arm)]
        target = 1.0 if term.state == "open" else 0.0
        return -term.weight * _over_time((g - target).abs(), term.when)
    if isinstance(term, Coverage):
        path = point_path(term.point, poses, scene)
        return term.weight * coverage_share(path, scene.regions[term.region], term, softness=coverage_softness)
    raise ObjectiveError(f"objective: no reward for term kind {getattr(term, 'kind', type(term).__name__)!r}")


def coverage_share(
    path: torch.Tensor, region: np.ndarray, term: Coverage, cells: int = 8, softness: float = 0.0
) -> torch.Tensor:
    """Share ``(B,)`` of a ``cells x cells`` grid over the region's x-y that the path ``(B, N, 3)``
    (densified 4x by linear interpolation) passes within ``radius`` of, at most ``height`` above the
    region's floor (the surface).

    The share is a sum of step functions: its gradient is zero almost everywhere. With ``softness`` > 0
    (metres) and a path that needs a gradient, the value is still exactly the share, but its gradient is
    a soft share's (straight-through): each cell counts ``sigmoid((radius - d) / softness)``, ``d`` the
    distance from the cell's column over the height band to the nearest point of the path, so a path
    is pulled toward the cells just out of its reach."""
    box = torch.as_tensor(region, dtype=path.dtype, device=path.device)
    u = (torch.arange(cells, dtype=path.dtype, device=path.device) + 0.5) / cells
    gx, gy = box[0, 0] + u * (box[1, 0] - box[0, 0]), box[0, 1] + u * (box[1, 1] - box[0, 1])
    grid = torch.stack(torch.meshgrid(gx, gy, indexing="ij"), dim=-1).reshape(-1, 2)  # (C, 2)
    w = torch.linspace(0, 1, 5, dtype=path.dtype, device=path.device)[:-1]
    dense = (path[:, :-1, None] * (1 - w[:, None]) + path[:, 1:, None] * w[:, None]).reshape(len(path), -1, 3)
    dense = torch.cat([dense, path[:, -1:]], dim=1)  # (B, T, 3)
    low = (dense[..., 2] >= box[0, 2] - 0.01) & (dense[..., 2] <= box[0, 2] + term.height)  # (B, T)
    d = torch.cdist(grid[None].expand(len(path), -1, -1), dense[..., :2])  # (B, C, T)
    hard = torch.where(low[:, None, :], d, torch.full_like(d, float("inf"))).amin(dim=-1) <= term.radius
    share = hard.to(path.dtype).mean(dim=-1)
    if softness <= 0 or not path.requires_grad:
        return share
    z = dense[..., 2]
    out = torch.clamp(box[0, 2] - 0.01 - z, min=0) + torch.clamp(z - box[0, 2] - term.height, min=0)  # (B, T)
    flat = ((grid[None, :, None] - dense[:, None, :, :2]) ** 2).sum(-1)  # (B, C, T) squared, without cdist
    reach = (flat + out[:, None, :] ** 2 + 1e-12).sqrt().amin(dim=-1)  # (B, C)
    soft = torch.sigmoid((term.radius - reach) / softness).mean(dim=-1)
    return share + (soft - soft.detach())


def reward(
    objective: Objective,
    poses: BimanualPoses,
    scene: Scene,
    original: BimanualPoses | None = None,
    coverage_softness: float = 0.0,
) -> torch.Tensor:
    """The objective's reward ``(B,)`` for absolute motions ``poses`` (``pos (B, N, 2, 3)``, ...);
    ``original`` (batch 1 or B) is the unadapted motion that offset terms are measured from. The value
    does not depend on ``coverage_softness``, only its gradient does (``coverage_share``)."""
    if original is not None and original.pos.shape[0] == 1 and poses.pos.shape[0] > 1:
        n = poses.pos.shape[0]
        original = BimanualPoses(*(x.expand(n, *x.shape[1:]) for x in original))
    total = torch.zeros(poses.pos.shape[0], dtype=poses.pos.dtype, device=poses.pos.device)
    for term in objective.terms:
        total = total + term_reward(term, poses, scene, original, coverage_softness)
    return total


@dataclass(frozen=True)
class ObjectiveReward:
    """An Objective's reward in one scene, as ``bisail.modulation.adapt`` takes it:
    ``reward(poses, original=None, softness=0.0) -> (B,)`` (see ``reward``; ``softness`` is the
    coverage's gradient-only softness), with what modulation needs of the Objective besides: its
    ``coordination`` category, whether an offset term ``needs_original`` and the reward's ``supremum``.
    Building one checks the Objective's names against the scene (``ObjectiveError`` naming the first
    unknown one)."""

    objective: Objective
    scene: Scene

    def __post_init__(self) -> None:
        self.objective.check(self.scene)

    @property
    def coordination(self) -> str:
        return self.objective.coordination

    @property
    def needs_original(self) -> bool:
        return any(isinstance(t, Offset) for t in self.objective.terms)

    @property
    def supremum(self) -> float:
        """An upper bound of the reward, reached where every term is met: every term but coverage is a
        weighted cost (at most 0, 0 where it is met), a coverage term its weight times a share (at most
        its weight)."""
        return float(sum(t.weight for t in self.objective.terms if isinstance(t, Coverage)))

    def __call__(
        self, poses: BimanualPoses, original: BimanualPoses | None = None, softness: float = 0.0
    ) -> torch.Tensor:
        return reward(self.objective, poses, self.scene, original, softness)


def objective_reward(objective: Objective, scene: Scene) -> ObjectiveReward:
    """The reward callable of ``objective`` in ``scene`` (``ObjectiveReward``)."""
    return ObjectiveReward(objective, scene)
