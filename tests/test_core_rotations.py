"""SO(3)/SE(3) maths against scipy's Rotation (independent implementation) and analytic identities."""

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from bisail.core import (
    hat,
    make_pose,
    matrix_to_quaternion,
    matrix_to_rot6d,
    pose_inverse,
    quaternion_to_matrix,
    rot6d_to_matrix,
    se3_exp,
    se3_log,
    so3_exp,
    so3_log,
)


def _rotvecs(n: int, seed: int = 0) -> np.ndarray:
    """Random rotation vectors, a third with angles within 1e-4 of 0 and a third within 1e-4 of pi."""
    rng = np.random.default_rng(seed)
    axes = rng.normal(size=(n, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    k = n // 3
    angles = np.concatenate(
        [
            rng.uniform(0, 1e-4, k),
            np.pi - rng.uniform(0, 1e-4, k),
            rng.uniform(0, np.pi, n - 2 * k),
        ]
    )
    return axes * angles[:, None]


@pytest.fixture(scope="module")
def rotvecs() -> np.ndarray:
    return _rotvecs(1200)


def test_so3_exp_matches_scipy(rotvecs):
    ours = so3_exp(torch.tensor(rotvecs)).numpy()
    ref = Rotation.from_rotvec(rotvecs).as_matrix()
    np.testing.assert_allclose(ours, ref, atol=1e-12)


def test_so3_log_matches_scipy_including_near_zero_and_pi(rotvecs):
    mats = Rotation.from_rotvec(rotvecs).as_matrix()
    ours = so3_log(torch.tensor(mats)).numpy()
    ref = Rotation.from_matrix(mats).as_rotvec()
    # Near pi, w and -w are the same rotation: compare as rotations and angles, and as vectors elsewhere.
    np.testing.assert_allclose(np.linalg.norm(ours, axis=1), np.linalg.norm(ref, axis=1), atol=1e-9)
    np.testing.assert_allclose(Rotation.from_rotvec(ours).as_matrix(), mats, atol=1e-9)
    away_from_pi = np.linalg.norm(ref, axis=1) < np.pi - 1e-3
    np.testing.assert_allclose(ours[away_from_pi], ref[away_from_pi], atol=1e-9)


def test_quaternions_match_scipy_scalar_first(rotvecs):
    mats = Rotation.from_rotvec(rotvecs).as_matrix()
    quat = matrix_to_quaternion(torch.tensor(mats)).numpy()
    ref = Rotation.from_matrix(mats).as_quat(scalar_first=True)
    ref *= np.where(ref[:, :1] < 0, -1.0, 1.0)
    # q and -q coincide when w == 0 (angle pi): compare up to sign there.
    dots = np.abs((quat * ref).sum(axis=1))
    np.testing.assert_allclose(dots, 1.0, atol=1e-9)
    back = quaternion_to_matrix(torch.tensor(ref)).numpy()
    np.testing.assert_allclose(back, mats, atol=1e-12)


def test_rot6d_is_first_two_columns_and_round_trips(rotvecs):
    mats = torch.tensor(Rotation.from_rotvec(rotvecs).as_matrix())
    d6 = matrix_to_rot6d(mats)
    torch.testing.assert_close(d6[:, :3], mats[:, :, 0])
    torch.testing.assert_close(d6[:, 3:], mats[:, :, 1])
    torch.testing.assert_close(matrix_to_rot6d(torch.eye(3)), torch.tensor([1.0, 0, 0, 0, 1, 0]))
    torch.testing.assert_close(rot6d_to_matrix(d6), mats, atol=1e-12, rtol=0)


def test_rot6d_gram_schmidt_on_perturbed_input():
    # Hand-checked case: columns (2,0,0) and (1,3,0) orthonormalise to x and y, third column z.
    out = rot6d_to_matrix(torch.tensor([2.0, 0, 0, 1, 3, 0], dtype=torch.float64))
    torch.testing.assert_close(out, torch.eye(3, dtype=torch.float64))


def test_hat_is_cross_product():
    rng = np.random.default_rng(1)
    w, v = rng.normal(size=(2, 50, 3))
    ours = (hat(torch.tensor(w)) @ torch.tensor(v)[..., None])[..., 0].numpy()
    np.testing.assert_allclose(ours, np.cross(w, v), atol=1e-12)


def test_se3_exp_log_round_trip(rotvecs):
    rng = np.random.default_rng(2)
    xi = torch.tensor(np.concatenate([rng.normal(size=(len(rotvecs), 3)), rotvecs], axis=1))
    back = se3_log(se3_exp(xi))
    near_pi = torch.linalg.norm(xi[:, 3:], dim=1) > np.pi - 1e-3
    torch.testing.assert_close(back[~near_pi], xi[~near_pi], atol=1e-9, rtol=0)
    # Near pi the twist is not unique, but exp(log(T)) must give T back.
    poses = se3_exp(xi)
    torch.testing.assert_close(se3_exp(se3_log(poses)), poses, atol=1e-9, rtol=0)


def test_se3_exp_pure_translation_and_screw_motion():
    # Pure translation: exp([v, 0]) translates by v.
    pose = se3_exp(torch.tensor([0.1, -0.2, 0.3, 0, 0, 0], dtype=torch.float64))
    torch.testing.assert_close(pose[:3, 3], torch.tensor([0.1, -0.2, 0.3], dtype=torch.float64))
    # Screw about z by pi/2 with unit speed along the tangent: analytic answer from the V matrix.
    theta = np.pi / 2
    pose = se3_exp(torch.tensor([1.0, 0, 0, 0, 0, theta], dtype=torch.float64))
    expected = np.array([np.sin(theta) / theta, (1 - np.cos(theta)) / theta, 0])
    np.testing.assert_allclose(pose[:3, 3].numpy(), expected, atol=1e-12)


def test_pose_inverse_and_make_pose():
    rng = np.random.default_rng(3)
    rot = torch.tensor(Rotation.random(20, random_state=4).as_matrix())
    pos = torch.tensor(rng.normal(size=(20, 3)))
    pose = make_pose(pos, rot)
    eye = torch.eye(4, dtype=torch.float64).expand(20, 4, 4)
    torch.testing.assert_close(pose @ pose_inverse(pose), eye, atol=1e-12, rtol=0)


@pytest.mark.parametrize("angle", [0.7, 1e-3, 1e-6, np.pi - 1e-2])
def test_se3_log_gradcheck(angle):
    rng = np.random.default_rng(5)
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    xi0 = torch.tensor(np.concatenate([rng.normal(size=3), axis * angle]), dtype=torch.float64)
    twist = xi0.clone().requires_grad_(True)
    assert torch.autograd.gradcheck(lambda x: se3_log(se3_exp(x)), (twist,), eps=1e-7, atol=1e-5)
    pose = se3_exp(xi0).requires_grad_(True)
    assert torch.autograd.gradcheck(se3_log, (pose,), eps=1e-7, atol=1e-5)


def test_log_gradients_are_finite_at_identity():
    pose = torch.eye(4, dtype=torch.float64, requires_grad=True)
    se3_log(pose).pow(2).sum().backward()
    assert torch.isfinite(pose.grad).all()
    twist = torch.zeros(6, dtype=torch.float64, requires_grad=True)
    se3_exp(twist).sum().backward()
    assert torch.isfinite(twist.grad).all()


def test_float32_small_angles_are_accurate():
    xi = torch.tensor([[0.1, 0.2, 0.3, 1e-3, -2e-3, 5e-4]], dtype=torch.float32)
    torch.testing.assert_close(se3_log(se3_exp(xi)), xi, atol=2e-6, rtol=1e-4)
