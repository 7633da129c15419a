"""Scene clearance: a task-compatible motion never pushes a hand or a held object into the scene.

The Objective says what should change; nothing in it says "and do not drive the bowl through the
shelf", and the task policy's pull is weak near clean levels. Like CHOMP's obstacle cost, the held
objects and the grippers are covered by points (a held object's corners and face centres, or its
rims; two spheres along each gripper's approach axis) and each point's signed distance to every
solid of the scene that nobody holds (and to the table top, z = 0) is measured. The cost is the summed
penetration below ``skin`` (plus the point's radius), in metres: zero for a clear motion, with a
gradient that leads out. The task's intended contacts (``Scene.allowed_contacts``) are left out, and so
is a point that already touches a solid at the start state (it rests there: the carrot on its board).

``Clearance(scene)(poses) -> (B,)`` on absolute poses (``pos (B, N, 2, 3)``, ``rot (B, N, 2, 3, 3)``).
"""

from __future__ import annotations

import itertools

import numpy as np
import torch

from bisail.core.distance import signed_distance
from bisail.core.motion import BimanualPoses
from bisail.core.scene import SIDE_NAMES, Scene, SceneObject

_Solids = tuple[torch.Tensor, ...]
HAND_SPHERES = ((0.0, 0.02), (-0.05, 0.03))  # (offset along the approach axis z, radius), metres
SKIN = 0.003
POINT_SPACING = 0.03  # the most a dense cover's points are apart (m): a thinner solid may pass between them


def object_points(obj: SceneObject, ring: int = 6) -> np.ndarray:
    """``(P, 3)`` points covering a solid in its own frame: a box's 8 corners and 6 face centres; a
    cylinder's two rims and its mid-height ring (``ring`` points each) and its two face centres."""
    if obj.shape == "box":
        grid = np.array(list(itertools.product((-1.0, 0.0, 1.0), repeat=3)))
        keep = np.isin(np.abs(grid).sum(1), (1, 3))  # face centres and corners
        return grid[keep] * np.asarray(obj.size)
    radius, half = obj.size[0], obj.size[1]
    angles = np.linspace(0, 2 * np.pi, ring, endpoint=False)
    circle = np.stack([radius * np.cos(angles), radius * np.sin(angles), np.zeros(ring)], axis=1)
    rims = [circle + np.array([0.0, 0.0, z]) for z in (-half, 0.0, half)]
    return np.concatenate([*rims, [[0.0, 0.0, -half], [0.0, 0.0, half]]])


def dense_object_points(obj: SceneObject, spacing: float = POINT_SPACING) -> np.ndarray:
    """``(P, 3)`` points covering a solid's surface in its own frame, no point of it farther than about
    ``spacing`` from one of them (a solid thinner than that between two points is not missed): a box's
    faces as grids over each face, edges and corners included; a cylinder's rims and the rings between
    them, and its two faces as concentric rings about their centres."""
    if obj.shape == "box":
        size = np.asarray(obj.size, dtype=np.float64)
        axes = [np.linspace(-s, s, max(2, int(np.ceil(2 * s / spacing)) + 1)) for s in size]
        grid = np.array(list(itertools.product(*axes)))
        on_face = np.any(np.isclose(np.abs(grid), size), axis=1)
        return grid[on_face]
    radius, half = obj.size[0], obj.size[1]

    def ring(r: float, z: float) -> np.ndarray:
        n = max(6, int(np.ceil(2 * np.pi * r / spacing)))
        a = np.linspace(0, 2 * np.pi, n, endpoint=False)
        return np.stack([r * np.cos(a), r * np.sin(a), np.full(n, z)], axis=1)

    heights = np.linspace(-half, half, max(3, int(np.ceil(2 * half / spacing)) + 1))
    radii = np.linspace(0.0, radius, max(2, int(np.ceil(radius / spacing)) + 1))[1:-1]
    parts = [ring(radius, z) for z in heights]
    parts += [ring(r, z) for r in radii for z in (-half, half)]
    return np.concatenate([*parts, [[0.0, 0.0, -half], [0.0, 0.0, half]]])


