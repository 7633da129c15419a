"""The adaptation ``Objective``: what reasoning hands to modulation (DESIGN.md, "Objective").

``{coordination, terms, rationale}``: ``coordination`` is one of the six categories of the paper's
taxonomy; each term names a primitive of a fixed library with typed arguments. The model is plain
data — validated by pydantic (unknown kinds or fields, wrong types, NaN or infinite numbers are
refused with the field named) and checked against a scene's names by ``check`` — and it is never
executed. ``reward`` (in ``bisail.reasoning.rewards``) turns it into a vectorised score.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from bisail.core.coordination import CATEGORIES, Coordination
from bisail.core.errors import ObjectiveError
from bisail.core.files import loads_json
from bisail.core.scene import Scene

COORDINATIONS = CATEGORIES  # the old name of the six categories
Arm = Literal["left", "right"]
When = Literal["end", "any", "all"]  # at the last step; at some step (best); at every step (mean)
NAMED_DIRECTIONS = {
    "up": (0.0, 0.0, 1.0),
    "down": (0.0, 0.0, -1.0),
    "left": (0.0, 1.0, 0.0),
    "right": (0.0, -1.0, 0.0),
    "forward": (1.0, 0.0, 0.0),
    "backward": (-1.0, 0.0, 0.0),
}
# A direction vector is normalised before use; components beyond 1e3 are a hostile input, not a direction
# (their squares overflow, and the reward would be NaN).
Component = Annotated[float, Field(ge=-1e3, le=1e3)]
Direction = Literal["up", "down", "left", "right", "forward", "backward"] | tuple[Component, Component, Component]


def _nonzero(v: Any) -> Any:
    if isinstance(v, tuple) and sum(x * x for x in v) < 1e-12:
        raise ValueError("direction vector must not be zero")
    return v


class _Term(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)
    weight: float = Field(1.0, gt=0, le=100, description="Relative importance of this term.")


class Reach(_Term):
    """Bring ``point`` to ``target`` (a keypoint, region or object)."""

    kind: Literal["reach"] = "reach"
    point: str = Field(description="'left', 'right' (end effectors) or a held point such as 'bowl.center'.")
    target: str = Field(
        description="A keypoint, region or object name of the scene ('person' is where the person stands)."
    )
    when: When = "end"
    tolerance: float = Field(0.0, ge=0, le=1, description="Distance (m) that counts as reached.")


class KeepAway(_Term):
    """Keep ``point`` at least ``margin`` from ``obstacle`` over the whole motion."""

    kind: Literal["keep_away"] = "keep_away"
    point: str
    obstacle: str = Field(description="An object or keypoint name.")
    margin: float = Field(0.05, ge=0, le=1, description="Clearance (m).")


class PassAbove(_Term):
    """Pass ``point`` high: up to at least ``height`` (m, world z) at some step, or ``margin`` above
    ``obstacle``'s top at every step it is over the obstacle's footprint."""

    kind: Literal["pass_above"] = "pass_above"
    point: str
    obstacle: str | None = None
    height: float | None = Field(None, ge=-1, le=3)
    margin: float = Field(0.05, ge=0, le=1)

    @model_validator(mode="after")
    def _one_reference(self) -> PassAbove:
        if (self.obstacle is None) == (self.height is None):
            raise ValueError("pass_above needs exactly one of obstacle or height")
        return self


class StayInRegion(_Term):
    """Keep ``point`` inside ``region`` (at every step, or at the end)."""

    kind: Literal["stay_in_region"] = "stay_in_region"
    point: str
    region: str
    when: Literal["end", "all"] = "all"


class _Directed(_Term):
    """A term with a ``direction``: a named one or a non-zero vector."""

    direction: Direction

    @field_validator("direction")
    @classmethod
    def _unit(cls, v: Any) -> Any:
        return _nonzero(v)


class Offset(_Directed):
    """Move ``point`` by ``distance`` along ``direction`` relative to the original motion (a point held by
    the non-tool hand moves the held object: with an asym category the other hand follows it)."""

    kind: Literal["offset"] = "offset"
    point: str
    distance: float = Field(ge=-1, le=1, description="Metres along direction (negative: opposite).")
    when: Literal["end", "all"] = Field(
        "end",
        description="'end': where the motion ends moves (put something elsewhere); 'all': every step moves, the "
        "same action done elsewhere (flip, cut, stir from another place).",
    )


class Orientation(_Directed):
    """Point the end effector's ``axis`` along ``direction``."""

    kind: Literal["orientation"] = "orientation"
    arm: Arm
    axis: Literal["x", "y", "z"] = Field("z", description="End-effector axis; z is the approach axis.")
    when: Literal["end", "all"] = "end"


