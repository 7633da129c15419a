"""Deixis: "closer to me", "toward you", "the side facing away from me" resolved against where the
person stands (the scene's ``person`` keypoint) and where the robot is (the midpoint of its arm
bases, the world origin), from the point the change is about. The result is a named direction
snapped to the dominant horizontal axis (and the side of a surface that lies that way), so the rest of
the reasoner and the annotations speak of forward / backward / left / right as before.
"""

from __future__ import annotations

import re

import numpy as np

from bisail.core.scene import PERSON, Scene

ROBOT = np.zeros(3)  # the world origin: midway between the arm bases, on the table top
TOWARD = (
    r"(?:toward|towards|closer to|nearer to|nearer|close to|nearest to|nearest|closest to|closest|next to|by|facing|"
    r"over to|up to|near to|near|to)"
)
AWAY = r"(?:away from|further from|farther from|furthest from|farthest from|facing away from|far from)"
ME = r"(?:me|us|myself|where i(?:'m| am)(?: standing| sitting)?|where i stand|where i sit|my side|my position|my end)"
YOU = r"(?:you|yourself|the robot|your body|your base|your arms|your shoulders)"
SIDE_OF = {"backward": "near", "forward": "far", "left": "left", "right": "right"}
# said without "toward": "on my side", "this way", "over here" (the person's); "your side" (the robot's)
# (the noun stays: "wipe on my side" -> "wipe on deictic_near side", a side of the surface)
NOUN = r"(?=\s+(?:side|end|half|part|edge)\b)"
MINE = rf"(?:my|our){NOUN}|this way|my way|over here|toward here"
YOURS = rf"your{NOUN}"


# "closer" with nothing it is closer to (not "closer to the tap", "closer together", "closer than that")
BARE_CLOSER = re.compile(
    r"\b(?:closer|nearer)\b(?!\s+(?:to|together|than|apart|in|into|by|with|toward|towards|up|the|its|each)\b)"
)


def direction_to(target: np.ndarray, origin: np.ndarray) -> str:
    """The named horizontal direction (forward, backward, left, right) nearest to ``target - origin``."""
    d = np.asarray(target, dtype=float)[:2] - np.asarray(origin, dtype=float)[:2]
    if abs(d[0]) >= abs(d[1]):
        return "forward" if d[0] > 0 else "backward"
    return "left" if d[1] > 0 else "right"


def resolve(text: str, scene: Scene, origin: np.ndarray) -> tuple[str, list[str]]:
    """Rewrite the deictic phrases of a normalised clause as ``deictic_<side>`` words (a side the
    lexicon knows, and through it a direction), measured from ``origin`` (3,); returns the text and
    what was resolved."""
    person = scene.keypoints.get(PERSON)
    if person is not None:  # "bring it closer": closer to the one who speaks
        text = BARE_CLOSER.sub(lambda m: f"{m.group(0)} to me", text)
    # the robot is as wide as its arm bases (a line along y through the origin): "toward you" heads for
    # the nearest point of it, straight back, not for the midpoint between the bases
    body = np.array([ROBOT[0], origin[1], ROBOT[2]])
    referents = [(ME, MINE, person), (YOU, YOURS, body)]
    said = []
    for words, own, where in referents:
        if where is None:
            continue
        toward = SIDE_OF[direction_to(where, origin)]
        away = SIDE_OF[direction_to(origin + (origin - where), origin)]
        patterns = ((rf"\b{AWAY}\s+{words}\b", away), (rf"\b{TOWARD}\s+{words}\b", toward), (rf"\b(?:{own})\b", toward))
        for pattern, side in patterns:
            for m in list(re.finditer(pattern, text))[::-1]:
                said.append(f"{m.group(0)} -> {side}")
                text = text[: m.start()] + f"deictic_{side}" + text[m.end() :]
    return text, said[::-1]
