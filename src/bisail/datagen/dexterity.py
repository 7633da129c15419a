"""The bimanual dexterity map (paper Sec. IV-B; Quan et al. 2022): per arm, a voxel grid over the
reachable workspace; at each voxel centre, IK for a set of end-effector orientations, each reachable
one scored with Yoshikawa's omega = sqrt(det(J J^T)).

Voxels are laid over the box that random forward samples of the arm reach above the table; a voxel
with no forward sample within one voxel size is unreachable without IK (it lies outside the reach),
the others get IK seeded from their nearest forward sample. An IK solution counts only if it is free
of self- and environment collision (inter-arm collision is a property of a pair, checked later).
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from scipy.spatial import cKDTree

from bisail.core.errors import ConfigError
from bisail.core.files import write_atomic
from bisail.datagen.config import DexterityConfig
from bisail.datagen.sampling import fibonacci_sphere, frames_from_directions
from bisail.embodiment import DualArm, IKSettings
from bisail.embodiment.chain import manipulability
from bisail.embodiment.describe import table_box
from bisail.embodiment.ik import solve_arm

SCHEMA_VERSION = 1
_BATCH = 20_000  # IK problems solved at once (memory ~ batch x 6 x n doubles per array)
_ROT_WEIGHT = 0.2  # m per unit of axis difference, for nearest-pose seeding


def grid_centers(origin: np.ndarray, voxel: float, shape: tuple[int, int, int]) -> np.ndarray:
    """Centres ``(V, 3)`` of a voxel grid in flat (C) order; voxel 0 is centred on ``origin``."""
    idx = np.stack(np.unravel_index(np.arange(int(np.prod(shape))), shape), axis=1)
    return origin + idx * voxel


@dataclass
class ArmDexterity:
    """One arm's map. The grid has ``shape (nx, ny, nz)`` voxels of size ``voxel`` from ``origin``
    (the centre of voxel 0); per voxel ``v`` (flat index) and orientation ``o``: ``reach (V, O)``,
    ``omega (V, O)`` and the IK solution ``q (V, O, n)``."""

    origin: np.ndarray
    voxel: float
    shape: tuple[int, int, int]
    orientations: np.ndarray  # (O, 3, 3)
    reach: np.ndarray  # (V, O) bool
    omega: np.ndarray  # (V, O) float32, 0 where unreachable
    q: np.ndarray  # (V, O, n) float32

    @property
    def centers(self) -> np.ndarray:
        """Voxel centres ``(V, 3)`` in the world frame."""
        return grid_centers(self.origin, self.voxel, self.shape)

    @property
    def ratio(self) -> np.ndarray:
        """Reachability ratio per voxel ``(V,)``: reachable orientations / orientations."""
        return self.reach.mean(axis=1)

    @property
    def max_omega(self) -> np.ndarray:
        return self.omega.max(axis=1)

    @property
    def mean_omega(self) -> np.ndarray:
        """Mean omega over the reachable orientations (0 where none is reachable), ``(V,)``."""
        count = self.reach.sum(axis=1)
        return np.where(count > 0, self.omega.sum(axis=1) / np.maximum(count, 1), 0.0)

    @property
    def best(self) -> np.ndarray:
        """Index of the best orientation per voxel ``(V,)``."""
        return self.omega.argmax(axis=1)

    def index(self, pos: np.ndarray) -> np.ndarray:
        """World positions ``(B, 3)`` -> flat voxel indices ``(B,)``, -1 outside the grid."""
        cell = np.rint((np.asarray(pos) - self.origin) / self.voxel).astype(int)
        inside = ((cell >= 0) & (cell < np.array(self.shape))).all(axis=1)
        flat = np.ravel_multi_index(np.where(inside[:, None], cell, 0).T, self.shape)
        return np.where(inside, flat, -1)

    def reachable(self, pos: np.ndarray, rot: np.ndarray) -> np.ndarray:
        """Is the pose ``pos (B, 3)``, ``rot (B, 3, 3)`` reachable by the map: its voxel's orientation
        nearest to ``rot`` (largest ``trace(R_o^T R)``) was reached? ``(B,)`` bool."""
        idx = self.index(pos)
        nearest = np.einsum("oij,bij->bo", self.orientations, rot).argmax(axis=1)
        return (idx >= 0) & self.reach[np.maximum(idx, 0), nearest]

    def reachability(self, pos: np.ndarray) -> np.ndarray:
        """Reachability ratio at world positions ``(B, 3)`` -> ``(B,)`` (0 outside the grid)."""
        idx = self.index(pos)
        return np.where(idx >= 0, self.ratio[np.maximum(idx, 0)], 0.0)


@dataclass
class DexterityMap:
    """Both arms' maps, with the embodiment they were computed for and the config used."""

    embodiment: str
    config: DexterityConfig
    arms: tuple[ArmDexterity, ArmDexterity]

    def save(self, path: str | Path) -> Path:
        """Write an ``.npz`` atomically."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        arrays: dict[str, np.ndarray] = {}
        for side, arm in zip(("left", "right"), self.arms, strict=True):
            arrays.update(
                {
                    f"{side}_origin": arm.origin,
                    f"{side}_voxel": np.array(arm.voxel),
                    f"{side}_shape": np.array(arm.shape),
                    f"{side}_orientations": arm.orientations,
                    f"{side}_reach": arm.reach,
                    f"{side}_omega": arm.omega,
                    f"{side}_q": arm.q,
                }
            )
        meta = {"schema_version": SCHEMA_VERSION, "embodiment": self.embodiment, "config": self.config.__dict__}

        def write(tmp: Path) -> None:
            with tmp.open("wb") as handle:  # a handle: np.savez given a name would append '.npz' to it
                payload: dict[str, Any] = {"meta": np.array(json.dumps(meta)), **arrays}
                np.savez_compressed(handle, **payload)

        return write_atomic(path, write, "--out")

    @classmethod
    def load(cls, path: str | Path) -> DexterityMap:
        path = Path(path)
        if not path.is_file():
            raise ConfigError(f"{path}: dexterity map not found")
        try:
            with np.load(path) as data:
                meta = json.loads(str(data["meta"]))
                config = DexterityConfig(**meta["config"])
                arms = tuple(
                    ArmDexterity(
                        origin=data[f"{s}_origin"],
                        voxel=float(data[f"{s}_voxel"]),
                        shape=_shape3(data[f"{s}_shape"]),
                        orientations=data[f"{s}_orientations"],
                        reach=data[f"{s}_reach"],
                        omega=data[f"{s}_omega"],
                        q=data[f"{s}_q"],
                    )
                    for s in ("left", "right")
                )
        except (KeyError, ValueError, OSError, TypeError, AttributeError) as exc:
            raise ConfigError(f"{path}: expected a bisail dexterity map (.npz) ({exc})") from None
        if meta.get("schema_version") != SCHEMA_VERSION:
            raise ConfigError(f"{path}: dexterity map schema {meta.get('schema_version')}, expected {SCHEMA_VERSION}")
        return cls(meta["embodiment"], config, arms)  # type: ignore[arg-type]


def build_arm_dexterity(
    robot: DualArm, side: int, cfg: DexterityConfig, progress: Callable[[int, int], None] | None
) -> ArmDexterity:
    arm, chain = robot.arms[side], robot.chains[side]
    rng = np.random.default_rng([cfg.seed, side])
    n = len(arm.joint_names)
    # Forward samples outline the reach; collision-free ones above the table seed the IK.
    samples = rng.uniform(arm.lower, arm.upper, size=(cfg.forward_samples, n))
    pos, rot = chain.fk(samples)
    keep = (pos[:, 2] >= cfg.z_min - cfg.voxel) & ~robot.in_collision(robot.with_arm(side, samples), inter_arm=False)
    samples, pos, rot = samples[keep], pos[keep], rot[keep]
    if len(samples) == 0:
        raise ConfigError(
            f"{robot.name} {arm.side} arm: no collision-free random configuration above z_min; "
            "check the description's joints, limits and table"
        )
    lo = np.floor(pos.min(axis=0) / cfg.voxel) * cfg.voxel
    lo[2] = max(lo[2], cfg.z_min)
    hi = np.ceil(pos.max(axis=0) / cfg.voxel) * cfg.voxel
    table = table_box(robot) if cfg.region == "table" else None
    if table is not None:
        lo[:2] = np.maximum(lo[:2], np.floor((table[0, :2] - cfg.table_margin) / cfg.voxel) * cfg.voxel)
        hi[:2] = np.minimum(hi[:2], np.ceil((table[1, :2] + cfg.table_margin) / cfg.voxel) * cfg.voxel)
    shape = _shape3(np.floor((hi - lo) / cfg.voxel + 1e-9).astype(int) + 1)
    centers = grid_centers(lo, cfg.voxel, shape)
    orientations = frames_from_directions(fibonacci_sphere(cfg.directions), cfg.rolls)
    n_vox, n_ori = len(centers), len(orientations)
    dist, _ = cKDTree(pos).query(centers)
    candidates = np.flatnonzero(dist <= cfg.voxel)
    # Seed each problem from the forward sample nearest in pose: position, plus the tool's z and x axes
    # scaled so that 1 rad of orientation weighs like _ROT_WEIGHT metres.
    pose_tree = cKDTree(np.concatenate([pos, _ROT_WEIGHT * rot[:, :, 2], _ROT_WEIGHT * rot[:, :, 0]], axis=1))
    reach = np.zeros((n_vox, n_ori), dtype=bool)
    omega = np.zeros((n_vox, n_ori), dtype=np.float32)
    q_out = np.zeros((n_vox, n_ori, n), dtype=np.float32)
    problems = np.stack(np.meshgrid(candidates, np.arange(n_ori), indexing="ij"), axis=-1).reshape(-1, 2)
    settings = IKSettings(max_iters=cfg.ik_iters, restarts=cfg.ik_restarts, stall_window=cfg.ik_stall_window)
    for start in range(0, len(problems), _BATCH):
        vox, ori = problems[start : start + _BATCH].T
        r_t = orientations[ori]
        _, seed = pose_tree.query(
            np.concatenate([centers[vox], _ROT_WEIGHT * r_t[:, :, 2], _ROT_WEIGHT * r_t[:, :, 0]], 1)
        )
        result = solve_arm(chain, arm.lower, arm.upper, centers[vox], r_t, samples[seed], settings, rng)
        ok = result.success.copy()
        ok[ok] = ~robot.in_collision(robot.with_arm(side, result.q[ok]), inter_arm=False)
        _, _, jac = chain.fk_jacobian(result.q)
        reach[vox, ori] = ok
        omega[vox, ori] = np.where(ok, manipulability(jac), 0.0)
        q_out[vox, ori] = result.q
        if progress is not None:
            progress(min(start + _BATCH, len(problems)), len(problems))
    return ArmDexterity(lo, cfg.voxel, shape, orientations, reach, omega, q_out)


def _shape3(values: np.ndarray) -> tuple[int, int, int]:
    """A voxel grid's shape as three ints."""
    nx, ny, nz = (int(v) for v in values)
    return nx, ny, nz


def build_dexterity_map(
    robot: DualArm, cfg: DexterityConfig | None = None, progress: Callable[[str, int, int], None] | None = None
) -> DexterityMap:
    """Compute both arms' maps. ``progress(side, done, total)`` is called after each IK batch."""
    cfg = (cfg or DexterityConfig()).validate()

    def report(name: str) -> Callable[[int, int], None] | None:
        return None if progress is None else lambda done, total: progress(name, done, total)

    left, right = (build_arm_dexterity(robot, side, cfg, report(name)) for side, name in enumerate(("left", "right")))
    return DexterityMap(robot.name, cfg, (left, right))
