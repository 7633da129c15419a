"""Step 5 of the offline reasoner: which arm's motion the words change, and so the coordination
category (DESIGN.md: the category describes the *adaptation*).

Per clause, ``mover`` tells whether it moves the object the non-tool hand holds ("bring the plate
toward me", "hold the pan higher": that hand leads and the tool hand follows it, ``asym_l`` when the
left holds), swaps the hands' roles ("use your other hand for the sponge": the other hand would hold,
``asym_r`` when the left held), or changes the tool ("wipe further left": ``uni_r``). ``category``
combines the clauses: a held-object clause and a tool clause together change both arms independently
(``uncoord_bi``); a phrase naming the arms ("with both hands", "only your left") decides when said;
otherwise the task's own category (``sym`` for carrying with both hands).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any, Literal

from bisail.core.scene import Scene
from bisail.reasoning.offline.lexicon import has

MOVES = (
    "hold|holding|bring|slide|move|shift|lift|raise|lower|keep|pull|push|tilt|set|put|place|carry|drop|angle|turn|"
    "rotate|nudge|draw|tip|hang|drag|shove|scoot|shuffle|swing|budge|ease|bump|reposition|roll|jiggle|inch|edge"
)
# the held thing said without its name: "shift what you're holding to the right"
HELD = ("what you're holding", "what you are holding", "the thing you're holding", "the thing you are holding",
        "whatever you're holding", "the thing in your hand", "what's in your hand", "the held object")  # fmt: skip
ARTICLE = r"(?:(?:the|your|this|that|my|its|our)\s+)?(?:\w+\s+)?"
SWAP = ("other hand", "other arm", "opposite hand", "swap hands", "switch hands", "swap arms", "switch arms",
        "change hands", "swap the hands", "switch the hands")  # fmt: skip
Mover = Literal["holder", "tool", "swap"] | None
ARMS = ("left", "right")
ARM = {"left": 0, "right": 1}


@dataclass(frozen=True)
class Roles:
    """Who does what in a task: the tool arm (0 left, 1 right), the holder arm, the names of the
    holder's and the tool's objects (with their synonyms), and the holder's point for terms."""

    tool: int
    holder: int
    holder_words: tuple[str, ...]
    tool_words: tuple[str, ...]
    holder_point: str


def roles(scene: Scene, task: dict[str, Any], synonyms: dict[str, list[str]]) -> Roles | None:
    """The roles of an asymmetric task (None for a task both hands carry together)."""
    if task["coordination"] == "sym":
        return None
    point = task["point"]
    tool = ARM.get(point, scene.held_points[point].arm if point in scene.held_points else 1)
    holder = 1 - tool

    def parts(arm: int) -> set[str]:
        return {o.name.split(".")[1] for o in scene.objects.values() if o.holder == arm and "." in o.name}

    def words(arm: int) -> tuple[str, ...]:
        out: list[str] = []
        for obj in scene.objects.values():
            if obj.holder == arm:
                base = obj.name.split(".")[0]
                out += [base, *synonyms.get(base, [])]
        # a part only this hand holds ("hold the handle lower" when only the pan has one)
        out += sorted(parts(arm) - parts(1 - arm))
        return tuple(dict.fromkeys(out + (list(HELD) if arm == holder else [])))

    held = [n for n, h in scene.held_points.items() if h.arm == holder and n.endswith(".center")]
    return Roles(tool, holder, words(holder), words(tool), held[0] if held else ARMS[holder])


# "the plate should be further left", "the pan is too far from me" (after the excess step: "closer to me"):
# the held thing as the subject of where it is, with a way it should go and no part of it named
STATE = (
    r"(?:'s|\s+(?:is|'s|was|should|needs|must|has|could|can|ought|sits|stays|seems|looks|feels|goes|has to|"
    r"come|comes))\b"
)
PARTICLE = r"(?:(?:up|down|over|back|in|out|forward|away|onto)\s+)?"  # "lift up the plate", "bring over the pan"
# verbs that say what one wants of a thing rather than move it: "I'd like the plate nearer", "get the pan up"
WISH = "get|have|let|want|like|need|prefer|make"
WAY = re.compile(r"\b(?:further|farther|more|higher|lower|closer|nearer|up|down|left|right|away|toward|towards|"
                 r"back|front|rear|forwards?|backwards?|ahead|deictic_\w+)\b")  # fmt: skip
