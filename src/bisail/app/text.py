"""The app's words: a round's ESA-CoT steps, Objective terms, safety verdict and outcome as Markdown
for the page. Pure functions of a ``Round``; every text that came from a person or a model is
escaped, so nothing said is ever read as markup."""

from __future__ import annotations

import re

from bisail.reasoning.objective import Objective
from bisail.session import Round

STEP_TITLES = {"intent": "1. User intent", "context": "2. Task context", "augmentation": "3. Embodied augmentation",
               "objective": "4. Adaptation objective"}  # fmt: skip
_MARKUP = re.compile(r"([\\`*_{}\[\]()#+\-.!|<>~])")


def escape(text: str) -> str:
    """``text`` with every Markdown and HTML special character escaped, on one line."""
    return _MARKUP.sub(r"\\\1", " ".join(str(text).split()))


def one_line(exc: BaseException) -> str:
    """An error as the one line the page shows: ``bisail: error: ...`` for the package's own errors, the
    error's type otherwise (a backend that timed out, a refused connection)."""
    from bisail.core.errors import BisailError

    text = " ".join(str(exc).split()) or type(exc).__name__
    return f"bisail: error: {text}" if isinstance(exc, BisailError) else f"error ({type(exc).__name__}): {text}"


def steps_markdown(r: Round) -> str:
    """The four ESA-CoT steps, one paragraph each (a retry has none: it says so)."""
    if not r.steps:
        of = (r.retry_of or 0) + 1
        return (f"*round {r.index + 1} is a retry of round {of}: another draw of the search, on its objective as "
                "the reflection refined it (as it was, if nothing was executed)*")  # fmt: skip
    lines = [f"**{STEP_TITLES.get(k, escape(k))}**: {escape(v)}" for k, v in r.steps.items()]
    return "\n\n".join(lines)


def term_line(term: dict) -> str:
    """One reward term, readable: ``keep away — point bowl.center, obstacle lamp, margin 0.05 (weight 1)``."""
    kind = str(term.get("kind", "term")).replace("_", " ")
    weight = term.get("weight", 1.0)
    args = [f"{k} {_value(v)}" for k, v in term.items() if k not in ("kind", "weight") and v is not None]
    return f"{escape(kind)} — {escape(', '.join(args))} (weight {weight:g})"


def _value(v: object) -> str:
    if isinstance(v, float):
        return f"{v:g}"
    if isinstance(v, list | tuple):
        return "(" + ", ".join(_value(x) for x in v) + ")"
    return str(v)


def objective_markdown(objective: Objective) -> str:
    """The coordination category, each reward term on its own line, and the rationale."""
    data = objective.model_dump()
    lines = [f"**coordination**: {escape(data['coordination'])}"]
    lines += [f"- {term_line(t)}" for t in data["terms"]]
    if data.get("rationale"):
        lines += ["", f"*{escape(data['rationale'])}*"]
    return "\n".join(lines)


def safety_markdown(r: Round) -> str:
    """The safety gate's one line for the round."""
    line = escape(r.selection.line())
    return line if r.executed is not None else f"**stopped**: {line}"


def outcome_rows(r: Round) -> list[tuple[str, str, str]]:
    """``(what, before, after)`` rows of the outcome: reward, intent, task, coordination; empty when
    nothing was executed."""
    out = r.outcome
    if out is None:
        return []
    rows = [("reward", f"{out.base_reward:.3f}", f"{out.reward:.3f}")]
    if out.intent is not None:
        rows.append(("intent", _ok(out.base_intent), _ok(out.intent)))
    rows.append(("task", _ok(out.base_task_success), _ok(out.task_success)))
    pos, rot = out.coordination_error
    rows.append((f"coordination {r.objective.coordination}", "-", f"{pos * 100:.2f} cm / {rot:.3f} rad"))
    return rows


def _ok(flag: bool | None) -> str:
    return "-" if flag is None else "yes" if flag else "no"


def outcome_markdown(r: Round) -> str:
    """The outcome as a table (before: the motion the round adapts; after: the executed one), the task's
    reasons when it fails and the reflection's verdict."""
    rows = outcome_rows(r)
    if not rows:
        return "**outcome**: nothing was executed (no motion passed the safety gate)"
    after = "adapted" if r.selection.source == "adapted" else escape(r.selection.source)
    lines = [f"**outcome** (round {r.index + 1})", "", f"| | before | {after} |", "|---|---|---|"]
    lines += [f"| {escape(a)} | {b} | {c} |" for a, b, c in rows]
    assert r.outcome is not None
    if not r.outcome.task_success:
        lines += ["", "task fails: " + escape("; ".join(r.outcome.task_reasons))]
    if r.reflection is not None:
        ref = r.reflection
        verdict = "success" if ref.success else "not yet: " + escape(", ".join(ref.unmet) or "see rules")
        lines += [
            "",
            f"reflection: {verdict}" + ("" if ref.success else " — Try again refines it or draws again"),
        ]
    return "\n".join(lines)
