"""Batched damped-least-squares inverse kinematics with joint limits, on ``ArmChain`` kinematics.

Each arm is its own kinematic chain, so the two arms are solved independently, every target of a
batch at once. One iteration takes ``dq = J^T (J J^T + lambda^2 I)^-1 e`` (Levenberg-Marquardt damping
``lambda^2 = l0 + l1 |e|^2``); joints that push against a limit they sit on are left out of the step
(an active set) so the others take up the motion; the step is clamped, then the joints. A problem
whose error falls by less than 10% over a window restarts, alternately from a random configuration
within limits and from a kick around its best point so far, up to ``restarts`` times; the generator
is seeded, so the same inputs give the same answer.

With ``continuous`` (tracking a path state by state, ``tasks.execution.track``) a solution must be
reachable from ``q0`` without jumping to another IK branch: every joint stays within
``max_joint_step`` of ``q0`` (a trust region intersected with the limits), restarts kick around
``q0`` and the best point instead of drawing uniformly, and where no solution in that region
reaches the target the closest one is returned unsolved, so its residual says so. A uniform restart
otherwise lands on whichever branch it finds: the forearm roll 2*pi away, or the wrist flipped by pi.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bisail.embodiment.chain import ArmChain


@dataclass(frozen=True)
class IKSettings:
    """Tolerances and effort of one IK solve (defaults reach 0.1 mm / 1 mrad)."""

    pos_tol: float = 1e-4  # m
    rot_tol: float = 1e-3  # rad
    max_iters: int = 150  # per attempt
    restarts: int = 40
    stall_window: int = 15  # restart when the error fell by less than 10% over this many iterations
    kick: float = 0.5  # std (rad) of the perturbation of the best point on alternate restarts
    damping: float = 1e-4  # lambda^2 floor
    damping_scale: float = 0.05  # lambda^2 grows with the squared error
    max_step: float = 0.4  # rad (or m) per iteration, per joint
    rot_weight: float = 0.5  # metres per radian when mixing errors in one vector
    continuous: bool = False  # stay on q0's branch: joints within max_joint_step of q0, restarts around q0
    max_joint_step: float = 0.5  # rad, with continuous: how far any joint may move from q0


@dataclass(frozen=True)
class IKResult:
    """Joint solution ``q (B, nq)``, per-arm ``success (B, 2)``, residuals ``pos_error``, ``rot_error``
    (B, 2) in m and rad, and the iterations spent per target over both arms ``(B,)``."""

    q: np.ndarray
    success: np.ndarray
    pos_error: np.ndarray
    rot_error: np.ndarray
    iterations: np.ndarray

    @property
    def solved(self) -> np.ndarray:
        """``(B,)``: both arms reached their targets."""
        return np.asarray(self.success.all(axis=1))


@dataclass(frozen=True)
class ArmIKResult:
    """One arm's solutions: ``q (B, n)``, ``success (B,)``, ``pos_error``, ``rot_error``, ``iterations``."""

    q: np.ndarray
    success: np.ndarray
    pos_error: np.ndarray
    rot_error: np.ndarray
    iterations: np.ndarray


def rotation_vector(rot: np.ndarray) -> np.ndarray:
    """Rotation matrices ``(B, 3, 3)`` -> rotation vectors ``(B, 3)`` with norm in ``[0, pi]``.

    The IK's orientation error, once per iteration: scipy's ``Rotation.from_matrix(...).as_rotvec()``
    gives the same vectors (to rounding; tested) but checks and promotes its input on every call,
    which cost as much as the rest of an iteration at tracking's batch sizes. The angle is
    ``atan2(sin, cos)`` of the skew part's norm and the trace, so it is exact near 0; past 120 degrees
    the skew part loses the axis, and those rows (rare: far from the target) go through the project's
    own log map, ``core.rotations.so3_log`` (Shepperd's quaternion; torch, imported only then). Unlike
    scipy it does not orthogonalise first: a matrix off SO(3) by ``e`` (float32 rounding, 1e-7) gives a
    vector off by about ``e``, far below the IK's tolerances. Targets are checked finite by ``DualArm.ik``.
    """
    m = rot.reshape(-1, 9)
    v = 0.5 * np.stack([m[:, 7] - m[:, 5], m[:, 2] - m[:, 6], m[:, 3] - m[:, 1]], -1)  # sin(angle) * axis
    cos = 0.5 * (m[:, 0] + m[:, 4] + m[:, 8] - 1.0)
    sin = np.sqrt((v * v).sum(-1))
    small = sin < 1e-6  # angle / sin(angle) near 0: its series (cos ~ 1 there)
    out = np.where(small, 1.0 + sin * sin / 6.0, np.arctan2(sin, cos) / np.where(small, 1.0, sin))[:, None] * v
    wide = cos < -0.5
    if wide.any():
        import torch

        from bisail.core.rotations import so3_log

        out[wide] = so3_log(torch.as_tensor(m[wide].reshape(-1, 3, 3))).numpy()
    return out