class Gripper(_Term):
    """Open or close ``arm``'s gripper."""

    kind: Literal["gripper"] = "gripper"
    arm: Arm
    state: Literal["open", "closed"]
    when: Literal["end", "all"] = "end"


class Coverage(_Term):
    """Sweep ``point`` over ``region``'s footprint (wiping): the share of a grid of cells over the
    region's x-y within ``radius`` of the path while the point is within ``height`` above its floor."""

    kind: Literal["coverage"] = "coverage"
    point: str
    region: str
    radius: float = Field(0.03, gt=0, le=0.5)
    height: float = Field(0.04, gt=0, le=0.5)


RewardTerm = Annotated[
    Reach | KeepAway | PassAbove | StayInRegion | Offset | Orientation | Gripper | Coverage, Field(discriminator="kind")
]
PRIMITIVES = ("reach", "keep_away", "pass_above", "stay_in_region", "offset", "orientation", "gripper", "coverage")


class Objective(BaseModel):
    """An adaptation objective: a coordination category and weighted reward terms."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)
    coordination: Coordination
    terms: list[RewardTerm] = Field(min_length=1, max_length=16)
    rationale: str = Field("", max_length=2000)

    @classmethod
    def parse(cls, data: str | bytes | dict[str, Any], source: str = "objective") -> Objective:
        """Validate JSON text or a dict; one-line ``ObjectiveError`` naming the first bad field."""
        if isinstance(data, bytes):
            try:
                data = data.decode("utf-8")
            except UnicodeDecodeError:
                raise ObjectiveError(f"{source}: not UTF-8 text") from None
        if isinstance(data, str):
            data = loads_json(data, source, error=ObjectiveError)  # depth bounded, NaN refused
        try:
            return cls.model_validate(data)
        except ValidationError as exc:
            raise ObjectiveError(f"{source}: {_first_error(exc)}") from None

    def check(self, scene: Scene) -> Objective:
        """Raise ``ObjectiveError`` unless every name the terms use exists in ``scene`` (a
        ``bisail.tasks.Scene``); returns self."""
        points, targets = scene.point_names(), scene.target_names()
        for i, term in enumerate(self.terms):
            for field_name in ("point", "target", "obstacle", "region"):
                value = getattr(term, field_name, None)
                if value is None:
                    continue
                known = points if field_name == "point" else list(scene.regions) if field_name == "region" else targets
                if value not in known:
                    raise ObjectiveError(
                        f"objective: terms.{i}.{field_name}: unknown name {value!r} in task "
                        f"{scene.task!r} (expected one of {', '.join(known)})"
                    )
        return self

    def obstacles(self) -> dict[str, str]:
        """The names the ``keep_away`` and ``pass_above`` terms keep the motion clear of -> what they ask
        (``"keep away"``, ``"pass above"``, or both joined), in the order the terms name them."""
        asks: dict[str, list[str]] = {}
        for term in self.terms:
            if isinstance(term, KeepAway | PassAbove) and term.obstacle is not None:
                ask = term.kind.replace("_", " ")
                if ask not in asks.setdefault(term.obstacle, []):
                    asks[term.obstacle].append(ask)
        return {name: ", ".join(kinds) for name, kinds in asks.items()}


def _first_error(exc: ValidationError) -> str:
    err = exc.errors()[0]
    where = ".".join(str(p) for p in err["loc"]) or "(top level)"
    return f"{where}: {err['msg']} (got {err.get('input')!r:.60})"


def objective_json_schema() -> dict[str, Any]:
    """The JSON Schema of ``Objective``, for LLM structured output."""
    return Objective.model_json_schema()
