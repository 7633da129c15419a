"""What every kitchen task shares: the task contract (``KitchenTask``, an ABC), scene models, start
states, scripted demos, execution and the common parts of the success predicate.

A task module subclasses ``KitchenTask`` and supplies ``layout`` (the objects, keypoints and regions
of one seed and variation, and the start end-effector poses), ``keyframes`` (the scripted skill as a
few end-effector poses) and ``goal_reached``. The base turns those into a MuJoCo scene (fixtures and
obstacles as mocap bodies, so a new seed moves them without recompiling; held objects as bodies of
their gripper), an IK-feasible start state, noisy demonstrations, executions and predicates.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field, replace
from functools import lru_cache
from typing import Any, ClassVar, Literal

import mujoco
import numpy as np
import torch

from bisail.core.errors import TaskError
from bisail.core.motion import BimanualPoses, encode, min_jerk
from bisail.core.scene import PERSON, HeldPoint, Scene, SceneMeta, SceneObject, StartState
from bisail.embodiment import DualArm
from bisail.embodiment.build import SIDES, prefix
from bisail.embodiment.spec import load_spec
from bisail.tasks.execution import Execution, track
from bisail.tasks.predicates import Outcome, grasp_kept, no_collisions
from bisail.tasks.variations import Variation, load_variations

HORIZON = 16


TaskKind = Literal["sym", "asym"]  # both hands carry one object, or one holds and the other works


@dataclass
class Layout:
    """One seed's scene before the start state is solved: objects, keypoints, regions, held points,
    obstacles, and the start end-effector poses ``pos (2, 3)``, ``rot (2, 3, 3)``, ``grip (2,)``."""

    objects: dict[str, SceneObject]
    keypoints: dict[str, np.ndarray]
    regions: dict[str, np.ndarray]
    held_points: dict[str, HeldPoint]
    start_pos: np.ndarray
    start_rot: np.ndarray
    start_grip: np.ndarray
    obstacles: tuple[str, ...] = ()
    meta: dict[str, Any] = field(default_factory=dict)  # the task's sizes: SceneMeta's fields (top, radius ...)

    def shifted(self, dx: float, dy: float) -> Layout:
        """The same layout moved by ``(dx, dy)`` m over the table: objects, keypoints, regions and the
        start poses (held points live in the hands' frames, heights are unchanged; ``meta`` holds no
        horizontal coordinates, by the tasks' convention)."""
        d = np.array([dx, dy, 0.0])
        objects = {k: replace(o, pos=o.pos + d) for k, o in self.objects.items()}
        return Layout(objects, {k: v + d for k, v in self.keypoints.items()},
                      {k: v + d for k, v in self.regions.items()}, dict(self.held_points), self.start_pos + d,
                      self.start_rot.copy(), self.start_grip.copy(), self.obstacles, dict(self.meta))  # fmt: skip


@dataclass(frozen=True)
class Keyframe:
    """End-effector targets at a time fraction ``s`` in ``[0, 1]`` of the chunk: ``pos (2, 3)``,
    ``rot (2, 3, 3)``, ``grip (2,)``."""

    s: float
    pos: np.ndarray
    rot: np.ndarray
    grip: np.ndarray


def _quat(rot: np.ndarray) -> list[float]:
    q = np.empty(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(rot, dtype=np.float64).ravel())
    return q.tolist()


def _geom_kwargs(obj: SceneObject) -> dict[str, Any]:
    kind = mujoco.mjtGeom.mjGEOM_BOX if obj.shape == "box" else mujoco.mjtGeom.mjGEOM_CYLINDER
    size = list(obj.size) + [0.0] * (3 - len(obj.size))
    return {"type": kind, "size": size, "rgba": list(obj.rgba)}


def yaw_rotation(yaw: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


class KitchenTask(ABC):
    """The contract every task meets and what the six share (see the module docstring): a task
    supplies ``layout``, ``keyframes`` and ``goal_reached``."""

    name: ClassVar[str]
    category: ClassVar[TaskKind]
    coordination: ClassVar[str]
    description: ClassVar[str]
    # where the person who talks to the robot stands (world frame, head height): the operator's place at
    # the near edge of the table, behind the line of the arm bases; "toward me" resolves against it
    person_at: ClassVar[tuple[float, float, float]] = (-0.45, 0.0, 0.45)
    # Body pairs that may touch without that being a collision (the second hand on a carried pot's
    # handle, the sponge on the held plate); ``left_hand`` / ``right_hand`` stand for every body of
    # that gripper (the end-effector body and below).
    allowed_contacts: ClassVar[tuple[tuple[str, str], ...]] = ()
    # The scene keypoints the task policy observes (beside the start end-effector positions and
    # grippers). Variation-specific objects are not observed: the policy is blind to them, as a
    # skill trained without them would be.
    observation_keypoints: ClassVar[tuple[str, ...]] = ()
    # Where the layout (drawn for the ALOHA pair) goes on another robot: moved by (dx, dy) m over the
    # table (``Layout.shifted``), by embodiment; each value lies inside the shifts under which the scripted
    # skill succeeds on 50 seeds of that robot (README, "Kitchen tasks", "On the dual Franka").
    layout_offsets: ClassVar[dict[str, tuple[float, float]]] = {}
    # Layout changes by embodiment (a deeper shelf, another grasp), under the variation's own changes
    layout_changes: ClassVar[dict[str, dict[str, Any]]] = {}
    # The task's own ModulationConfig defaults (field: value), measured on its Table III row; a user's
    # ``--set`` and a method's preset go on top (``session.task_config``)
    modulation: ClassVar[dict[str, Any]] = {}

    def __init__(self, embodiment: str = "aloha") -> None:
        self.embodiment = embodiment
        self.layout_offset: tuple[float, float] = self.layout_offsets.get(embodiment, (0.0, 0.0))
        self.variations: dict[str, Variation] = load_variations(self.name)

    def placement(self) -> list[Any]:
        """The robot and how this task's layout sits on it: what a cache of results must tell apart."""
        return [self.embodiment, self.layout_offset, self.layout_changes.get(self.embodiment)]

    # -- to be supplied by each task ----------------------------------------------------------

    @abstractmethod
    def layout(self, rng: np.random.Generator, changes: dict[str, Any]) -> Layout:
        """Object poses, keypoints, regions and the start pose of one seed under a variation's changes."""

    @abstractmethod
    def keyframes(self, scene: Scene, rng: np.random.Generator, noise: float, plan: dict[str, Any]) -> list[Keyframe]:
        """The scripted skill (after the start pose, which is implied); ``plan`` holds a variation's
        hand-made adaptation (e.g. another goal), empty for the nominal skill."""

    @abstractmethod
    def goal_reached(self, execution: Execution, scene: Scene) -> Outcome:
        """The task's own goal on executed motions (``success`` adds contacts, coordination, tracking)."""

    # -- scenes --------------------------------------------------------------------------------

    def variation(self, name: str | None) -> Variation | None:
        if name is None or name == "nominal":
            return None
        if name not in self.variations:
            raise TaskError(
                f"task {self.name!r}: unknown variation {name!r} (expected one of {', '.join(self.variations)})"
            )
        return self.variations[name]

    def scene(self, seed: int, variation: str | None = None, shapes: dict[str, Any] | None = None) -> Scene:
        """The scene of ``seed`` (object poses randomised) under ``variation`` (None: nominal); ``shapes``:
        object geometry changes on top (``shape_changes``, for demonstrations)."""
        var = self.variation(variation)
        changes = {**self.layout_changes.get(self.embodiment, {}), **(shapes or {}), **(var.changes if var else {})}
        layout = self.layout(np.random.default_rng(seed), changes)
        if any(self.layout_offset):
            layout = layout.shifted(*self.layout_offset)
        robot = self.robot_for(layout)
        q0 = self._solve_start(robot, layout, seed)
        return Scene(
            task=self.name,
            embodiment=self.embodiment,
            objects=layout.objects,
            keypoints={**layout.keypoints, PERSON: np.asarray(self.person_at, dtype=np.float64)},
            held_points=layout.held_points,
            regions=layout.regions,
            start=StartState(q0, layout.start_pos, layout.start_rot, layout.start_grip),
            obstacles=layout.obstacles,
            allowed_contacts=tuple(self.allowed_contacts),
            meta=SceneMeta(seed=seed, variation=variation or "nominal", **layout.meta),
        )

    def robot_for(self, layout: Layout | Scene) -> DualArm:
        """The scene model for this layout's set of objects, with the layout's object poses set: the
        compiled model is cached by shapes and shared; the state is this call's own (``DualArm.fork``)."""
        signature = tuple(_signature(o) for o in layout.objects.values())
        robot = _scene_robot(self.embodiment, signature, self.allowed_contacts).fork()
        for obj in layout.objects.values():
            if obj.holder is not None:
                continue
            mocap = robot.model.body_mocapid[robot.model.body(obj.name).id]
            robot.data.mocap_pos[mocap] = obj.pos
            robot.data.mocap_quat[mocap] = _quat(yaw_rotation(obj.yaw))
        return robot

    def _solve_start(self, robot: DualArm, layout: Layout, seed: int) -> np.ndarray:
        result = robot.ik(layout.start_pos, layout.start_rot, seed=seed)
        if not result.success.all():
            raise TaskError(
                f"task {self.name!r}, seed {seed}: the start pose is not reachable "
                f"(position errors {result.pos_error.round(4).tolist()} m)"
            )
        q0 = result.q[0]
        hits = robot.collisions(q0, layout.start_grip)[0]
        if hits.any:
            first = hits.contacts[0]
            raise TaskError(
                f"task {self.name!r}, seed {seed}: the start state collides "
                f"({first.kind}: {first.body1} - {first.body2})"
            )
        return q0

    # -- observation ---------------------------------------------------------------------------

    def observation_names(self) -> list[str]:
        names = [f"{arm}.{c}" for arm in ("left", "right") for c in "xyz"] + ["left.grip", "right.grip"]
        return names + [f"{k}.{c}" for k in self.observation_keypoints for c in "xyz"]

    def observation(self, scene: Scene) -> np.ndarray:
        """The policy's observation ``(O,)``: start end-effector positions, grippers, keypoints."""
        parts = [scene.start.pos.ravel(), scene.start.grip, *(scene.keypoints[k] for k in self.observation_keypoints)]
        return np.concatenate(parts).astype(np.float64)

    # -- demonstrations ------------------------------------------------------------------------

    def demo(
        self, scene: Scene, rng: np.random.Generator, noise: float = 1.0, plan: dict[str, Any] | None = None
    ) -> torch.Tensor:
        """One scripted motion ``(1, 16, 20)`` (relative Motion layout) from ``scene.start``."""
        frames = [
            Keyframe(0.0, scene.start.pos, scene.start.rot, scene.start.grip),
            *self.keyframes(scene, rng, noise, plan or {}),
        ]
        return interpolate_keyframes(frames)

    def broad_plan(self, scene: Scene, rng: np.random.Generator) -> dict[str, Any]:
        """A random plan within what the task means (any goal its success predicate accepts, a carry
        height, an approach), for demonstrations that teach a policy the task rather than one path; a
        task without one returns ``{}`` (the nominal skill)."""
        return {}

    def shape_changes(self, rng: np.random.Generator) -> dict[str, Any]:
        """Random object geometry within what the task means (a plate or a pan of any plausible size),
        as ``layout`` changes, for demonstrations that teach a policy the task on objects of any size:
        where the holding hand starts and the keypoints it observes move with the size (not all of it
        is observed: a platter's length is not), and a policy that saw one size only drifts the holding
        hand by centimetres on another. A task without one returns ``{}``."""
        return {}

    def adapted_demo(self, scene: Scene, variation: str, rng: np.random.Generator | None = None) -> torch.Tensor:
        """The hand-made adapted motion of ``variation`` (its ``adapted`` plan), ``(1, 16, 20)``."""
        var = self.variation(variation)
        if var is None:
            raise TaskError("adapted_demo needs a variation")
        return self.demo(scene, rng or np.random.default_rng(0), noise=0.0, plan=dict(var.adapted))

    # -- execution and success -----------------------------------------------------------------

    def execute(self, motion: torch.Tensor, scene: Scene, tracked: Execution | None = None) -> Execution:
        """Execute motions ``(B, 16, 20)`` in ``scene`` (IK tracking, ``tasks.execution.track``). ``tracked``:
        that tracking already done for this very batch (the safety gate's, ``Selection.tracked``), used
        instead of tracking again when its commanded poses are the batch's."""
        if tracked is not None and tracked.commands(motion, scene):
            return replace(tracked, free=dict(tracked.free))  # its arrays shared, what a task adds its own
        return track(self.robot_for(scene), motion, scene)

    def success(self, execution: Execution, scene: Scene) -> Outcome:
        """Goal reached, no collision of the robot or what it holds, and (sym tasks) the two grippers
        kept their relative pose (the carried object was not dropped)."""
        parts = [self.goal_reached(execution, scene), no_collisions(execution)]
        if self.category == "sym":
            parts.append(grasp_kept(execution, scene))
        parts.append(Outcome.check(execution.tracking_error.max(axis=(1, 2)) < 0.01, "not tracked (IK error > 1 cm)"))
        return Outcome.combine(*parts)


def interpolate_keyframes(frames: list[Keyframe], steps: int = HORIZON) -> torch.Tensor:
    """Minimum-jerk interpolation between keyframes (positions, rotations by geodesic, grippers) at
    ``steps`` evenly spaced times -> relative motion ``(1, steps, 20)``."""
    from bisail.core.rotations import so3_exp, so3_log

    s = np.linspace(0.0, 1.0, steps)
    times = np.array([f.s for f in frames])
    if times[0] != 0.0 or times[-1] != 1.0 or np.any(np.diff(times) <= 0):
        raise TaskError(f"keyframes: expected increasing times from 0 to 1, got {times.tolist()}")
    pos, rot, grip = np.empty((steps, 2, 3)), np.empty((steps, 2, 3, 3)), np.empty((steps, 2))
    for k, t in enumerate(s):
        i = min(int(np.searchsorted(times, t, side="right")) - 1, len(frames) - 2)
        a, b = frames[i], frames[i + 1]
        u = float(min_jerk(np.clip((t - a.s) / (b.s - a.s), 0.0, 1.0)))
        pos[k] = a.pos + u * (b.pos - a.pos)
        grip[k] = a.grip + u * (b.grip - a.grip)
        rel = torch.as_tensor(np.swapaxes(a.rot, -1, -2) @ b.rot)
        rot[k] = a.rot @ so3_exp(u * so3_log(rel)).numpy()
    poses = BimanualPoses(*(torch.as_tensor(x)[None] for x in (pos, rot, grip)))
    return encode(poses).float()


def _signature(o: SceneObject) -> tuple:
    grasp = None if o.grasp is None else np.asarray(o.grasp, dtype=np.float64).round(6).tobytes()
    return (o.name, o.shape, tuple(np.round(o.size, 6)), o.role, o.holder, grasp, tuple(o.rgba))


def _grasp(raw: bytes | None) -> np.ndarray | None:
    return None if raw is None else np.frombuffer(raw).reshape(4, 4)


def _gripper_root(world: mujoco.MjSpec, spec: Any, side: str) -> Any:
    """The body a gripper hangs from: the deepest common ancestor of the end-effector body and the
    finger joints' bodies (ALOHA's fingers hang below its end-effector body, which is that body; the
    Panda's hang beside its grasp-target body, from the hand)."""

    def chain(body: Any) -> list[str]:
        names = []
        while body.name != "world":
            names.append(body.name)
            body = body.parent
        return names[::-1]

    arm, pre = spec.arms[side], prefix(spec, side)
    chains = [chain(world.body(pre + arm.ee.body))]
    chains += [chain(world.joint(pre + j).parent) for j in (arm.gripper.joints if arm.gripper else [])]
    common = 0
    while all(len(c) > common for c in chains) and len({c[common] for c in chains}) == 1:
        common += 1
    return world.body(chains[0][common - 1])


@lru_cache(maxsize=32)
def _scene_robot(embodiment: str, signature: tuple, allowed: tuple[tuple[str, str], ...]) -> DualArm:
    """A ``DualArm`` with the scene's objects added (one per embodiment and set of object shapes): a
    shared template that nobody changes (``robot_for`` hands out forks of it)."""
    spec = load_spec(embodiment)
    objects = [
        SceneObject(name, shape, size, np.zeros(3), 0.0, rgba, role, holder, _grasp(g))
        for (name, shape, size, role, holder, g, rgba) in signature
    ]

    def extend(world: mujoco.MjSpec) -> None:
        for obj in objects:
            if obj.holder is None:
                body = world.worldbody.add_body(name=obj.name, mocap=True)
                body.add_geom(name=obj.name, **_geom_kwargs(obj))
                continue
            side = SIDES[obj.holder]
            ee = spec.arms[side].ee
            parent = world.body(prefix(spec, side) + ee.body)
            site = np.eye(4)
            site[:3, 3] = ee.pos
            rot = np.empty(9)
            mujoco.mju_quat2Mat(rot, np.asarray(ee.quat, dtype=np.float64))
            site[:3, :3] = rot.reshape(3, 3)
            assert obj.grasp is not None  # a held object has its grasp (SceneObject)
            pose = site @ obj.grasp
            body = parent.add_body(name=obj.name, pos=pose[:3, 3].tolist(), quat=_quat(pose[:3, :3]))
            body.add_geom(name=obj.name, **_geom_kwargs(obj))

        def bodies(name: str) -> list[str]:
            if name not in ("left_hand", "right_hand"):
                return [name]
            root = _gripper_root(world, spec, SIDES[("left_hand", "right_hand").index(name)])
            return [root.name, *(b.name for b in root.find_all(mujoco.mjtObj.mjOBJ_BODY))]

        names = {o.name for o in objects}
        for a, b in allowed:
            if not {a, b} - {"left_hand", "right_hand"} <= names:
                continue  # a pair for an object this variation does not have
            for name_a in bodies(a):
                for name_b in bodies(b):
                    world.add_exclude(bodyname1=name_a, bodyname2=name_b)

    return DualArm(spec, extend)