class Clearance:
    """The clearance cost of a scene (see the module docstring). ``dense``: the held objects covered by
    ``dense_object_points`` instead, for a check (a solid as thin as a kettle does not pass between its
    points) rather than a push (the search's: its sparse points, measured better there)."""

    def __init__(self, scene: Scene, skin: float = SKIN, dense: bool = False) -> None:
        allowed = {frozenset(pair) for pair in scene.allowed_contacts}
        static = [o for o in scene.objects.values() if o.role != "held"]
        self.skin = skin
        # the solids in the dtype and device last asked for (``_solids``), with the tensors they were made from
        self._cache: tuple[tuple[torch.dtype, torch.device], tuple[torch.Tensor, ...], _Solids] | None = None
        # per arm: points in the end-effector frame (P, 3), their radii (P,), and which solids they must clear
        self.points: list[torch.Tensor] = []
        self.radii: list[torch.Tensor] = []
        self.masks: list[torch.Tensor] = []
        self.table: list[torch.Tensor] = []  # (P,) points that must stay above the table top
        self.static = static
        # the solids stacked, so one batched pass measures every point against all of them
        self.centres = torch.as_tensor(np.array([o.pos for o in static]).reshape(-1, 3), dtype=torch.float64)
        self.rotations = torch.as_tensor(np.array([o.rotation for o in static]).reshape(-1, 3, 3), dtype=torch.float64)
        sizes = [o.size if o.shape == "box" else (*o.size[:2], 0.0) for o in static]
        self.sizes = torch.as_tensor(np.array(sizes, dtype=np.float64).reshape(-1, 3))
        self.is_box = torch.as_tensor([o.shape == "box" for o in static], dtype=torch.bool)
        for arm, side in enumerate(SIDE_NAMES):
            pts, radii, names = [], [], []
            for z, radius in HAND_SPHERES:
                pts.append(np.array([[0.0, 0.0, z]]))
                radii.append(radius)
                names.append(f"{side}_hand")
            for obj in scene.objects.values():
                if obj.role == "held" and obj.holder == arm and obj.grasp is not None:
                    cover = dense_object_points(obj) if dense else object_points(obj)
                    local = cover @ obj.grasp[:3, :3].T + obj.grasp[:3, 3]
                    pts.extend(local[:, None])
                    radii.extend([0.0] * len(local))
                    names.extend([obj.name] * len(local))
            local = np.concatenate(pts)
            need = skin + np.asarray(radii)
            at_start = scene.start.pos[arm] + local @ scene.start.rot[arm].T  # (P, 3)
            # a point already within reach of a solid at the start rests on it (the carrot on its board)
            mask = [[frozenset((n, o.name)) not in allowed and o.distance(p) >= need[i] for o in static]
                    for i, (n, p) in enumerate(zip(names, at_start, strict=True))]  # fmt: skip
            self.points.append(torch.as_tensor(local, dtype=torch.float64))
            self.radii.append(torch.as_tensor(radii, dtype=torch.float64))
            self.masks.append(torch.as_tensor(np.array(mask, dtype=bool).reshape(len(names), len(static))))
            self.table.append(torch.as_tensor(at_start[:, 2] >= need))

    def __call__(self, poses: BimanualPoses) -> torch.Tensor:
        """Summed penetration ``(B,)`` (m) of the hands and held objects over the motion's steps."""
        total = torch.zeros(poses.pos.shape[0], dtype=poses.pos.dtype, device=poses.pos.device)
        worlds = [  # (B, N, P, 3) per arm
            poses.pos[:, :, arm, None] + torch.einsum("bnij,pj->bnpi", poses.rot[:, :, arm], points.to(poses.pos))
            for arm, points in enumerate(self.points)
        ]
        needs = [self.skin + r.to(poses.pos) for r in self.radii]  # (P,) per arm
        touching: tuple[torch.Tensor, ...] = ()
        if self.static:  # one dense pass without a graph over both arms' points: which triples come close
            with torch.no_grad():
                close = self._distances(torch.cat(worlds, dim=2)) < torch.cat(needs)[:, None]
                touching = (close & torch.cat(self.masks).to(close.device)).split([len(p) for p in self.points], dim=2)
        for arm, (world, need) in enumerate(zip(worlds, needs, strict=True)):
            above = self.table[arm].to(poses.pos)
            total = total + (torch.clamp(need - world[..., 2], min=0) * above).sum(dim=(1, 2))  # the table top
            if self.static:
                total = total + self._penetration(world, need, touching[arm])
        return total

    def _penetration(self, world: torch.Tensor, need: torch.Tensor, touching: torch.Tensor) -> torch.Tensor:
        """``(B,)`` the summed ``need - distance`` over the (step, point, solid) triples ``touching`` (a
        ``(B, N, P, K)`` mask of those closer than ``need``, from a pass without autograd), measured again
        with it: the same sum and gradient as over every triple, without a graph over all of them."""
        b, n, p, k = torch.nonzero(touching, as_tuple=True)
        total = torch.zeros(len(world), dtype=world.dtype, device=world.device)
        if len(b) == 0:
            return total
        gap = torch.clamp(need[p] - self._signed(world[b, n, p], k), min=0)
        return total.index_add(0, b, gap)

    def _signed(self, pts: torch.Tensor, k: torch.Tensor) -> torch.Tensor:
        """Signed distances ``(...)`` of points ``(..., 3)`` to the static solids ``k (...)`` (indices), with
        autograd: ``rewards.object_distance``, both shapes' formulas evaluated and the solid's kept."""
        centre, rot, size, box = (t[k] for t in self._solids(pts.dtype, pts.device)[:4])
        local = torch.einsum("...i,...ij->...j", pts - centre, rot)  # R^T (p - c)
        sd_box = signed_distance(local.abs() - size)
        radial = torch.stack([local[..., :2].norm(dim=-1) - size[..., 0], local[..., 2].abs() - size[..., 1]], -1)
        return torch.where(box, sd_box, signed_distance(radial))

    def _distances(self, world: torch.Tensor) -> torch.Tensor:
        """Signed distances ``(B, N, P, K)`` from points ``(B, N, P, 3)`` to every static solid, for a pass
        without autograd (``_signed``'s formulas with the norms and maxima over 2 or 3 components written
        out: torch's reductions over a last axis that short cost more than all the rest; their gradient
        is not finite at a zero norm). Every solid's frame in one product: ``R_k^T (p - c_k)`` is the
        row ``p^T R_k - c_k^T R_k``, and the ``R_k`` side by side are one ``(3, 3K)`` matrix."""
        _, _, size, box, side_by_side, offset = self._solids(world.dtype, world.device)
        local = (world.reshape(-1, 3) @ side_by_side).reshape(*world.shape[:-1], len(size), 3) - offset
        x, y, z = local.unbind(-1)
        sd_box = sd_cyl = None
        if box.any():
            qx, qy, qz = x.abs() - size[:, 0], y.abs() - size[:, 1], z.abs() - size[:, 2]
            cx, cy, cz = qx.clamp(min=0), qy.clamp(min=0), qz.clamp(min=0)
            sd_box = (cx * cx + cy * cy + cz * cz).sqrt() + torch.maximum(torch.maximum(qx, qy), qz).clamp(max=0)
        if not box.all():
            qr, qh = (x * x + y * y).sqrt() - size[:, 0], z.abs() - size[:, 1]
            cr, ch = qr.clamp(min=0), qh.clamp(min=0)
            sd_cyl = (cr * cr + ch * ch).sqrt() + torch.maximum(qr, qh).clamp(max=0)
        if sd_cyl is None:
            assert sd_box is not None  # some solid is a box or a cylinder
            return sd_box
        if sd_box is None:
            return sd_cyl
        return torch.where(box, sd_box, sd_cyl)

    def _solids(self, dtype: torch.dtype, device: torch.device) -> _Solids:
        """The solids' centres ``(K, 3)``, rotations ``(K, 3, 3)``, sizes ``(K, 3)`` and shapes ``(K,)``, the
        rotations side by side ``(3, 3K)`` and the offsets ``c_k^T R_k (K, 3)``, in ``dtype`` on ``device``;
        kept for the last dtype and device asked (a search asks thousands of times) while the solids are
        the same tensors (tests swap in a subset of them)."""
        source = (self.centres, self.rotations, self.sizes, self.is_box)
        cached = self._cache
        same = cached is not None and cached[0] == (dtype, device)
        if cached is None or not same or any(a is not b for a, b in zip(cached[1], source, strict=True)):
            centre, rot, size = (t.to(device=device, dtype=dtype) for t in source[:3])
            solids = (centre, rot, size, self.is_box.to(device), rot.permute(1, 0, 2).reshape(3, -1),
                      torch.einsum("ki,kij->kj", centre, rot))  # fmt: skip
            cached = self._cache = ((dtype, device), source, solids)
        return cached[2]
