"""Turning a model's reply into a validated Objective, whatever the reply holds.

A reply is text: ideally one JSON object (the ESA-CoT answer ``{intent, context, augmentation,
objective}`` or a bare Objective), possibly wrapped in prose or a Markdown fence. ``parse_reply``
bounds its size and nesting before parsing, refuses NaN and infinities, extracts the first JSON
object when the reply is not pure JSON, and validates the objective with the pydantic model (unknown
primitives or fields — e.g. a "reward" holding code — are refused by name). Nothing in a reply is
ever evaluated or executed; every failure is one ``ReplyError`` line.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any

from bisail.core.errors import ObjectiveError
from bisail.core.files import json_depth
from bisail.core.scene import Scene
from bisail.reasoning.objective import Objective

MAX_REPLY_CHARS = 1_000_000
MAX_DEPTH = 32
STEPS = ("intent", "context", "augmentation", "reasoning")  # the steps before the objective (CoT: "reasoning")


class ReplyError(ObjectiveError):
    """A model reply that is not a usable Objective (one line, naming what was wrong)."""


@dataclass(frozen=True)
class ReasonedObjective:
    """A validated Objective and the reasoning steps that came with it (empty when absent)."""

    objective: Objective
    steps: dict[str, str] = field(default_factory=dict)


def _refuse_constant(name: str) -> Any:
    raise ReplyError(f"reply: {name} is not a number an objective may hold")


def _first_object(text: str, tries: int = 64) -> Any | None:
    """The first JSON object that parses starting at one of the first ``tries`` ``{`` of ``text``
    (each attempt is linear, so a truncated reply costs at most ``tries`` scans), or None."""
    decoder = json.JSONDecoder(parse_constant=_refuse_constant)
    start = text.find("{")
    for _ in range(tries):
        if start < 0:
            return None
        try:
            return decoder.raw_decode(text, start)[0]
        except json.JSONDecodeError:
            start = text.find("{", start + 1)
    return None


def _loads(text: str) -> Any:
    return json.loads(text, parse_constant=_refuse_constant)


def extract_json(text: Any) -> dict[str, Any]:
    """The reply's JSON object: the whole text, or the first ``{...}`` in it."""
    if not isinstance(text, str):
        raise ReplyError(f"reply: expected text, got {type(text).__name__}")
    if len(text) > MAX_REPLY_CHARS:
        raise ReplyError(f"reply: {len(text):,} characters, more than the {MAX_REPLY_CHARS:,} accepted")
    if json_depth(text) > MAX_DEPTH:
        raise ReplyError(f"reply: JSON nested deeper than {MAX_DEPTH} levels")
    try:
        data = _loads(text)
    except json.JSONDecodeError:
        data = _first_object(text)
        if data is None:
            raise ReplyError("reply: no complete JSON object found (expected the objective as JSON)") from None
    except RecursionError:  # belt and braces: json_depth already bounds this
        raise ReplyError(f"reply: JSON nested deeper than {MAX_DEPTH} levels") from None
    if not isinstance(data, dict):
        raise ReplyError(f"reply: expected a JSON object, got {type(data).__name__}")
    return data


def parse_reply(text: Any, scene: Scene | None = None) -> ReasonedObjective:
    """Validate a model reply into an Objective (checked against ``scene``'s names when given)."""
    data = extract_json(text)
    steps: dict[str, str] = {}
    body = data.get("objective", data) if isinstance(data.get("objective"), dict) else data
    if body is not data:
        unknown = sorted(set(data) - {*STEPS, "objective"})
        if unknown:
            raise ReplyError(f"reply: unexpected fields {', '.join(map(repr, unknown))} beside the objective")
        for step in STEPS:
            value = data.get(step, "")
            steps[step] = value if isinstance(value, str) else json.dumps(value)[:4000]
    objective = Objective.parse(body, source="reply objective")
    if scene is not None:
        objective.check(scene)
    return ReasonedObjective(objective, steps)
