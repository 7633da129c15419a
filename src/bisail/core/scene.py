"""The ``Scene`` a task hands to the rest of the system: named objects, keypoints, regions, obstacles,
the points that move with the grippers, and the skill's start state.

It is the vocabulary the online stages exchange (DESIGN.md, "Target layout"): a task builds one in
MuJoCo, reasoning and modulation read it without any simulator, and torch distances to its solids
are in ``bisail.core.distance``.

Everything is numpy, float64, world frame (x forward, y left, z up, metres). Every task scene has
the keypoint ``person``: where the person talking to the robot stands. Object names may hold
dots (``shelf.top``); keypoint names are ``<object>.<where>`` (``shelf.top.center``, ``bowl.rim``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

Shape = Literal["box", "cylinder"]
Role = Literal["fixture", "obstacle", "held"]
SIDE_NAMES = ("left", "right")
PERSON = "person"  # the keypoint of the person's position in every task scene


Size = Literal["top", "radius", "half_height", "half_length"]


@dataclass(frozen=True)
class SceneMeta:
    """Where a scene came from (its ``seed`` and ``variation``) and the task's own sizes that its skill
    and predicates read, metres; a task sets those it has (``None``: not this task's):

    - ``top``: the height of the surface the tool works on (the carrot's top, the pan's or plate's floor);
    - ``radius``: of the carried bowl or pot, or of the pan; ``half_height``: of the carried vessel;
    - ``half_length``: of the carrot; ``plate_half``: the plate's half extents (x, y); ``steak_half``:
      the steak's half extents (x, y, z).
    """

    seed: int = 0
    variation: str = "nominal"
    top: float | None = None
    radius: float | None = None
    half_height: float | None = None
    half_length: float | None = None
    plate_half: tuple[float, float] | None = None
    steak_half: tuple[float, float, float] | None = None

    def size(self, name: Size) -> float:
        """The size ``name``, which the task must have set."""
        return float(self._set(name))

    def extents(self, name: Literal["plate_half", "steak_half"]) -> np.ndarray:
        """The half extents ``name``, which the task must have set, as an array."""
        return np.asarray(self._set(name), dtype=np.float64)

    def _set(self, name: str) -> Any:
        value = getattr(self, name)
        if value is None:
            raise KeyError(f"the scene has no {name} (its task sets none)")
        return value


@dataclass(frozen=True)
class SceneObject:
    """A primitive solid. ``size``: a box's half-extents ``(3,)``, a cylinder's ``(radius, half
    height)``. A held object's world pose is its holder's end-effector pose times ``grasp (4, 4)``;
    ``pos``/``yaw`` are then its pose at the start state."""

    name: str
    shape: Shape
    size: tuple[float, ...]
    pos: np.ndarray  # (3,)
    yaw: float = 0.0
    rgba: tuple[float, float, float, float] = (0.7, 0.7, 0.7, 1.0)
    role: Role = "fixture"
    holder: int | None = None
    grasp: np.ndarray | None = None  # (4, 4) object pose in the holder's end-effector frame

    @property
    def top(self) -> float:
        """Height of the object's top face at its start pose (m)."""
        return float(self.pos[2] + (self.size[2] if self.shape == "box" else self.size[1]))

    @property
    def rotation(self) -> np.ndarray:
        c, s = np.cos(self.yaw), np.sin(self.yaw)
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])

    def distance(self, points: np.ndarray) -> np.ndarray:
        """Distance from points ``(..., 3)`` to the solid at its start pose (0 inside), ``(...)``.

        Numpy and unsigned on purpose: it is the intent predicates' ground truth on executed paths,
        written apart from the rewards' signed torch distance (``core.distance.object_distance``) so that
        a mistake in one does not hide in the other (``tests/test_reasoning_objective.py`` compares them)."""
        local = (np.asarray(points) - self.pos) @ self.rotation  # world -> object frame
        if self.shape == "box":
            outside = np.maximum(np.abs(local) - np.asarray(self.size), 0.0)
            return np.linalg.norm(outside, axis=-1)
        radial = np.maximum(np.linalg.norm(local[..., :2], axis=-1) - self.size[0], 0.0)
        vertical = np.maximum(np.abs(local[..., 2]) - self.size[1], 0.0)
        return np.hypot(radial, vertical)

    def footprint(self) -> np.ndarray:
        """Axis-aligned bounding box ``(2, 3)`` [min, max] of the solid at its start pose."""
        if self.shape == "box":
            corners = np.array(np.meshgrid(*[[-s, s] for s in self.size])).reshape(3, -1).T @ self.rotation.T
            half = np.abs(corners).max(axis=0)
        else:
            half = np.array([self.size[0], self.size[0], self.size[1]])
        return np.stack([self.pos - half, self.pos + half])


@dataclass(frozen=True)
class HeldPoint:
    """A point fixed in arm ``arm``'s end-effector frame at ``offset (3,)`` (m)."""

    arm: int
    offset: np.ndarray


@dataclass(frozen=True)
class StartState:
    """The skill's start: joints ``q (nq,)``, end-effector poses ``pos (2, 3)``, ``rot (2, 3, 3)`` and
    grippers ``grip (2,)`` in ``[0, 1]``."""

    q: np.ndarray
    pos: np.ndarray
    rot: np.ndarray
    grip: np.ndarray


@dataclass
class Scene:
    task: str
    embodiment: str
    objects: dict[str, SceneObject]
    keypoints: dict[str, np.ndarray]  # name -> (3,), static
    held_points: dict[str, HeldPoint]  # name -> point moving with a gripper
    regions: dict[str, np.ndarray]  # name -> (2, 3) [min, max]
    start: StartState
    obstacles: tuple[str, ...] = ()  # objects nothing may touch
    allowed_contacts: tuple[tuple[str, str], ...] = ()  # the task's intended contacts (body names, either order)
    meta: SceneMeta = field(default_factory=SceneMeta)

    def point_names(self) -> list[str]:
        """Names a reward term may use as its moving point: the end effectors and the held points."""
        return [*SIDE_NAMES, *self.held_points]

    def target_names(self) -> list[str]:
        """Names a reward term may use as a target: keypoints, regions and objects."""
        return [*self.keypoints, *self.regions, *self.objects]

    def held_start(self, name: str) -> np.ndarray:
        """A held point's world position at the start state, ``(3,)``."""
        hp = self.held_points[name]
        return self.start.pos[hp.arm] + self.start.rot[hp.arm] @ hp.offset

    def describe(self) -> dict[str, Any]:
        """A JSON-able summary for prompts and reports (positions rounded to mm)."""

        def r(v: np.ndarray | tuple[float, ...]) -> list[float]:
            return [round(float(x), 3) for x in np.asarray(v).ravel()]

        return {
            "task": self.task,
            "objects": {
                n: {"shape": o.shape, "center": r(o.pos), "size": r(o.size), "role": o.role}
                | ({"held_by": SIDE_NAMES[o.holder]} if o.holder is not None else {})
                for n, o in self.objects.items()
            },
            "keypoints": {n: r(p) for n, p in self.keypoints.items()},
            "held_points": {
                n: {"arm": SIDE_NAMES[h.arm], "start": r(self.held_start(n))} for n, h in self.held_points.items()
            },
            "regions": {n: {"min": r(b[0]), "max": r(b[1])} for n, b in self.regions.items()},
            "obstacles": list(self.obstacles),
            "end_effectors": {SIDE_NAMES[s]: r(self.start.pos[s]) for s in range(2)},
        }
