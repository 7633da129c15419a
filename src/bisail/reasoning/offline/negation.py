"""Step 3 of the offline reasoner: negation and its scope. "Never on the right half" must not reach the
right half; "not so high" means lower; "anywhere but the upper board" rules the upper board out.

A cue ("don't", "never", "not", "no", "avoid", "anywhere but", "keep out of" ...) opens a scope that
runs to the end of its clause or to a "but" / "instead". Inside a scope a side word becomes its
complement ("never on the right half" -> the left half) and a degree word its antonym ("not so high"
-> "lower"); ``negated`` tells a later step whether a phrase it found lies inside a scope. An excess is
the same request said the other way round ("too high" -> "lower", "too far from me" -> "closer to me"):
``excess`` rewrites it, before deixis.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

CUES = (
    "don't", "dont", "do not", "never", "not", "no", "avoid", "without", "except", "anywhere but", "anything but",
    "other than", "rather than", "instead of", "stay off", "keep off", "keep out of", "stay out of", "stay away from",
    "keep away from", "nothing on", "leave out", "skip", "ignore", "apart from", "stay clear of", "keep clear of",
    "steer clear of", "mustn't", "shouldn't", "can't", "cannot", "won't", "no need to",
)  # fmt: skip
LEAVE_ALONE = re.compile(r"\bleave\b(?=(?:\s+[\w']+){1,6}\s+alone\b)")  # "leave the left half alone": a cue
# "leave the right half" (for later): a part of the work left undone, not a place to leave something
LEAVE_PART = re.compile(
    r"\bleave\b(?=\s+(?:the\s+)?(?:\w+\s+)?(?:half|side|part|bit|end|edge|corner)\b(?!\s+(?:on|at|in)\b))"
)
# a cue that takes a noun phrase ("instead of the whole plate, just do the left half"): its scope ends
# where a verb or "just" / "only" begins what is wanted, after the phrase
PHRASE_CUES = ("instead of", "rather than", "other than", "except", "apart from", "anywhere but", "anything but",
               "without")  # fmt: skip
WANTED = re.compile(r"\b(?:just|only|do|use|go|put|set|place|wipe|clean|scrub|cut|slice|stir|flip|move|keep|try|aim)\b")
CUE = re.compile(r"\b(?:" + "|".join(re.escape(c) for c in sorted(CUES, key=len, reverse=True)) + r")\b")
END = re.compile(r"\b(?:but|instead|rather|alone)\b")  # "leave the left half alone" ends at "alone"
DEICTIC = ("left", "right", "near", "far")  # the sides deixis names (deixis.SIDE_OF)
SIDES = {"left": "right", "right": "left", "near": "far", "far": "near", "front": "back", "back": "front"}
# "not so high": the degree word's opposite, as a comparative the direction step knows
ANTONYMS = {
    "high": "lower", "higher": "lower", "low": "higher", "lower": "higher", "thick": "thinner", "thicker": "thinner",
    "thin": "thicker", "thinner": "thicker", "deep": "shallower", "deeper": "shallower", "far": "closer",
    "big": "smaller", "bigger": "smaller", "wide": "narrower", "wider": "narrower", "hard": "gentler",
    "fast": "slower", "quick": "slower", "much": "less", "shallow": "deeper", "narrow": "wider", "small": "bigger",
}  # fmt: skip
DEGREE = re.compile(r"\b(?:not|n't|no|never)\s+(?:so|too|as|that)\s+(" + "|".join(ANTONYMS) + r")\b")
# "less high": the degree's opposite; "not as far to the left": the other side
LESS = re.compile(r"\bless\s+(" + "|".join(ANTONYMS) + r")\b")
NEG = r"\b(?:don't|do not|dont|didn't|never|not|no)\s+((?:[a-z']+\s+){0,3}?)"  # the cue, then up to 3 words kept
LESS_FAR = re.compile(NEG + r"(?:so|as|that|too)\s+far\s+(?:over\s+)?(?:to\s+|towards?\s+)?(?:the\s+)?(left|right)\b")
# a negated degree a few words after its cue: "don't flip it so far from me" -> "flip it closer to me",
# "don't cut so near my fingers" -> "cut further from my fingers", "don't make them so thin" -> "thicker"
NEG_DEGREE = re.compile(
    NEG + r"(?:so|as|that|too)\s+(?:(far\s+(?:away\s+)?from)|((?:close|near)(?:\s+to)?)(?!\s+together)|("
    + "|".join(a for a in ANTONYMS if a not in ("far", "much")) + r"))\b"
)
# "don't raise it that much", "never lift the pan so high": the verb's movement, less of it -> the other way
VERB_DEGREE = re.compile(
    r"\b(?:don't|do not|dont|never|not|no need to)\s+(raise|lift|lower|drop|go up|move up|come up|go down|come down)"
    r"\s+((?:it|them|this|that|the\s+[a-z]+)\s+)?"
    r"(?:up\s+|down\s+)?(?:so|too|as|that|very)\s+(?:much|high|far|low|a lot)\b"
)
OTHER_WAY = {"raise": "lower", "lift": "lower", "lower": "higher", "drop": "higher", "go up": "lower",
             "move up": "lower", "come up": "lower", "go down": "higher", "come down": "higher"}
# a level of the scene's places said after "the" ("never the lower board"): its complement, like a side
LEVELS = {"lower": "upper", "upper": "lower", "top": "bottom", "bottom": "top", "higher": "lower", "highest": "lowest",
          "lowest": "highest", "uppermost": "lowest"}  # fmt: skip
# "too high", "too far from me", "too far to the left": an excess asks for the other way. Applied before
# deixis, so that "too far from me" becomes "closer to me" and is then resolved against the person.
# (not after a negation, which the degree step reads, nor after a preposition: "dropping from too high" says
# what happens, not which way to go)
NOT_BEFORE = r"(?<!\bnot\s)(?<!n't\s)(?<!\bno\s)(?<!\bnever\s)(?<!\bfrom\s)(?<!\bof\s)(?<!\bat\s)(?<!\bwith\s)"
EXCESS = (
    (re.compile(NOT_BEFORE + r"\btoo\s+(?:close|near)\s+together\b"), lambda m: "further apart"),
    (re.compile(NOT_BEFORE + r"\btoo\s+far\s+apart\b"), lambda m: "closer together"),
    (re.compile(NOT_BEFORE + r"\btoo\s+(?:far|much)\s+(?:over\s+)?(?:to\s+|towards?\s+)?(?:the\s+)?(left|right)\b"),
     lambda m: "further " + SIDES[m.group(1)]),
    (re.compile(NOT_BEFORE + r"\btoo\s+far\s+(?:away\s+|off\s+|out\s+)?from\b"), lambda m: "closer to"),
    (re.compile(NOT_BEFORE + r"\btoo\s+(?:close|near)\s+(?:to\s+)?(?=(?:the|me|us|you|your|my|this|that)\b)"),
     lambda m: "further from "),
    (re.compile(NOT_BEFORE + r"\btoo\s+far(?:\s+(?:away|off|out|back))?\b"), lambda m: "closer to me"),
    (re.compile(NOT_BEFORE + r"\btoo\s+(?:close|near)\b"), lambda m: "further away"),
    (re.compile(NOT_BEFORE + r"\btoo\s+(" + "|".join(ANTONYMS) + r")\b"), lambda m: ANTONYMS[m.group(1)]),
    # a fraction or a multiple of a degree: "half as thick" -> "thinner", "twice as high" -> "higher"
    (re.compile(r"\b(?:half|a third|a quarter|a fraction)\s+as\s+(" + "|".join(ANTONYMS) + r")(?:\s+as)?\b"),
     lambda m: ANTONYMS[m.group(1)]),
    (re.compile(r"\b(?:twice|double|three times|two times)\s+as\s+("
                + "|".join(a for a in ANTONYMS if ANTONYMS[a] in ANTONYMS) + r")(?:\s+as)?\b"),
     lambda m: ANTONYMS[ANTONYMS[m.group(1)]]),
)


@dataclass(frozen=True)
class Negated:
    text: str  # the clause with its negated sides and degrees rewritten
    scopes: tuple[tuple[int, int], ...]  # character spans of ``text`` inside a negation
    flipped: tuple[str, ...]  # what was rewritten ("right -> left", "not so high -> lower")
    level_ruled_out: bool = False  # a level of a place was negated ("anything but the top shelf")


def scopes(text: str) -> list[tuple[int, int]]:
    """Spans from each cue to the end of the clause or to a "but" / "instead"."""
    out = []
    for m in CUE.finditer(text):
        end = END.search(text, m.end())
        stop = end.start() if end else len(text)
        if m.group(0) in PHRASE_CUES:
            first = re.search(r"\S+\s", text[m.end() :])  # the phrase's first word stays in the scope
            wanted = WANTED.search(text, m.end() + (first.end() if first else 0))
            stop = min(stop, wanted.start()) if wanted else stop
        out.append((m.start(), stop))
    return out


def negated(spans: tuple[tuple[int, int], ...] | list[tuple[int, int]], start: int) -> bool:
    return any(a <= start < b for a, b in spans)


def excess(text: str) -> tuple[str, list[str]]:
    """Rewrite a normalised clause's excesses as the way wanted ("too high" -> "lower", "too far from
    me" -> "closer to me", "too far to the left" -> "further right"); returns the text and what changed."""
    said = []
    for pattern, wanted in EXCESS:
        def sub(m: re.Match[str], wanted: Any = wanted) -> str:
            said.append(f"{m.group(0).strip()} -> {wanted(m).strip()}")
            return wanted(m)

        text = pattern.sub(sub, text)
    return text, said


