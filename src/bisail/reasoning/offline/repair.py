"""Step 1b of the offline reasoner: the words as meant. People type fast and change their minds in
mid-sentence; this step mends both before anything reads the words.

- **Typos** (``spell``): a word neither English (pyspellchecker's frequency list) nor the lexicon's
  is replaced by the likeliest word within two edits, the lexicon's words first ("lfit" -> "lift",
  "burnr" -> "burner", "spatual" -> "spatula", not "spatial"); chat shorthand ("plz", "u") by its word.
  A word with no candidate stays as said (the embedding layer and the refusal see it).
- **Self-corrections** (``corrections``): "move it left, no wait, right", "lift it 5 cm, make that
  8 cm", "the top shelf. Actually no, keep it on the lower one": in the order said, what follows a
  marker (up to the next) corrects what came before it. A fragment (a side, a direction, an amount, a
  few words with no verb) takes the place of the last thing of its kind said before it; a request of
  its own replaces what came before a marker that only corrects.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Callable, Iterable, Mapping
from typing import Any

from bisail.reasoning.offline import quantities

# chat shorthand that no edit distance reaches
SHORTHAND = {"plz": "please", "pls": "please", "plse": "please", "u": "you", "ur": "your", "thx": "thanks",
             "abt": "about", "cuz": "because", "bc": "because", "tho": "though",
             # contractions typed without their apostrophe: "shouldnt" is no "should" (the "not" is the point)
             "dont": "don't", "doesnt": "doesn't", "didnt": "didn't", "cant": "can't", "wont": "won't",
             "shouldnt": "shouldn't", "couldnt": "couldn't", "wouldnt": "wouldn't", "isnt": "isn't",
             "arent": "aren't", "wasnt": "wasn't", "werent": "weren't", "mustnt": "mustn't", "havent": "haven't",
             "hasnt": "hasn't", "youre": "you're", "ive": "i've", "im": "i'm", "thats": "that's",
             "theres": "there's", "whats": "what's", "itll": "it'll", "youll": "you'll"}  # fmt: skip
# one word spelt two ways, read as the spelling the lexicon uses ("farther back" is "further back")
SPELLINGS = {"farther": "further", "farthest": "furthest"}
# words no edit should touch (and units, ``quantities.UNIT``): fillers a word list of English lacks
KEEP = frozenset("um umm erm er uh uhh hmm hm ok okay".split())
# British spellings: kept when their American form is a word ("realise", "centre", "colour", "metre")
BRITISH = (("ise", "ize"), ("ised", "ized"), ("ising", "izing"), ("isation", "ization"), ("our", "or"),
           ("tre", "ter"), ("tres", "ters"), ("bre", "ber"), ("yse", "yze"), ("ogue", "og"), ("lled", "led"),
           ("lling", "ling"))  # fmt: skip
# what starts a correction of what was just said; "no" only on its own between pauses ("no, the right")
MARKER = re.compile(
    r"(?:\b(?:no\s+wait|wait\s+no|no\s+sorry|sorry\s+no|no\s+no|i\s+mean|i\s+meant|or\s+rather|rather(?!\s+than)|"
    r"make\s+(?:that|it)(?=\s+(?:\d|an?\b|one|two|three|four|five|six|seven|eight|nine|ten|half))|"
    r"scratch\s+that|strike\s+that|correction|on\s+second\s+thoughts?|let\s+me\s+rephrase|actually\s+no|"
    r"no\s+actually|actually|sorry|wait|oops|whoops)\b"
    r"|(?:^|[,.;:!?…—–-])\s*(?:(?:um+|uh+|erm?|oh|ah)\s+)?(?:no|nope|nah)\s*(?=[,.;:!?…—–-]))",
    re.I,
)
PAUSE = r"[\s,.;:!?…—–-]*"
FILLER = re.compile(rf"^{PAUSE}(?:(?:no|nope|nah|wait|sorry|um+|uh+|er+m?|i mean|make that)\b{PAUSE})*", re.I)
TRAILING = re.compile(r"(?:[\s,.;:!?…—–-]*\b(?:no|nope|nah|wait|sorry|um+|uh+|erm?|oh|ah)\b)+[\s,.;:!?…—–-]*$", re.I)
MAX_TRIES, MAX_LETTERS = 12, 14  # unknown words searched a phrase, and the longest searched
# markers that also just lead into more ("actually, closer to me"): a correction only of a thing of its kind
WEAK = re.compile(r"actually|sorry|wait|rather|oops|whoops", re.I)
NEGATION = re.compile(r"\b(?:not|never|don't|do not|dont|isn't|without|except|but|instead|avoid|anywhere)\b", re.I)
ADDING = re.compile(r"\s*(?:also|and|plus|too|as\s+well)\b", re.I)
AXES = (("left", "right"), ("higher", "lower", "up", "down"), ("near", "far", "front", "back",
        "closer", "further", "farther", "forward", "backward", "nearer"), ("thinner", "thicker", "thin", "thick"),
        ("bigger", "smaller", "wider", "narrower", "larger", "big", "small", "wide", "narrow"),
        ("top", "bottom", "upper", "lowest", "highest"))  # fmt: skip
SIDE_WORDS = frozenset(w for axis in AXES for w in axis)
VERB_START = re.compile(
    r"\b(?:put|set|place|move|bring|slide|push|pull|keep|hold|go|stay|stir|wipe|clean|cut|slice|flip|turn|"
    r"carry|avoid|make|use|do|shift|leave|land|aim|take|give|tilt|nudge|lift|raise|lower|drop|try|start)\b"
)


@functools.cache
def _checker() -> Any:
    from spellchecker import SpellChecker

    return SpellChecker(distance=1)  # English's words one edit away; the lexicon's (few) two away, below


def is_english(word: str) -> bool:
    """Whether ``word`` is in English's word list (lower case)."""
    return word.lower() in _checker()