def _limited_step(
    jac: np.ndarray, err: np.ndarray, q: np.ndarray, lower: np.ndarray, upper: np.ndarray, lam2: np.ndarray
) -> np.ndarray:
    """Damped least-squares steps ``(b, n)`` for ``jac (b, 6, n)``, ``err (b, 6)``, leaving out joints
    that push against a limit (``lower``, ``upper`` ``(b, n)``) they sit on."""
    eye = np.eye(jac.shape[1])
    # every joint free: the whole batch at once (most iterations end here)
    y = np.linalg.solve(jac @ jac.swapaxes(1, 2) + lam2[:, None, None] * eye, err[:, :, None])
    dq = (jac.swapaxes(1, 2) @ y)[..., 0]
    blocked = ((q <= lower + 1e-9) & (dq < 0)) | ((q >= upper - 1e-9) & (dq > 0))
    rows = np.flatnonzero(blocked.any(axis=1))  # rows whose step is recomputed without their blocked joints
    free = ~blocked
    for _ in range(q.shape[1] - 1):
        if not len(rows):
            break
        j = jac[rows] * free[rows, None, :]
        y = np.linalg.solve(j @ j.swapaxes(1, 2) + lam2[rows, None, None] * eye, err[rows, :, None])
        dq[rows] = (j.swapaxes(1, 2) @ y)[..., 0]
        qr, dr = q[rows], dq[rows]
        lo, hi = lower[rows], upper[rows]
        blocked = free[rows] & (((qr <= lo + 1e-9) & (dr < 0)) | ((qr >= hi - 1e-9) & (dr > 0)))
        again = blocked.any(axis=1)
        free[rows[again]] &= ~blocked[again]
        rows = rows[again]
    return dq


def solve_arm(
    chain: ArmChain,
    lower: np.ndarray,
    upper: np.ndarray,
    target_pos: np.ndarray,
    target_rot: np.ndarray,
    q0: np.ndarray,
    s: IKSettings,
    rng: np.random.Generator,
) -> ArmIKResult:
    """Solve ``B`` targets of one arm: ``target_pos (B, 3)``, ``target_rot (B, 3, 3)``, ``q0 (B, n)``."""
    batch, n = q0.shape
    q = np.clip(np.asarray(q0, dtype=np.float64), lower, upper)
    start = q.copy()
    lower, upper = np.broadcast_to(lower, (batch, n)), np.broadcast_to(upper, (batch, n))  # per problem
    if s.continuous:  # the trust region around q0 bounds every iterate and restart
        lower = np.maximum(lower, start - s.max_joint_step)
        upper = np.minimum(upper, start + s.max_joint_step)
    best_q, best_score = q.copy(), np.full(batch, np.inf)
    best_pos, best_rot = np.full(batch, np.inf), np.full(batch, np.inf)
    success = np.zeros(batch, dtype=bool)
    active = np.ones(batch, dtype=bool)
    attempts = np.zeros(batch, dtype=int)
    in_attempt = np.zeros(batch, dtype=int)
    window_start = np.full(batch, np.inf)
    iterations = np.zeros(batch, dtype=int)
    while active.any():
        idx = np.flatnonzero(active)
        pos, rot, jac = chain.fk_jacobian(q[idx])
        e_pos = target_pos[idx] - pos
        e_rot = rotation_vector(target_rot[idx] @ rot.swapaxes(1, 2))
        pos_err, rot_err = np.linalg.norm(e_pos, axis=1), np.linalg.norm(e_rot, axis=1)
        score = pos_err + s.rot_weight * rot_err
        better = score < best_score[idx]
        best_score[idx[better]], best_q[idx[better]] = score[better], q[idx[better]]
        best_pos[idx[better]], best_rot[idx[better]] = pos_err[better], rot_err[better]
        iterations[idx] += 1
        in_attempt[idx] += 1
        done = (pos_err <= s.pos_tol) & (rot_err <= s.rot_tol)
        success[idx[done]] = True
        best_pos[idx[done]], best_rot[idx[done]] = pos_err[done], rot_err[done]  # residuals of the returned q
        at_window = in_attempt[idx] % s.stall_window == 0
        stalled = at_window & (score > 0.9 * window_start[idx])
        window_start[idx[at_window]] = score[at_window]
        restart = ~done & (stalled | (in_attempt[idx] >= s.max_iters))
        active[idx[done]] = False
        for i in idx[restart]:
            attempts[i] += 1
            if attempts[i] > s.restarts:
                active[i] = False
                continue
            if s.continuous:  # odd attempts kick around q0, even ones around the best point so far
                around = start[i] if attempts[i] % 2 else best_q[i]
                q[i] = np.clip(around + rng.normal(0.0, s.kick, n), lower[i], upper[i])
            else:
                q[i] = rng.uniform(lower[i], upper[i])
                if attempts[i] % 2 == 0:
                    q[i] = np.clip(best_q[i] + rng.normal(0.0, s.kick, n), lower[i], upper[i])
            in_attempt[i], window_start[i] = 0, np.inf
        step = ~done & ~restart
        if step.any():
            rows = idx[step]
            j = jac[step].copy()
            j[:, 3:] *= s.rot_weight
            err = np.concatenate([e_pos[step], s.rot_weight * e_rot[step]], axis=1)
            lam2 = s.damping + s.damping_scale * (err * err).sum(axis=1)
            dq = _limited_step(j, err, q[rows], lower[rows], upper[rows], lam2)
            dq *= np.minimum(1.0, s.max_step / np.maximum(np.abs(dq).max(axis=1), 1e-12))[:, None]
            q[rows] = np.clip(q[rows] + dq, lower[rows], upper[rows])
    q_out = np.where(success[:, None], q, best_q)
    return ArmIKResult(q_out, success, best_pos, best_rot, iterations)
