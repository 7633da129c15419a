"""Coordination energies (DESIGN.md, "Coordination energies"; paper Eq. 25).

Each energy is an SE(3) log residual between the two arms' poses, squared and summed over the 16
steps, on absolute poses (world frame, metres and radians). It is differentiable (autograd through
``decode`` and ``se3_log``); modulation evaluates it on the Tweedie estimate ``x0_hat`` of a noised
motion. The same residual on an *executed* trajectory gives the benchmark's coordination metric (CS).

- ``sym``: the right gripper seen from the left keeps the start's relative pose.
- ``asym_l`` / ``asym_r``: the non-dominant arm (right / left), seen from the dominant one, stays on
  the original motion's relative trajectory (time-indexed), measured in the dominant arm's frame.
- ``uni_l`` / ``uni_r``: the paper adds none; with ``hold_other`` (our default) the arm that is not
  adapted stays on its original motion (modulation's ``hold_still``: a holding arm, one that never leaves
  its start by more than the coordination tolerance, at its start).
- ``uncoord_bi``: none.
"""

from __future__ import annotations

import torch

from bisail.core.coordination import CATEGORIES, check_category
from bisail.core.errors import ObjectiveError
from bisail.core.motion import BimanualPoses
from bisail.core.rotations import se3_log_rt

__all__ = ["CATEGORIES", "coordination_energy", "coordination_error", "coordination_residual", "has_energy"]


def _relative(
    rot: torch.Tensor, pos: torch.Tensor, rot_b: torch.Tensor, pos_b: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor]:
    """``T_a^-1 T_b`` of poses given as rotations ``(..., 3, 3)`` and positions ``(..., 3)``: ``(R_a^T R_b,
    R_a^T (p_b - p_a))``."""
    rot_t = rot.transpose(-1, -2)
    return rot_t @ rot_b, (rot_t @ (pos_b - pos)[..., :, None])[..., 0]


def has_energy(category: str, hold_other: bool = True) -> bool:
    """Whether ``category`` adds a coordination energy."""
    return category != "uncoord_bi" and not (category.startswith("uni") and not hold_other)


def coordination_residual(
    category: str, poses: BimanualPoses, original: BimanualPoses | None, hold_other: bool = True
) -> torch.Tensor | None:
    """Per-step twists ``(B, N, 6)`` ``[v | w]`` whose zero means the category's coordination holds,
    or ``None`` for a category without an energy. ``original`` (batch 1 or B) is the unadapted motion;
    ``sym`` uses only its first step (the start), the others its whole trajectory."""
    check_category(category)
    if not has_energy(category, hold_other):
        return None
    if original is None:
        raise ObjectiveError(f"coordination {category!r}: the energy needs the original motion")
    ref_pos, ref_rot = original.pos.to(poses.pos), original.rot.to(poses.pos)  # batch 1 or B: broadcast
    if category in ("uni_l", "uni_r"):
        other = 1 if category == "uni_l" else 0  # the arm that should not move
        return se3_log_rt(*_relative(ref_rot[:, :, other], ref_pos[:, :, other], poses.rot[:, :, other],
                                     poses.pos[:, :, other]))  # fmt: skip
    dominant = 1 if category == "asym_r" else 0  # sym measures the right arm in the left's frame
    d, o = dominant, 1 - dominant
    rel_rot, rel_pos = _relative(poses.rot[:, :, d], poses.pos[:, :, d], poses.rot[:, :, o], poses.pos[:, :, o])
    ref_rel_rot, ref_rel_pos = _relative(ref_rot[:, :, d], ref_pos[:, :, d], ref_rot[:, :, o], ref_pos[:, :, o])
    if category == "sym":  # the start's relative pose, at every step
        ref_rel_rot, ref_rel_pos = ref_rel_rot[:, :1], ref_rel_pos[:, :1]
    # rel @ ref_rel^-1: the rotation R R_f^T, the translation p - R R_f^T p_f
    rot = rel_rot @ ref_rel_rot.transpose(-1, -2)
    return se3_log_rt(rot, rel_pos - (rot @ ref_rel_pos[..., :, None])[..., 0])


def coordination_energy(
    category: str,
    poses: BimanualPoses,
    original: BimanualPoses | None,
    hold_other: bool = True,
    length: float = 1.0,
) -> torch.Tensor:
    """``c(tau) (B,)``: the squared residual summed over steps (zeros for categories without one),
    its translation measured in units of ``length`` metres (rotation in radians)."""
    residual = coordination_residual(category, poses, original, hold_other)
    if residual is None:
        return torch.zeros(poses.pos.shape[0], dtype=poses.pos.dtype, device=poses.pos.device)
    scaled = torch.cat([residual[..., :3] / length, residual[..., 3:]], dim=-1)
    return (scaled * scaled).sum(dim=(-1, -2))


def coordination_error(
    category: str, poses: BimanualPoses, original: BimanualPoses | None, hold_other: bool = True
) -> tuple[torch.Tensor, torch.Tensor]:
    """Worst-step translation (m) and rotation (rad) of the residual, each ``(B,)`` (zeros without one)."""
    residual = coordination_residual(category, poses, original, hold_other)
    if residual is None:
        zero = torch.zeros(poses.pos.shape[0], dtype=poses.pos.dtype, device=poses.pos.device)
        return zero, zero
    return residual[..., :3].norm(dim=-1).amax(dim=1), residual[..., 3:].norm(dim=-1).amax(dim=1)