def degrees(text: str) -> tuple[str, list[str]]:
    """Rewrite a normalised clause's negated degrees as the way wanted ("not so high" -> "lower", "don't
    carry it so close to me" -> "carry it further from me", "less high" -> "lower"); returns the text and
    what changed. Before deixis, which then resolves "further from me"."""
    flipped = []

    def verb_degree(m: re.Match[str]) -> str:
        wanted = OTHER_WAY[m.group(1)]
        flipped.append(f"{m.group(0).strip()} -> {wanted}")
        return f" {wanted} "

    def less_far(m: re.Match[str]) -> str:
        wanted = f"{m.group(1)}further {SIDES[m.group(2)]}"
        flipped.append(f"{m.group(0).strip()} -> {wanted}")
        return wanted

    def neg_degree(m: re.Match[str]) -> str:
        way = "closer to" if m.group(2) else "further from" if m.group(3) else ANTONYMS[m.group(4)]
        flipped.append(f"{m.group(0).strip()} -> {m.group(1)}{way}")
        return f"{m.group(1)}{way}"

    def degree(m: re.Match[str]) -> str:
        flipped.append(f"{m.group(0).strip()} -> {ANTONYMS[m.group(1)]}")
        return ANTONYMS[m.group(1)]

    text = VERB_DEGREE.sub(verb_degree, text)
    text = LESS_FAR.sub(less_far, text)
    text = NEG_DEGREE.sub(neg_degree, text)
    text = DEGREE.sub(degree, text)
    text = LESS.sub(degree, text)
    return text, flipped


