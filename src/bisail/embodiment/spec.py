"""The robot description file: which model, which joints make each arm, where the end effectors are.

Built-in embodiments are such files (``robots/*.yaml`` in this package); a user's own robot is one
more (README, "Your own robot"). Paths may be absolute, relative to the file, or ``pkg://module/path``
inside an installed Python package (so the ALOHA and Panda models are read from their wheels).
"""

from __future__ import annotations

import importlib.util
import math
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from bisail.core.errors import EmbodimentError, MissingDependencyError
from bisail.core.files import read_data

Side = Literal["left", "right"]  # an arm of a dual-arm robot

BUILTIN_DIR = Path(__file__).parent / "robots"
MAX_DESCRIPTION_BYTES = 1 << 20  # a description is a few hundred bytes; 1 MiB bounds a hostile one
# Which pip extra provides a module that a built-in description reads from.
_EXTRA_FOR_MODULE = {"pybullet_data": "franka"}

Metres = Annotated[float, Field(ge=-100, le=100)]  # a robot, a table: metres, not light years
Vec3 = tuple[Metres, Metres, Metres]
Quat = tuple[float, float, float, float]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


def _nonzero_quat(quat: Quat) -> Quat:
    """A quaternion must be a rotation: a zero one is refused (MuJoCo would read it as the identity)."""
    if math.sqrt(sum(v * v for v in quat)) < 1e-6:
        raise ValueError("quaternion (w, x, y, z) must not be zero")
    return quat


class Pose(_Strict):
    """A rigid transform: position (m) and scalar-first unit quaternion (w, x, y, z)."""

    pos: Vec3 = (0.0, 0.0, 0.0)
    quat: Quat = (1.0, 0.0, 0.0, 0.0)

    @field_validator("quat")
    @classmethod
    def _is_rotation(cls, quat: Quat) -> Quat:
        return _nonzero_quat(quat)


class EndEffector(_Strict):
    """The tool frame, fixed on ``body``: z along the approach direction, y along the finger opening."""

    body: str
    pos: Vec3 = (0.0, 0.0, 0.0)
    quat: Quat = (1.0, 0.0, 0.0, 0.0)

    @field_validator("quat")
    @classmethod
    def _is_rotation(cls, quat: Quat) -> Quat:
        return _nonzero_quat(quat)


class Gripper(_Strict):
    """Finger joints and their values when fully open (gripper 1) and closed (gripper 0)."""

    joints: list[str]
    open: list[float]
    closed: list[float]

    @model_validator(mode="after")
    def _same_lengths(self) -> Gripper:
        if not (len(self.joints) == len(self.open) == len(self.closed)):
            raise ValueError("gripper joints, open and closed must have the same length")
        return self


PositiveRate = Annotated[float, Field(gt=0, le=1e4)]  # rad/s or rad/s^2 (m/s, m/s^2 for a prismatic joint)


class ArmSpec(_Strict):
    """One arm. ``model``/``base`` only when each arm is its own file (e.g. one URDF used twice).
    ``max_velocity`` (rad/s) and ``max_acceleration`` (rad/s^2), one per joint, are what the safety
    gate holds every executed motion to (MuJoCo models carry no velocity limits); ``min_position`` /
    ``max_position`` (rad) narrow the model's joint ranges for the gate (a maker's published limits)."""

    joints: list[str] = Field(min_length=1)
    ee: EndEffector
    gripper: Gripper | None = None
    home: list[float] | None = None
    model: str | None = None
    base: Pose | None = None
    max_velocity: list[PositiveRate] | None = None
    max_acceleration: list[PositiveRate] | None = None
    min_position: list[Metres] | None = None
    max_position: list[Metres] | None = None

    @model_validator(mode="after")
    def _home_length(self) -> ArmSpec:
        if self.home is not None and len(self.home) != len(self.joints):
            raise ValueError(f"home has {len(self.home)} values for {len(self.joints)} joints")
        for key in ("max_velocity", "max_acceleration", "min_position", "max_position"):
            values = getattr(self, key)
            if values is not None and len(values) != len(self.joints):
                raise ValueError(f"{key} has {len(values)} values for {len(self.joints)} joints")
        if self.min_position is not None and self.max_position is not None:
            for name, lo, hi in zip(self.joints, self.min_position, self.max_position, strict=True):
                if not lo < hi:
                    raise ValueError(f"joint {name!r}: min_position {lo:g} is not below max_position {hi:g}")
        repeated = sorted({j for j in self.joints if self.joints.count(j) > 1})
        if repeated:
            raise ValueError(f"joint {repeated[0]!r} is listed twice")
        shared = sorted(set(self.joints) & set(self.gripper.joints if self.gripper else []))
        if shared:
            raise ValueError(f"joint {shared[0]!r} is both an arm joint and a gripper joint")
        return self


