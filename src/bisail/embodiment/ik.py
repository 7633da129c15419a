"""Batched damped-least-squares inverse kinematics on MuJoCo Jacobians, with joint limits.

Each arm is its own kinematic chain, so the two arms are solved independently. One solve iterates
``dq = J^T (J J^T + lambda^2 I)^-1 e`` (Levenberg-Marquardt damping ``lambda^2 = l0 + l1 |e|^2``),
clamps the step and then the joints to their limits, and stops when the position and rotation
errors are within tolerance. A start that stalls is replaced by a random configuration within
limits, up to ``restarts`` times, from a seeded generator (same seed, same answer).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import mujoco
import numpy as np

if TYPE_CHECKING:
    from bisail.embodiment.dualarm import DualArm


@dataclass(frozen=True)
class IKSettings:
    """Tolerances and effort of one IK solve (defaults reach 0.1 mm / 1 mrad)."""

    pos_tol: float = 1e-4  # m
    rot_tol: float = 1e-3  # rad
    max_iters: int = 150
    restarts: int = 40
    stall_window: int = 15  # restart when the error fell by less than 10% over this many iterations
    kick: float = 0.5  # std (rad) of the perturbation of the best point on alternate restarts
    damping: float = 1e-4  # lambda^2 floor
    damping_scale: float = 0.05  # lambda^2 grows with the squared error
    max_step: float = 0.4  # rad (or m) per iteration, per joint
    rot_weight: float = 0.5  # metres per radian when mixing errors in one vector


@dataclass(frozen=True)
class IKResult:
    """Joint solution ``q (B, nq)``, per-arm ``success (B, 2)``, residuals ``pos_error``, ``rot_error``
    (B, 2) in m and rad, and the total iterations spent per target ``(B,)``."""

    q: np.ndarray
    success: np.ndarray
    pos_error: np.ndarray
    rot_error: np.ndarray
    iterations: np.ndarray

    @property
    def solved(self) -> np.ndarray:
        """``(B,)``: both arms reached their targets."""
        return self.success.all(axis=1)


def rotation_error(target_rot: np.ndarray, rot: np.ndarray) -> np.ndarray:
    """World-frame rotation vector ``(3,)`` taking ``rot`` to ``target_rot`` (angle in [0, pi])."""
    q_t, q_c, q_inv, q_err, w = np.empty(4), np.empty(4), np.empty(4), np.empty(4), np.empty(3)
    mujoco.mju_mat2Quat(q_t, target_rot.reshape(9))
    mujoco.mju_mat2Quat(q_c, rot.reshape(9))
    mujoco.mju_negQuat(q_inv, q_c)
    mujoco.mju_mulQuat(q_err, q_t, q_inv)
    mujoco.mju_quat2Vel(w, q_err, 1.0)
    return w


def _limited_step(
    jac: np.ndarray, err: np.ndarray, q: np.ndarray, lower: np.ndarray, upper: np.ndarray, lam2: float
) -> np.ndarray:
    """Damped least-squares step ``(n,)`` that leaves out joints pushing against a limit they sit on
    (an active set), so the other joints take up the motion instead of the step being clipped away."""
    free = np.ones(len(q), dtype=bool)
    dq = np.zeros(len(q))
    for _ in range(len(q)):
        j = jac[:, free]
        dq[:] = 0.0
        dq[free] = j.T @ np.linalg.solve(j @ j.T + lam2 * np.eye(len(err)), err)
        blocked = free & (((q <= lower + 1e-9) & (dq < 0)) | ((q >= upper - 1e-9) & (dq > 0)))
        if not blocked.any():
            break
        free &= ~blocked
        if not free.any():
            break
    return dq


def _solve_arm(
    robot: DualArm,
    side: int,
    p_t: np.ndarray,
    r_t: np.ndarray,
    q_start: np.ndarray,
    s: IKSettings,
    rng: np.random.Generator,
) -> tuple[np.ndarray, bool, float, float, int]:
    arm, data = robot.arms[side], robot.data
    best: tuple[float, np.ndarray, float, float] | None = None
    spent = 0
    q = np.clip(q_start, arm.lower, arm.upper)
    for attempt in range(s.restarts + 1):
        if attempt:
            # Alternate between a fresh random start and a kick from the best point so far.
            q = rng.uniform(arm.lower, arm.upper)
            if attempt % 2 == 0 and best is not None:
                q = np.clip(best[1] + rng.normal(0.0, s.kick, len(q)), arm.lower, arm.upper)
        window_start = np.inf
        for it in range(s.max_iters):
            spent += 1
            data.qpos[arm.qpos_idx] = q
            mujoco.mj_kinematics(robot.model, data)
            e_pos = p_t - data.site_xpos[arm.site_id]
            e_rot = rotation_error(r_t, data.site_xmat[arm.site_id])
            pos_err, rot_err = float(np.linalg.norm(e_pos)), float(np.linalg.norm(e_rot))
            score = pos_err + s.rot_weight * rot_err
            if best is None or score < best[0]:
                best = (score, q.copy(), pos_err, rot_err)
            if pos_err <= s.pos_tol and rot_err <= s.rot_tol:
                return q, True, pos_err, rot_err, spent
            if it % s.stall_window == 0:
                if score > 0.9 * window_start:
                    break  # stalled in a local minimum: restart
                window_start = score
            jac = robot.arm_jacobian(side)
            jac[3:] *= s.rot_weight
            err = np.concatenate([e_pos, s.rot_weight * e_rot])
            dq = _limited_step(jac, err, q, arm.lower, arm.upper, s.damping + s.damping_scale * float(err @ err))
            dq *= min(1.0, s.max_step / max(float(np.abs(dq).max()), 1e-12))
            q = np.clip(q + dq, arm.lower, arm.upper)
    assert best is not None
    return best[1], False, best[2], best[3], spent


def solve_ik(
    robot: DualArm, target_pos: np.ndarray, target_rot: np.ndarray, q0: np.ndarray, s: IKSettings, seed: int
) -> IKResult:
    """Solve a batch: ``target_pos (B, 2, 3)``, ``target_rot (B, 2, 3, 3)``, ``q0 (B, nq)``."""
    batch = len(target_pos)
    q = np.array(q0, dtype=np.float64, copy=True)
    success = np.zeros((batch, 2), dtype=bool)
    pos_error, rot_error = np.zeros((batch, 2)), np.zeros((batch, 2))
    iterations = np.zeros(batch, dtype=int)
    rng = np.random.default_rng(seed)
    for b in range(batch):
        robot.set_state(q[b])
        halves = list(robot.split(q[b]))
        for side in range(2):
            halves[side], success[b, side], pos_error[b, side], rot_error[b, side], n = _solve_arm(
                robot, side, target_pos[b, side], target_rot[b, side], halves[side], s, rng
            )
            iterations[b] += n
        q[b] = np.concatenate(halves)
    return IKResult(q, success, pos_error, rot_error, iterations)