def spell(text: str, vocabulary: Mapping[str, int]) -> tuple[str, list[str]]:
    """``text`` with its typos mended and what was mended ("lfit -> lift"); ``vocabulary``: the
    lexicon's words with how often it uses them (its likelier word first among equally near ones)."""
    domain = vocabulary
    checker = _checker()
    fixes: list[str] = []
    tries = [MAX_TRIES]

    def mend(m: re.Match[str]) -> str:
        word = m.group(0)
        low = word.lower()
        meant = SHORTHAND.get(low) or SPELLINGS.get(low)
        if meant is not None:
            fixes.append(f"{word} -> {meant}")
            return meant
        if len(low) < 3 or len(low) > MAX_LETTERS or low in domain or low in checker or low in KEEP or tries[0] <= 0:
            return word
        if re.fullmatch(quantities.UNIT, low):
            return word
        if any(low.endswith(gb) and low[: -len(gb)] + us in checker for gb, us in BRITISH):
            return word
        tries[0] -= 1  # garbage is not searched word by word without end
        bound = 1.0 if len(low) <= 4 else 2.0
        close = (c for c in domain if abs(len(c) - len(low)) <= 2 and len(c) > 2)
        near = {c: cost for c in close if (cost := _edits(low, c)) <= bound}
        best = max(near, key=lambda c: (-near[c], domain[c], checker.word_usage_frequency(c), c), default=None)
        english = checker.correction(low)  # English's likeliest word one edit away, when the lexicon's is further
        if best is None or (english and english != low and _edits(low, english) < near[best]):
            best = english
        if not best or best == low:
            return word
        fixes.append(f"{word} -> {best}")
        return best

    return re.sub(r"(?<![\w'-])[A-Za-z]+(?![\w'-])", mend, text), fixes


# where each letter sits on a QWERTY keyboard (rows staggered): a slip hits a neighbouring key
KEYS = {c: (r, k + 0.5 * r) for r, row in enumerate(("qwertyuiop", "asdfghjkl", "zxcvbnm")) for k, c in enumerate(row)}


def _swap_cost(x: str, y: str) -> float:
    """One letter typed for another: 1 for a neighbouring key, 1.5 for any other."""
    if x == y:
        return 0.0
    (r0, c0), (r1, c1) = KEYS.get(x, (9, 9)), KEYS.get(y, (-9, -9))
    return 1.0 if (r0 - r1) ** 2 + (c0 - c1) ** 2 <= 1.3 else 1.5


def _edits(a: str, b: str) -> float:
    """Optimal string alignment distance, a letter left out, added or two swapped costing 1 ("lfit" is
    one from "lift") and a letter typed for another 1 next to it on the keyboard, else 1.5 ("thik" is
    nearer "thick" than "thin")."""
    d = [[float(i + j) if i * j == 0 else 0.0 for j in range(len(b) + 1)] for i in range(len(a) + 1)]
    for i in range(1, len(a) + 1):
        for j in range(1, len(b) + 1):
            d[i][j] = min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + _swap_cost(a[i - 1], b[j - 1]))
            if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                d[i][j] = min(d[i][j], d[i - 2][j - 2] + 1)
    return d[-1][-1]


