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

VAGUE = {"a few": "3", "a couple of": "2", "a couple": "2", "several": "3", "a pair of": "2", "a dozen": "12"}
NUMBER_WORDS = set(
    "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen sixteen "
    "seventeen eighteen nineteen twenty thirty forty fifty sixty seventy eighty ninety hundred".split()
)
# a length unit as people write it (words, plurals, abbreviations); "in" only where the text says it is one
UNIT = r"(?:millimet(?:re|er)s?|centimet(?:re|er)s?|met(?:re|er)s?|inch(?:es)?|foot|feet|mms?|cms?|ft|m)"
FRACTION_WORDS = {"half": 0.5, "quarter": 0.25, "third": 1 / 3, "tenth": 0.1}
SEVERAL_PARTS = {"three quarters": "0.75", "three quarter": "0.75", "two thirds": "0.667"}  # "... of an inch"
UNICODE_FRACTIONS = {"½": " 1/2", "¼": " 1/4", "¾": " 3/4", "⅓": " 1/3", "⅔": " 2/3", "⅛": " 1/8"}
ABBREVIATIONS = ((r"\bmms\b", "mm"), (r"\bcms\b", "cm"), (r"(\d)\s*(?:in\.|inches|inch)", r"\1 inch"),
                 (r"(\d)\s*in\b(?=\s*(?:$|[,.;!?]|higher|lower|up|down|left|right|further|farther|more|less|closer"
                  r"|back|forward|toward|towards|away|over|across|deeper|thinner|thicker|to the|from|or|and))",
                  r"\1 inch"))  # fmt: skip
_NUM = r"\d+(?:\.\d+)?"
MAX_DISTANCE = 1.0  # metres: an Offset term's bound
MAX_NUMBER_WORDS = 8  # a longer run of number words is read in pieces ("one one one ...")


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


@cache
def load() -> None:
    """Load the quantity parser and the unit registry (their first use takes seconds), once."""
    _parser().parse("1 cm")
    _units()


def spell_numbers(text: str) -> str:
    """Runs of number words as digits ("twenty five" -> "25"), with word2number."""
    from word2number import w2n

    words, out = text.split(" "), []
    run: list[str] = []
    for w in [*words, ""]:
        if (w in NUMBER_WORDS or (run and w == "and")) and len(run) < MAX_NUMBER_WORDS:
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


def _fraction(whole: str | None, num: str, den: str, said: str) -> str:
    """``whole + num / den`` as a plain number, or the words as said when ``den`` is 0."""
    return f"{int(whole or 0) + int(num) / int(den):g}" if int(den) else said


def protect(text: str) -> str:
    """What the reasoner's normalisation and clause split would destroy, as plain numbers first: "½",
    "2 1/2", "5-6 cm", a decimal comma before a unit ("1,5 cm"), an inch mark ('4"')."""
    for char, value in UNICODE_FRACTIONS.items():
        text = text.replace(char, value)
    text = re.sub(r"\b(\d+)\s+(\d+)/(\d+)\b", lambda m: _fraction(m[1], m[2], m[3], m[0]), text)  # "2 1/2"
    text = re.sub(r"(?<![\d.])(\d+)/(\d+)\b", lambda m: _fraction(None, m[1], m[2], m[0]), text)
    text = re.sub(rf"\b({_NUM})\s*[-–]\s*({_NUM})(?=\s*{UNIT}\b)",
                  lambda m: f"{(float(m.group(1)) + float(m.group(2))) / 2:g}", text, flags=re.I)  # fmt: skip
    text = re.sub(rf"(\d),(\d{{1,2}})(?=\s*{UNIT}\b)", r"\1.\2", text, flags=re.I)
    return re.sub(r"(\d)\s*(?:\"|″)", r"\1 inch", text)


def normalise(text: str) -> str:
    """The text with every stated length as ``<number> <unit>``, which quantulum3 reads: number words as
    digits, fractions ("an inch and a half", "a quarter inch", "2 1/2 cm", "three quarters of an inch",
    "½"), ranges as their middle ("5-6 cm", "two or three millimetres", "a centimetre or two"), a decimal
    comma ("1,5 cm"), abbreviations ("3 cms", "4 in.") and vague counts ("a few", "a dozen")."""
    text = " " + protect(text.lower()) + " "
    text = re.sub(r"(?<=\d)-?ish\b|(?<=[a-z])-ish\b", "", text)  # "three-ish centimetres", "5ish cm": about that many
    text = re.sub(r"(?<=[a-z])-(?=[a-z])", " ", text)  # "twenty-five", "quarter-inch", "eight-centimetre"
    for pattern, repl in ABBREVIATIONS:
        text = re.sub(pattern, repl, text)
    text = re.sub(rf"\b(?:an?|one)\s+({UNIT})\s+or\s+(?:two|2)\b", r"1.5 \1", text)  # "a centimetre or two"
    for phrase, value in {**VAGUE, **SEVERAL_PARTS}.items():
        text = re.sub(rf"\b{phrase}\b", value, text)
    text = spell_numbers(text)
    text = re.sub(rf"\b({_NUM})\s+of\s+an?\s+({UNIT})\b", r"\1 \2", text)  # "0.75 of an inch"
    fraction = "|".join(sorted(FRACTION_WORDS, key=len, reverse=True))
    # "(2 and) (a) quarter (of) (an) inch", "half a centimetre"
    text = re.sub(rf"\b(?:({_NUM})\s+and\s+)?(?:an?\s+|one\s+)?({fraction})\s+(?:of\s+)?(?:an?\s+)?({UNIT})\b",
                  lambda m: f"{float(m.group(1) or 0) + FRACTION_WORDS[m.group(2)]:g} {m.group(3)}", text)  # fmt: skip
    text = re.sub(rf"\b(?:an?|one)\s+({UNIT})\b", r"1 \1", text)  # "an inch", "a cm"
    # "1 inch and a half", "2 inches and a quarter"
    text = re.sub(rf"\b({_NUM})\s+({UNIT})\s+and\s+an?\s+({fraction})\b",
                  lambda m: f"{float(m.group(1)) + FRACTION_WORDS[m.group(3)]:g} {m.group(2)}", text)  # fmt: skip
    text = re.sub(
        rf"\b({_NUM})\s+and\s+an?\s+({fraction})\b",
        lambda m: f"{float(m.group(1)) + FRACTION_WORDS[m.group(2)]:g}",
        text,
    )  # "two and a half (cm)"
    # a range in words says its middle: "5 to 6 cm", "2 or 3 mm" ("5-6 cm": protect)
    text = re.sub(rf"\b({_NUM})\s+(?:to|or)\s+({_NUM})\s*({UNIT})\b",
                  lambda m: f"{(float(m.group(1)) + float(m.group(2))) / 2:g} {m.group(3)}", text)  # fmt: skip
    return text


def amounts(text: str) -> list[Amount]:
    """The lengths ``text`` states, in the order said (a number of more than 12 digits is none)."""
    text = re.sub(r"\d{13,}", " ", normalise(text))
    if not re.search(r"\d", text):
        return []
    found = []
    for q in _parser().parse(text):
        unit = q.unit.name.removeprefix("per ").strip()  # "0.5 centimetre" may come back as "per centimetre"
        pieces = unit.endswith(" set")  # "2 cm pieces" comes back as "centimetre set": a length of each piece
        unit = unit.removesuffix(" set")
        if q.unit.entity.name != "length" and not q.unit.name.startswith("per ") and not pieces:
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
