"""Distances to the scene's solids in torch, differentiable (rewards and the modulation's clearance).

Points are ``(..., 3)`` in the world frame (metres); a solid is a ``SceneObject`` at its start pose.
"""

from __future__ import annotations

import math

import torch

from bisail.core.scene import SceneObject


def box_distance(p: torch.Tensor, box: torch.Tensor) -> torch.Tensor:
    """Distance from points ``(..., 3)`` to an axis-aligned box ``(2, 3)`` (0 inside)."""
    return (torch.clamp(box[0] - p, min=0) + torch.clamp(p - box[1], min=0)).norm(dim=-1)


def object_distance(p: torch.Tensor, obj: SceneObject) -> torch.Tensor:
    """Signed distance from points ``(..., 3)`` to a box or cylinder at its start pose: the distance
    outside, minus the depth inside (so a point inside still has a gradient that leads out)."""
    c = torch.as_tensor(obj.pos, dtype=p.dtype, device=p.device)
    cos, sin = math.cos(obj.yaw), math.sin(obj.yaw)
    d = p - c
    local = torch.stack([cos * d[..., 0] + sin * d[..., 1], -sin * d[..., 0] + cos * d[..., 1], d[..., 2]], dim=-1)
    if obj.shape == "box":
        q = local.abs() - torch.as_tensor(obj.size, dtype=p.dtype, device=p.device)
    else:
        q = torch.stack([local[..., :2].norm(dim=-1) - obj.size[0], local[..., 2].abs() - obj.size[1]], dim=-1)
    return signed_distance(q)


def signed_distance(q: torch.Tensor) -> torch.Tensor:
    """A box's (or a cylinder's) signed distance ``(...)`` from ``q (..., k)``, the point's per-axis
    excess over the half-extents in the solid's frame: the norm of the positive part outside, the
    largest (negative) excess inside."""
    return torch.clamp(q, min=0).norm(dim=-1) + torch.clamp(q.amax(dim=-1), max=0)
