"""Step 3 of the offline reasoner: negation and its scope. "Never on the right half" must not reach the
right half; "not so high" means lower; "anywhere but the upper board" rules the upper board out.

A cue ("don't", "never", "not", "no", "avoid", "anywhere but", "keep out of" ...) opens a scope that
runs to the end of its clause or to a "but" / "instead". Inside a scope a side word becomes its
complement ("never on the right half" -> the left half) and a degree word its antonym ("not so high"
-> "lower"); ``negated`` tells a later step whether a phrase it found lies inside a scope.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

CUES = (
    "don't", "dont", "do not", "never", "not", "no", "avoid", "without", "except", "anywhere but", "anything but",
    "other than", "rather than", "instead of", "stay off", "keep off", "keep out of", "stay out of", "stay away from",
    "keep away from", "nothing on", "leave out", "skip", "ignore", "apart from", "stay clear of", "keep clear of",
    "steer clear of", "mustn't", "shouldn't", "can't", "cannot", "won't", "no need to",
)  # fmt: skip
LEAVE_ALONE = re.compile(r"\bleave\b(?=(?:\s+[\w']+){1,6}\s+alone\b)")  # "leave the left half alone": a cue
CUE = re.compile(r"\b(?:" + "|".join(re.escape(c) for c in sorted(CUES, key=len, reverse=True)) + r")\b")
END = re.compile(r"\b(?:but|instead|rather|alone)\b")  # "leave the left half alone" ends at "alone"
SIDES = {"left": "right", "right": "left", "near": "far", "far": "near", "front": "back", "back": "front"}
# "not so high": the degree word's opposite, as a comparative the direction step knows
ANTONYMS = {
    "high": "lower", "higher": "lower", "low": "higher", "lower": "higher", "thick": "thinner", "thicker": "thinner",
    "thin": "thicker", "thinner": "thicker", "deep": "shallower", "deeper": "shallower", "far": "closer",
    "big": "smaller", "bigger": "smaller", "wide": "narrower", "wider": "narrower", "hard": "gentler",
    "fast": "slower", "quick": "slower", "much": "less",
}  # fmt: skip
DEGREE = re.compile(r"\b(?:not|n't|no|never)\s+(?:so|too|as|that)\s+(" + "|".join(ANTONYMS) + r")\b")


@dataclass(frozen=True)
class Negated:
    text: str  # the clause with its negated sides and degrees rewritten
    scopes: tuple[tuple[int, int], ...]  # character spans of ``text`` inside a negation
    flipped: tuple[str, ...]  # what was rewritten ("right -> left", "not so high -> lower")


def scopes(text: str) -> list[tuple[int, int]]:
    """Spans from each cue to the end of the clause or to a "but" / "instead"."""
    out = []
    for m in CUE.finditer(text):
        end = END.search(text, m.end())
        out.append((m.start(), end.start() if end else len(text)))
    return out


def negated(spans: tuple[tuple[int, int], ...] | list[tuple[int, int]], start: int) -> bool:
    return any(a <= start < b for a, b in spans)


def apply(text: str) -> Negated:
    """Rewrite a normalised clause's negated sides and degrees (module docstring)."""
    flipped = []

    def degree(m: re.Match[str]) -> str:
        flipped.append(f"{m.group(0).strip()} -> {ANTONYMS[m.group(1)]}")
        return ANTONYMS[m.group(1)]

    text = DEGREE.sub(degree, text)
    text = LEAVE_ALONE.sub("avoid", text)
    spans = scopes(text)
    pieces, last, holes = [], 0, []
    for m in re.finditer(r"\b(" + "|".join(SIDES) + r")\b", text):
        side = m.group(1)
        if not negated(spans, m.start()):
            continue
        # "the back" is a side; "back" as in "bring it back" is a direction, left alone
        if side == "back" and not re.search(r"\b(?:the|to|toward|towards)\s+$", text[: m.start()]):
            continue
        pieces += [text[last : m.start()], SIDES[side]]
        at = sum(len(x) for x in pieces) - len(SIDES[side])
        holes.append((at, at + len(SIDES[side])))
        last = m.end()
        flipped.append(f"not {side} -> {SIDES[side]}")
    rewritten = "".join([*pieces, text[last:]])
    # a flipped side says what is wanted ("not the left burner" -> the right burner): outside the scope
    spans = []
    for a, b in scopes(rewritten):
        for h0, h1 in sorted(h for h in holes if a <= h[0] < b):
            spans.append((a, h0))
            a = h1
        spans.append((a, b))
    return Negated(rewritten, tuple((a, b) for a, b in spans if b > a), tuple(flipped))
