"""The bimanual ``Motion`` layout and its one encode/decode (DESIGN.md, "Motion").

A motion is a float tensor ``(B, N, D)`` with ``N = 16`` steps and ``D = 20`` channels: per arm
``[position 3 | rot6d 6 | gripper 1]``, left arm ``0:10``, right arm ``10:20``. It is stored
*relative to its start pose*: ``p_n = p_0 + dp_n`` (world frame) and ``R_n = R_0 @ dR_n``
(end-effector frame); the gripper is absolute in ``[0, 1]`` (0 closed, 1 open). Step 0 of an
encoded motion is therefore ``[0, 0, 0, 1, 0, 0, 0, 1, 0, g_0]`` for each arm.

Absolute poses travel as a ``BimanualPoses``: ``pos (B, N, 2, 3)``, ``rot (B, N, 2, 3, 3)`` and
``grip (B, N, 2)``, arm index 0 left and 1 right.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple, TypeVar

import numpy as np
import torch

from bisail.core.errors import ShapeError
from bisail.core.rotations import matrix_to_rot6d, rot6d_to_matrix

if TYPE_CHECKING:
    from bisail.core.scene import StartState

HORIZON = 16
ARM_DIM = 10
MOTION_DIM = 2 * ARM_DIM
LEFT, RIGHT = 0, 1
POS = slice(0, 3)
ROT6D = slice(3, 9)
GRIPPER = 9
# Channels the normaliser rescales (positions and grippers of both arms); rot6d passes through.
SCALED_CHANNELS = (0, 1, 2, 9, 10, 11, 12, 19)
POSITION_CHANNELS = (0, 1, 2, 10, 11, 12)


def position_bound(position: float, rest: float = 1.0) -> torch.Tensor:
    """Per-channel bounds ``(20,)`` of a normalised motion: ``position`` on both arms' position channels
    (never tighter than ``rest``), ``rest`` on the rot6d and gripper channels (bounded by what they are:
    a unit rotation's columns, an opening in [0, 1])."""
    bound = torch.full((MOTION_DIM,), float(rest))
    bound[list(POSITION_CHANNELS)] = max(float(position), float(rest))
    return bound


class BimanualPoses(NamedTuple):
    """Absolute end-effector poses of both arms over time (world frame)."""

    pos: torch.Tensor  # (B, N, 2, 3)
    rot: torch.Tensor  # (B, N, 2, 3, 3)
    grip: torch.Tensor  # (B, N, 2)


Blend = TypeVar("Blend", np.ndarray, torch.Tensor)


def min_jerk(s: Blend) -> Blend:
    """The minimum-jerk (quintic) blend ``10 s^3 - 15 s^4 + 6 s^5`` on ``s in [0, 1]``: 0 to 1 with zero
    velocity and acceleration at both ends. The scripted skills' keyframe interpolation and the
    prior dataset's joint-space motions both use it."""
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def check_motion(motion: torch.Tensor, name: str = "motion") -> torch.Tensor:
    """Raise ``ShapeError`` unless ``motion`` is a finite float tensor ``(B, N, 20)``; return it."""
    if not isinstance(motion, torch.Tensor) or not motion.is_floating_point():
        raise ShapeError(f"{name}: expected a float torch tensor (B, N, {MOTION_DIM}), got {type(motion)}")
    if motion.ndim != 3 or motion.shape[-1] != MOTION_DIM:
        raise ShapeError(f"{name}: expected shape (B, N, {MOTION_DIM}), got {tuple(motion.shape)}")
    if not torch.isfinite(motion).all():
        raise ShapeError(f"{name}: contains NaN or infinite values")
    return motion


def valid_rotations(motion: torch.Tensor, floor: float = 0.2) -> torch.Tensor:
    """``(B,)``: a motion ``(B, N, 20)`` is finite and every step's rot6d columns of both arms are
    neither tiny nor near parallel (so Gram-Schmidt gives a well-defined rotation)."""
    per_arm = arms(motion)[..., ROT6D]
    a1, a2 = per_arm[..., :3], per_arm[..., 3:]
    n1 = a1.norm(dim=-1)
    ok = (n1 > floor) & (torch.linalg.cross(a1, a2, dim=-1).norm(dim=-1) > floor * n1)
    return ok.flatten(1).all(dim=1) & torch.isfinite(motion).flatten(1).all(dim=1)


def arms(motion: torch.Tensor) -> torch.Tensor:
    """View a motion ``(B, N, 20)`` as ``(B, N, 2, 10)``: one row of channels per arm."""
    return motion.reshape(*motion.shape[:-1], 2, ARM_DIM)


def encode(poses: BimanualPoses) -> torch.Tensor:
    """Absolute poses -> relative motion ``(B, N, 20)``, relative to each motion's step 0."""
    pos, rot, grip = poses
    if pos.ndim != 4 or pos.shape[-2:] != (2, 3) or rot.shape != (*pos.shape, 3) or grip.shape != pos.shape[:-1]:
        raise ShapeError(
            f"poses: expected pos (B,N,2,3), rot (B,N,2,3,3), grip (B,N,2); got "
            f"{tuple(pos.shape)}, {tuple(rot.shape)}, {tuple(grip.shape)}"
        )
    dp = pos - pos[:, :1]
    d_rot = rot[:, :1].transpose(-1, -2) @ rot
    per_arm = torch.cat([dp, matrix_to_rot6d(d_rot), grip[..., None]], dim=-1)  # (B, N, 2, 10)
    return per_arm.reshape(*pos.shape[:2], MOTION_DIM)


def decode(motion: torch.Tensor, start_pos: torch.Tensor, start_rot: torch.Tensor) -> BimanualPoses:
    """Relative motion ``(B, N, 20)`` and start poses ``(B, 2, 3)``, ``(B, 2, 3, 3)`` -> absolute poses."""
    if motion.ndim != 3 or motion.shape[-1] != MOTION_DIM:
        raise ShapeError(f"motion: expected shape (B, N, {MOTION_DIM}), got {tuple(motion.shape)}")
    batch = motion.shape[0]
    if start_pos.shape != (batch, 2, 3) or start_rot.shape != (batch, 2, 3, 3):
        raise ShapeError(
            f"start pose: expected ({batch}, 2, 3) and ({batch}, 2, 3, 3), "
            f"got {tuple(start_pos.shape)} and {tuple(start_rot.shape)}"
        )
    per_arm = arms(motion)
    pos = start_pos[:, None] + per_arm[..., POS]
    rot = start_rot[:, None] @ rot6d_to_matrix(per_arm[..., ROT6D])
    return BimanualPoses(pos, rot, per_arm[..., GRIPPER])


def decode_from_start(motion: torch.Tensor, start: StartState) -> BimanualPoses:
    """Relative motions ``(B, N, 20)`` -> absolute poses from one start state (``start.pos (2, 3)``,
    ``start.rot (2, 3, 3)``, shared by the batch), in the dtype of ``motion``."""
    b = len(motion)
    pos = torch.as_tensor(start.pos, dtype=motion.dtype, device=motion.device).expand(b, 2, 3)
    rot = torch.as_tensor(start.rot, dtype=motion.dtype, device=motion.device).expand(b, 2, 3, 3)
    return decode(motion, pos, rot)
