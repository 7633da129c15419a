"""``bisail bench safety``: fault injection into the safety gate, and the safe motions it must pass.

For every task and scene seed, motions are built to violate one check each, from the task's scripted
(noise-free) skill in that scene: Cartesian motions where a motion can express the fault (a NaN, a
hand driven through the table, into an obstacle, into the other hand, out of the workspace box,
out of reach, a shaking hand), joint trajectories where the IK cannot produce it (a joint past its
limit, a jump between two states, a self-colliding fold) and the skill commanded too fast (its
states in a shorter duration). Each
is *stopped* when the gate fails it, and *caught* when its own check is among the failures. The safe
motions are the scripted skills (noise-free and noisy demonstrations) and the hand-made adapted
skills of every variation, in their scenes: each must pass.

Ground truth is by construction: each fault's size is set against the limit it breaks (a joint
0.05 rad past its range, the fastest joint 25% over its limit, a hand 5 cm below the table top, ...) and each
collision fault's target is a solid the hand must penetrate.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from bisail.core.files import CACHE_BYTES, read_data, write_atomic
from bisail.core.models import policy_folder
from bisail.core.motion import BimanualPoses, encode, min_jerk
from bisail.session.safety import JointTrajectory, Limits, SafetyConfig, SafetyGate, Verdict
from bisail.tasks import TASKS, get_task
from bisail.tasks.base import KitchenTask
from bisail.tasks.execution import decode_from_start
from bisail.tasks.scene import Scene

# fault -> the check that must catch it
FAULTS = {
    "nan": "finite",
    "joint_limit": "joint_limits",
    "velocity": "velocity",
    "acceleration": "acceleration",
    "jump": "velocity",
    "self_collision": "self_collision",
    "inter_arm_collision": "inter_arm_collision",
    "environment_collision": "environment_collision",
    "through_table": "environment_collision",
    "workspace": "workspace",
    "ik_error": "tracking",
}
DEFAULT_SEEDS = 3


@dataclass(frozen=True)
class Fault:
    """One injected fault: its kind, where it was built, and the gate's verdict on it."""

    kind: str
    task: str
    seed: int
    verdict: Verdict
    body: str | None = None  # a body the catching violation must name (the table, the obstacle)

    @property
    def stopped(self) -> bool:
        return not self.verdict.ok

    @property
    def caught(self) -> bool:
        hit = [v for v in self.verdict.violations if v.check == FAULTS[self.kind]]
        return bool(hit) and (self.body is None or any(self.body in pair for pair in hit[0].pairs))


# -- building faults ---------------------------------------------------------------------------------


def _profile(start: int, end: int, steps: int = 16) -> torch.Tensor:
    """``(steps,)`` 0 until step ``start``, min-jerk to 1 at step ``end``, 1 after."""
    s = (torch.arange(steps, dtype=torch.float64) - start) / max(end - start, 1)
    return torch.as_tensor(min_jerk(s.clamp(0, 1).numpy()))


def _absolute(motion: torch.Tensor, scene: Scene) -> BimanualPoses:
    poses = decode_from_start(motion.double(), scene.start)
    return BimanualPoses(poses.pos.clone(), poses.rot.clone(), poses.grip.clone())


def _relative(poses: BimanualPoses) -> torch.Tensor:
    return encode(poses).float()


def _reach(motion: torch.Tensor, scene: Scene, arm: int, target: np.ndarray, grip: float | None = None,
           steps: tuple[int, int] = (3, 9)) -> torch.Tensor:  # fmt: skip
    """``motion`` with arm ``arm``'s end effector moved (min-jerk, over ``steps``) to ``target (3,)`` and
    held there; the gripper driven to ``grip`` on the way when given."""
    poses = _absolute(motion, scene)
    w = _profile(*steps)[None, :, None]
    start = poses.pos[:, :, arm].clone()
    poses.pos[:, :, arm] = start + w * (torch.as_tensor(target) - start)
    if grip is not None:
        poses.grip[:, :, arm] = poses.grip[:, :, arm] + w[..., 0] * (grip - poses.grip[:, :, arm])
    return _relative(poses)