HAND = re.compile(r"\b(?:left|right)\s+(?:hand|arm)s?\b")  # "the left arm": which arm, not which way
PART = re.compile(
    r"\b(?:side|half|part|edge|end|corner|(?<!\ba\s)bit|rim|centre|center|middle|border|spot|area|surface)\b"
)
WORK = re.compile(r"\b(?:wip\w*|scrub\w*|clean\w*|cut\w*|slic\w*|chop\w*|stir\w*|flip\w*|mix\w*|toss\w*)\b")


def _moved(text: str, words: tuple[str, ...]) -> bool:
    if any(re.search(rf"\b(?:{MOVES})\s+{PARTICLE}{ARTICLE}{re.escape(w)}\b", text) for w in words):
        return True
    said_where = any(re.search(rf"\b(?:the|your|this|that|my)\s+(?:\w+\s+)?{re.escape(w)}{STATE}", text) for w in words)
    wished = any(re.search(rf"\b(?:{WISH})\s+{ARTICLE}{re.escape(w)}\b", text) for w in words)
    # said with no verb, the thing and then its way: "pan down a little", "the plate a bit higher"
    bare = any(re.match(rf"\s*(?:the\s+|your\s+)?{re.escape(w)}\s+(?:(?:a\s+)?(?:bit|little|touch|tad)\s+|"
                        rf"slightly\s+)?{WAY.pattern}", text) for w in words)  # fmt: skip
    said = said_where or wished or bare
    return said and WAY.search(text) is not None and not PART.search(text) and not WORK.search(text)


def _holding_hand(text: str, r: Roles, names_holder: bool) -> bool:
    """ "Raise your left hand" (the left holds), "the holding hand", "the hand with the pan": the holder's
    hand itself, moved some way, with no work of the tool said."""
    hand = re.search(rf"\b{ARMS[r.holder]}\s+(?:hand|arm)\b|\bholding\s+(?:hand|arm)\b", text) or (
        names_holder and re.search(r"\b(?:hand|arm)\s+(?:holding|with|that holds|carrying)\b", text)
    )
    arms_phrase = re.search(r"\b(?:use|using|with|only|just)\s+(?:your|the)\s+(?:left|right)\b", text)
    return bool(hand) and not arms_phrase and WAY.search(text) is not None and not WORK.search(text)


def mover(text: str, r: Roles | None, context: str = "") -> Mover:
    """What a normalised clause changes (module docstring). ``context``: the whole request, in which a
    held thing named and the tool not makes "it" that thing ("hold it nearer to me, the pan")."""
    if r is None:
        return None
    holder_side, tool_side = ARMS[r.holder], ARMS[r.tool]
    names_holder = any(has(text, w) for w in r.holder_words)
    names_tool = any(has(text, w) for w in r.tool_words)
    if any(has(text, w) for w in SWAP):
        return "swap"
    # "hold the carrot with your right hand", "cut with the left", "the sponge in your left hand"
    if names_holder and re.search(rf"\b{tool_side}\s+(?:hand|arm)\b", text):
        return "swap"
    if (names_tool or has(text, "cut with") or has(text, "wipe with") or has(text, "stir with")) and re.search(
        rf"\b(?:with|in)\s+(?:your|the)\s+{holder_side}\b", text
    ):
        return "swap"
    if _moved(text, r.holder_words) or _holding_hand(text, r, names_holder):
        return "holder"
    context_holder = any(has(context, w) for w in r.holder_words) and not any(has(context, w) for w in r.tool_words)
    if context_holder and not names_tool and _moved(text, ("it",)) and not WORK.search(context):
        return "holder"
    return "tool"


def category(movers: list[Mover], task: dict[str, Any], arms: str | None, r: Roles | None, tool_terms: bool) -> str:
    """The coordination category of the whole request (module docstring). ``arms``: the category an
    arm phrase of the words names, if any; ``tool_terms``: whether the tool clauses changed anything."""
    if r is not None:
        lead = {0: "asym_l", 1: "asym_r"}
        if "swap" in movers:
            return lead[r.tool]  # the other hand would hold the object and lead
        if "holder" in movers:
            return "uncoord_bi" if tool_terms else lead[r.holder]
    return arms or task["coordination"]
