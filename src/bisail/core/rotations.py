"""SO(3) and SE(3) maths in torch, batched over any leading dimensions.

Conventions (DESIGN.md):
- rot6d is the first two *columns* of a rotation matrix, concatenated: ``[R[:, 0], R[:, 1]]``;
  the identity is ``[1, 0, 0, 0, 1, 0]``. Decoding is Gram-Schmidt (Zhou et al. 2019).
- Quaternions are scalar-first ``(w, x, y, z)``, as in MuJoCo.
- A twist ``xi`` is ``[v (3) | w (3)]``: translational part first, rotation vector second.
- A pose is a homogeneous matrix ``(..., 4, 4)``.

Everything is written here (tested against scipy's ``Rotation`` and by ``gradcheck``): the SO(3)
log goes through a quaternion found by Shepperd's method (stable near angle 0 and near pi), and the
closed forms switch to Taylor series near angle 0 so that values and gradients stay finite. (roma
fits too, but importing it imports ``torch._dynamo``: 1.3 s on every start of the CLI and of each
data-generation worker.)
"""

from __future__ import annotations

import torch

# Below this angle (rad) the closed forms lose precision in float32 (cancellation in 1 - cos), so
# their Taylor series (three terms, error < 1e-9 at the switch) are used instead.
_SMALL_ANGLE = 0.1


def matrix_to_rot6d(rot: torch.Tensor) -> torch.Tensor:
    """Rotation matrices ``(..., 3, 3)`` -> rot6d ``(..., 6)``: first two columns, concatenated."""
    return torch.cat([rot[..., :, 0], rot[..., :, 1]], dim=-1)


def rot6d_to_matrix(d6: torch.Tensor) -> torch.Tensor:
    """rot6d ``(..., 6)`` -> rotation matrices ``(..., 3, 3)`` by Gram-Schmidt on the two columns."""
    a1, a2 = d6[..., 0:3], d6[..., 3:6]
    b1 = torch.nn.functional.normalize(a1, dim=-1)
    b2 = torch.nn.functional.normalize(a2 - (b1 * a2).sum(-1, keepdim=True) * b1, dim=-1)
    return torch.stack([b1, b2, torch.linalg.cross(b1, b2, dim=-1)], dim=-1)


def quaternion_to_matrix(quat: torch.Tensor) -> torch.Tensor:
    """Quaternions ``(..., 4)`` (w, x, y, z; normalised here) -> rotation matrices ``(..., 3, 3)``."""
    w, x, y, z = torch.nn.functional.normalize(quat, dim=-1).unbind(-1)
    rows = [
        torch.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], dim=-1),
        torch.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], dim=-1),
        torch.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], dim=-1),
    ]
    return torch.stack(rows, dim=-2)


def matrix_to_quaternion(rot: torch.Tensor) -> torch.Tensor:
    """Rotation matrices ``(..., 3, 3)`` -> unit quaternions ``(..., 4)`` (w, x, y, z) with w >= 0.

    Shepperd's method: of the four ways to read the quaternion off the matrix, use the one whose
    pivot component is largest, so no division by a small number occurs anywhere on SO(3).
    """
    # the nine entries at once (one unbind: its gradient is one stack, where nine index reads would each
    # scatter into a zero matrix)
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = rot.flatten(-2).unbind(-1)
    pivots = torch.stack([1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22], -1)
    half = 0.5 * torch.sqrt(torch.clamp(pivots, min=1e-12))  # |w|, |x|, |y|, |z|
    d21, d02, d10 = m21 - m12, m02 - m20, m10 - m01
    s21, s02, s10 = m21 + m12, m02 + m20, m10 + m01
    candidates = torch.stack(
        [  # row k: the quaternion read with component k as pivot, times 4 * half_k
            torch.stack([pivots[..., 0], d21, d02, d10], -1),
            torch.stack([d21, pivots[..., 1], s10, s02], -1),
            torch.stack([d02, s10, pivots[..., 2], s21], -1),
            torch.stack([d10, s02, s21, pivots[..., 3]], -1),
        ],
        dim=-2,
    ) / (4 * half[..., :, None])
    best = pivots.argmax(dim=-1)
    quat = torch.gather(candidates, -2, best[..., None, None].expand(*best.shape, 1, 4))[..., 0, :]
    quat = torch.nn.functional.normalize(quat, dim=-1)
    return quat * torch.where(quat[..., :1] < 0, -1.0, 1.0).to(quat.dtype)


def hat(w: torch.Tensor) -> torch.Tensor:
    """Vectors ``(..., 3)`` -> skew-symmetric matrices ``(..., 3, 3)`` with ``hat(w) @ v == w x v``."""
    zero = torch.zeros_like(w[..., 0])
    wx, wy, wz = w.unbind(-1)
    rows = [
        torch.stack([zero, -wz, wy], dim=-1),
        torch.stack([wz, zero, -wx], dim=-1),
        torch.stack([-wy, wx, zero], dim=-1),
    ]
    return torch.stack(rows, dim=-2)