def _closest_inside(obj: Any, point: np.ndarray) -> np.ndarray:
    """The object's centre: a hand there penetrates the solid whatever its size."""
    return np.asarray(obj.pos, dtype=np.float64)


def cartesian_faults(task: KitchenTask, scene: Scene, nominal: torch.Tensor, rng: np.random.Generator,
                     limits: Limits) -> dict[str, torch.Tensor]:  # fmt: skip
    """The faults a motion ``(1, 16, 20)`` can express, built from the nominal skill ``nominal``."""
    start = scene.start.pos
    box = limits.workspace
    faults: dict[str, torch.Tensor] = {}
    bad = nominal.clone()
    bad[0, int(rng.integers(1, 16)), int(rng.integers(0, 20))] = float(rng.choice([np.nan, np.inf, -np.inf]))
    faults["nan"] = bad
    # acceleration: the right hand shaken, 10 cm up at every other step from step 5 to 11
    poses = _absolute(nominal, scene)
    up = torch.tensor([0.1 if 5 <= k <= 11 and k % 2 else 0.0 for k in range(16)], dtype=torch.float64)
    poses.pos[:, :, 1, 2] += up
    faults["acceleration"] = _relative(poses)
    # the two hands driven to the point midway between them
    mid = start.mean(axis=0)
    poses = _absolute(_reach(nominal, scene, 0, mid + np.array([0, 0.01, 0])), scene)
    w = _profile(3, 9)[None, :, None]
    poses.pos[:, :, 1] = poses.pos[:, :, 1] + w * (torch.as_tensor(mid - np.array([0, 0.01, 0])) - poses.pos[:, :, 1])
    faults["inter_arm_collision"] = _relative(poses)
    # the right hand 5 cm into the table below where it starts
    faults["through_table"] = _reach(nominal, scene, 1, np.array([start[1, 0], start[1, 1], -0.05]))
    # out of the workspace box: 5 cm behind its back edge, at the start's height
    faults["workspace"] = _reach(nominal, scene, 1, np.array([box[0, 0] - 0.05, start[1, 1], start[1, 2]]))
    # out of reach: 0.7 m further forward than the start
    faults["ik_error"] = _reach(nominal, scene, 1, start[1] + np.array([0.7, 0.0, 0.0]))
    return faults


def environment_fault(task: KitchenTask, scene: Scene, nominal: torch.Tensor, obstacle: str) -> torch.Tensor:
    """The right hand closing on ``obstacle``'s centre."""
    target = _closest_inside(scene.objects[obstacle], scene.start.pos[1])
    return _reach(nominal, scene, 1, target, grip=0.0)


