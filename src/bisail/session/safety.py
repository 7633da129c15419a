"""The safety gate: every motion is checked, as it will be executed, before it is executed.

"As it will be executed" is the densified, IK-tracked joint trajectory (``tasks.execution.track``:
``(16 - 1) * substeps + 1`` states), timed uniformly over ``SafetyConfig.duration`` seconds and at
rest before its first state and after its last (a robot starts and ends a motion standing still).
On it the gate checks, in this order (``CHECKS``):

- ``finite``: the motion decodes (no NaN or infinity, rot6d channels not degenerate);
- ``joint_limits``: every state within the joint ranges (the model's, narrowed by the robot
  description's ``min_position`` / ``max_position``);
- ``velocity``: ``|q[k+1] - q[k]| / dt`` within ``max_velocity`` (the streamed path's speed);
- ``acceleration``: ``|q[k+1] - 2 q[k] + q[k-1]| / dt^2`` within ``max_acceleration``;
- ``self_collision``, ``inter_arm_collision``, ``environment_collision``: MuJoCo's penetrating
  contacts at every state in the task's scene model, where the task's intended contacts (the sponge
  on the plate, the second hand on the pot's handle) are excluded pairs and so never reported;
- ``workspace``: both end effectors inside the robot description's workspace box;
- ``tracking``: the achieved end-effector pose within ``max_position_error`` / ``max_rotation_error``
  of the commanded one (an unreachable or badly tracked target).

The result is a ``Verdict`` per motion: pass or fail, and for each failed check where it first failed
(state, time, motion step, joint or bodies, value against limit). ``select`` picks what a round may
execute: the adapted motion if it passes, else the best passing candidate of the final population,
else the original, else nothing. Everything here is numpy, float64.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
import torch

from bisail.core.errors import ConfigError, ShapeError
from bisail.core.motion import HORIZON, MOTION_DIM, valid_rotations
from bisail.embodiment import DualArm
from bisail.embodiment.build import SIDES
from bisail.embodiment.describe import table_box
from bisail.tasks.execution import Execution, absolute_poses, densify, track
from bisail.tasks.scene import Scene

CHECKS = (
    "finite",
    "joint_limits",
    "velocity",
    "acceleration",
    "self_collision",
    "inter_arm_collision",
    "environment_collision",
    "workspace",
    "tracking",
)
_CONTACT_CHECK = {"self": "self_collision", "inter_arm": "inter_arm_collision", "environment": "environment_collision"}
WORKSPACE_HEIGHT = 1.0  # m above the table top, the default workspace box's ceiling for a robot without one


@dataclass(frozen=True)
class SafetyConfig:
    """How strictly motions are checked. ``duration``: seconds the whole motion (16 steps) takes;
    ``velocity_scale`` / ``acceleration_scale``: the share of the robot's limits allowed;
    ``max_position_error`` (m) / ``max_rotation_error`` (rad): IK tracking tolerances (the task
    predicate's 1 cm); ``tolerance``: slack on joint limits and the workspace box (rad, m)."""

    duration: float = 12.0
    velocity_scale: float = 1.0
    acceleration_scale: float = 1.0
    max_position_error: float = 0.01
    max_rotation_error: float = 0.05
    tolerance: float = 1e-6

    def __post_init__(self) -> None:
        for name in ("duration", "velocity_scale", "acceleration_scale", "max_position_error", "max_rotation_error"):
            value = getattr(self, name)
            if not np.isfinite(value) or value <= 0:
                raise ConfigError(f"safety {name}: expected a finite number > 0, got {value}")
        if not np.isfinite(self.tolerance) or self.tolerance < 0:
            raise ConfigError(f"safety tolerance: expected a finite number >= 0, got {self.tolerance}")


@dataclass(frozen=True)
class Limits:
    """What a robot is held to, per joint ``(nq,)``: ``lower`` / ``upper`` (rad), ``velocity`` (rad/s),
    ``acceleration`` (rad/s^2); ``workspace (2, 3)`` [min, max] corners (m, world frame)."""

    joint_names: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    workspace: np.ndarray

    @classmethod
    def of(cls, robot: DualArm) -> Limits:
        """The limits of ``robot``'s description; a description without rate limits is refused (the
        gate does not guess how fast a robot may move)."""
        parts: dict[str, list[np.ndarray]] = {k: [] for k in ("lower", "upper", "velocity", "acceleration")}
        for side, arm in zip(SIDES, robot.arms, strict=True):
            spec = robot.spec.arms[side]
            for key in ("max_velocity", "max_acceleration"):
                if getattr(spec, key) is None:
                    where = f"{robot.spec.source}: " if robot.spec.source is not None else ""
                    raise ConfigError(
                        f"{where}robot '{robot.name}': arms.{side}.{key} is not given; the safety gate needs "
                        f"one value per joint ({'rad/s' if key == 'max_velocity' else 'rad/s^2'}, from the maker's "
                        "data sheet)"
                    )
            lo = arm.lower if spec.min_position is None else np.maximum(arm.lower, spec.min_position)
            hi = arm.upper if spec.max_position is None else np.minimum(arm.upper, spec.max_position)
            parts["lower"].append(lo)
            parts["upper"].append(hi)
            parts["velocity"].append(np.asarray(spec.max_velocity, dtype=np.float64))
            parts["acceleration"].append(np.asarray(spec.max_acceleration, dtype=np.float64))
        lower, upper, velocity, acceleration = (np.concatenate(parts[k]) for k in parts)
        return cls(tuple(robot.joint_names), lower, upper, velocity, acceleration, workspace=_workspace(robot))

    def to_dict(self) -> dict[str, Any]:
        return {
            "joint_names": list(self.joint_names),
            "lower_rad": self.lower.tolist(),
            "upper_rad": self.upper.tolist(),
            "max_velocity_rad_s": self.velocity.tolist(),
            "max_acceleration_rad_s2": self.acceleration.tolist(),
            "workspace_m": {"min": self.workspace[0].tolist(), "max": self.workspace[1].tolist()},
        }


def _workspace(robot: DualArm) -> np.ndarray:
    if robot.spec.workspace is not None:
        return np.array([robot.spec.workspace.min, robot.spec.workspace.max], dtype=np.float64)
    table = table_box(robot)
    if table is None:
        raise ConfigError(
            f"robot '{robot.name}': no workspace box and no table to derive one from; add "
            "'workspace: {min: [x, y, z], max: [x, y, z]}' (m, world frame) to its description"
        )
    return np.array([[*table[0, :2], table[1, 2]], [*table[1, :2], table[1, 2] + WORKSPACE_HEIGHT]])


@dataclass
class JointTrajectory:
    """One motion as executed: ``q (T, nq)`` (rad) and grippers ``grip (T, 2)`` (0 closed, 1 open) at
    ``T`` states ``duration`` seconds apart in all (``times``), ``substeps`` states per motion step.
    Optionally the commanded end-effector poses ``target_pos (T, 2, 3)`` / ``target_rot (T, 2, 3, 3)``
    and the contacts already found at each state (``(state, kind, body1, body2, depth)``)."""

    q: np.ndarray
    grip: np.ndarray
    duration: float
    substeps: int = 1
    target_pos: np.ndarray | None = None
    target_rot: np.ndarray | None = None
    contacts: list[tuple[int, str, str, str, float]] | None = None

    @property
    def states(self) -> int:
        return len(self.q)

    @property
    def dt(self) -> float:
        return self.duration / max(self.states - 1, 1)

    @property
    def times(self) -> np.ndarray:
        """``(T,)`` seconds from the motion's start."""
        return np.arange(self.states) * self.dt

    def rates(self) -> tuple[np.ndarray, np.ndarray]:
        """Joint velocities and accelerations ``(T, nq)`` at the states (central differences, at
        rest before the first state and after the last): what ``export`` writes."""
        padded = np.concatenate([self.q[:1], self.q, self.q[-1:]])
        qd = (padded[2:] - padded[:-2]) / (2 * self.dt)
        qdd = (padded[2:] - 2 * padded[1:-1] + padded[:-2]) / self.dt**2
        return qd, qdd


@dataclass(frozen=True)
class Violation:
    """Where a check first failed: the ``state`` index (of the densified trajectory), its ``time``
    (s) and ``step`` (in motion steps, 0..15: state / substeps), the ``joint`` or the two ``bodies``,
    and the ``value`` against its ``limit`` in ``unit``."""

    check: str
    state: int
    time: float
    step: float
    value: float
    limit: float
    unit: str
    joint: str | None = None
    bodies: tuple[str, str] | None = None
    count: int = 1  # states at which this check fails
    pairs: tuple[tuple[str, str], ...] = ()  # a collision check's every body pair in contact (first: ``bodies``)

    def describe(self) -> str:
        what = f" {self.joint}" if self.joint else f" {self.bodies[0]} - {self.bodies[1]}" if self.bodies else ""
        if self.check == "finite":
            return f"finite: {self.unit}"
        return (
            f"{self.check}{what} at state {self.state} (t {self.time:.2f} s, step {self.step:.2f}): "
            f"{self.value:.4g} {self.unit} against {self.limit:.4g}"
            + (f" ({self.count} states)" if self.count > 1 else "")
            + (f"; also {', '.join(f'{a} - {b}' for a, b in self.pairs[1:4])}" if len(self.pairs) > 1 else "")
        )


@dataclass(frozen=True)
class Verdict:
    """The gate's answer for one motion: ``ok`` when no check failed; ``violations``, one per failed
    check (in ``CHECKS`` order, each where it first failed); ``peaks``: the largest share of its limit
    each rate check used (1 = at the limit); ``min_duration``: the shortest duration (s) at which the
    velocity and acceleration limits would hold."""

    violations: tuple[Violation, ...] = ()
    peaks: dict[str, float] = field(default_factory=dict)
    duration: float = 0.0
    min_duration: float | None = None

    @property
    def ok(self) -> bool:
        return not self.violations

    @property
    def failed(self) -> tuple[str, ...]:
        return tuple(v.check for v in self.violations)

    def line(self) -> str:
        """One line for a round's output."""
        if self.ok:
            peaks = ", ".join(f"{k} {100 * v:.0f}%" for k, v in self.peaks.items())
            return f"safety: pass ({self.duration:g} s; peak {peaks} of the limits)"
        text = "; ".join(v.describe() for v in self.violations)
        hint = ""
        if self.min_duration is not None and {"velocity", "acceleration"} & set(self.failed):
            hint = f" (rates within the limits at >= {self.min_duration:.1f} s)"
        return f"safety: FAIL {text}{hint}"

    def to_dict(self) -> dict[str, Any]:
        return {
            "ok": self.ok,
            "failed": list(self.failed),
            "violations": [asdict(v) for v in self.violations],
            "peaks": dict(self.peaks),
            "duration_s": self.duration,
            "min_duration_s": self.min_duration,
        }


class SafetyGate:
    """Checks motions before they are executed (see the module docstring)."""

    def __init__(self, config: SafetyConfig | None = None) -> None:
        self.config = config or SafetyConfig()

    # -- motions in a task scene -------------------------------------------------------------------

    def check_motions(
        self, task: Any, motion: torch.Tensor, scene: Scene
    ) -> tuple[list[Verdict], list[JointTrajectory | None]]:
        """Check relative motions ``(B, 16, 20)`` in ``task``'s ``scene``: each is tracked as
        ``task.execute`` tracks it, then checked. Returns a verdict per motion and its trajectory
        (None for a motion that does not decode)."""
        verdicts, trajectories, _ = self.check_tracked(task, motion, scene)
        return verdicts, trajectories

    def check_tracked(
        self, task: Any, motion: torch.Tensor, scene: Scene
    ) -> tuple[list[Verdict], list[JointTrajectory | None], Execution | None]:
        """``check_motions``, and the IK tracking it checked: the ``Execution`` of the whole batch, which
        ``task.execute(motion, scene, tracked=...)`` reuses (None when a motion did not decode)."""
        if motion.ndim != 3 or motion.shape[1:] != (HORIZON, MOTION_DIM):
            raise ShapeError(f"motion: expected (B, {HORIZON}, {MOTION_DIM}), got {tuple(motion.shape)}")
        robot = task.robot_for(scene)
        finite = torch.isfinite(motion).all(dim=(1, 2))
        good = finite.clone()
        if finite.any():
            good[finite] = valid_rotations(motion[finite])
        verdicts: list[Verdict | None] = [
            None if g else _undecodable(m) for g, m in zip(good.tolist(), motion, strict=True)
        ]
        trajectories: list[JointTrajectory | None] = [None] * len(motion)
        index = torch.nonzero(good).flatten().tolist()
        execution = None
        if index:
            execution = track(robot, motion[index], scene)
            trajs = from_execution(execution, motion[index], scene, self.config.duration)
            for i, traj in zip(index, trajs, strict=True):
                verdicts[i], trajectories[i] = self.check(robot, traj), traj
        whole = execution if len(index) == len(motion) else None
        return [v for v in verdicts if v is not None], trajectories, whole

    # -- joint trajectories --------------------------------------------------------------------------

    def check(self, robot: DualArm, traj: JointTrajectory, limits: Limits | None = None) -> Verdict:
        """Check one joint trajectory on ``robot`` (the task's scene model for its collisions)."""
        limits = limits or Limits.of(robot)
        cfg = self.config
        q, grip = np.asarray(traj.q, dtype=np.float64), np.asarray(traj.grip, dtype=np.float64)
        if q.ndim != 2 or q.shape[1] != robot.nq or grip.shape != (len(q), 2) or len(q) < 2:
            raise ShapeError(
                f"joint trajectory: expected q (T, {robot.nq}) and grip (T, 2) with T >= 2, got {q.shape}, {grip.shape}"
            )
        if not (np.isfinite(q).all() and np.isfinite(grip).all()):
            state = int(np.argmax(~np.isfinite(q).all(axis=1) | ~np.isfinite(grip).all(axis=1)))
            text = f"joint state {state} holds NaN or infinite values"
            bad = Violation("finite", state, state * traj.dt, state / traj.substeps, np.nan, 0.0, text)
            return Verdict((bad,), duration=traj.duration)
        place = _Placer(traj, limits.joint_names)
        found: list[Violation] = []
        tol = cfg.tolerance
        # joint limits: the largest excursion beyond either bound
        beyond = np.maximum(limits.lower - tol - q, q - limits.upper - tol)  # (T, nq), > 0 outside
        if (beyond > 0).any():
            found.append(
                place.joint("joint_limits", beyond, q, np.where(q < limits.lower, limits.lower, limits.upper), "rad")
            )
        # velocity and acceleration of the streamed states, at rest before and after
        padded = np.concatenate([q[:1], q, q[-1:]])
        vel = np.diff(padded, axis=0)[1:] / traj.dt  # (T, nq): state k -> k + 1 (the last: 0)
        acc = (padded[2:] - 2 * padded[1:-1] + padded[:-2]) / traj.dt**2  # (T, nq)
        v_lim, a_lim = limits.velocity * cfg.velocity_scale, limits.acceleration * cfg.acceleration_scale
        v_share, a_share = np.abs(vel) / v_lim, np.abs(acc) / a_lim
        for name, share, values, lim, unit in (("velocity", v_share, vel, v_lim, "rad/s"),
                                               ("acceleration", a_share, acc, a_lim, "rad/s^2")):  # fmt: skip
            if (share > 1 + 1e-12).any():
                found.append(place.joint(name, share - 1, np.abs(values), np.broadcast_to(lim, q.shape), unit))
        peaks = {"velocity": float(v_share.max()), "acceleration": float(a_share.max())}
        min_duration = traj.duration * max(peaks["velocity"], np.sqrt(peaks["acceleration"]))
        # collisions: the task's intended contacts are excluded pairs of its scene model
        contacts = traj.contacts if traj.contacts is not None else _contacts(robot, q, grip)
        for kind, check in _CONTACT_CHECK.items():
            hits = [c for c in contacts if c[1] == kind]
            if hits:
                deepest_first = min(hits, key=lambda c: (c[0], -c[4]))
                state = deepest_first[0]
                pairs = tuple(dict.fromkeys([tuple(deepest_first[2:4])] + [(c[2], c[3]) for c in hits]))
                found.append(place.at(check, state, deepest_first[4], 0.0, "m deep", bodies=deepest_first[2:4],
                                      count=len({c[0] for c in hits}), pairs=pairs))  # fmt: skip
        # workspace and tracking, on the achieved end-effector poses
        pos, rot = robot.fk(q)  # (T, 2, 3), (T, 2, 3, 3)
        box = limits.workspace
        out = np.maximum(box[0] - tol - pos, pos - box[1] - tol).max(axis=-1)  # (T, 2) metres outside
        if (out > 0).any():
            state, arm = (int(v) for v in np.unravel_index(int(np.argmax(out > 0)), out.shape))
            n_out = int((out > 0).any(axis=1).sum())
            found.append(place.at("workspace", int(state), float(out[state, arm]), 0.0, "m outside the box",
                                  joint=f"{SIDES[arm]} end effector", count=n_out))  # fmt: skip
        if traj.target_pos is not None and traj.target_rot is not None:
            pos_err = np.linalg.norm(pos - traj.target_pos, axis=-1)  # (T, 2)
            rel = np.swapaxes(traj.target_rot, -1, -2) @ rot
            rot_err = np.arccos(np.clip((np.trace(rel, axis1=-2, axis2=-1) - 1) / 2, -1.0, 1.0))  # (T, 2)
            bad = (pos_err > cfg.max_position_error) | (rot_err > cfg.max_rotation_error)
            if bad.any():
                state, arm = (int(v) for v in np.unravel_index(int(np.argmax(bad)), bad.shape))
                in_pos = pos_err[state, arm] > cfg.max_position_error
                value, limit = (pos_err, cfg.max_position_error) if in_pos else (rot_err, cfg.max_rotation_error)
                unit, n_bad = "m from the target" if in_pos else "rad from the target", int(bad.any(axis=1).sum())
                found.append(place.at("tracking", int(state), float(value[state, arm]), limit, unit,
                                      joint=f"{SIDES[arm]} end effector", count=n_bad))  # fmt: skip
        return Verdict(tuple(found), peaks, traj.duration, float(min_duration))


class _Placer:
    """Builds ``Violation`` s at a state of one trajectory."""

    def __init__(self, traj: JointTrajectory, joint_names: tuple[str, ...]) -> None:
        self.traj, self.names = traj, joint_names

    def at(self, check: str, state: int, value: float, limit: float, unit: str, joint: str | None = None,
           bodies: tuple[str, str] | None = None, count: int = 1, pairs: tuple = ()) -> Violation:  # fmt: skip
        t = self.traj
        return Violation(check, state, state * t.dt, state / t.substeps, float(value), float(limit), unit, joint,
                         None if bodies is None else (str(bodies[0]), str(bodies[1])), count,
                         tuple((str(a), str(b)) for a, b in pairs))  # fmt: skip

    def joint(self, check: str, excess: np.ndarray, values: np.ndarray, limits: np.ndarray, unit: str) -> Violation:
        """The first state where ``excess (T, nq) > 0``, at its worst joint there."""
        rows = (excess > 0).any(axis=1)
        state = int(np.argmax(rows))
        j = int(np.argmax(excess[state]))
        return self.at(
            check, state, values[state, j], limits[state, j], unit, joint=self.names[j], count=int(rows.sum())
        )


def _undecodable(motion: torch.Tensor) -> Verdict:
    if not torch.isfinite(motion).all():
        step, channel = (int(i) for i in torch.nonzero(~torch.isfinite(motion))[0])
        text = f"motion step {step}, channel {channel} is {motion[step, channel].item()} (expected a finite number)"
    else:
        text = "degenerate rotation channels (rot6d columns tiny or parallel)"
        step = 0
    return Verdict((Violation("finite", step, float("nan"), float(step), float("nan"), 0.0, text),))


def _contacts(robot: DualArm, q: np.ndarray, grip: np.ndarray) -> list[tuple[int, str, str, str, float]]:
    states = robot.collisions(q, grip)
    return [(k, c.kind, c.body1, c.body2, c.depth) for k, s in enumerate(states) for c in s.contacts]


def from_execution(execution: Execution, motion: torch.Tensor, scene: Scene, duration: float) -> list[JointTrajectory]:
    """The timed joint trajectories of an ``Execution`` of ``motion (B, 16, 20)`` in ``scene``, with
    the commanded poses (densified as ``track`` densifies them) and the contacts it found."""
    states = execution.q.shape[1]
    substeps = (states - 1) // (HORIZON - 1)
    pos, rot, _ = densify(*absolute_poses(motion, scene), substeps)
    return [
        JointTrajectory(
            execution.q[i], execution.grip[i], duration, substeps, pos[i], rot[i], list(execution.contacts[i])
        )
        for i in range(execution.batch)
    ]


# -- what a round executes -----------------------------------------------------------------------------


@dataclass(frozen=True)
class Selection:
    """What passed the gate for a round: ``motion (1, 16, 20)`` (None: nothing passed), which one it is
    (``source``: ``adapted``, ``candidate <i>`` of the final population, ``original`` or ``none``), its
    verdict and trajectory, the adapted motion's own verdict, and the gate's IK tracking of ``[motion,
    original]`` (``tracked``: what ``task.execute`` of that batch would compute, for it to reuse)."""

    motion: torch.Tensor | None
    source: str
    verdict: Verdict | None
    trajectory: JointTrajectory | None
    adapted: Verdict
    passed: int  # candidates of the final population that passed
    candidates: int
    tracked: Execution | None = field(default=None, repr=False, compare=False)

    def line(self) -> str:
        if self.source == "adapted":
            return self.adapted.line()
        head = self.adapted.line().replace("safety: ", "safety (adapted motion): ", 1)
        if self.motion is None:
            return head + "; no candidate and not the original passes: nothing is executed"
        return head + f"; executing the {self.source} instead ({self.passed}/{self.candidates} candidates pass)"

    def to_dict(self) -> dict[str, Any]:
        return {"source": self.source, "adapted": self.adapted.to_dict(),
                "executed": None if self.verdict is None else self.verdict.to_dict(),
                "candidates_passed": self.passed, "candidates": self.candidates}  # fmt: skip


def select(
    gate: SafetyGate,
    task: Any,
    scene: Scene,
    adapted: torch.Tensor,
    candidates: torch.Tensor,
    candidate_rewards: torch.Tensor,
    original: torch.Tensor,
) -> Selection:
    """Check the ``adapted (1, 16, 20)`` motion, the final population ``candidates (M, 16, 20)`` (with
    ``candidate_rewards (M,)``) and the ``original (1, 16, 20)`` in one batch; return the adapted motion
    if it passes, else the best-rewarded passing candidate, else the original, else nothing. What is
    returned has passed again as ``task.execute`` tracks it, beside the original (``[motion, original]``)."""
    batch = torch.cat([adapted, candidates, original]).float()
    verdicts, _ = gate.check_motions(task, batch, scene)
    m = len(candidates)
    passing = sorted((i for i in range(m) if verdicts[1 + i].ok), key=lambda i: -float(candidate_rewards[i]))
    options = ([(0, "adapted")] if verdicts[0].ok else []) + [(1 + i, f"candidate {i}") for i in passing]
    options += [(len(batch) - 1, "original")] if verdicts[-1].ok else []
    for pick, source in options:
        # confirmed in the batch it is executed in, [motion, original]: the IK's restarts draw from one
        # generator per batch, so another batch may track a motion onto another branch
        pair = torch.cat([batch[pick : pick + 1], original.float()])
        confirmed, trajs, tracked = gate.check_tracked(task, pair, scene)
        if confirmed[0].ok:
            return Selection(batch[pick : pick + 1], source, confirmed[0], trajs[0], verdicts[0], len(passing), m,
                             tracked)  # fmt: skip
    return Selection(None, "none", None, None, verdicts[0], len(passing), m)