def apply(text: str) -> Negated:
    """Rewrite a normalised clause's negated sides and degrees (module docstring)."""
    text, flipped = degrees(text)
    text = LEAVE_PART.sub("skip", LEAVE_ALONE.sub("avoid", text))
    spans = scopes(text)
    pieces, last, holes, level = [], 0, [], False
    # a side resolved from deixis too ("stay off the half nearest me" -> "... deictic_near" -> the far half)
    flips = {**LEVELS, **SIDES, **{f"deictic_{a}": f"deictic_{b}" for a, b in SIDES.items() if a in DEICTIC}}
    for m in re.finditer(r"\b(" + "|".join(flips) + r")\b", text):
        side = m.group(1)
        if not negated(spans, m.start()):
            continue
        # a level only as a place's adjective: "the lower board" ("lower it", "the top of the vase" are not)
        if side in LEVELS and side not in SIDES and (
            not re.search(r"\b(?:the|that|this)\s+$", text[: m.start()]) or re.match(r"\s+of\b", text[m.end() :])
        ):
            continue
        # "the back" is a side; "back" as in "bring it back" is a direction, left alone
        if side == "back" and not re.search(r"\b(?:the|to|toward|towards)\s+$", text[: m.start()]):
            continue
        pieces += [text[last : m.start()], flips[side]]
        at = sum(len(x) for x in pieces) - len(flips[side])
        holes.append((at, at + len(flips[side])))
        last = m.end()
        flipped.append(f"not {side} -> {flips[side]}")
        level |= side in LEVELS
    rewritten = "".join([*pieces, text[last:]])
    # a flipped side says what is wanted ("not the left burner" -> the right burner): outside the scope
    spans = []
    for a, b in scopes(rewritten):
        for h0, h1 in sorted(h for h in holes if a <= h[0] < b):
            spans.append((a, h0))
            a = h1
        spans.append((a, b))
    return Negated(rewritten, tuple((a, b) for a, b in spans if b > a), tuple(flipped), level)
