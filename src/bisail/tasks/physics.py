"""Full physics for objects that are not held: a MuJoCo world stepped along an executed motion.

The kinematic execution (``execution.track``) moves the arms and whatever they hold; a task whose
outcome depends on a *free* object (the steak that SteakFlip turns over) simulates it here. The world
holds the table (z = 0), the scene's fixtures and obstacles as static geoms, each hand's held objects
as one free body welded (a stiff equality) to a mocap target that follows the executed end-effector
pose — so the tools carry real velocities into their contacts — and the free objects as free bodies.
Held bodies do not collide with static geometry (the kinematic check already judges that). Between
two tracked states the targets move linearly in position and along the geodesic in rotation.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from bisail.tasks.execution import Execution
from bisail.tasks.scene import Scene, SceneObject

TIMESTEP = 0.002


@dataclass(frozen=True)
class FreeObject:
    """A box free to move: half-extents ``size (3,)``, ``mass`` (kg), start pose ``pos (3,)``,
    ``rot (3, 3)``, sliding ``friction``."""

    name: str
    size: tuple[float, float, float]
    mass: float
    pos: np.ndarray
    rot: np.ndarray
    friction: float = 0.8
    rgba: tuple[float, float, float, float] = (0.55, 0.25, 0.2, 1.0)


@dataclass(frozen=True)
class FreeTrajectory:
    """Poses of each free object at every tracked state, ``pos (B, T, 3)``, ``rot (B, T, 3, 3)``; the
    last state is taken after ``settle`` seconds with the hands held still (the object has landed)."""

    pos: dict[str, np.ndarray]
    rot: dict[str, np.ndarray]


def _quat(rot: np.ndarray) -> list[float]:
    x, y, z, w = Rotation.from_matrix(rot).as_quat()
    return [w, x, y, z]


def _geom(body: mujoco.MjsBody, obj: SceneObject, pose: np.ndarray | None = None, **kw: object) -> None:
    kind = mujoco.mjtGeom.mjGEOM_BOX if obj.shape == "box" else mujoco.mjtGeom.mjGEOM_CYLINDER
    size = [*obj.size, 0.0, 0.0][:3]
    extra = {} if pose is None else {"pos": pose[:3, 3].tolist(), "quat": _quat(pose[:3, :3])}
    body.add_geom(name=obj.name, type=kind, size=size, rgba=list(obj.rgba), **extra, **kw)


def build_world(scene: Scene, free: tuple[FreeObject, ...], tool_friction: float = 1.0) -> mujoco.MjModel:
    """The physics world of ``scene`` with ``free`` objects (see the module docstring)."""
    spec = mujoco.MjSpec()
    spec.option.timestep = TIMESTEP
    spec.worldbody.add_geom(name="table", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[2, 2, 0.1])
    for obj in scene.objects.values():
        if obj.holder is None:
            pose = np.eye(4)
            pose[:3, :3], pose[:3, 3] = obj.rotation, obj.pos
            _geom(spec.worldbody, obj, pose)
    for arm, side in enumerate(("left", "right")):
        held = [o for o in scene.objects.values() if o.holder == arm and o.name not in {f.name for f in free}]
        if not held:
            continue
        spec.worldbody.add_body(name=f"{side}.target", mocap=True)
        body = spec.worldbody.add_body(name=f"{side}.held")
        body.add_freejoint()
        for obj in held:
            _geom(body, obj, obj.grasp, mass=0.3, friction=[tool_friction, 0.005, 0.0001])
        # data: anchor, relative pose (position, quaternion) and torque scale — the identity weld
        spec.add_equality(type=mujoco.mjtEq.mjEQ_WELD, name1=f"{side}.target", name2=f"{side}.held",
                          objtype=mujoco.mjtObj.mjOBJ_BODY, solref=[0.004, 1.0],
                          data=[0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1])  # fmt: skip
        spec.add_exclude(bodyname1="world", bodyname2=f"{side}.held")
    for f in free:
        body = spec.worldbody.add_body(name=f.name, pos=f.pos.tolist(), quat=_quat(f.rot))
        body.add_freejoint()
        body.add_geom(name=f.name, type=mujoco.mjtGeom.mjGEOM_BOX, size=list(f.size), mass=f.mass,
                      friction=[f.friction, 0.005, 0.0001], rgba=list(f.rgba), solref=[0.004, 1.0])  # fmt: skip
    return spec.compile()


def simulate(
    scene: Scene,
    execution: Execution,
    free: tuple[FreeObject, ...],
    duration: float = 1.6,
    settle: float = 1.0,
    tool_friction: float = 1.0,
) -> FreeTrajectory:
    """Step the world along each executed motion (``duration`` seconds for the tracked states) and
    record the free objects' poses at every tracked state."""
    model = build_world(scene, free, tool_friction)
    data = mujoco.MjData(model)
    b, t = execution.batch, execution.pos.shape[1]
    targets = {
        side: (model.body(f"{side}.target").mocapid[0], arm)
        for arm, side in enumerate(("left", "right"))
        if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"{side}.target") >= 0
    }
    ids = {f.name: model.body(f.name).id for f in free}
    pos = {n: np.empty((b, t, 3)) for n in ids}
    rot = {n: np.empty((b, t, 3, 3)) for n in ids}
    per_state = max(1, round(duration / max(t - 1, 1) / TIMESTEP))
    # where the tool targets are at every physics step: the tracked states interpolated (positions
    # linearly, orientations by slerp), all steps of a motion at once (one slerp call, not one a step)
    steps = np.concatenate([[0.0], [k - 1 + (s + 1) / per_state for k in range(1, t) for s in range(per_state)]])
    lo = np.minimum(steps.astype(int), t - 1)
    hi, w = np.minimum(lo + 1, t - 1), (steps - lo)[:, None]
    for i in range(b):
        mujoco.mj_resetData(model, data)
        at = {side: ((1 - w) * execution.pos[i, lo, arm] + w * execution.pos[i, hi, arm],
                     np.roll(Slerp(np.arange(t), Rotation.from_matrix(execution.rot[i, :, arm]))(
                         np.minimum(steps, t - 1)).as_quat(), 1, axis=-1))
              for side, (_, arm) in targets.items()}  # fmt: skip

        def place(step: int, at=at) -> None:
            for side, (mocap, _) in targets.items():
                data.mocap_pos[mocap], data.mocap_quat[mocap] = at[side][0][step], at[side][1][step]

        place(0)
        for side, (mocap, _) in targets.items():  # the welded tools start at their targets
            adr = model.jnt_qposadr[model.body(f"{side}.held").jntadr[0]]
            data.qpos[adr : adr + 3], data.qpos[adr + 3 : adr + 7] = data.mocap_pos[mocap], data.mocap_quat[mocap]
        mujoco.mj_forward(model, data)
        for _ in range(int(0.2 / TIMESTEP)):  # the free objects come to rest
            mujoco.mj_step(model, data)
        step = 0
        for k in range(t):
            for _ in range(per_state if k else 0):
                step += 1
                place(step)
                mujoco.mj_step(model, data)
            if k == t - 1:
                for _ in range(int(settle / TIMESTEP)):
                    mujoco.mj_step(model, data)
            for n, bid in ids.items():
                pos[n][i, k] = data.xpos[bid]
                rot[n][i, k] = data.xmat[bid].reshape(3, 3)
    return FreeTrajectory(pos, rot)
