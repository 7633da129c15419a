"""Task variations as data (paper Sec. V-E): ``tasks/data/<task>.yaml`` beside this file.

A variation is an object, environment or human-preference change: the scene change (keys the task's
``layout`` reads), at least five feedback phrasings, the coordination category the adaptation
implies, a ground-truth intent predicate (``bisail.tasks.predicates``, independent of the reward
code), an annotated Objective (plain JSON here; ``bisail.reasoning`` validates it) and the plan of a
hand-made adapted motion that meets the intent (used by the tests and as a reference).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from bisail.core.errors import TaskError
from bisail.core.files import read_data
from bisail.tasks.intents import Intent, parse_intent

DATA_DIR = Path(__file__).parent / "data"
KINDS = ("object", "environment", "preference")


@dataclass(frozen=True)
class Variation:
    name: str
    kind: Literal["object", "environment", "preference"]
    description: str
    changes: dict[str, Any]
    feedback: tuple[str, ...]
    coordination: str
    intent: Intent
    objective: dict[str, Any]
    adapted: dict[str, Any]


def load_variations(task: str, path: Path | None = None) -> dict[str, Variation]:
    """The variations of ``task`` (empty when the task has no data file)."""
    path = path or DATA_DIR / f"{task}.yaml"
    if not path.is_file():
        return {}
    raw = read_data(path, "variations file", "yaml", error=TaskError)
    out = {}
    for name, v in (raw or {}).get("variations", {}).items():
        try:
            var = Variation(
                name=name,
                kind=v["kind"],
                description=v["description"],
                changes=dict(v.get("changes") or {}),
                feedback=tuple(v["feedback"]),
                coordination=v["coordination"],
                intent=parse_intent(v["intent"], f"{path}: variation {name!r} intent"),
                objective=dict(v["objective"]),
                adapted=dict(v.get("adapted") or {}),
            )
        except (KeyError, TypeError) as exc:
            raise TaskError(f"{path}: variation {name!r} lacks or mistypes {exc}") from None
        if var.kind not in KINDS or len(var.feedback) < 5:
            raise TaskError(f"{path}: variation {name!r}: expected kind in {KINDS} and at least 5 feedback phrasings")
        out[name] = var
    return out
