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
    "rotate|nudge|draw|tip|hang"
)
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

    def words(arm: int) -> tuple[str, ...]:
        out: list[str] = []
        for obj in scene.objects.values():
            if obj.holder == arm:
                base = obj.name.split(".")[0]
                out += [base, *synonyms.get(base, [])]
        return tuple(dict.fromkeys(out))

    held = [n for n, h in scene.held_points.items() if h.arm == holder and n.endswith(".center")]
    return Roles(tool, holder, words(holder), words(tool), held[0] if held else ARMS[holder])


def _moved(text: str, words: tuple[str, ...]) -> bool:
    return any(re.search(rf"\b(?:{MOVES})\s+{ARTICLE}{re.escape(w)}\b", text) for w in words)


def mover(text: str, r: Roles | None) -> Mover:
    """What a normalised clause changes (module docstring)."""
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
    if _moved(text, r.holder_words):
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
