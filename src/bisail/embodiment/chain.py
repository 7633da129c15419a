"""Batched forward kinematics and Jacobians of one arm, in numpy, read off the compiled MuJoCo model.

MuJoCo evaluates one state per call; data generation and IK need thousands at once. An ``ArmChain``
walks the bodies from the arm's root to its end-effector site once, keeps their fixed transforms and
joint axes, and then evaluates any batch ``q (B, n)`` with vectorised numpy, following MuJoCo's own
``mj_kinematics`` (hinges rotate about their anchor by ``q - qpos0``; slides translate). Tested
against MuJoCo on random configurations.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from bisail.core.errors import EmbodimentError


def _quat_to_mat(quat: np.ndarray) -> np.ndarray:
    mat = np.empty(9)
    mujoco.mju_quat2Mat(mat, np.asarray(quat, dtype=np.float64))
    return mat.reshape(3, 3)


@dataclass(frozen=True)
class _Link:
    """One body on the chain: fixed offset from its parent, then its joints (indices into q, or -1)."""

    pos: np.ndarray  # (3,)
    rot: np.ndarray  # (3, 3)
    joints: tuple[tuple[int, int, np.ndarray, np.ndarray, float], ...]  # (q index, type, axis, anchor, qpos0)


class ArmChain:
    """Kinematics of the chain world -> arm root -> ... -> end-effector site."""

    def __init__(self, model: mujoco.MjModel, joint_ids: list[int], site_id: int) -> None:
        self.n = len(joint_ids)
        q_index = {int(j): k for k, j in enumerate(joint_ids)}
        path = []
        body = int(model.site_bodyid[site_id])
        while body != 0:
            path.append(body)
            body = int(model.body_parentid[body])
        links = []
        seen = set()
        for body in reversed(path):
            joints = []
            for j in range(model.body_jntadr[body], model.body_jntadr[body] + model.body_jntnum[body]):
                jtype = int(model.jnt_type[j])
                if j not in q_index:
                    raise EmbodimentError(
                        f"joint '{model.joint(j).name}' moves the end effector but is not listed among the arm's joints"
                    )
                if jtype not in (mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE):
                    raise EmbodimentError(f"joint '{model.joint(j).name}': only hinge and slide joints are supported")
                seen.add(j)
                joints.append(
                    (
                        q_index[j],
                        jtype,
                        model.jnt_axis[j].copy(),
                        model.jnt_pos[j].copy(),
                        float(model.qpos0[model.jnt_qposadr[j]]),
                    )
                )
            links.append(_Link(model.body_pos[body].copy(), _quat_to_mat(model.body_quat[body]), tuple(joints)))
        missing = set(q_index) - seen
        if missing:
            names = ", ".join(model.joint(j).name for j in sorted(missing))
            raise EmbodimentError(f"arm joints {names} do not move the end-effector site")
        self._links = tuple(links)
        # per joint, the axis' cross-product matrix K and K^2 (Rodrigues), computed once
        self._skew = {k: _skew(axis) for link in links for k, _, axis, _, _ in link.joints}
        joint_of = {k: (jtype, anchor) for link in links for k, jtype, _, anchor, _ in link.joints}
        self._hinge = np.array([joint_of[k][0] == mujoco.mjtJoint.mjJNT_HINGE for k in range(self.n)])
        self._anchored = [bool(np.any(joint_of[k][1] != 0.0)) for k in range(self.n)]
        self._site_pos = model.site_pos[site_id].copy()
        self._site_rot = _quat_to_mat(model.site_quat[site_id])

    def _walk(self, q: np.ndarray, jacobian: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        batch = len(q)
        pos = np.zeros((batch, 3))
        rot = np.broadcast_to(np.eye(3), (batch, 3, 3)).copy()
        # every arm joint is on the chain (checked in __init__), so each row is set below
        axes = np.empty((batch, self.n, 3))
        anchors = np.empty((batch, self.n, 3))
        for link in self._links:
            pos = pos + rot @ link.pos
            rot = rot @ link.rot
            for k, jtype, axis, anchor, ref in link.joints:
                angle = q[:, k] - ref
                axes[:, k] = rot @ axis
                anchors[:, k] = pos + rot @ anchor if self._anchored[k] else pos
                if jtype == mujoco.mjtJoint.mjJNT_HINGE:
                    rot = rot @ _axis_angle(self._skew[k], angle)
                    if self._anchored[k]:  # a hinge off the body's origin turns the origin about it
                        pos = anchors[:, k] - rot @ anchor
                else:
                    pos = pos + axes[:, k] * angle[:, None]
        site_pos = pos + rot @ self._site_pos
        site_rot = rot @ self._site_rot
        if not jacobian:
            return site_pos, site_rot, None
        jac = np.empty((batch, 6, self.n))
        # hinges: [axis x (site - anchor); axis]; slides: [axis; 0] (every joint's columns at once)
        jac[:, :3] = np.where(self._hinge[:, None], _cross(axes, site_pos[:, None] - anchors), axes).swapaxes(1, 2)
        jac[:, 3:] = (axes * self._hinge[:, None]).swapaxes(1, 2)
        return site_pos, site_rot, jac

    def fk(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``q (B, n)`` -> end-effector ``pos (B, 3)``, ``rot (B, 3, 3)`` in the world frame."""
        pos, rot, _ = self._walk(np.atleast_2d(q), jacobian=False)
        return pos, rot

    def fk_jacobian(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``q (B, n)`` -> ``pos (B, 3)``, ``rot (B, 3, 3)``, Jacobian ``(B, 6, n)`` [linear; angular]."""
        pos, rot, jac = self._walk(np.atleast_2d(q), jacobian=True)
        assert jac is not None
        return pos, rot, jac


def _skew(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The cross-product matrix ``K`` of a unit ``axis (3,)`` and ``K @ K``."""
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return k, k @ k


_EYE3 = np.eye(3)


def _axis_angle(skew: tuple[np.ndarray, np.ndarray], angle: np.ndarray) -> np.ndarray:
    """Rotations ``(B, 3, 3)`` about a fixed unit axis (its ``_skew``) by ``angle (B,)`` (Rodrigues)."""
    k, kk = skew
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    return _EYE3 + s * k + (1 - c) * kk


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a x b`` over the last axis of two arrays of one shape ``(..., 3)``: the products ``np.cross``
    forms, without its axis handling."""
    out = np.empty(a.shape)
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def manipulability(jac: np.ndarray) -> np.ndarray:
    """Yoshikawa's ``sqrt(det(J J^T))`` for Jacobians ``(B, 6, n)`` -> ``(B,)``; for arms with fewer
    than 6 joints ``J J^T`` is singular, and ``sqrt(det(J^T J))`` (the product of the singular values)
    is used instead."""
    gram = jac @ jac.swapaxes(1, 2) if jac.shape[2] >= jac.shape[1] else jac.swapaxes(1, 2) @ jac
    return np.sqrt(np.clip(np.linalg.det(gram), 0.0, None))
