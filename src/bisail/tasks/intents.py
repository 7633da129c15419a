"""The intent predicates' specs, typed: one pydantic model per kind, ``All`` combining several.

A variation's ``intent`` (its YAML) and a task's success checks are parsed into these when they are
read (``parse_intent``), so an unknown kind, a missing or unknown argument or a wrong type is a
one-line ``TaskError`` naming the field, at load time rather than at the first evaluation.
``bisail.tasks.predicates`` evaluates them. Lengths are metres; ``point`` names an end effector
(``left``, ``right``) or a held point, ``region`` a region or an object's footprint.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, ValidationError

from bisail.core.errors import TaskError

Arm = Literal["left", "right"]


class _Spec(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)


class EndsIn(_Spec):
    """The point's last position lies in the region (``tol`` of slack)."""

    kind: Literal["ends_in"] = "ends_in"
    point: str
    region: str
    tol: float = 0.0


class EndsNear(_Spec):
    """The point ends within ``tol`` of a keypoint."""

    kind: Literal["ends_near"] = "ends_near"
    point: str
    keypoint: str
    tol: float


class ClearOf(_Spec):
    """No contact with the object, and every listed point (default: both hands and the held points)
    stays ``margin`` from its solid."""

    kind: Literal["clear_of"] = "clear_of"
    object: str
    points: tuple[str, ...] | None = None
    margin: float = 0.0


class MinHeight(_Spec):
    """The point reaches ``height`` (world z, or above keypoint ``above``) at some state or at the end."""

    kind: Literal["min_height"] = "min_height"
    point: str
    height: float
    above: str | None = None
    at: Literal["any", "end"] = "any"


class MaxHeight(_Spec):
    """The point never goes above ``height`` (world z, or above keypoint ``above``)."""

    kind: Literal["max_height"] = "max_height"
    point: str
    height: float
    above: str | None = None


class HeightAbove(_Spec):
    """The point ends between ``low`` and ``high`` above a keypoint's height."""

    kind: Literal["height_above"] = "height_above"
    point: str
    keypoint: str
    low: float = 0.0
    high: float


class ArmStill(_Spec):
    """The arm's end effector stays within ``tol`` of where the nominal skill put it."""

    kind: Literal["arm_still"] = "arm_still"
    arm: Arm
    tol: float = 0.02


class Covers(_Spec):
    """Wiping: at least ``share`` of a 10 x 10 grid over the region's x-y has the point pass within
    ``radius`` while no higher than ``height`` above the region's floor."""

    kind: Literal["covers"] = "covers"
    point: str
    region: str
    share: float = Field(ge=0, le=1)
    radius: float = 0.03
    height: float = 0.03


class StaysOver(_Spec):
    """Whenever the point is low (at most ``height`` above the region's floor), its x-y lies inside
    the region's (``tol`` of slack)."""

    kind: Literal["stays_over"] = "stays_over"
    point: str
    region: str
    height: float = 0.015
    tol: float = 0.0


class Cuts(_Spec):
    """At least ``count`` through-cuts, neighbours ``spacing`` (min, max) apart, each ``hand`` from the
    holding hand and ``end`` from the carrot's tip, all within ``within`` (lo, hi) of the carrot's
    centre along y when given."""

    kind: Literal["cuts"] = "cuts"
    count: int = Field(2, ge=1)
    spacing: tuple[float, float] = (0.015, 1.0)
    hand: float = 0.025
    end: float = 0.01
    within: tuple[float, float] | None = None


class Flipped(_Spec):
    """A free object ends upside down: its top face's normal points down by more than ``cos``."""

    kind: Literal["flipped"] = "flipped"
    object: str
    cos: float = 0.7


class Gripper(_Spec):
    """The gripper ends open (>= 0.8) or closed (<= 0.2)."""

    kind: Literal["gripper"] = "gripper"
    arm: Arm
    state: Literal["open", "closed"]


class All(_Spec):
    """Every one of ``of`` holds."""

    kind: Literal["all"] = "all"
    of: tuple[Intent, ...] = Field(min_length=1)


Check = EndsIn | EndsNear | ClearOf | MinHeight | MaxHeight | HeightAbove | ArmStill | Covers | StaysOver | Cuts
Intent = Annotated[All | Check | Flipped | Gripper, Field(discriminator="kind")]
All.model_rebuild()
_INTENT: TypeAdapter[Intent] = TypeAdapter(Intent)


def parse_intent(data: Any, source: str = "intent predicate") -> Intent:
    """``data`` (a mapping with a ``kind``, or an already typed spec) as its typed spec; a one-line
    ``TaskError`` naming ``source`` and the field when it is not one."""
    if isinstance(data, _Spec):
        return data  # type: ignore[return-value]
    try:
        return _INTENT.validate_python(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        where = ".".join(str(p) for p in err["loc"])
        raise TaskError(f"{source}: {where + ': ' if where else ''}{err['msg']}") from None