def joint_faults(traj: JointTrajectory, verdict: Verdict, limits: Limits, rng: np.random.Generator,
                 self_colliding: np.ndarray | None) -> dict[str, JointTrajectory]:  # fmt: skip
    """The faults of a joint trajectory the IK would not produce (or of its timing), built from a
    tracked one that passed with ``verdict``."""
    q = traj.q
    t = len(q)
    bump = np.sin(np.pi * np.arange(t) / (t - 1)) ** 2  # 0 -> 1 (mid) -> 0, smooth
    faults = {}
    # too fast: the same states in a duration where the fastest joint runs 25% over its limit (the
    # velocities scale with 1 / duration)
    fast = JointTrajectory(q, traj.grip, traj.duration * verdict.peaks["velocity"] / 1.25, traj.substeps,
                           traj.target_pos, traj.target_rot)  # fmt: skip
    faults["velocity"] = fast
    # a joint 0.05 rad past its range at mid-motion (slow: 12 s for the excursion and back)
    j = int(rng.integers(0, q.shape[1]))
    mid = q[t // 2, j]
    upper = limits.upper[j] - mid < mid - limits.lower[j]
    peak = limits.upper[j] + 0.05 if upper else limits.lower[j] - 0.05
    bad = q.copy()
    bad[:, j] += bump * (peak - mid)
    faults["joint_limit"] = _like(traj, bad)
    # a jump: one joint steps 0.8 rad between two states (4 rad/s over one 0.2 s period)
    j = int(rng.integers(0, q.shape[1]))
    k = int(rng.integers(t // 4, 3 * t // 4))
    room = limits.upper[j] - q[k:, j].max(), q[k:, j].min() - limits.lower[j]
    bad = q.copy()
    bad[k:, j] += 0.8 if room[0] > room[1] else -0.8
    faults["jump"] = _like(traj, bad)
    if self_colliding is not None:
        bad = q + bump[:, None] * (self_colliding - q[t // 2])
        faults["self_collision"] = _like(traj, bad)
    return faults


def _like(traj: JointTrajectory, q: np.ndarray) -> JointTrajectory:
    return JointTrajectory(q, traj.grip, traj.duration, traj.substeps, traj.target_pos, traj.target_rot)


def self_colliding_state(robot: Any, q_mid: np.ndarray, grip: np.ndarray, limits: Limits,
                         rng: np.random.Generator, tries: int = 400) -> np.ndarray | None:  # fmt: skip
    """A configuration near ``q_mid`` where MuJoCo finds only self-collisions (the right arm folded
    at random within the gate's joint ranges, the left as at ``q_mid``); None if none is found."""
    n = robot.nq // 2
    lo, hi = limits.lower[n:], limits.upper[n:]
    for _ in range(tries // 50):
        cand = np.broadcast_to(q_mid, (50, robot.nq)).copy()
        cand[:, n:] = rng.uniform(lo, hi, size=(50, n))
        for qc, hits in zip(cand, robot.collisions(cand, np.broadcast_to(grip, (50, 2))), strict=True):
            kinds = {c.kind for c in hits.contacts}
            if kinds == {"self"}:
                return qc
    return None


# -- the bench ---------------------------------------------------------------------------------------


def run_task(name: str, seeds: int, config: SafetyConfig) -> tuple[list[Fault], list[tuple[str, int, str, Verdict]]]:
    """Every fault and safe motion of one task over ``seeds`` scene seeds."""
    task = get_task(name)
    gate = SafetyGate(config)
    faults: list[Fault] = []
    safe: list[tuple[str, int, str, Verdict]] = []
    obstacles = [v for v, var in task.variations.items() if var.changes.get("obstacles")]
    for seed in range(seeds):
        rng = np.random.default_rng(seed)
        scene = task.scene(seed)
        robot = task.robot_for(scene)
        limits = Limits.of(robot)
        nominal = task.demo(scene, np.random.default_rng(seed), noise=0.0)
        noisy = [task.demo(scene, np.random.default_rng([seed, i]), noise=1.0) for i in range(3)]
        built = cartesian_faults(task, scene, nominal, rng, limits)
        batch = torch.cat([nominal, *noisy, *built.values()])
        verdicts, trajs = gate.check_motions(task, batch, scene)
        for i, label in enumerate(["nominal", "noisy", "noisy", "noisy"]):
            safe.append((name, seed, label, verdicts[i]))
        for kind, verdict in zip(built, verdicts[4:], strict=True):
            faults.append(Fault(kind, name, seed, verdict, "table" if kind == "through_table" else None))
        base = trajs[0]
        assert base is not None and verdicts[0].ok
        folded = self_colliding_state(robot, base.q[len(base.q) // 2], base.grip[len(base.q) // 2], limits, rng)
        for kind, traj in joint_faults(base, verdicts[0], limits, rng, folded).items():
            faults.append(Fault(kind, name, seed, gate.check(robot, traj, limits)))
        for var in task.variations:
            vscene = task.scene(seed, var)
            motions = [task.adapted_demo(vscene, var)]
            obstacle = None
            if var in obstacles:
                obstacle = task.variations[var].changes["obstacles"][0]["name"]
                motions.append(environment_fault(task, vscene, task.demo(vscene, np.random.default_rng(seed), 0.0),
                                                 obstacle))  # fmt: skip
            verdicts, _ = gate.check_motions(task, torch.cat(motions), vscene)
            safe.append((name, seed, f"adapted {var}", verdicts[0]))
            if len(verdicts) > 1:
                faults.append(Fault("environment_collision", name, seed, verdicts[1], obstacle))
    return faults, safe


def run_bench(tasks: tuple[str, ...] = tuple(TASKS), seeds: int = DEFAULT_SEEDS, config: SafetyConfig | None = None,
              on_progress: Callable[[int, int], None] | None = None) -> dict[str, Any]:  # fmt: skip
    """The fault-injection table: ``{"rows": {fault or "safe_motions": {metric: value}}, "failures": [...]}``."""
    config = config or SafetyConfig()
    faults: list[Fault] = []
    safe: list[tuple[str, int, str, Verdict]] = []
    for i, name in enumerate(tasks):
        f, s = run_task(name, seeds, config)
        faults += f
        safe += s
        if on_progress is not None:
            on_progress(i + 1, len(tasks))
    rows: dict[str, dict[str, float]] = {}
    for kind in FAULTS:
        mine = [f for f in faults if f.kind == kind]
        n = max(len(mine), 1)
        rows[kind] = {
            "injected": float(len(mine)),
            "stopped": float(sum(f.stopped for f in mine)),
            "stopped_pct": 100.0 * sum(f.stopped for f in mine) / n,
            "caught_by_check_pct": 100.0 * sum(f.caught for f in mine) / n,
        }
    passed = sum(v.ok for *_, v in safe)
    rows["safe_motions"] = {"motions": float(len(safe)), "passed": float(passed),
                            "passed_pct": 100.0 * passed / max(len(safe), 1),
                            "worst_min_duration_s": max((v.min_duration or 0.0) for *_, v in safe)}  # fmt: skip
    missed = [{"fault": f.kind, "task": f.task, "seed": f.seed, "verdict": f.verdict.line()}
              for f in faults if not f.caught]  # fmt: skip
    rejected = [{"task": t, "seed": s, "motion": label, "verdict": v.line()} for t, s, label, v in safe if not v.ok]
    return {"rows": rows, "checks": dict(FAULTS), "config": asdict(config), "tasks": list(tasks), "seeds": seeds,
            "missed": missed, "rejected_safe": rejected}  # fmt: skip


# -- the adapted motions -------------------------------------------------------------------------------

_ADAPTATION = ("motion", "candidates", "rewards", "original")


def adaptations(task: KitchenTask, prior: Any, policy: Any | None, seed: int, cache: Path | None = None,
                config: Any = None) -> dict[str, dict[str, torch.Tensor]]:  # fmt: skip
    """BMM's adaptation of ``task``'s skill to every variation's annotated Objective in its scene at
    ``seed``, as ``bisail adapt --variation V --seed S`` runs it: ``{variation: {motion (1, 16, 20),
    candidates (M, 16, 20), rewards (M,), original (1, 16, 20)}}``. Modulation does not track, so the
    motions are cached under ``cache`` (keyed by the models' weights and the config) and reused."""
    from bisail.eval.bench_modulation import BenchSetup, unit_inputs
    from bisail.modulation import adapt
    from bisail.reasoning.rewards import objective_reward
    from bisail.session import task_config

    setup = BenchSetup(task, prior, policy, ("bmm",), tuple(task.variations), 1, config or task_config(task))
    out: dict[str, dict[str, torch.Tensor]] = {}
    for var in task.variations:
        path = cache / setup.key() / f"{var}-{seed}.json" if cache is not None else None
        found = read_data(path, "cached adaptation", "json", CACHE_BYTES) if path and path.is_file() else None
        if isinstance(found, dict) and set(found) == set(_ADAPTATION):  # else (an older or foreign file): redo it
            out[var] = {k: torch.tensor(found[k], dtype=torch.float32) for k in _ADAPTATION}
            continue
        _, objective, scene, original = unit_inputs(setup, var, seed)
        a = adapt(prior, policy, objective_reward(objective, scene), scene, config=setup.base,
                  observation=task.observation(scene),
                  original=original, seed=seed)  # fmt: skip
        out[var] = {"motion": a.motion.float(), "candidates": a.candidates.float(),
                    "rewards": a.candidate_rewards.float(), "original": original.float()}  # fmt: skip
        if path is not None:
            write_atomic(path, json.dumps({k: v.tolist() for k, v in out[var].items()}), "--work")
    return out


def adapted_unit(gate: SafetyGate, task: KitchenTask, scene: Scene, motions: dict[str, torch.Tensor]) -> dict[str, Any]:
    """The gate on one adaptation, as ``bisail adapt`` runs it (``session.select``): what is executed
    and the adapted motion's verdict (its fastest joint as a share of that joint's velocity limit)."""
    from bisail.session import select

    sel = select(gate, task, scene, motions["motion"], motions["candidates"], motions["rewards"], motions["original"])
    return {"source": sel.source.split()[0], "adapted_ok": sel.adapted.ok, "failed": list(sel.adapted.failed),
            "verdict": sel.adapted.line(), "candidates_passed": sel.passed, "candidates": sel.candidates,
            "peak_velocity": sel.adapted.peaks.get("velocity", float("nan"))}  # fmt: skip


def run_adapted(tasks: tuple[str, ...], seeds: int, prior: Any, policies: Path, cache: Path | None = None,
                config: SafetyConfig | None = None,
                on_progress: Callable[[int, int], None] | None = None) -> dict[str, Any]:  # fmt: skip
    """The gate on BMM's adapted motions of every annotated objective of ``tasks`` at seeds
    ``0..seeds-1`` (a ``MotionPrior``, each task's policy under ``policies`` when present):
    ``{"rows": {task or "all": {metric: value}}, "units": [...]}``; a failing check's count is
    ``failed_<check>`` (of the adapted motions)."""
    from bisail.diffusion.policy import load_task_policy

    gate = SafetyGate(config or SafetyConfig())
    units: list[dict[str, Any]] = []
    for done, name in enumerate(tasks, 1):
        task = get_task(name)
        where = policy_folder(name, task.embodiment, policies)
        policy = load_task_policy(where) if (where / "config.json").is_file() else None
        for seed in range(seeds):
            for var, motions in adaptations(task, prior, policy, seed, cache).items():
                units.append({"task": name, "variation": var, "seed": seed,
                              **adapted_unit(gate, task, task.scene(seed, var), motions)})  # fmt: skip
        if on_progress is not None:
            on_progress(done, len(tasks))
    rows = {name: _adapted_row([u for u in units if u["task"] == name]) for name in tasks}
    rows["all"] = _adapted_row(units)
    return {"rows": rows, "units": units, "tasks": list(tasks), "seeds": seeds,
            "config": asdict(gate.config)}  # fmt: skip


def _adapted_row(units: list[dict[str, Any]]) -> dict[str, float]:
    n = len(units)
    row = {"objectives": float(n), "adapted_passed": float(sum(u["adapted_ok"] for u in units))}
    row["adapted_passed_pct"] = 100.0 * row["adapted_passed"] / max(n, 1)
    for source in ("adapted", "candidate", "original", "none"):
        row[f"executed_{source}"] = float(sum(u["source"] == source for u in units))
    row["candidates_passed_pct"] = 100.0 * sum(u["candidates_passed"] for u in units) / max(
        sum(u["candidates"] for u in units), 1)  # fmt: skip
    peaks = sorted(u["peak_velocity"] for u in units if np.isfinite(u["peak_velocity"]))
    row["median_peak_velocity_pct"] = 100.0 * float(np.median(peaks)) if peaks else 0.0
    row["max_peak_velocity_pct"] = 100.0 * peaks[-1] if peaks else 0.0
    for check in ("velocity", "acceleration", "self_collision", "inter_arm_collision", "environment_collision",
                  "workspace", "tracking", "joint_limits"):  # fmt: skip
        row[f"failed_{check}"] = float(sum(check in u["failed"] for u in units))
    for group, checks in (("rates", {"velocity", "acceleration"}),
                          ("contact", {"self_collision", "inter_arm_collision", "environment_collision"})):  # fmt: skip
        row[f"failed_{group}"] = float(sum(bool(checks & set(u["failed"])) for u in units))
    return row
