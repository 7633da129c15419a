"""Executing a Motion in a task scene: IK tracking in MuJoCo, held objects, contacts.

The 16 steps are densified (``substeps`` per interval: linear in position, geodesic in rotation,
linear in the gripper) and tracked with the batched IK of ``bisail.embodiment``, each waypoint warm
started from the previous solution and kept on its branch (``TRACK_IK``: no joint moves more than
0.5 rad between two states, restarts stay near the previous state), so the arms move continuously; a
waypoint no continuous solution reaches is left off target, and the tracking error says so.
Achieved end-effector poses come from forward kinematics of the tracked joints; held objects move
with their grippers (they are bodies of the gripper in the scene model); every tracked state is
collision-checked and its penetrating contacts are recorded with their class.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import torch

from bisail.core.errors import ShapeError
from bisail.core.motion import HORIZON, MOTION_DIM, BimanualPoses, decode_from_start, valid_rotations
from bisail.core.rotations import so3_exp, so3_log
from bisail.embodiment import DualArm
from bisail.embodiment.ik import IKSettings
from bisail.tasks.scene import Scene

# each state continues from the previous one's branch (``IKSettings.continuous``): a joint moves at most
# 0.5 rad between two states (2.5 rad/s at the gate's 0.2 s per state), never to another IK branch
TRACK_IK = IKSettings(pos_tol=5e-4, rot_tol=5e-3, max_iters=40, restarts=2, continuous=True, max_joint_step=0.5)


@dataclass
class Execution:
    """The executed trajectory of ``B`` motions over ``T`` tracked states.

    ``q (B, T, nq)``; achieved ``pos (B, T, 2, 3)``, ``rot (B, T, 2, 3, 3)``, ``grip (B, T, 2)``;
    commanded ``target_pos (B, T, 2, 3)`` and ``target_rot (B, T, 2, 3, 3)``; ``tracking_error (B, T,
    2)`` (m); ``held (name -> (B, T, 3))`` world positions of the scene's held points (where the hands
    carry them); ``contacts[b]`` a list of ``(t, kind, body1, body2, depth)``; ``free (name -> (B, T,
    3))`` points of objects that are not held but simulated (SteakFlip's steak), which ``point`` reads
    before ``held``.
    """

    q: np.ndarray
    pos: np.ndarray
    rot: np.ndarray
    grip: np.ndarray
    target_pos: np.ndarray
    target_rot: np.ndarray
    tracking_error: np.ndarray
    held: dict[str, np.ndarray]
    contacts: list[list[tuple[int, str, str, str, float]]] = field(default_factory=list)
    free: dict[str, np.ndarray] = field(default_factory=dict)
    scene: Scene | None = field(default=None, repr=False, compare=False)  # the scene it was tracked in

    @property
    def batch(self) -> int:
        return len(self.q)

    def commands(self, motion: torch.Tensor, scene: Scene) -> bool:
        """Whether this is the tracking of ``motion (B, 16, 20)`` in ``scene`` (that very scene: its
        contacts are that scene model's): the same commanded poses and grippers, state by state
        (``track``'s densification of it)."""
        if self.scene is not scene or len(motion) != self.batch:
            return False
        substeps = (self.q.shape[1] - 1) // (HORIZON - 1)
        pos, rot, grip = densify(*absolute_poses(motion, scene), substeps)
        same = (self.target_pos, self.target_rot, self.grip)
        return all(a.shape == b.shape and np.array_equal(a, b) for a, b in zip(same, (pos, rot, grip), strict=True))

    def poses(self, i: int) -> BimanualPoses:
        """Motion ``i``'s achieved poses as torch ``BimanualPoses`` with batch 1 (``(1, T, 2, 3)``, ...)."""
        return BimanualPoses(*(torch.as_tensor(a[i : i + 1]) for a in (self.pos, self.rot, self.grip)))

    def point(self, name: str) -> np.ndarray:
        """``(B, T, 3)`` executed path of ``left``, ``right``, a simulated free object's point, or a held
        point (from the tracked joints' forward kinematics): what the ground-truth predicates read, apart
        from the planned torch path of the same point that the rewards use (``reasoning.rewards.point_path``)."""
        if name in ("left", "right"):
            return self.pos[:, :, ("left", "right").index(name)]
        return self.free[name] if name in self.free else self.held[name]


def absolute_poses(motion: torch.Tensor, scene: Scene) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Relative motions ``(B, 16, 20)`` -> world ``pos (B, 16, 2, 3)``, ``rot (B, 16, 2, 3, 3)``,
    ``grip (B, 16, 2)`` from the scene's start pose."""
    if motion.ndim != 3 or motion.shape[1:] != (HORIZON, MOTION_DIM):
        raise ShapeError(f"motion: expected (B, {HORIZON}, {MOTION_DIM}), got {tuple(motion.shape)}")
    if not torch.isfinite(motion).all():
        raise ShapeError("motion: contains NaN or infinite values; expected a finite motion to execute")
    bad = torch.nonzero(~valid_rotations(motion)).flatten().tolist()
    if bad:
        raise ShapeError(f"motion {bad[0]}: degenerate rotation channels (rot6d columns tiny or parallel)")
    poses = decode_from_start(motion.double(), scene.start)
    return poses.pos.numpy(), poses.rot.numpy(), poses.grip.clamp(0, 1).numpy()


def densify(
    pos: np.ndarray, rot: np.ndarray, grip: np.ndarray, substeps: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(B, N, ...)`` waypoints -> ``(B, (N-1) * substeps + 1, ...)``."""
    if substeps <= 1:
        return pos, rot, grip
    w = np.arange(substeps) / substeps  # (S,)
    p = pos[:, :-1, None] + w[None, None, :, None, None] * (pos[:, 1:, None] - pos[:, :-1, None])
    g = grip[:, :-1, None] + w[None, None, :, None] * (grip[:, 1:, None] - grip[:, :-1, None])
    rel = torch.as_tensor(np.swapaxes(rot[:, :-1], -1, -2) @ rot[:, 1:])  # (B, N-1, 2, 3, 3)
    omega = so3_log(rel)  # (B, N-1, 2, 3)
    steps = so3_exp(omega[:, :, None] * torch.as_tensor(w)[None, None, :, None, None]).numpy()
    r = rot[:, :-1, None] @ steps  # (B, N-1, S, 2, 3, 3)
    b = len(pos)
    cat = np.concatenate
    return (
        cat([p.reshape(b, -1, 2, 3), pos[:, -1:]], 1),
        cat([r.reshape(b, -1, 2, 3, 3), rot[:, -1:]], 1),
        cat([g.reshape(b, -1, 2), grip[:, -1:]], 1),
    )


def track(robot: DualArm, motion: torch.Tensor, scene: Scene, substeps: int = 4) -> Execution:
    """Execute motions ``(B, 16, 20)`` (relative to ``scene.start``) in ``robot`` (the task's scene
    model) by IK tracking; see the module docstring."""
    pos, rot, grip = densify(*absolute_poses(motion, scene), substeps)
    b, t = pos.shape[:2]
    q = np.empty((b, t, robot.nq))
    current = np.broadcast_to(scene.start.q, (b, robot.nq)).copy()
    for k in range(t):
        result = robot.ik(pos[:, k], rot[:, k], q0=current, settings=TRACK_IK, seed=k)
        current = result.q
        q[:, k] = current
    flat = q.reshape(b * t, robot.nq)
    got_pos, got_rot = robot.fk(flat)
    got_pos, got_rot = got_pos.reshape(b, t, 2, 3), got_rot.reshape(b, t, 2, 3, 3)
    held = {name: got_pos[:, :, hp.arm] + got_rot[:, :, hp.arm] @ hp.offset for name, hp in scene.held_points.items()}
    contacts: list[list[tuple[int, str, str, str, float]]] = []
    states = robot.collisions(flat, grip.reshape(b * t, 2))
    for i in range(b):
        found = []
        for k in range(t):
            for c in states[i * t + k].contacts:
                found.append((k, c.kind, c.body1, c.body2, c.depth))
        contacts.append(found)
    return Execution(
        q=q,
        pos=got_pos,
        rot=got_rot,
        grip=grip,
        target_pos=pos,
        target_rot=rot,
        scene=scene,
        tracking_error=np.linalg.norm(got_pos - pos, axis=-1),
        held=held,
        contacts=contacts,
    )
