"""``DualArm``: a dual-arm robot in MuJoCo, in bisail's world frame.

World frame (DESIGN.md): x forward, y left, z up, origin midway between the two arm bases on the
table top. A joint vector ``q`` is ``(nq,)`` or ``(B, nq)``: the left arm's joints then the right
arm's (grippers excluded). End-effector poses are ``pos (B, 2, 3)`` and ``rot (B, 2, 3, 3)``, arm 0
left. A gripper value is in ``[0, 1]``: 0 closed, 1 open. Everything here is numpy, float64.
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import mujoco
import numpy as np

from bisail.core.errors import EmbodimentError, ShapeError
from bisail.embodiment.build import SIDES, build_model, ee_site_name, joint_id, prefix
from bisail.embodiment.chain import ArmChain, manipulability
from bisail.embodiment.collisions import CollisionChecker, Collisions
from bisail.embodiment.ik import IKResult, IKSettings, solve_arm
from bisail.embodiment.spec import RobotSpec, Side, load_spec


@dataclass(frozen=True)
class Arm:
    """Indices of one arm in the assembled model."""

    side: Side
    joint_names: list[str]
    qpos_idx: np.ndarray  # (n,) into data.qpos
    dof_idx: np.ndarray  # (n,) into Jacobian columns
    lower: np.ndarray  # (n,)
    upper: np.ndarray  # (n,)
    site_id: int
    root_body: int
    gripper_qpos_idx: np.ndarray  # (g,)
    gripper_open: np.ndarray  # (g,)
    gripper_closed: np.ndarray  # (g,)


class DualArm:
    """A dual-arm robot: kinematics, Jacobians, manipulability, IK and classified collisions."""

    def __init__(self, spec: RobotSpec, extend: Callable[[mujoco.MjSpec], None] | None = None) -> None:
        """``extend(world_spec)`` adds a scene to the robot before compiling (see ``build_model``)."""
        self.spec = spec
        self.name = spec.name
        self.model, self.excluded_pairs = build_model(spec, self._default_qpos, extend)
        self.data = mujoco.MjData(self.model)
        self.arms = tuple(self._arm(side) for side in SIDES)
        self._check_home()
        self.nq = sum(len(a.joint_names) for a in self.arms)
        self._split = len(self.arms[0].joint_names)
        self.collider = CollisionChecker(self.model, self.data, (self.arms[0].root_body, self.arms[1].root_body))
        self.data.qpos[:] = self._default_qpos(self.model)[0]

    @classmethod
    def load(cls, name_or_path: str | Path, extend: Callable[[mujoco.MjSpec], None] | None = None) -> DualArm:
        """A built-in embodiment by name (``aloha``, ``dual_panda``) or a robot description file,
        optionally with a scene added by ``extend``."""
        return cls(load_spec(name_or_path), extend)

    def fork(self) -> DualArm:
        """This robot on the same compiled model with its own ``MjData`` (joint state, mocap poses,
        contacts), so a user of a shared robot changes its state without touching anyone else's."""
        twin = copy.copy(self)
        twin.data = mujoco.MjData(self.model)
        twin.data.qpos[:] = self.data.qpos
        twin.data.mocap_pos[:] = self.data.mocap_pos
        twin.data.mocap_quat[:] = self.data.mocap_quat
        twin.collider = self.collider.on(twin.data)
        return twin

    # -- construction -------------------------------------------------------------------------

    def _joint(self, model: mujoco.MjModel, side: str, name: str) -> int:
        return joint_id(model, self.spec, side, name)

    def _default_qpos(self, model: mujoco.MjModel) -> list[np.ndarray]:
        """Home pose with grippers open and closed (the model's own qpos0 elsewhere)."""
        poses = []
        for grip in ("open", "closed"):
            qpos = model.qpos0.copy()
            for side in SIDES:
                arm = self.spec.arms[side]
                ids = [self._joint(model, side, j) for j in arm.joints]
                home = arm.home if arm.home is not None else [_mid(model, j) for j in ids]
                qpos[[model.jnt_qposadr[j] for j in ids]] = home
                if arm.gripper is not None:
                    gids = [self._joint(model, side, j) for j in arm.gripper.joints]
                    qpos[[model.jnt_qposadr[j] for j in gids]] = getattr(arm.gripper, grip)
            poses.append(qpos)
        return poses

    def _arm(self, side: Side) -> Arm:
        m, arm = self.model, self.spec.arms[side]
        ids = [self._joint(m, side, j) for j in arm.joints]
        ranges = np.array([_range(m, j) for j in ids])
        gids = [self._joint(m, side, j) for j in arm.gripper.joints] if arm.gripper else []
        return Arm(
            side=side,
            joint_names=[prefix(self.spec, side) + j for j in arm.joints],
            qpos_idx=np.array([m.jnt_qposadr[j] for j in ids]),
            dof_idx=np.array([m.jnt_dofadr[j] for j in ids]),
            lower=ranges[:, 0],
            upper=ranges[:, 1],
            site_id=mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, ee_site_name(side)),
            root_body=int(m.body_rootid[m.jnt_bodyid[ids[0]]]),
            gripper_qpos_idx=np.array([m.jnt_qposadr[j] for j in gids], dtype=int),
            gripper_open=np.array(arm.gripper.open if arm.gripper else []),
            gripper_closed=np.array(arm.gripper.closed if arm.gripper else []),
        )

    def _check_home(self) -> None:
        """A home pose outside the joint limits is a wrong description, not a pose to start from."""
        for side, arm in zip(SIDES, self.arms, strict=True):
            home = self.spec.arms[side].home
            if home is None:
                continue
            ids = [self._joint(self.model, side, j) for j in self.spec.arms[side].joints]
            for jid, name, value, lo, hi in zip(ids, arm.joint_names, home, arm.lower, arm.upper, strict=True):
                if self.model.jnt_limited[jid] and not lo - 1e-6 <= value <= hi + 1e-6:
                    where = f"{self.spec.source}: " if self.spec.source is not None else ""
                    raise EmbodimentError(
                        f"{where}robot '{self.name}': {side} home of joint {name!r} is {value:g} rad, "
                        f"outside its limits [{lo:g}, {hi:g}]"
                    )

    # -- joint space --------------------------------------------------------------------------

    @property
    def joint_names(self) -> list[str]:
        return self.arms[0].joint_names + self.arms[1].joint_names

    @property
    def lower(self) -> np.ndarray:
        """Lower joint limits ``(nq,)``."""
        return np.concatenate([a.lower for a in self.arms])

    @property
    def upper(self) -> np.ndarray:
        """Upper joint limits ``(nq,)``."""
        return np.concatenate([a.upper for a in self.arms])

    @cached_property
    def home(self) -> np.ndarray:
        """Home configuration ``(nq,)``."""
        qpos = self._default_qpos(self.model)[0]
        return np.concatenate([qpos[a.qpos_idx] for a in self.arms])

    def split(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(..., nq)`` -> left ``(..., nL)``, right ``(..., nR)``."""
        return q[..., : self._split], q[..., self._split :]

    def random_q(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """Uniform joint configurations within limits, ``(n, nq)``."""
        return rng.uniform(self.lower, self.upper, size=(n, self.nq))

    def within_limits(self, q: np.ndarray, tol: float = 1e-9) -> np.ndarray:
        """``(B, nq)`` -> ``(B,)`` bool."""
        q = self._batch(q)
        return np.asarray(((q >= self.lower - tol) & (q <= self.upper + tol)).all(axis=-1))

    def _batch(self, q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=np.float64)
        q = q[None] if q.ndim == 1 else q
        if q.ndim != 2 or q.shape[1] != self.nq:
            raise ShapeError(f"q: expected shape ({self.nq},) or (B, {self.nq}) for {self.name}, got {q.shape}")
        if not np.isfinite(q).all():
            raise ShapeError("q: contains NaN or infinite values")
        return q

    # -- grippers -----------------------------------------------------------------------------

    def gripper_to_joints(self, side: int, g: float | np.ndarray) -> np.ndarray:
        """Gripper value in [0, 1] (0 closed, 1 open; a scalar or ``(B, 1)``) -> finger joint positions
        of arm ``side``, ``(g,)`` or ``(B, g)``."""
        arm = self.arms[side]
        return arm.gripper_closed + np.clip(g, 0.0, 1.0) * (arm.gripper_open - arm.gripper_closed)

    def joints_to_gripper(self, side: int, fingers: np.ndarray) -> float:
        """Finger joint positions -> gripper value in [0, 1] (least squares over the fingers)."""
        arm = self.arms[side]
        span = arm.gripper_open - arm.gripper_closed
        if span.size == 0:
            return 1.0
        return float(np.clip(np.dot(fingers - arm.gripper_closed, span) / np.dot(span, span), 0.0, 1.0))

    def set_state(self, q: np.ndarray, grip: np.ndarray | None = None) -> None:
        """Write one configuration ``(nq,)`` and optional grippers ``(2,)`` into ``self.data``."""
        for i, (arm, qa) in enumerate(zip(self.arms, self.split(np.asarray(q)), strict=True)):
            self.data.qpos[arm.qpos_idx] = qa
            if grip is not None and arm.gripper_qpos_idx.size:
                self.data.qpos[arm.gripper_qpos_idx] = self.gripper_to_joints(i, grip[i])
        mujoco.mj_kinematics(self.model, self.data)

    # -- kinematics ---------------------------------------------------------------------------

    def ee_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """End-effector poses in the current ``self.data``: ``pos (2, 3)``, ``rot (2, 3, 3)``."""
        pos = np.stack([self.data.site_xpos[a.site_id] for a in self.arms])
        rot = np.stack([self.data.site_xmat[a.site_id].reshape(3, 3) for a in self.arms])
        return pos.copy(), rot.copy()

    def fk(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Joint configurations ``(B, nq)`` -> end-effector ``pos (B, 2, 3)``, ``rot (B, 2, 3, 3)``."""
        q = self._batch(q)
        pos, rot = np.empty((len(q), 2, 3)), np.empty((len(q), 2, 3, 3))
        for b, qb in enumerate(q):
            self.set_state(qb)
            pos[b], rot[b] = self.ee_pose()
        return pos, rot

    def arm_jacobian(self, side: int) -> np.ndarray:
        """Jacobian ``(6, n)`` of arm ``side``'s end-effector in the current state: rows
        ``[linear velocity of the site point; angular velocity]``, both in the world frame."""
        mujoco.mj_comPos(self.model, self.data)
        jacp, jacr = np.zeros((3, self.model.nv)), np.zeros((3, self.model.nv))
        arm = self.arms[side]
        mujoco.mj_jacSite(self.model, self.data, jacp, jacr, arm.site_id)
        return np.vstack([jacp[:, arm.dof_idx], jacr[:, arm.dof_idx]])

    def jacobian(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(B, nq)`` -> per-arm Jacobians ``(B, 6, nL)``, ``(B, 6, nR)`` (see ``arm_jacobian``)."""
        q = self._batch(q)
        out = [np.empty((len(q), 6, len(a.joint_names))) for a in self.arms]
        for b, qb in enumerate(q):
            self.set_state(qb)
            for side in range(2):
                out[side][b] = self.arm_jacobian(side)
        return out[0], out[1]

    def manipulability(self, q: np.ndarray) -> np.ndarray:
        """Yoshikawa's measure ``sqrt(det(J J^T))`` per arm, ``(B, nq)`` -> ``(B, 2)``."""
        return np.stack([manipulability(j) for j in self.jacobian(q)], -1)

    def ik(
        self,
        target_pos: np.ndarray,
        target_rot: np.ndarray,
        q0: np.ndarray | None = None,
        settings: IKSettings | None = None,
        seed: int = 0,
    ) -> IKResult:
        """Joint configurations reaching end-effector targets ``pos (B, 2, 3)``, ``rot (B, 2, 3, 3)``.

        Damped least squares with joint limits and seeded restarts, all targets at once (see
        ``bisail.embodiment.ik``). ``q0 (B, nq)`` defaults to ``home``. ``settings.continuous`` keeps
        each answer on ``q0``'s branch (for tracking a path state by state).
        """
        target_pos = np.asarray(target_pos, dtype=np.float64)
        target_rot = np.asarray(target_rot, dtype=np.float64)
        if target_pos.ndim == 2:
            target_pos, target_rot = target_pos[None], target_rot[None]
        batch = len(target_pos)
        if target_pos.shape != (batch, 2, 3) or target_rot.shape != (batch, 2, 3, 3):
            raise ShapeError(
                f"IK targets: expected (B, 2, 3) and (B, 2, 3, 3), got {target_pos.shape}, {target_rot.shape}"
            )
        if not (np.isfinite(target_pos).all() and np.isfinite(target_rot).all()):
            raise ShapeError("IK targets: contain NaN or infinite values")  # no IK iterates on them to its limits
        q0 = np.broadcast_to(self.home, (batch, self.nq)) if q0 is None else self._batch(q0)
        settings = settings or IKSettings()
        rng = np.random.default_rng(seed)
        arms = [
            solve_arm(self.chains[i], arm.lower, arm.upper, target_pos[:, i], target_rot[:, i], q0_arm, settings, rng)
            for i, (arm, q0_arm) in enumerate(zip(self.arms, self.split(q0), strict=True))
        ]
        return IKResult(
            q=np.concatenate([a.q for a in arms], axis=1),
            success=np.stack([a.success for a in arms], axis=1),
            pos_error=np.stack([a.pos_error for a in arms], axis=1),
            rot_error=np.stack([a.rot_error for a in arms], axis=1),
            iterations=arms[0].iterations + arms[1].iterations,
        )

    @cached_property
    def chains(self) -> tuple[ArmChain, ArmChain]:
        """Batched numpy kinematics of each arm (``ArmChain``), for many states at once."""
        left, right = (
            ArmChain(
                self.model,
                [mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in a.joint_names],
                a.site_id,
            )
            for a in self.arms
        )
        return left, right

    # -- collisions (bisail.embodiment.collisions) ---------------------------------------------

    def collisions(self, q: np.ndarray, grip: np.ndarray | None = None) -> list[Collisions]:
        """Classified penetrating contacts per state, ``q (B, nq)``, ``grip (B, 2)`` (default open)."""
        q = self._batch(q)
        grips = np.ones((len(q), 2)) if grip is None else np.broadcast_to(grip, (len(q), 2))
        out = []
        for qb, gb in zip(q, grips, strict=True):
            self.set_state(qb, gb)
            out.append(self.collider.contacts())
        return out

    def in_collision(self, q: np.ndarray, grip: np.ndarray | None = None, inter_arm: bool = True) -> np.ndarray:
        """``(B, nq)`` -> ``(B,)`` bool: any self, inter-arm or environment penetration (inter-arm
        left out when ``inter_arm`` is False). ``grip (B, 2)`` or ``(2,)``, default open."""
        q = self._batch(q)
        grips = np.ones((len(q), 2)) if grip is None else np.broadcast_to(grip, (len(q), 2))
        qpos = self.full_qpos(q, grips)
        return self.in_collision_qpos(qpos, inter_arm)

    def full_qpos(self, q: np.ndarray, grip: np.ndarray) -> np.ndarray:
        """Arm joints ``(B, nq)`` and grippers ``(B, 2)`` -> full MuJoCo ``qpos (B, model.nq)``."""
        qpos = np.broadcast_to(self.data.qpos, (len(q), self.model.nq)).copy()
        qpos[:, self._arm_qpos_idx] = q
        for side, arm in enumerate(self.arms):
            if arm.gripper_qpos_idx.size:
                qpos[:, arm.gripper_qpos_idx] = self.gripper_to_joints(side, grip[:, side : side + 1])
        return qpos

    def in_collision_qpos(self, qpos: np.ndarray, inter_arm: bool = True, first: bool = False) -> np.ndarray:
        """Full MuJoCo ``qpos (B, model.nq)`` -> ``(B,)`` bool; the hot loop of data generation.
        With ``first``, stop at the first colliding state (later states are reported False)."""
        return self.collider.in_collision_qpos(qpos, inter_arm, first)

    def with_arm(self, side: int, q_arm: np.ndarray, other: np.ndarray | None = None) -> np.ndarray:
        """Full joint vectors ``(B, nq)``: arm ``side`` at ``q_arm (B, n)``, the other arm at ``other``
        (its ``(n',)`` joints; default its home)."""
        halves = list(self.split(self.home))
        if other is not None:
            halves[1 - side] = np.asarray(other)
        halves[side] = q_arm
        batch = len(q_arm)
        return np.concatenate([np.broadcast_to(h, (batch, h.shape[-1])) for h in halves], axis=1)

    @cached_property
    def _arm_qpos_idx(self) -> np.ndarray:
        return np.concatenate([a.qpos_idx for a in self.arms])


def _range(model: mujoco.MjModel, jid: int) -> tuple[float, float]:
    if model.jnt_limited[jid]:
        return float(model.jnt_range[jid, 0]), float(model.jnt_range[jid, 1])
    return -np.pi, np.pi


def _mid(model: mujoco.MjModel, jid: int) -> float:
    lo, hi = _range(model, jid)
    return (lo + hi) / 2
