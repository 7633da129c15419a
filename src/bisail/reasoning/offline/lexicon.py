"""The offline reasoner's knowledge, as data (``reasoning/data/lexicon.yaml``), and phrase matching."""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path
from typing import Any

from bisail.core.files import read_data
from bisail.reasoning.offline.text import ReasoningError

LEXICON = Path(__file__).parents[1] / "data" / "lexicon.yaml"


@cache
def lexicon() -> dict[str, Any]:
    data = read_data(LEXICON, "lexicon", "yaml", error=ReasoningError)
    if not isinstance(data, dict) or data.get("version") != 1:
        raise ReasoningError(f"{LEXICON}: expected a version 1 lexicon")
    return data


@cache
def _pattern(phrase: str) -> re.Pattern[str]:
    return re.compile(r"\b" + r"\s+".join(re.escape(w).replace(r"\*", r"\w*") for w in phrase.lower().split()) + r"\b")


def has(text: str, phrase: str) -> bool:
    """``phrase`` (words, ``*`` a word prefix) occurs in the normalised ``text`` on word boundaries."""
    return _pattern(phrase).search(text) is not None


def find(text: str, phrase: str) -> re.Match[str] | None:
    return _pattern(phrase).search(text)


def fill(template: Any, values: dict[str, Any]) -> Any:
    """A lexicon template with ``{name}`` placeholders filled (a whole-string placeholder keeps its type)."""
    if isinstance(template, str):
        if template.startswith("{") and template.endswith("}") and template[1:-1] in values:
            return values[template[1:-1]]
        return template.format(**values) if "{" in template else template
    if isinstance(template, list):
        return [fill(t, values) for t in template]
    if isinstance(template, dict):
        return {k: fill(v, values) for k, v in template.items()}
    return template