def corrections(text: str) -> tuple[str, list[str]]:
    """``text`` with each self-correction applied (module docstring) and what was corrected, in the
    order said ("lower it 2 cm, no, 3, no, 4" is 4 cm): each marker corrects what came before it with
    what it is followed by, up to the next marker."""
    said: list[str] = []
    done = 0  # markers before this offset were weighed and are no correction
    while True:
        marks = [m for m in MARKER.finditer(text) if text[: m.start()].strip(" ,.;:!?…—–-")]
        # a marker with nothing after it ("the pan I mean") is an aside, not a correction
        marks = [m for m in marks if FILLER.sub("", text[m.end() :]).strip(" ,.;:!?…—–-")]
        # "lift it higher, actually also to the left": an addition, not a correction
        marks = [m for m in marks if not ADDING.match(FILLER.sub("", text[m.end() :]))]
        runs = _runs(text, marks)
        mended = None
        for k, (start, end, strong) in enumerate(runs):
            if start < done:
                continue
            stop = runs[k + 1][0] if k + 1 < len(runs) else len(text)
            before = TRAILING.sub("", text[:start]).rstrip(" ,.;:!?…—–-")
            after = FILLER.sub("", text[end:stop]).strip(" ,.;:!?…—–-")
            mended = _replace(before, after, strong)
            if mended is not None:
                rest = text[stop:]
                text, done = mended + (" " + rest.lstrip() if rest.strip() else ""), 0
                said.append(f"{before!r} corrected by {after!r}")
                break
            done = end
        if mended is None:
            return text.strip(), said


def _runs(text: str, marks: list[re.Match[str]]) -> list[tuple[int, int, bool]]:
    """The markers as runs (start, end, strong): "sorry, I mean" and "no wait, actually" are one; a run
    of only weak markers ("actually") is weak."""
    runs: list[tuple[int, int, bool]] = []
    for m in marks:
        strong = not WEAK.fullmatch(m.group(0).strip(" ,.;:!?…—–-"))
        if runs and not text[runs[-1][1] : m.start()].strip(" ,.;:!?…—–-"):
            runs[-1] = (runs[-1][0], m.end(), runs[-1][2] or strong)
        else:
            runs.append((m.start(), m.end(), strong))
    return runs


def _replace(before: str, after: str, whole: bool) -> str | None:
    """What ``after`` makes of ``before``: a fragment takes the place of the last thing of its kind;
    a request of its own (a verb in it) replaces all when the marker only corrects (``whole``: "no
    wait", not "actually"); None: no correction (a fragment after a negation says what is wanted
    instead, "not the left half, I mean the right one"; an explanation, "I mean, it's in the way")."""
    words = re.findall(r"[a-z']+", after.lower())
    request = VERB_START.search(after.lower()) is not None
    fragment = len(words) <= 5 and len(after) <= 60 and not request
    if fragment and NEGATION.search(before):
        return None
    span = _last(before, _amount_spans)
    if fragment and span is not None and re.fullmatch(rf"(?:about\s+|like\s+)?{NUMBER}", after.strip(), re.I):
        unit = re.search(rf"{UNIT}$", before[span[0] : span[1]], re.I)  # "3 cm, or rather 4": 4 of the same unit
        return before[: span[0]] + f"{after.strip()} {unit.group(0) if unit else ''}".strip() + before[span[1] :]
    way = next((w for w in words if w in SIDE_WORDS), None)
    if fragment and way is None and quantities.amounts(after):
        return before[: span[0]] + after + before[span[1] :] if span is not None else f"{before} {after}"
    if fragment and way is not None:
        axis = next(a for a in AXES if way in a)
        at = _last(before, lambda t: _word_spans(t, axis))
        if at is None:  # "move it left, no, higher": nothing of that kind said before; both stand
            return f"{before}, {after}" if whole else None
        # "..., no, the left one, further back": the way said takes the place of the other; the rest is added
        rest = re.sub(rf"(?:\b(?:to|on|at)\s+)?(?:\bthe\s+)?\b{re.escape(way)}\b(?:\s+(?:one|side|half|part|end)\b)?",
                      "", after.strip(), count=1, flags=re.I).strip(" ,.;:!?…—–-")  # fmt: skip
        mended = before[: at[0]] + way + before[at[1] :]
        if rest and quantities.amounts(rest) and _last(before, _amount_spans):  # "2 cm left, no, 3 cm right"
            amount = _last(mended, _amount_spans)
            if amount is not None:
                return mended[: amount[0]] + rest + mended[amount[1] :]
        return f"{mended}, {rest}" if rest else mended
    return after if whole and request else None


def _last(text: str, spans: Callable[[str], list[tuple[int, int]]]) -> tuple[int, int] | None:
    found = spans(text)
    return found[-1] if found else None


def _word_spans(text: str, words: Iterable[str]) -> list[tuple[int, int]]:
    pattern = r"\b(?:" + "|".join(re.escape(w) for w in sorted(words, key=len, reverse=True)) + r")\b"
    return [m.span() for m in re.finditer(pattern, text, re.I)]


NUMBER = rf"(?:\d+(?:[.,]\d+)?|a|an|half|{'|'.join(sorted(quantities.NUMBER_WORDS, key=len, reverse=True))})"
UNIT = quantities.UNIT


def _amount_spans(text: str) -> list[tuple[int, int]]:
    """Where lengths are said: a number (digits or words, a fraction or "a" / "an") and its unit."""
    pattern = rf"\b{NUMBER}(?:[\s-]+(?:and\s+a\s+half|{NUMBER}))*\s*-?\s*{UNIT}\b"
    return [m.span() for m in re.finditer(pattern, text, re.I)]