def so3_exp(w: torch.Tensor) -> torch.Tensor:
    """Rotation vectors ``(..., 3)`` -> rotation matrices ``(..., 3, 3)`` (Rodrigues)."""
    theta, theta2, small = _angle_and_masks(w)
    a = torch.where(small, 1 - theta2 / 6 + theta2**2 / 120, torch.sin(theta) / theta)
    b = torch.where(small, 0.5 - theta2 / 24 + theta2**2 / 720, (1 - torch.cos(theta)) / theta**2)
    big_w = hat(w)
    eye = torch.eye(3, dtype=w.dtype, device=w.device).expand(big_w.shape)
    return eye + a[..., None, None] * big_w + b[..., None, None] * (big_w @ big_w)


def so3_log(rot: torch.Tensor) -> torch.Tensor:
    """Rotation matrices ``(..., 3, 3)`` -> rotation vectors ``(..., 3)`` with norm in ``[0, pi]``."""
    quat = matrix_to_quaternion(rot)
    w, v = quat[..., 0], quat[..., 1:]
    n2 = (v * v).sum(-1)
    small = n2 < 1e-10
    n = torch.sqrt(torch.where(small, torch.ones_like(n2), n2))
    # angle / sin(angle / 2) with angle = 2 atan2(|v|, w); near 0 its series in |v| (w ~ 1 there).
    factor = torch.where(small, 2 / w * (1 - n2 / (3 * w * w)), 2 * torch.atan2(n, w) / n)
    return factor[..., None] * v


def _angle_and_masks(w: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Angle ``|w|`` safe to differentiate at 0, its square, and the small-angle mask, all ``(...,)``."""
    theta2 = (w * w).sum(-1)
    small = theta2 < _SMALL_ANGLE**2
    # Evaluate the closed forms at a harmless angle where the Taylor branch is used (keeps grads finite).
    theta = torch.sqrt(torch.where(small, torch.ones_like(theta2), theta2))
    return theta, theta2, small


def _v_coefficients(w: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Coefficients ``b, c`` of the SE(3) left Jacobian ``V = I + b W + c W^2``, each ``(...,)``."""
    theta, theta2, small = _angle_and_masks(w)
    b_exact = (1 - torch.cos(theta)) / theta**2
    c_exact = (theta - torch.sin(theta)) / theta**3
    b_taylor = 0.5 - theta2 / 24 + theta2**2 / 720
    c_taylor = 1 / 6 - theta2 / 120 + theta2**2 / 5040
    return torch.where(small, b_taylor, b_exact), torch.where(small, c_taylor, c_exact)


def _v_inverse_coefficient(w: torch.Tensor) -> torch.Tensor:
    """Coefficient ``d`` of ``V^-1 = I - W / 2 + d W^2``, ``(...,)``."""
    theta, theta2, small = _angle_and_masks(w)
    d_exact = (1 - theta * torch.sin(theta) / (2 * (1 - torch.cos(theta)))) / theta**2
    d_taylor = 1 / 12 + theta2 / 720 + theta2**2 / 30240
    return torch.where(small, d_taylor, d_exact)


def make_pose(pos: torch.Tensor, rot: torch.Tensor) -> torch.Tensor:
    """Positions ``(..., 3)`` and rotations ``(..., 3, 3)`` -> homogeneous poses ``(..., 4, 4)``."""
    top = torch.cat([rot, pos[..., :, None]], dim=-1)
    bottom = torch.zeros_like(top[..., :1, :])
    bottom[..., 0, 3] = 1
    return torch.cat([top, bottom], dim=-2)


def pose_inverse(pose: torch.Tensor) -> torch.Tensor:
    """Inverse of homogeneous poses ``(..., 4, 4)``."""
    rot_t = pose[..., :3, :3].transpose(-1, -2)
    return make_pose(-(rot_t @ pose[..., :3, 3:4])[..., 0], rot_t)


def se3_exp(xi: torch.Tensor) -> torch.Tensor:
    """Twists ``(..., 6)`` ``[v | w]`` -> poses ``(..., 4, 4)``."""
    v, w = xi[..., :3], xi[..., 3:]
    big_w = hat(w)
    b, c = _v_coefficients(w)
    eye = torch.eye(3, dtype=xi.dtype, device=xi.device).expand(big_w.shape)
    v_mat = eye + b[..., None, None] * big_w + c[..., None, None] * (big_w @ big_w)
    return make_pose((v_mat @ v[..., :, None])[..., 0], so3_exp(w))


def se3_log(pose: torch.Tensor) -> torch.Tensor:
    """Poses ``(..., 4, 4)`` -> twists ``(..., 6)`` ``[v | w]`` with ``|w|`` in ``[0, pi]``."""
    return se3_log_rt(pose[..., :3, :3], pose[..., :3, 3])


def se3_log_rt(rot: torch.Tensor, trans: torch.Tensor) -> torch.Tensor:
    """``se3_log`` of the poses with rotations ``(..., 3, 3)`` and translations ``(..., 3)``, without
    building the ``4 x 4`` matrices: twists ``(..., 6)`` ``[v | w]``, ``v = V^-1 t``."""
    w = so3_log(rot)
    d = _v_inverse_coefficient(w)
    # V^-1 t = t - w x t / 2 + d w x (w x t), with W = hat(w)
    wt = torch.linalg.cross(w, trans, dim=-1)
    v = trans - 0.5 * wt + d[..., None] * torch.linalg.cross(w, wt, dim=-1)
    return torch.cat([v, w], dim=-1)