class Table(_Strict):
    """A box table whose top face is at z = 0 (the world frame's origin is on the table top)."""

    center: tuple[float, float] = (0.0, 0.0)
    size: tuple[float, float] = (1.0, 1.2)
    thickness: float = 0.04


class Box(_Strict):
    """An axis-aligned box in the world frame (m): ``min`` and ``max`` corners."""

    min: Vec3
    max: Vec3

    @model_validator(mode="after")
    def _ordered(self) -> Box:
        if not all(lo < hi for lo, hi in zip(self.min, self.max, strict=True)):
            raise ValueError(f"expected min < max on every axis, got min {list(self.min)} and max {list(self.max)}")
        return self


class RobotSpec(_Strict):
    """A dual-arm robot: either one ``model`` holding both arms, or one ``model`` per arm."""

    name: str
    model: str | None = None
    transform: Pose = Pose()
    remove_bodies: list[str] = []
    arms: dict[Side, ArmSpec]
    table: Table | None = None
    # Where the end effectors may go (the safety gate's workspace box); default: over the table.
    workspace: Box | None = None
    source: Path | None = None  # the file this was read from; relative paths resolve against it

    @model_validator(mode="after")
    def _one_model_per_layout(self) -> RobotSpec:
        if set(self.arms) != {"left", "right"}:
            raise ValueError("arms must name exactly 'left' and 'right'")
        per_arm = [arm.model is not None for arm in self.arms.values()]
        if self.model is None and not all(per_arm):
            raise ValueError("give either a top-level 'model' or a 'model' for each arm")
        if self.model is not None and any(per_arm):
            raise ValueError("give a top-level 'model' or per-arm models, not both")
        return self

    def resolve(self, path: str) -> Path:
        """Resolve a model path (absolute, relative to the description, or ``pkg://module/rest``)."""
        if path.startswith("pkg://"):
            module, _, rest = path[len("pkg://") :].partition("/")
            found = importlib.util.find_spec(module)
            if found is None or not found.submodule_search_locations:
                extra = _EXTRA_FOR_MODULE.get(module)
                hint = f" (pip install 'bisail[{extra}]')" if extra else ""
                raise MissingDependencyError(
                    f"robot '{self.name}': needs the Python package '{module}', which is not installed{hint}"
                )
            resolved = Path(next(iter(found.submodule_search_locations))) / rest
        else:
            resolved = Path(path).expanduser()
            if not resolved.is_absolute() and self.source is not None:
                resolved = self.source.parent / resolved
        if not resolved.is_file():
            raise EmbodimentError(f"robot '{self.name}': model file {resolved} not found")
        return resolved


def builtin_names() -> list[str]:
    return sorted(p.stem for p in BUILTIN_DIR.glob("*.yaml"))


def load_spec(name_or_path: str | Path) -> RobotSpec:
    """Read a built-in embodiment by name, or a user's description file (YAML or JSON)."""
    text_name = str(name_or_path)
    path = BUILTIN_DIR / f"{text_name}.yaml" if text_name in builtin_names() else Path(text_name).expanduser()
    if not path.is_file():
        looks_like_file = path.suffix in {".yaml", ".yml", ".json"} or "/" in text_name
        if looks_like_file:
            raise EmbodimentError(f"{path}: robot description file not found")
        raise EmbodimentError(
            f"unknown embodiment '{text_name}': expected one of {', '.join(builtin_names())} "
            "or a path to a robot description (.yaml/.json)"
        )
    if path.suffix in {".urdf", ".xml"}:
        raise EmbodimentError(
            f"{path}: expected a robot description (.yaml/.json) that names this model and its arms' joints"
        )
    stat = path.stat()
    return _read_spec(path, stat.st_mtime_ns, stat.st_size).model_copy(deep=True)


@lru_cache(maxsize=16)
def _read_spec(path: Path, mtime_ns: int, size: int) -> RobotSpec:
    """One description file read and validated, cached while the file is unchanged (``load_spec`` hands
    out deep copies: a caller cannot change the cached one); a file that fails is not cached."""
    raw = read_data(path, "robot description", max_bytes=MAX_DESCRIPTION_BYTES, error=EmbodimentError)
    if not isinstance(raw, dict):
        raise EmbodimentError(f"{path}: expected a mapping with 'name' and 'arms' at the top level")
    raw.pop("source", None)  # set from where the file was read, not from the file
    try:
        return RobotSpec(**raw, source=path.resolve())
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first["loc"]) or "(top level)"
        raise EmbodimentError(f"{path}: invalid robot description at '{where}': {first['msg']}") from None
