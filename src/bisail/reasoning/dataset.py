"""The reasoning dataset (paper Table I): every task variation's feedback phrasings with the scene,
the annotated Objective and an annotated reasoning chain; the demonstration / test split; and the
Reasoning Accuracy of a predicted objective.

**Reasoning Accuracy** (RA) of one item: the predicted coordination category is the annotated one,
and every annotated term's primitive and target — the ``target`` of reach, the ``obstacle`` of
keep-away and pass-above (or "height" for a pass-above to a height), the ``region`` of
stay-in-region and coverage, the ``direction`` of an offset, arm and axis of an orientation, arm and
state of a gripper term — appears among the predicted terms (extra predicted terms are allowed and
counted by the term precision reported beside RA).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from bisail.reasoning.objective import Objective

DEMONSTRATIONS = 20


@dataclass(frozen=True)
class ReasoningItem:
    task: str
    variation: str
    kind: str
    feedback: str
    phrasing: int
    objective: dict[str, Any]
    chain: dict[str, str]
    pattern: str = ""  # a held-out item's kind of phrasing (issue 14's patterns), "" for the variation dataset
    amount: float | None = None  # metres every offset of the annotated direction must move (within 30%)
    refuse: str | None = None  # a language code: the right answer is a refusal naming that language


def reasoning_items() -> list[ReasoningItem]:
    """Every (task, variation, phrasing), in a fixed order."""
    from bisail.tasks import TASKS, get_task

    items = []
    for name in TASKS:
        task = get_task(name)
        for var in task.variations.values():
            chain = {
                "intent": var.description,
                "context": f"{name}: {task.description} ({task.category}); coordination {var.coordination}",
                "augmentation": ", ".join(sorted({str(t.get(k)) for t in var.objective["terms"]
                                                  for k in ("target", "obstacle", "region") if t.get(k)})),
                "objective": var.objective.get("rationale", ""),
            }  # fmt: skip
            for i, text in enumerate(var.feedback):
                items.append(ReasoningItem(name, var.name, var.kind, text, i, var.objective, chain))
    return items


def split(items: list[ReasoningItem], demonstrations: int = DEMONSTRATIONS) -> tuple[list, list]:
    """The first phrasing of every second variation, up to ``demonstrations`` items, are the few-shot
    demonstrations; everything else is the test set (no demonstration phrasing is ever tested)."""
    first = [it for it in items if it.phrasing == 0]
    demos = first[::2][:demonstrations]
    chosen = {(d.task, d.variation, d.phrasing) for d in demos}
    return demos, [it for it in items if (it.task, it.variation, it.phrasing) not in chosen]


def term_key(term: Any) -> tuple[str, str]:
    """(primitive, target) of a term (see the module docstring)."""
    kind = term.kind
    if kind == "reach":
        return kind, term.target
    if kind in ("keep_away", "pass_above"):
        return kind, term.obstacle or "height"
    if kind in ("stay_in_region", "coverage"):
        return kind, term.region
    if kind == "offset":
        return kind, str(term.direction)
    if kind == "orientation":
        return kind, f"{term.arm}.{term.axis}"
    return kind, f"{term.arm}.{term.state}"


def score(predicted: Objective, annotated: Objective) -> tuple[bool, float]:
    """(reasoning correct, term precision) of a predicted objective against the annotated one."""
    gold = {term_key(t) for t in annotated.terms}
    pred = {term_key(t) for t in predicted.terms}
    correct = predicted.coordination == annotated.coordination and gold <= pred
    return correct, len(gold & pred) / max(len(pred), 1)
