"""Step 2 of the offline reasoner: amounts the words state, in any unit and in words ("three inches",
"half a centimetre", "a few millimetres", "4 cm"), in metres.

Number words become digits with ``word2number``; ``quantulum3`` finds the quantities and their units in
the text (its unit disambiguation by a pickled classifier is switched off: its rule-based one is used);
``pint`` converts each length to metres. A vague count ("a few", "a couple of", "several") reads as a
number before parsing; a quantity that is not a length (a time, a percentage) is no distance.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache

VAGUE = {"a few": "3", "a couple of": "2", "a couple": "2", "several": "3", "a pair of": "2"}
NUMBER_WORDS = set(
    "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen sixteen "
    "seventeen eighteen nineteen twenty thirty forty fifty sixty seventy eighty ninety hundred".split()
)
FRACTIONS = {"half a": "0.5", "half an": "0.5", "a half": "0.5", "a quarter of an": "0.25", "a quarter of a": "0.25",
             "quarter of an": "0.25", "quarter of a": "0.25"}  # fmt: skip
ARTICLE_UNIT = re.compile(r"\b(?:an?|one)\s+(inch|centimet(?:re|er)|millimet(?:re|er)|met(?:re|er)|foot)\b")
MAX_DISTANCE = 1.0  # metres: an Offset term's bound


@dataclass(frozen=True)
class Amount:
    metres: float
    surface: str  # the words that stated it


@cache
def _units():
    import pint

    return pint.UnitRegistry()


@cache
def _parser():
    import quantulum3.classifier as classifier

    classifier.USE_CLF = False  # its classifier is a pickle (never loaded); the rule-based path decides
    from quantulum3 import parser

    return parser


def spell_numbers(text: str) -> str:
    """Runs of number words as digits ("twenty five" -> "25"), with word2number."""
    from word2number import w2n

    words, out = text.split(" "), []
    run: list[str] = []
    for w in [*words, ""]:
        if w in NUMBER_WORDS or (run and w == "and"):
            run.append(w)
            continue
        tail = []
        while run and run[-1] == "and":  # "two and" + a non-number: the "and" is not part of the number
            tail.append(run.pop())
        if run:
            try:
                out.append(str(w2n.word_to_num(" ".join(run))))
            except ValueError:
                out.extend(run)
        out.extend(tail)
        run = []
        out.append(w)
    return " ".join(out).strip()


def amounts(text: str) -> list[Amount]:
    """The lengths ``text`` states, in the order said."""
    text = " " + text.lower() + " "
    for phrase, value in {**FRACTIONS, **VAGUE}.items():
        text = re.sub(rf"\b{phrase}\b", value, text)
    text = ARTICLE_UNIT.sub(r"1 \1", text)
    text = spell_numbers(text)
    text = re.sub(r"\b(\d+) and 0\.5\b", lambda m: f"{int(m.group(1)) + 0.5:g}", text)  # "two and a half"
    if not re.search(r"\d", text):
        return []
    found = []
    for q in _parser().parse(text):
        unit = q.unit.name.removeprefix("per ").strip()  # "0.5 centimetre" may come back as "per centimetre"
        if q.unit.entity.name != "length" and not q.unit.name.startswith("per "):
            continue
        if unit == "inch" and "inch" not in q.surface and '"' not in q.surface:
            continue  # "the left one in the middle": "in" is a preposition
        try:
            metres = float((q.value * _units()(unit.replace(" ", "_"))).to("metre").magnitude)
        except Exception:  # pint names a few units differently; such a quantity is no distance we know
            continue
        if 0 < metres <= MAX_DISTANCE:
            found.append(Amount(metres, q.surface))
    return found


def amount(text: str) -> float | None:
    """The first length ``text`` states, in metres, or None."""
    found = amounts(text)
    return found[0].metres if found else None
