"""One chunk of the motion-prior dataset: initial poses, goals, IK, quintics, filter, encoding.

A chunk is the unit of work: ``ChunkGenerator.generate(index, size)`` draws everything from a
generator seeded by ``(seed, index)`` and returns exactly ``size`` valid motions, so a dataset is the
same whatever the number of workers or the order the chunks finish in.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import torch

from bisail.core.errors import ConfigError, DatasetError
from bisail.core.motion import BimanualPoses, encode, min_jerk
from bisail.datagen.config import DatagenConfig
from bisail.datagen.dexterity import DexterityMap
from bisail.datagen.sampling import fibonacci_sphere, random_rotations
from bisail.embodiment import DualArm, IKSettings
from bisail.embodiment.ik import solve_arm

REASONS = ("start_collision", "unreachable_map", "goal_ik", "joint_limits", "self", "inter_arm", "environment")
PAIRINGS = ("symmetric", "mirrored", "independent")
GRIPPER_PATTERNS = ("open", "closed", "open_close", "close_open")
STAGES = ("initial", "goals", "ik", "interpolation", "collision", "encode")
_MIRROR = np.diag([1.0, -1.0, 1.0])  # reflection through the x-z plane (left <-> right)
_MAX_CANDIDATES_PER_MOTION = 1000  # give up on a chunk that finds nothing valid in this many


@dataclass
class ChunkResult:
    """``size`` valid motions and how they were found."""

    index: int
    motion: np.ndarray  # (C, N, 20) float32, relative Motion layout
    start_pose: np.ndarray  # (C, 2, 4, 4) float32, absolute start poses (world frame)
    q: np.ndarray  # (C, N, nq) float32, joint trajectory
    pairing: np.ndarray  # (C,) int8 into PAIRINGS
    gripper: np.ndarray  # (C,) int8 into GRIPPER_PATTERNS
    rejections: np.ndarray  # (len(REASONS),) int64
    attempts: int
    timings: dict[str, float] = field(default_factory=dict)  # seconds per stage


@dataclass
class _Batch:
    """One batch of candidates as it goes through the stages: ``reason (k,)`` (index into REASONS, -1
    while valid), the start ``q0 (k, nq)``, grippers at the check times ``grip (k, T, 2)`` and their
    ``patterns (k,)``, then the ``pairing (k,)`` and the joint trajectories ``traj (k, T, nq)``."""

    reason: np.ndarray
    q0: np.ndarray
    grip: np.ndarray
    patterns: np.ndarray
    pairing: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    traj: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def reject(self, mask: np.ndarray, name: str) -> None:
        """Reject the still-valid candidates in ``mask`` for ``name`` (the first reason is kept)."""
        self.reason[mask & (self.reason < 0)] = REASONS.index(name)


@dataclass(frozen=True)
class _Goals:
    """Per arm, goal positions ``(k, 3)`` and rotations ``(k, 3, 3)``; per via slot ``j`` (``cfg.vias``
    of them) the via poses likewise; how many via poses each candidate passes through ``(k,)`` (0:
    point-to-point; its unused slots hold the goal) and when ``(k, vias)`` (1.0 in the unused slots)."""

    goal_pos: list[np.ndarray]
    goal_rot: list[np.ndarray]
    via_pos: list[list[np.ndarray]]
    via_rot: list[list[np.ndarray]]
    vias: np.ndarray
    via_time: np.ndarray


class ChunkGenerator:
    """Generates chunks for one robot, dexterity map and config."""

    def __init__(self, robot: DualArm, dexterity: DexterityMap, cfg: DatagenConfig) -> None:
        self.robot, self.dex, self.cfg = robot, dexterity, cfg.validate()
        self.n_arm = [len(a.joint_names) for a in robot.arms]
        self.top = []
        for arm_map in dexterity.arms:
            reachable = np.flatnonzero(arm_map.ratio > 0)
            order = reachable[np.argsort(-arm_map.max_omega[reachable], kind="stable")]
            if len(order) == 0:
                raise ConfigError(
                    f"{robot.name}: the dexterity map has no reachable voxel for an arm; "
                    "try region 'reach' or a finer voxel"
                )
            self.top.append(order[: max(1, int(np.ceil(cfg.top_fraction * len(order))))])
        self.lattice = fibonacci_sphere(cfg.sphere_points)
        # Sphere radii: the centres of `radii` equal bands over [radius_min, radius_max].
        self.band = (cfg.radius_max - cfg.radius_min) / cfg.radii
        self.radii = cfg.radius_min + (np.arange(cfg.radii) + 0.5) * self.band
        self.times = np.linspace(0.0, 1.0, (cfg.steps - 1) * cfg.substeps + 1)
        # The stored motion is FK of the joint trajectory, so goals need not be met exactly: 1 mm, 0.01 rad.
        self.ik = IKSettings(pos_tol=1e-3, rot_tol=1e-2, max_iters=cfg.goal_ik_iters, restarts=0, stall_window=10)

    # -- stages -------------------------------------------------------------------------------

    def _initial(self, k: int, rng: np.random.Generator) -> np.ndarray:
        """``k`` initial joint configurations ``(k, nq)`` at high-dexterity voxels of each arm."""
        halves = []
        for side, arm_map in enumerate(self.dex.arms):
            vox = self.top[side][rng.integers(0, len(self.top[side]), k)]
            other = rng.random(k) >= self.cfg.best_orientation_prob
            # A random reachable orientation of that voxel: the argmax of random scores over reachable ones.
            random_reachable = (rng.random((k, arm_map.reach.shape[1])) * arm_map.reach[vox]).argmax(axis=1)
            ori = np.where(other, random_reachable, arm_map.best[vox])
            arm = self.robot.arms[side]  # float32 storage may round a limit value outwards
            halves.append(np.clip(arm_map.q[vox, ori].astype(np.float64), arm.lower, arm.upper))
        return np.concatenate(halves, axis=1)

    def _displacements(
        self, k: int, rng: np.random.Generator, lattice: np.ndarray, band: tuple[float, float] | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Goal offsets ``(k, 3)`` on Fibonacci spheres and orientation perturbations ``(k, 3, 3)``; with
        ``band`` the offsets' lengths are uniform in it instead of on the goal spheres."""
        if band is not None:
            radius = rng.uniform(*band, k)
        else:
            radius = self.radii[rng.integers(0, len(self.radii), k)]
            if self.cfg.radius_jitter:
                radius = radius + rng.uniform(-self.band / 2, self.band / 2, k)
        offsets = radius[:, None] * lattice[rng.integers(0, len(lattice), k)]
        return offsets, random_rotations(k, np.deg2rad(self.cfg.max_rotation_deg), rng)

    def _paired_goals(
        self,
        starts: list[tuple[np.ndarray, np.ndarray]],
        pairing: np.ndarray,
        rng: np.random.Generator,
        lattice: np.ndarray,
        band: tuple[float, float] | None = None,
    ) -> tuple[list[np.ndarray], list[np.ndarray]]:
        """Goal positions and rotations per arm around ``starts`` (per arm ``(k, 3)``, ``(k, 3, 3)``): the
        right arm's offset equals the left's (symmetric), mirrors it (mirrored) or is its own (independent)."""
        k = len(pairing)
        d_left, r_left = self._displacements(k, rng, lattice, band)
        d_right, r_right = self._displacements(k, rng, lattice, band)
        sym, mir = pairing == 0, pairing == 1
        d_right[sym], r_right[sym] = d_left[sym], r_left[sym]
        d_right[mir], r_right[mir] = d_left[mir] @ _MIRROR, _MIRROR @ r_left[mir] @ _MIRROR
        return [starts[0][0] + d_left, starts[1][0] + d_right], [r_left @ starts[0][1], r_right @ starts[1][1]]

    def _solve(
        self,
        idx: np.ndarray,
        pos: list[np.ndarray],
        rot: list[np.ndarray],
        seed: np.ndarray,
        out: np.ndarray,
        rng: np.random.Generator,
    ) -> np.ndarray:
        """IK of both arms for the candidates ``idx`` from ``seed (k, nq)`` into ``out``; the failed ones as a mask."""
        failed = np.zeros(len(seed), dtype=bool)
        for side, arm in enumerate(self.robot.arms):
            cols = slice(0, self.n_arm[0]) if side == 0 else slice(self.n_arm[0], self.robot.nq)
            chain = self.robot.chains[side]
            res = solve_arm(chain, arm.lower, arm.upper, pos[side][idx], rot[side][idx], seed[idx, cols], self.ik, rng)
            out[idx, cols] = res.q
            failed[idx[~res.success]] = True
        return failed

    def _trajectory(self, qs: np.ndarray, times: np.ndarray) -> np.ndarray:
        """Joint trajectories ``(k, T, nq)`` at the check times through the poses ``qs (k, P, nq)`` (the
        start first, the goal last), reached at ``times (k, P)`` (0 first, 1 last, non-decreasing): a
        quintic between each two, at rest at each pose; a pose reached at 1.0 before the last is the goal."""
        t = self.times[None, :]
        seg = (t[:, :, None] > times[:, None, 1:-1]).sum(axis=2)  # (k, T): the segment each check time is in
        rows = np.arange(len(qs))[:, None]
        t0, t1 = times[rows, seg], times[rows, seg + 1]
        s = np.clip((t - t0) / np.maximum(t1 - t0, 1e-12), 0.0, 1.0)
        a, b = qs[rows, seg], qs[rows, seg + 1]
        return a + (b - a) * min_jerk(s)[..., None]

    def _gripper(self, patterns: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """Gripper values at the collision-check times ``(k, T, 2)`` for each pattern ``(k,)``."""
        k, steps = len(patterns), self.cfg.steps
        switch = rng.integers(1, steps, size=(k, 2))  # first step of the new state, per arm
        step_of_time = np.floor(self.times * (steps - 1) + 1e-9)[None, :, None]
        after = step_of_time >= switch[:, None, :]
        grip = np.ones((k, len(self.times), 2))
        grip[patterns == 1] = 0.0
        grip[patterns == 2] = np.where(after[patterns == 2], 0.0, 1.0)
        grip[patterns == 3] = np.where(after[patterns == 3], 1.0, 0.0)
        return grip

    def _reject_kind(self, grip: np.ndarray, q: np.ndarray) -> str:
        """The class of the first contact of a colliding state ``q (nq,)``, ``grip (2,)``."""
        kinds = [c.kind for c in self.robot.collisions(q[None], grip[None])[0].contacts]
        return kinds[0] if kinds else "self"

    # -- one chunk ----------------------------------------------------------------------------

    def generate(self, index: int, size: int | None = None) -> ChunkResult:
        """Exactly ``size`` (default ``chunk_size``) valid motions, deterministic in ``(seed, index)``."""
        cfg = self.cfg
        size = cfg.chunk_size if size is None else size
        rng = np.random.default_rng([cfg.seed, index])
        lattice = fibonacci_sphere(cfg.sphere_points) @ random_rotations(1, np.pi, rng)[0].T  # lattice turned per chunk
        timings = dict.fromkeys(STAGES, 0.0)
        rejections = dict.fromkeys(REASONS, 0)
        kept: list[dict[str, np.ndarray]] = []
        n_kept, attempts = 0, 0
        accept = 0.5  # running estimate of the share of candidates that turn out valid
        while n_kept < size:
            if attempts > _MAX_CANDIDATES_PER_MOTION * size and n_kept == 0:
                raise DatasetError(
                    f"chunk {index}: no valid motion in {attempts} candidates ({dict(rejections)}); the goal radii "
                    "or the dexterity map do not fit this robot"
                )
            # Draw enough candidates to finish in about one more batch (fixed costs are per batch).
            k = int(min(20 * size, max(64, 1.2 * (size - n_kept) / max(accept, 0.02))))
            batch = self._batch(k, rng, lattice, timings)
            # Keep the first valid candidates in draw order; count attempts and rejections up to the
            # last one kept, as a one-at-a-time generator would have.
            reason = batch.reason
            valid = np.flatnonzero(reason < 0)
            accept = max(len(valid) / k, 1e-3)
            good = valid[: size - n_kept]
            considered = good[-1] + 1 if len(good) == size - n_kept else k
            attempts += int(considered)
            for r, count in enumerate(
                np.bincount(reason[:considered][reason[:considered] >= 0], minlength=len(REASONS))
            ):
                rejections[REASONS[r]] += int(count)
            step_times = slice(None, None, cfg.substeps)
            kept.append(
                {
                    "q": batch.traj[good][:, step_times],
                    "grip": batch.grip[good][:, step_times],
                    "pairing": batch.pairing[good].astype(np.int8),
                    "gripper": batch.patterns[good].astype(np.int8),
                }
            )
            n_kept += len(good)
        t7 = time.perf_counter()
        q_all = np.concatenate([b["q"] for b in kept])
        grip_all = np.concatenate([b["grip"] for b in kept])
        motion, start_pose = self.encode(q_all, grip_all)
        timings["encode"] += time.perf_counter() - t7
        return ChunkResult(
            index=index,
            motion=motion,
            start_pose=start_pose,
            q=q_all.astype(np.float32),
            pairing=np.concatenate([b["pairing"] for b in kept]),
            gripper=np.concatenate([b["gripper"] for b in kept]),
            rejections=np.array([rejections[r] for r in REASONS], dtype=np.int64),
            attempts=attempts,
            timings=timings,
        )

    def _batch(self, k: int, rng: np.random.Generator, lattice: np.ndarray, timings: dict[str, float]) -> _Batch:
        """``k`` candidates through every stage, each stage's seconds added to ``timings``: the start pair
        and its grippers, the goals (and via poses), the start's collision check, IK, the joint
        trajectories within limits, and their collision check. The draws from ``rng`` are in that order."""
        t0 = time.perf_counter()
        q0 = self._initial(k, rng)
        patterns = rng.choice(len(GRIPPER_PATTERNS), size=k, p=np.array(self.cfg.gripper) / sum(self.cfg.gripper))
        b = _Batch(np.full(k, -1), q0, self._gripper(patterns, rng), patterns)
        t1 = time.perf_counter()
        timings["initial"] += t1 - t0
        goals = self._goals(b, rng, lattice)
        t2 = time.perf_counter()
        timings["goals"] += t2 - t1
        idx = np.flatnonzero(b.reason < 0)  # the start pair must not collide (self, inter-arm, table)
        hit = np.zeros(k, dtype=bool)
        hit[idx] = self.robot.in_collision_qpos(self.robot.full_qpos(q0[idx], b.grip[idx, 0]))
        b.reject(hit, "start_collision")
        t3 = time.perf_counter()
        timings["initial"] += t3 - t2
        qs = self._goal_ik(b, goals, rng)
        t4 = time.perf_counter()
        timings["ik"] += t4 - t3
        self._interpolate(b, qs, goals.via_time)
        t5 = time.perf_counter()
        timings["interpolation"] += t5 - t4
        for i in np.flatnonzero(b.reason < 0):
            hits = self.robot.in_collision_qpos(self.robot.full_qpos(b.traj[i], b.grip[i]), first=True)
            if hits.any():
                first = int(np.argmax(hits))
                b.reason[i] = REASONS.index(self._reject_kind(b.grip[i, first], b.traj[i, first]))
        timings["collision"] += time.perf_counter() - t5
        return b

    def _goals(self, b: _Batch, rng: np.random.Generator, lattice: np.ndarray) -> _Goals:
        """The pairing and the goals of the candidates (via-point candidates: each via pose a step from
        the pose before it, the first from the start, the goal a step from the last), those with a pose
        off the dexterity map rejected."""
        k, cfg = len(b.q0), self.cfg
        b.pairing = rng.choice(len(PAIRINGS), size=k, p=np.array(cfg.pairing) / sum(cfg.pairing))
        starts = [self.robot.chains[s].fk(half) for s, half in enumerate(self.robot.split(b.q0))]
        goal_pos, goal_rot = self._paired_goals(starts, b.pairing, rng, lattice)
        vias = np.zeros(k, dtype=int)
        via_time = np.ones((k, cfg.vias))
        via_pos, via_rot = [goal_pos] * cfg.vias, [goal_rot] * cfg.vias
        if cfg.via_fraction > 0:
            vias = (rng.random(k) < cfg.via_fraction).astype(int)
            via_time[:, 0] = rng.uniform(*cfg.via_time, size=k)
            zero = [(np.zeros_like(p), np.broadcast_to(np.eye(3), r.shape)) for p, r in starts]
            steps = [self._paired_goals(zero, b.pairing, rng, lattice, cfg.via_radius) for _ in range(cfg.vias)]
            if cfg.via_radius is not None:  # the first via pose a step of that band too
                first = self._paired_goals(starts, b.pairing, rng, lattice, cfg.via_radius)
                via_pos, via_rot = [first[0]], [first[1]]
            else:
                via_pos, via_rot = [goal_pos], [goal_rot]
            if cfg.vias > 1:
                vias *= rng.integers(1, cfg.vias + 1, k)
                durations = rng.uniform(1.0, 2.0, (k, cfg.vias + 1))
                durations[np.arange(cfg.vias + 1)[None, :] > vias[:, None]] = 0.0
                ends = np.cumsum(durations, axis=1) / durations.sum(axis=1, keepdims=True)
                many = vias > 1
                via_time[many] = np.where(np.arange(cfg.vias)[None, :] < vias[many, None], ends[many, :-1], 1.0)
            via_time[vias == 0] = 1.0
            for j in range(1, cfg.vias):  # via pose j: a step from via pose j - 1
                via_pos.append([p + sp for p, sp in zip(via_pos[-1], steps[j - 1][0], strict=True)])
                via_rot.append([sr @ r for r, sr in zip(via_rot[-1], steps[j - 1][1], strict=True)])
            last = [np.arange(k), np.clip(vias, 1, None) - 1]  # each candidate's last via pose
            stacked_pos = [np.stack([v[side] for v in via_pos], axis=1) for side in range(2)]
            stacked_rot = [np.stack([v[side] for v in via_rot], axis=1) for side in range(2)]
            # the goal's step: the one after the last via pose (drawn as steps[vias - 1])
            step_pos = [np.stack([st[0][side] for st in steps], axis=1)[tuple(last)] for side in range(2)]
            step_rot = [np.stack([st[1][side] for st in steps], axis=1)[tuple(last)] for side in range(2)]
            on = vias > 0
            goal_pos = [
                np.where(on[:, None], stacked_pos[side][tuple(last)] + step_pos[side], goal_pos[side])
                for side in range(2)
            ]
            goal_rot = [
                np.where(on[:, None, None], step_rot[side] @ stacked_rot[side][tuple(last)], goal_rot[side])
                for side in range(2)
            ]
            for j in range(cfg.vias):  # the unused slots hold the goal
                unused = vias <= j
                via_pos[j] = [np.where(unused[:, None], g, v) for g, v in zip(goal_pos, via_pos[j], strict=True)]
                via_rot[j] = [
                    np.where(unused[:, None, None], g, v) for g, v in zip(goal_rot, via_rot[j], strict=True)
                ]
        for side in range(2):
            b.reject(~self.dex.arms[side].reachable(goal_pos[side], goal_rot[side]), "unreachable_map")
            for j in range(cfg.vias):
                used = vias > j
                if used.any():
                    off_map = np.zeros(k, dtype=bool)
                    off_map[used] = ~self.dex.arms[side].reachable(via_pos[j][side][used], via_rot[j][side][used])
                    b.reject(off_map, "unreachable_map")
        return _Goals(goal_pos, goal_rot, via_pos, via_rot, vias, via_time)

    def _goal_ik(self, b: _Batch, g: _Goals, rng: np.random.Generator) -> np.ndarray:
        """Joint configurations ``(k, vias + 2, nq)``: the start, at each via pose (by IK from the pose
        before it; the goal's in the unused slots) and at the goal (from the last via pose, or the
        start); the candidates whose IK fails are rejected."""
        qs = [b.q0]
        for j in range(len(g.via_pos)):
            qv = qs[-1].copy()
            used = (b.reason < 0) & (g.vias > j)
            if used.any():
                b.reject(self._solve(np.flatnonzero(used), g.via_pos[j], g.via_rot[j], qs[-1], qv, rng), "goal_ik")
            qs.append(qv)
        q1 = b.q0.copy()
        b.reject(self._solve(np.flatnonzero(b.reason < 0), g.goal_pos, g.goal_rot, qs[-1], q1, rng), "goal_ik")
        for j in range(1, len(qs)):
            qs[j] = np.where((g.vias < j)[:, None], q1, qs[j])
        return np.stack([*qs, q1], axis=1)

    def _interpolate(self, b: _Batch, qs: np.ndarray, via_time: np.ndarray) -> None:
        """The joint trajectories of the surviving candidates at the check times into ``b.traj``; those
        leaving the joint limits are rejected."""
        robot, times = self.robot, len(self.times)
        idx = np.flatnonzero(b.reason < 0)
        b.traj = np.zeros((len(b.q0), times, robot.nq))
        k = len(b.q0)
        knots = np.concatenate([np.zeros((k, 1)), via_time, np.ones((k, 1))], axis=1)
        b.traj[idx] = self._trajectory(qs[idx], knots[idx])
        outside = np.zeros(len(b.q0), dtype=bool)
        outside[idx] = ~robot.within_limits(b.traj[idx].reshape(-1, robot.nq)).reshape(len(idx), times).all(axis=1)
        b.reject(outside, "joint_limits")

    def encode(self, q: np.ndarray, grip: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Joint trajectories ``(C, N, nq)`` and grippers ``(C, N, 2)`` -> relative motions ``(C, N, 20)``
        float32 and absolute start poses ``(C, 2, 4, 4)`` float32."""
        c, n = q.shape[:2]
        pos = np.empty((c, n, 2, 3))
        rot = np.empty((c, n, 2, 3, 3))
        for side, half in enumerate(self.robot.split(q.reshape(c * n, -1))):
            p, r = self.robot.chains[side].fk(half)
            pos[:, :, side], rot[:, :, side] = p.reshape(c, n, 3), r.reshape(c, n, 3, 3)
        motion = encode(BimanualPoses(torch.from_numpy(pos), torch.from_numpy(rot), torch.from_numpy(grip)))
        start = np.tile(np.eye(4), (c, 2, 1, 1))
        start[:, :, :3, :3], start[:, :, :3, 3] = rot[:, 0], pos[:, 0]
        return motion.numpy().astype(np.float32), start.astype(np.float32)
