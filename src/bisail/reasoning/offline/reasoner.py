"""The offline reasoner: feedback -> the four ESA-CoT steps and an Objective, deterministic, grounded
in the scene, no network. It runs as small steps, each its own module:

1. ``text.tokenise``: bounds, other languages refused by name, clauses, "all right" is not a side;
2. ``deixis.resolve``: "toward me" / "away from you" against the person's and the robot's positions;
3. ``negation.apply``: "never on the right half" -> the left half, "not so high" -> lower (and, before
   deixis, ``negation.excess``: "too high" -> lower, "too far from me" -> closer to me);
4. ``quantities.amounts``: "three inches", "half a centimetre" in metres (quantulum3, pint, word2number);
5. grounding (here): the task's concepts, the obstacles the words name, a side of the work surface, a
   plain direction — the lexicon (``reasoning/data/lexicon.yaml``) first, the sentence-embedding
   layer (``embedding``) for what the lexicon does not know, with a threshold below which it refuses;
6. ``coordination``: which arm the change moves, hence the category (a held object moved: asym);
7. terms: assembled, deduplicated and validated into an ``Objective`` checked against the scene.

What it cannot ground it says (``understood`` and ``ungrounded`` of the result); with nothing grounded
it refuses with a one-line ``ReasoningError`` instead of guessing.
"""

from __future__ import annotations

import functools
import itertools
import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from bisail.core.scene import Scene
from bisail.reasoning.objective import Objective
from bisail.reasoning.offline import coordination, deixis, embedding, negation, quantities
from bisail.reasoning.offline.lexicon import fill, find, has, lexicon
from bisail.reasoning.offline.text import ReasoningError, normalise, tokenise

STOP = set(
    "the a an it its is this that please to of and you your i me my so be there there's it's on in at for with just "
    "one now".split()
)
RETURN = re.compile(r"\b(?:bring|pull|draw|take)\b(?:\s+\w+){0,3}?\s+back\b(?!\s+(?:of|half|side|part|edge))")
# "set it down", "put the pot down": setting down, not a direction (a stated "lower" still is one)
SET_DOWN = re.compile(r"\b((?:set|put|lay|place|settle)(?:\s+(?:it|them|this|that|the\s+\w+))?)\s+down\b")
OPPOSITE = {"left": "right", "right": "left", "near": "far", "far": "near"}
# words at the two ends of one scale: a concept that says one is not reached by meaning from the other
OPPOSITES = {a: b for x, y in (("top", "bottom"), ("upper", "lower"), ("highest", "lowest"), ("left", "right"),
                               ("near", "far"), ("front", "back"), ("higher", "lower"), ("high", "low"),
                               ("thick", "thin"), ("thicker", "thinner"), ("big", "small"), ("bigger", "smaller"),
                               ("tall", "short"), ("taller", "shorter"), ("deep", "shallow"), ("deeper", "shallower"),
                               ("wide", "narrow"), ("wider", "narrower")) for a, b in ((x, y), (y, x))}  # fmt: skip
REVERSE = {"left": "right", "right": "left", "up": "down", "down": "up", "forward": "backward", "backward": "forward"}
# the parts of one request; not the "and" of a number ("two and a half centimetres")
PARTS = re.compile(r"\b(?:and also|and then|and(?!\s+an?\s+(?:half|quarter|third)\b)|also|then|plus|as well as)\b|[,;]")
ASIDE = re.compile(r"\s*(?:the|that|this|your|my)?\s*([\w ]+?)\s*(?:i mean|please)?\s*")  # "..., the pan I mean"
# the last part of a scene name that says where on a thing, not what ("shelf.top", "pan.low", "hand.left")
GENERIC_PARTS = frozenset("left right near far top bottom lower upper center centre space above below low high "
                          "body start surface edge front back middle".split())
OWN = "_own_amount"  # an offset that carries its own part's amount (not the request's first one)
ROLE_SWAP_NOTE = (
    "the hands' roles would swap, which modulation cannot do online (each hand keeps its grasp): "
    "re-grasp, or record a demonstration with the roles swapped"
)


def _opposite_words(words: set[str], bases: bool = False) -> set[str]:
    """The other ends of ``words`` (``OPPOSITES``), not themselves; with ``bases`` a comparative's by
    its base too ("higher" -> "lower" and "low")."""
    said = words | {w[: -len(end)] for w in words for end in ("er", "est") if w.endswith(end)} if bases else words
    opposite = {OPPOSITES[w] for w in said if w in OPPOSITES}
    if bases:
        opposite |= {b for w in opposite for end in ("er", "est") if (b := w.removesuffix(end)) != w}
    return opposite - words


def _in_scene(concept: dict[str, Any], names: set[str]) -> bool:
    """Whether every thing a concept's terms name (an obstacle, a target, a region) is in the scene."""
    return all(t[k] in names for t in concept["terms"] for k in ("obstacle", "target", "region")
               if t.get(k) is not None and "{" not in str(t[k]))  # fmt: skip


def _opposed(said: str, other: str) -> bool:
    """Whether ``other`` says the other end of a word ``said`` does, a comparative by its base too
    ("flip higher" against "keep the spatula low")."""
    return bool(_opposite_words(set(said.split()), bases=True) & set(other.split()))


# words of size and degree that say the same before a noun and after it ("thicker slices", "the slices a bit thicker")
SIZE_WORDS = frozenset(
    "thick thin thicker thinner big small bigger smaller tall short taller shorter deep shallow deeper shallower "
    "wide narrow wider narrower long longer large larger tiny fat fatter slim slimmer chunky".split()
)


# a place named, then its side: "the one on the right", "the burner on the left" (the concepts say "right one")
PLACE_ON_SIDE = re.compile(
    r"\b(one|burner|shelf|half|side|part|end)\s+on\s+(?:the\s+)?(left|right)\b(?!\s+(?:of|side)\b)"
)


def _it_named(text: str, phrase: str) -> re.Match[str] | None:
    """A phrase with "it" said with the thing's name instead ("keep the spatula low" says "keep it low")."""
    words = phrase.split()
    if "it" not in words or len(words) < 2 or "*" in phrase:
        return None
    parts = [r"(?:the|this|that|your|my)\s+[a-z]+" if w == "it" else re.escape(w) for w in words]
    return re.search(r"\b" + r"\s+".join(parts) + r"\b", text)


def _predicative(text: str, phrase: str) -> re.Match[str] | None:
    """A two-word phrase of a size word and its noun said the other way round, the noun first and the
    size word within four words after it ("make the slices 2 cm thicker" says "thicker slices")."""
    words = phrase.split()
    if len(words) != 2 or words[0] not in SIZE_WORDS or "*" in phrase:
        return None
    noun = re.escape(words[1].removesuffix("s"))
    return re.search(rf"\b{noun}s?\b(?:\s+(?!and\b|but\b|then\b)\S+){{0,4}}?\s+{re.escape(words[0])}\b", text)


def _same(a: dict[str, Any], b: dict[str, Any]) -> bool:
    """Two terms that ask the same thing of the same point (the weights and margins aside)."""
    keys = ("kind", "point", "target", "obstacle", "region", "direction")
    return all(a.get(k) == b.get(k) for k in keys)


@dataclass
class Reasoning:
    """An answer in the four ESA-CoT steps, the Objective, and what was (not) understood."""

    steps: dict[str, str]
    objective: Objective
    understood: list[str] = field(default_factory=list)
    ungrounded: list[str] = field(default_factory=list)
    backend: str = "offline"

    def text(self) -> str:
        return "\n".join(f"{k}: {v}" for k, v in self.steps.items())


@dataclass
class Clause:
    """One clause through the steps: its text after deixis and negation, where negation reaches,
    the amounts it states and what it moves."""

    text: str
    said: str = ""  # the clause before deixis (negation applied): lexicon phrases such as "further from me"
    scopes: tuple[tuple[int, int], ...] = ()
    amounts: list[float] = field(default_factory=list)
    mover: coordination.Mover = None
    notes: list[str] = field(default_factory=list)
    # the clause as said, before other words for things and sizes became the concepts' words (``text``)
    plain: str = ""
    plain_scopes: tuple[tuple[int, int], ...] = ()
    level_ruled_out: bool = False  # a level of a place negated ("never the lower board")


class OfflineReasoner:
    """``reason(feedback, scene) -> Reasoning`` (see the module docstring)."""

    name = "offline"

    def __init__(self, data: dict[str, Any] | None = None, embeddings: bool = True) -> None:
        self.data = data or lexicon()
        self.embeddings = embeddings

    def _task(self, scene: Scene) -> dict[str, Any]:
        tasks = self.data["tasks"]
        if scene.task not in tasks:
            raise ReasoningError(
                f"offline reasoning: no lexicon for task {scene.task!r} (expected one of {', '.join(tasks)})"
            )
        return tasks[scene.task]

    @staticmethod
    def _joined_scopes(parts: list[tuple[str, tuple[tuple[int, int], ...]]]) -> list[tuple[int, int]]:
        """The clauses' negation scopes in their normalised join."""
        out, offset = [], 1
        for text, spans in parts:
            out += [(a - 1 + offset, b - 1 + offset) for a, b in spans]
            offset += len(text.strip()) + 1
        return out

    @functools.cached_property
    def _rewrites(self) -> list[tuple[re.Pattern[str], str, str]]:
        """(pattern, the concepts' word, the word said): the lexicon's other words for things (longest
        first), then for sizes before a thing's name."""
        synonyms = self.data["synonyms"]
        pairs = sorted(((w, name) for name, words in synonyms.items() for w in words if w != name),
                       key=lambda p: -len(p[0]))  # fmt: skip
        out = [(re.compile(rf"\b{re.escape(word)}\b"), name, word) for word, name in pairs]
        things = "|".join(sorted({re.escape(n) for n in synonyms}, key=len, reverse=True))
        for size, words in self.data["general"].get("sizes", {}).items():
            alts = "|".join(re.escape(w) for w in sorted(words, key=len, reverse=True))
            out.append((re.compile(rf"\b(?:{alts})\b(?=\s+(?:[a-z']+\s+)?(?:{things})\b)"), size, ""))
        return out

    @functools.cached_property
    def _collision(self) -> re.Pattern[str] | None:
        """The lexicon's verbs of running into a thing, with "the bowl into" after them (not negated)."""
        words = sorted(self.data["general"].get("collisions", []), key=len, reverse=True)
        if not words:
            return None
        alts = "|".join(re.escape(w) for w in words)
        return re.compile(rf"(?<!don't )(?<!not )\b(?:{alts})\b(?:\s+(?:the|it|this|that)\s+(?:[a-z]+\s+)?into)?")

    def _canonical(self, text: str, scene: Scene) -> str:
        """``text`` with other words for the scene's things and sizes replaced by the words the concepts
        use ("this huge wok" -> "this big pan"); a word that is the name of one of the scene's own things
        stays that thing (a cutting board is no shelf's board)."""
        own = {name.split(".")[0].split("_")[0] for name in scene.objects}
        for pattern, word, said in self._rewrites:
            if said not in own:
                text = pattern.sub(word, text)
        return PLACE_ON_SIDE.sub(r"\2 \1", text)  # "the one on the right" -> "the right one"

    def _names(self, name: str) -> list[str]:
        """Words that refer to scene object ``name``: its own words and the lexicon's synonyms (and for
        the holding hand's keypoint, ``hand.<side>``, what it does: "the holding hand")."""
        words = [name.replace(".", " ").replace("_", " "), name.split(".")[0]]
        if name.startswith("hand."):
            words += ["holding hand", "hand holding it", "hand that holds it"]
        return words + list(self.data["synonyms"].get(name.split(".")[0], []))

    # -- the steps before grounding ----------------------------------------------------------------

    def clauses(self, feedback: str, scene: Scene, task: dict[str, Any]) -> list[Clause]:
        """Steps 1-4 and the mover of each clause."""
        utterance = tokenise(feedback)
        origin = self._work_point(scene, task)
        r = coordination.roles(scene, task, self.data["synonyms"])
        out = []
        things = r.holder_words + r.tool_words if r is not None else ()
        # "hold it nearer to me, the pan": a clause that only names a thing says what "it" is (the context)
        asides = [m.group(1) for m in map(ASIDE.fullmatch, utterance.clauses) if m is not None and m.group(1) in things]
        context = f" {' '.join(asides)} " if len(utterance.clauses) > 1 else ""
        earlier = ""  # the clauses said before: "keep hold of the carrot but nudge it toward me"
        for words in utterance.clauses:
            aside = ASIDE.fullmatch(words)
            if context and aside is not None and aside.group(1) in things:
                continue
            if len(utterance.clauses) > 1 and r is not None and self._holds_only(words, r.holder_words):
                earlier += words  # "keep hold of the carrot, but ...": asks for nothing, says what "it" is
                continue
            if len(utterance.clauses) > 1 and self._goes_on(words, task):
                continue  # "lift the wok 2 cm, keep stirring": going on with the task asks for nothing
            if self._collision is not None:  # "crashing the bowl into the board" -> "hits the board"
                words = self._collision.sub("hits", words)
            words, excess = negation.excess(words)  # "too far from me" -> "closer to me", "too high" -> "lower"
            words, degrees = negation.degrees(words)  # "not so close to me" -> "further from me"
            raw = self._canonical(words, scene)  # "the other hob" -> "the other burner", "a huge wok" -> "a big pan"
            text, said = deixis.resolve(raw, scene, origin)
            neg = negation.apply(text)
            # the words as said, for a concept whose phrase uses one of the other words ("the higher board")
            plain = negation.apply(deixis.resolve(words, scene, origin)[0]) if raw != words else neg
            clause = Clause(neg.text, negation.apply(raw).text, neg.scopes,
                            [a.metres for a in quantities.amounts(neg.text)],
                            coordination.mover(neg.text, r, context + earlier),
                            [*excess, *degrees, *said, *neg.flipped], plain.text, plain.scopes,
                            neg.level_ruled_out)  # fmt: skip
            out.append(clause)
            earlier += words
        return out

    @staticmethod
    def _holds_only(words: str, holder_words: tuple[str, ...]) -> bool:
        """A clause that only says to go on holding the held thing ("keep hold of the carrot", "grab the
        pan", "hold the plate steady")."""
        things = "|".join(re.escape(w) for w in sorted(holder_words, key=len, reverse=True))
        return bool(things) and re.fullmatch(
            rf"\s*(?:keep\s+(?:a\s+)?hold\s+of|hold\s+on\s+to|keep\s+holding|grab|grip|take|pick\s+up|hold|keep)"
            rf"\s+(?:the\s+|your\s+|that\s+|this\s+)?(?:{things})(?:\s+(?:still|steady|firmly|tight|tightly))?\s*",
            words,
        ) is not None

    @staticmethod
    def _goes_on(words: str, task: dict[str, Any]) -> bool:
        """A clause that only says to go on with the task ("keep stirring", "carry on wiping as before",
        "and continue cutting")."""
        doing = "|".join(re.escape(w) for w in task.get("doing", []))
        return (
            bool(doing)
            and re.fullmatch(
                rf"\s*(?:and\s+|but\s+|then\s+)?(?:just\s+)?(?:keep(?:\s+on)?|carry\s+on|go\s+on|continue|still)"
                rf"\s+(?:{doing})(?:\s+(?:it|as\s+before|as\s+you\s+were|like\s+before|the\s+same))?\s*",
                words,
            )
            is not None
        )

    def _work_point(self, scene: Scene, task: dict[str, Any]) -> np.ndarray:
        if "surface" in task:
            return np.asarray(scene.regions[task["surface"]]).mean(axis=0)
        return self._point_start(scene, task["point"])

    @staticmethod
    def _point_start(scene: Scene, point: str) -> np.ndarray:
        """Where a reward point (a held thing's point, or a hand) is at the start."""
        if point in scene.held_points:
            return scene.held_start(point)
        return scene.start.pos[0 if point == "left" else 1]

    # -- grounding -----------------------------------------------------------------------------------

    def reason(
        self, feedback: str, scene: Scene, nominal: list[str] | None = None, perceived: dict[str, Any] | None = None
    ) -> Reasoning:
        """Ground ``feedback`` in ``scene``. ``nominal`` names the objects of the unvaried scene (those
        are fixtures, not news); by default every ``obstacle``-role object counts as news."""
        task = self._task(scene)
        clauses = self.clauses(feedback, scene, task)
        if self.embeddings:
            embedding.encoder()  # loaded once, by the first phrase, so every later one is quick
        quantities.load()  # the same for the quantity parser (a later phrase with a number would pay it)
        r = coordination.roles(scene, task, self.data["synonyms"])
        holder = [c for c in clauses if c.mover == "holder"]
        rest = [c for c in clauses if c.mover not in ("holder", "swap")]
        said: list[str] = []
        understood: list[str] = [n for c in clauses for n in c.notes]
        terms: list[dict[str, Any]] = []
        keep_goal = True

        # the held object moved by its hand: that hand's point, in the direction said
        for c in holder:
            t, u, s = self._held_move(c, scene, task, r, nominal)
            terms += t
            understood += u
            said += s
        tool_terms: list[dict[str, Any]] = []
        if rest:
            tool_terms, u, s, keep_goal = self._ground(rest, scene, task, nominal)
            understood += u
            said += s
        terms += tool_terms
        movers = [c.mover for c in clauses]
        if "swap" in movers:
            said.append(ROLE_SWAP_NOTE)
            if not terms:
                terms += task.get("goal_terms", task.get("nominal", []))
            if not terms:
                raise ReasoningError(f"offline reasoning: {ROLE_SWAP_NOTE} ({scene.task})")
        if not terms:
            known = [w for w in normalise(feedback).split() if w not in STOP]
            raise ReasoningError(
                f"offline reasoning: could not ground {feedback.strip()!r} in {scene.task} "
                f"(understood: {', '.join(known[:8]) or 'nothing'}; name an object, a side, a direction or a height)"
            )
        if keep_goal:
            terms += task.get("nominal", [])
        arms = self._arms(" ".join(c.text for c in clauses))
        changed = any(t.get("kind") != "reach" or t not in task.get("nominal", []) for t in tool_terms)
        category = coordination.category(movers, task, arms, r, tool_terms=bool(holder) and changed)
        clean, seen = [], set()
        for t in terms:
            t = {k: v for k, v in t.items() if k != "side"}
            key = tuple(sorted((k, str(v)) for k, v in t.items() if k != "weight"))
            if key not in seen:
                seen.add(key)
                clean.append(t)
        rationale = "; ".join(said)[:2000]
        objective = Objective.parse({"coordination": category, "terms": clean[:16], "rationale": rationale},
                                    source="offline objective").check(scene)  # fmt: skip
        steps = self._steps(feedback, scene, task, said, objective, perceived or {})
        text = normalise(" ".join(c.text for c in clauses))
        ungrounded = [w for w in text.split() if w not in STOP and not any(w in u.split() for u in understood)]
        return Reasoning(steps, objective, understood, ungrounded)

    @staticmethod
    def _toward_tool(text: str, scene: Scene, r: Any) -> tuple[str | None, str]:
        """The way a held thing goes "closer to the knife" / "away from the spatula": toward (or from)
        where the other hand starts, snapped to the dominant horizontal axis."""
        things = "|".join(re.escape(w) for w in sorted(r.tool_words, key=len, reverse=True))
        if not things:
            return None, ""
        m = re.search(rf"\b(?:(closer|nearer|toward|towards|over)(?:\s+to)?|(away\s+from|further\s+from|farther"
                      rf"\s+from))\s+(?:the\s+|your\s+|that\s+)?(?:{things})\b", text)  # fmt: skip
        if m is None:
            return None, ""
        way = deixis.direction_to(scene.start.pos[r.tool], scene.start.pos[r.holder])
        return (way if m.group(1) else REVERSE[way]), m.group(0)

    @staticmethod
    def _measure(text: str, task: dict[str, Any]) -> tuple[str | None, float, str] | None:
        """(direction, distance, the words) when ``text`` gives a size the task measures by its own
        measure ("1.5 cm slices", "cut it into 2 cm pieces", "slices half an inch thick", "cuts 5 cm
        apart"), against the skill's own (``measure.nominal``); the direction None for the skill's own
        size ("3 cm slices": no change); None for a change said ("2 cm thinner", "a centimetre too fat")."""
        spec = task.get("measure")
        if not spec:
            return None
        nouns = "|".join(re.escape(w) for w in spec["nouns"])
        words = "|".join(re.escape(w) for w in spec["words"])
        linking = (r"of|about|around|roughly|approximately|like|at|that are|to be|are|be|is|each|maybe|say|should be|"
                   r"must be|needs? to be|ha(?:ve|s) to be|ought to be|want(?:ed)?|please")  # fmt: skip
        text = quantities.normalise(text)  # the words as the amounts were read from them ("half an" -> "0.5")
        cursor = 0
        for a in quantities.amounts(text):
            at = text.find(a.surface, cursor)
            if at < 0:
                continue
            cursor = at + len(a.surface)
            before, after = text[:at], text[cursor:]
            if re.match(r"\s*(?:too|thinner|thicker|wider|narrower|bigger|smaller|more|less|further|closer|nearer|"
                        r"longer|shorter|to|toward|towards|from|left|right|up|down|over)\b", after):
                continue  # a change, or a place: not a size
            if (re.search(rf"\b(?:{nouns})$", a.surface) or re.match(rf"\s*(?:(?:{words})\s+)?(?:{nouns})\b", after)
                    or re.match(rf"\s*(?:{words})\b", after)
                    or re.search(rf"\b(?:{nouns})\s+(?:(?:{linking})\s+)*$", before)):  # fmt: skip
                delta = a.metres - spec["nominal"]
                if abs(delta) < 0.002:
                    return None, 0.0, a.surface
                return (spec["larger"] if delta > 0 else spec["smaller"]), round(abs(delta), 4), a.surface
        return None

    def _thing_names(self, name: str) -> set[str]:
        """Words for a scene thing or keypoint said by name: ``_names``, and a part by its own name ("the
        handle" of ``pan.handle``) when that names no side, level or place of something else."""
        names = set(self._names(name))
        parts = name.split(".")
        if len(parts) == 2 and parts[1] not in GENERIC_PARTS:
            names.add(parts[1])
        return names

    def _kept_clear(self, text: str, scene: Scene, task: dict[str, Any]) -> tuple[str, str] | None:
        """(the thing, the words) when ``text`` asks to keep clear of one of the scene's things by name
        ("never touch the handle", "mind my fingers", "careful of the lid"); never a thing the task works
        on or with (its point's thing, its surface, its goal, what its nominal terms reach, or a thing
        under any of those: "careful with the pan", "mind the stove")."""
        said_names = [task.get("surface"), task.get("goal"),
                      *(t.get(k) for t in [*task.get("nominal", []), *task.get("goal_terms", [])]
                        for k in ("target", "region"))]  # fmt: skip
        named = [str(n) for n in said_names if n]
        spots = [np.asarray(scene.keypoints[n]) if n in scene.keypoints else np.asarray(scene.regions[n]).mean(axis=0)
                 for n in named if n in scene.keypoints or n in scene.regions]  # fmt: skip
        work = {name for name, obj in scene.objects.items()
                if any(n == name or n.startswith(f"{name}.") for n in named)
                or any(obj.distance(np.array([p[0], p[1], obj.pos[2]]))[()] == 0 for p in spots)}  # fmt: skip
        tool = task["point"].split(".")[0]
        for name in [*scene.objects, *(k for k in scene.keypoints if k != deixis.PERSON)]:
            if name.split(".")[0] == tool or name in work or (
                name in scene.keypoints and any(name.startswith(f"{w}.") for w in work)
            ):
                continue  # (a keypoint of a thing worked on is that thing: "stove.top.center")
            names = self._thing_names(name)
            if name.split(".")[0] in work:  # a part of a thing worked on by its own name ("the handle", not "the pan")
                names -= set(self._names(name.split(".")[0]))
            words = "|".join(re.escape(w) for w in sorted(names, key=len, reverse=True))
            m = re.search(rf"\b(?:(?<!never )mind|avoid|watch|careful\s+(?:of|with|around)|touch|hit|bump|knock|"
                          rf"clear\s+of|keep\s+off|stay\s+off|miss)\s+(?:out\s+for\s+)?"
                          rf"(?:the\s+|your\s+|my\s+|that\s+|its\s+)?(?:{words})\b", text)  # fmt: skip
            if m is not None and (m.group(0).split()[0] not in ("touch", "hit", "bump", "knock")
                                  or negation.CUE.search(text[: m.start()])):  # fmt: skip
                return name, m.group(0)  # ("touch the handle" only when said not to)
        return None

    def _toward_thing(self, text: str, scene: Scene, point: str, origin: np.ndarray) -> tuple[str | None, str]:
        """The way "toward the handle" / "closer to the tap" / "away from the lid" says: from ``origin``,
        where ``point`` works, to one of the scene's things, snapped to the dominant horizontal axis
        (none for the thing ``point`` is on or a thing already where it works)."""
        own = point.split(".")[0]
        best: tuple[int, str, str] | None = None
        places = {name: np.asarray(obj.pos) for name, obj in scene.objects.items()}
        places |= {name: np.asarray(at) for name, at in scene.keypoints.items() if name != deixis.PERSON}
        for name, pos in places.items():
            if name.split(".")[0] == own or np.linalg.norm(pos[:2] - origin[:2]) < 0.03:
                continue
            if abs(pos[2] - origin[2]) > np.linalg.norm(pos[:2] - origin[:2]):
                continue  # a thing mostly above or below: no way along the table to it
            words = "|".join(re.escape(w) for w in sorted(self._thing_names(name), key=len, reverse=True))
            m = re.search(rf"\b(?:(toward|towards|closer\s+to|nearer\s+to|nearer|over\s+to|in\s+the\s+direction\s+of)"
                          rf"|(away\s+from|further\s+from))\s+(?:the\s+|your\s+|my\s+|that\s+|its\s+)?(?:{words})\b",
                          text)  # fmt: skip
            if m is not None and (best is None or m.start() < best[0]):
                way = deixis.direction_to(pos, origin)
                best = (m.start(), way if m.group(1) else REVERSE[way], m.group(0))
        return (best[1], best[2]) if best is not None else (None, "")

    def _held_move(self, c: Clause, scene: Scene, task: dict[str, Any], r: Any, nominal: list[str] | None) -> tuple:
        """Terms of a clause that moves the held object: keep it from an obstacle the clause names, or
        move it the way the clause says."""
        terms, understood, said = [], [], []
        point = r.holder_point
        for obj, word in self._news(c.text, scene, nominal):
            terms.append({"kind": "keep_away", "point": point, "obstacle": obj.name, "margin": 0.05, "weight": 2.0})
            understood.append(word)
            said.append(f"keep the held {point} away from the {obj.name}")
        if not terms:
            direction, word = self._toward_tool(c.text, scene, r)
            if direction is None:
                direction, word = self._direction(c.text)
            if direction is None:  # "slide the plate toward the tap"
                direction, word = self._toward_thing(c.text, scene, point, self._point_start(scene, point))
            if direction is not None:
                distance = c.amounts[0] if c.amounts else self.data["general"]["default_distance"]
                terms.append({"kind": "offset", "point": point, "direction": direction, "distance": distance,
                              "weight": 2.0})  # fmt: skip
                understood.append(word)
                said.append(f"move the held object ({point}) {distance * 100:.3g} cm {direction}; the other follows")
        return terms, understood, said

    @functools.cached_property
    def _side_noun(self) -> re.Pattern[str]:
        """A side word with a noun after it ("far end", "front edge")."""
        general = self.data["general"]
        sides = "|".join(re.escape(w) for words in general["sides"].values() for w in words)
        nouns = "|".join([*general["side_nouns"], "edge", "corner"])
        return re.compile(rf"\b({sides})\s+(?:{nouns})\b")

    def _about_side(self, concept: dict[str, Any], word: str) -> bool:
        """Whether a concept's own phrases speak of the side ``word`` names ("the back of the burner")."""
        sides = self.data["general"]["sides"]
        side = next(s for s, words in sides.items() if word in words)
        said = normalise(" ".join([concept["means"], *concept["when"]]))
        return any(has(said, w) for w in sides[side] if not w.startswith("deictic"))

    def _direction(self, text: str) -> tuple[str | None, str]:
        """The first plain direction the words say ("higher", "to the left", "back" ...); "bring it
        back" is toward the robot, "further back" away from it."""
        m = RETURN.search(text)
        if m is not None:
            return "backward", m.group(0).strip()
        text = coordination.HAND.sub(" hand ", SET_DOWN.sub(r"\1", text))
        hits = []
        for direction, words in self.data["general"]["directions"].items():
            for w in words:
                m = find(text, w)
                if m is None or (w in negation.LEVELS and re.search(r"\b(?:the|that|this)\s+$", text[: m.start()])):
                    continue  # "the lower board" is a place, not a way
                hits.append((m.start(), -len(w), direction, w))
        if not hits:  # "the far end of the shelf", "its front edge": a side with a noun says the way too
            for m in self._side_noun.finditer(text):
                side = next(s for s, words in self.data["general"]["sides"].items() if m.group(1) in words)
                hits.append((m.start(), -len(m.group(1)), self.data["general"]["side_directions"][side], m.group(0)))
        m = re.search(r"\bfurther\b(?!\s+(?:from|than|to|down|up|into|along)\b)", text)
        if not hits and m and not re.search(r"\b(?:no|not|any|never|don't|stop|enough)\b", text[: m.start()]):
            hits.append((m.start(), 0, "forward", "further"))  # no way said with it: further on, away from the robot
            # ("no further", "don't push it any further": no way at all)
        if not hits:
            return None, ""
        _, _, direction, word = min(hits)
        return direction, word

    def _ground(self, clauses: list[Clause], scene: Scene, task: dict[str, Any], nominal: list[str] | None) -> tuple:
        """The tool's terms from the clauses that do not move the held object: concepts, obstacles,
        sides, a plain direction (lexicon first, then the embedding layer)."""
        text = normalise(" ".join(c.text for c in clauses))
        scopes = self._joined_scopes([(c.text, c.scopes) for c in clauses])
        as_said = normalise(" ".join(c.plain for c in clauses))
        as_said_scopes = self._joined_scopes([(c.plain, c.plain_scopes) for c in clauses])
        general = self.data["general"]
        terms: list[dict[str, Any]] = []
        understood: list[str] = []
        said: list[str] = []
        keep_goal = True
        news = self._news(text, scene, nominal)

        # the task's concepts (a concept the words rule out keeps the task's own goal)
        exclusive, ruled_out = False, False
        parts = self._parts(clauses)
        exclusive_parts: set[int] = set()
        before_deixis = normalise(" ".join(c.said for c in clauses))
        for concept in task.get("concepts", []):
            hit = (self._concept_hit(text, concept, scopes) or self._concept_hit(before_deixis, concept, [])
                   or (self._concept_hit(as_said, concept, as_said_scopes) if as_said != text else None))  # fmt: skip
            if hit is None or any(has(text, p) for p in concept.get("unless", [])):
                continue
            if hit == "negated":
                ruled_out |= concept.get("goal", False)
                continue
            part = next((i for i, p in enumerate(parts) if self._concept_hit(p, concept, []) is not None), -1)
            if concept.get("unless_news", False) and news and (
                len(parts) < 2 or part < 0 or self._news(parts[part], scene, nominal)
            ):  # "keep it low" is shadowed by a thing named beside it, not by one another part names
                continue
            if exclusive and (part in exclusive_parts or part < 0):
                continue  # one exclusive concept a part ("the top shelf, clear of the ladle" shadows "the top shelf")
            new_terms = concept["terms"]
            if exclusive:  # another part's concept adds what it says beside the place already chosen
                new_terms = [t for t in new_terms if t.get("kind") != "reach" and not any(_same(t, u) for u in terms)]
                if not new_terms:
                    continue
            terms += new_terms
            understood.append(hit)
            said.append(concept["means"])
            keep_goal &= not concept.get("goal", False)
            if concept.get("exclusive", False):
                exclusive = True
                exclusive_parts.add(part)

        # obstacles: what the words name, by where they are
        sides = self._sides(text)
        side_word = sides[0] if sides else None
        for obj, word in news:
            where = self._where(obj, scene, task)
            away = self._away(obj, scene, task)
            named = [s for s in sides if s != OPPOSITE[away]]  # a side for the work, not the obstacle's
            away = named[0] if named else away
            values = {"obstacle": obj.name, "away": away, "away_direction": general["side_directions"][away]}
            rule = task.get(f"obstacle_{where}", task.get("obstacle", []))
            for t in fill(rule, values):
                terms += self._side_terms(task, t["use_side"]) if "use_side" in t else [t]
            understood.append(word)
            said.append(
                f"{'pass over' if where == 'in_path' and 'pass_above' in str(rule) else 'keep away from'} "
                f"the {obj.name} ({where.replace('_', ' ')})"
            )
            if where == "on_surface" and task.get("obstacle_on_surface_goal", False):
                keep_goal = False
            if "use_side" in str(rule):
                side_word = None  # the side is used up by the obstacle rule
                keep_goal = False

        # a side of the work surface
        side_terms = self._side_terms(task, side_word) if side_word else []
        side_said = task.get("bare_sides", False) or any(has(text, w) for w in general["side_nouns"])
        whole = [t for t in terms if t.get("region") is not None and t.get("region") == task.get("surface")]
        if exclusive and side_word and side_terms and side_said and whole:
            # "the edges on the left": a side said is more precise than a concept of the whole surface
            terms = [t for t in terms if t not in whole]
            exclusive = False
        if side_word and side_terms and not exclusive and side_said:
            terms += side_terms
            understood.append(side_word)
            said.append(f"work on the {side_word} side")
            keep_goal &= not task.get("side_changes_goal", False)
            terms = self._second_side(text, scopes, task, sides, side_word, terms, understood, said)
        elif (
            side_word
            and side_terms
            and exclusive
            and side_said
            and not any(has(f" {hit} ", w) for hit in understood for w in general["sides"][side_word])
        ):  # (not a side word of the concept's own phrase: "further back")
            # "the right side of the top shelf": the place chosen, moved the way the side says
            extra = [t for t in side_terms if t.get("kind") not in ("reach", "stay_in_region", "coverage")
                     and not any(_same(t, u) for u in terms)]  # fmt: skip
            if extra:
                terms += extra
                understood.append(side_word)
                said.append(f"toward its {side_word} side")

        # a size said by its own measure ("1.5 cm slices"): the change from the skill's own size
        measured = self._measure(text, task)
        if measured is not None:  # (in place of a concept of the size: "thinner slices, 1.5 cm")
            way, by, surface = measured
            sizes = [t for c in task.get("concepts", []) if c.get("size", False) for t in c["terms"]]
            terms = [t for t in terms if t not in sizes]
            understood.append(surface)
            if way is None:  # the skill's own size: nothing changes
                terms += [t for t in task.get("nominal", []) if t not in terms]
                said.append(f"{surface}: the skill's own size")
            else:
                terms.append({"kind": "offset", "point": task["point"], "direction": way, "distance": by,
                              "weight": 2.0, OWN: True})  # fmt: skip
                said.append(f"{surface} against the skill's {task['measure']['nominal'] * 100:.3g} cm: "
                            f"move {by * 100:.3g} cm {way}")

        # a plain direction ("more to the left", "higher", "5 cm closer")
        stated = next((a for c in clauses for a in c.amounts), None)
        plain, toward = False, False
        if not terms or (stated is not None and not any(t.get("kind") == "offset" for t in terms)):
            direction, word = self._direction(text)
            if direction is None:
                direction, word = self._toward_thing(text, scene, task["point"], self._work_point(scene, task))
                toward = direction is not None  # a way to a thing named: no shorthand for a concept of another way
            if direction is not None:
                distance = stated or general["default_distance"]
                understood.append(word)
                terms.append({"kind": "offset", "point": task["point"], "direction": direction, "distance": distance,
                              "when": task.get("offset_when", "end"), "weight": 2.0})  # fmt: skip
                said.append(f"move {distance * 100:.3g} cm {direction}")
                plain = not terms[:-1]

        # a bare direction word with no amount may be shorthand for a concept near in meaning
        # (deixis and a side with its noun, "the far end", are precise: not shorthand)
        bare = plain and stated is None and not news and "deictic" not in word
        side_said = self._side_noun.fullmatch(word) if bare else None
        if bare and self.embeddings:
            for c in clauses:
                # (the opposite is judged below: near in meaning and the other way round is no shorthand)
                match = self._nearest_concept(c.text, task, scene, news, opposites=False)
                if match is not None and match.score >= embedding.STRONG and not negation.negated(c.scopes, 1):
                    concept = task["concepts"][int(match.key)]
                    if (self._direction(normalise(concept["means"]))[0] == REVERSE.get(direction or "")
                            or _opposed(c.text, f"{concept['means']} {match.phrase}")):  # fmt: skip
                        continue  # near in meaning, the other way round ("lower" ~ "carry it higher"): no
                    if toward and any(t.get("kind") == "offset" and t.get("direction") != direction
                                      for t in concept["terms"]):  # fmt: skip
                        continue  # the way to a thing named is precise: a concept moving another way is none
                    if self._direction(normalise(match.phrase))[0] not in (None, direction):
                        continue  # the phrase says another way: near for the other words ("set it down further
                        # back" ~ "set it down higher")
                    if side_said and not self._about_side(concept, side_said.group(1)):
                        continue  # "the far end of the shelf" is no shorthand for a concept of no side
                    terms = list(concept["terms"])
                    understood.append(f"{c.text.strip()} ~ {match.phrase} ({match.score:.2f})")
                    said[-1] = concept["means"]
                    keep_goal &= not concept.get("goal", False)
                    break

        if not terms:  # "never touch the handle", "mind my fingers": a thing of the scene kept clear of
            kept = self._kept_clear(text, scene, task)
            if kept is not None:
                terms.append({"kind": "keep_away", "point": task["point"], "obstacle": kept[0],
                              "margin": general["keep_margin"], "weight": 2.0})  # fmt: skip
                understood.append(kept[1])
                said.append(f"keep the {task['point']} clear of the {kept[0]}")

        # what the lexicon does not know: the nearest concept in meaning, above the threshold
        if not terms and self.embeddings:
            for c in clauses:
                match = self._nearest_concept(c.text, task, scene, news)
                if match is None:
                    continue
                concept = task["concepts"][int(match.key)]
                if negation.negated(c.scopes, 1) and not self._same_polarity(match.phrase):
                    ruled_out |= concept.get("goal", False)  # "anywhere but the upper board": ruled out
                    continue
                terms += concept["terms"]
                understood.append(f"{c.text.strip()} ~ {match.phrase} ({match.score:.2f})")
                said.append(concept["means"])
                keep_goal &= not concept.get("goal", False)
                break
        if not terms and self.embeddings and not any(c.scopes for c in clauses):
            # no part means a concept alone: the parts together may ("you're flipping it out of the pan,
            # gentler"); and as the last resort before a refusal, the nearest concept at a lower threshold,
            # said as a guess (nothing that is no request comes that near: "sing me a song", "hello")
            whole_text = " ".join(c.text.strip() for c in clauses)
            match = self._nearest_concept(f" {whole_text} ", task, scene, news) if len(clauses) > 1 else None
            guess = match is None
            if guess:
                match = self._nearest_concept(f" {whole_text} ", task, scene, news, threshold=embedding.GUESS)
                if match is not None and not embedding.shares_a_word(
                    whole_text, f"{match.phrase} {task['concepts'][int(match.key)]['means']}"
                ):
                    match = None  # a guess shares a word with what it guesses ("faster" is near no concept's words)
            if match is not None:
                concept = task["concepts"][int(match.key)]
                terms += concept["terms"]
                understood.append(f"{whole_text} ~ {match.phrase} ({match.score:.2f})")
                said.append(f"{concept['means']} (a guess: say it more plainly if not)" if guess else concept["means"])
                keep_goal &= not concept.get("goal", False)
        terms += self._further_directions(clauses, terms, task, scene, nominal, understood, said)
        # "anything but the top shelf" said the other level: the task's own place, when no concept is that level
        ruled_out |= any(c.level_ruled_out for c in clauses)
        if ruled_out and not terms:
            terms += task.get("nominal", [])
            said.append("the ruled-out place leaves the task's own goal")
            understood.append("ruled out")
            keep_goal = False
        if stated is not None and terms:  # "3 cm to the left": a stated amount sets every offset's distance,
            # the amount of the part that says the offset's direction where parts state their own
            terms = [{**t, "distance": self._amount_for(clauses, t["direction"], stated)}
                     if t.get("kind") == "offset" and OWN not in t else t for t in terms]  # fmt: skip
            understood.append(f"{stated * 100:g} cm")
        return [{k: v for k, v in t.items() if k != OWN} for t in terms], understood, said, keep_goal

    def _parts(self, clauses: list[Clause]) -> list[str]:
        """The parts of a request: its clauses, each split again at "and", "also", "then", commas."""
        return [normalise(p) for c in clauses for p in PARTS.split(c.text) if p.strip()]

    def _amount_for(self, clauses: list[Clause], direction: str, stated: float) -> float:
        """The amount stated in the part that says ``direction`` ("lift it 3 cm and 2 cm to the left"),
        else ``stated`` (the request's first)."""
        for part in self._parts(clauses):
            found = quantities.amounts(part)
            if found and self._direction(part)[0] == direction:
                return found[0].metres
        return stated

    def _further_directions(self, clauses: list[Clause], terms: list[dict[str, Any]], task: dict[str, Any],
                            scene: Scene, nominal: list[str] | None, understood: list[str],
                            said: list[str]) -> list[dict[str, Any]]:  # fmt: skip
        """A request of several parts ("carry it higher and a bit more to the right"): a part that no
        concept, obstacle or side explains but that says a plain direction adds that offset, by its own
        amount (or the default), when the rest of the request was grounded."""
        parts = self._parts(clauses)
        if len(parts) < 2 or not terms:
            return []
        general, out = self.data["general"], []
        have = {t.get("direction") for t in terms if t.get("kind") == "offset"}
        for part in parts:
            if negation.CUE.search(part):  # "not lower", "don't go left": what is not wanted is no offset
                continue
            found_concepts = [
                (c, h) for c in task.get("concepts", []) if (h := self._concept_hit(part, c, [])) is not None
            ]
            if any(not self._measured_direction(part, h) for _, h in found_concepts):
                continue
            if any(t.get("kind") == "offset" and any(_same(t, u) for u in terms)
                   for c, _ in found_concepts for t in c["terms"]):  # fmt: skip
                continue  # "3 cm further back": the concept chosen says which way the task means (its amount, above)
            if self._news(part, scene, nominal) or any(has(part, w) for w in general["side_nouns"]):
                continue
            if task.get("bare_sides", False) and any(s in understood for s in self._sides(part)):
                continue  # "stir the left and the near side": the left is a side already worked on, not a way
            direction, word = self._direction(part)
            if direction is None or direction in have:
                continue
            found = quantities.amounts(part)
            distance = found[0].metres if found else general["default_distance"]
            have.add(direction)
            out.append({"kind": "offset", "point": task["point"], "direction": direction, "distance": distance,
                        "when": task.get("offset_when", "end"), "weight": 2.0, OWN: True})  # fmt: skip
            understood.append(word)
            said.append(f"also move {distance * 100:.3g} cm {direction}")
        return out

    def _measured_direction(self, part: str, hit: str) -> bool:
        """Whether a concept's phrase found in ``part`` is only a direction word said with an amount."""
        return bool(quantities.amounts(part)) and self._direction(normalise(hit))[1] == hit.strip()

    def _concept_hit(self, text: str, concept: dict[str, Any], scopes: list[tuple[int, int]]) -> str | None:
        """The concept's phrase the words say, "negated" when a goal concept ("the top shelf") is said
        only inside a negation (a phrase that holds its own negation, "don't drop", is the concept
        itself), or None."""
        negated_hit = False
        for phrase in concept["when"]:
            m = find(text, phrase) or _predicative(text, phrase) or _it_named(text, phrase)
            if m is None:
                continue
            if not concept.get("goal", False) or negation.CUE.search(phrase) or not negation.negated(scopes, m.start()):
                return phrase  # a constraint's phrase ("past the edge") already means what is unwanted
            negated_hit = True
        return "negated" if negated_hit else None

    @staticmethod
    def _same_polarity(phrase: str) -> bool:
        """Whether a negated request means what a concept means, matched by meaning: its phrase is
        negated too ("never cut the board" ~ "don't hit the board"). (Not every constraint: a phrase may
        say the unwanted thing, "past the rim", or the wanted one, "keep it low", and meaning cannot tell.)"""
        return bool(negation.CUE.search(f" {phrase} "))

    def _nearest_concept(
        self, text: str, task: dict[str, Any], scene: Scene, news: list, opposites: bool = True,
        threshold: float = embedding.CONCEPT_THRESHOLD,
    ) -> embedding.Match | None:
        """The concept nearest in meaning to ``text``, of those whose terms name only things in ``scene``
        (no other carrot to keep off where there is none); with ``opposites``, never one that says the
        other end of a word said ("the bottom shelf" is near "the top shelf" in meaning, and its opposite)."""
        said = set(text.split())
        opposite = _opposite_words(said) if opposites else set()
        names = set(scene.target_names())

        def fits(phrase: str) -> bool:
            return not opposite & set(phrase.split())

        candidates = {
            str(i): [p for p in [c["means"], *c["when"]] if fits(p)]
            for i, c in enumerate(task.get("concepts", []))
            if not (c.get("unless_news", False) and news) and fits(c["means"]) and _in_scene(c, names)
        }
        return embedding.nearest([text.strip()], candidates, threshold, embedding.MARGIN)

    def _news(self, text: str, scene: Scene, nominal: list[str] | None) -> list[tuple[Any, str]]:
        """The objects the skill did not know (obstacles) that the words name, with the word; an
        obstacle at the goal also counts when the words say the place is taken. A word the lexicon
        does not have for the object may still name it by meaning (the embedding layer)."""
        found = []
        candidates = [o for o in scene.objects.values() if o.holder is None
                      and (o.role == "obstacle" or (nominal is not None and o.name not in nominal))]  # fmt: skip
        for obj in candidates:
            word = next((w for w in self._names(obj.name) if has(text, w)), None)
            if word is None and any(has(text, w) for w in self.data["general"]["taken"]):
                if self._where(obj, scene, self._task(scene)) == "on_surface":
                    word = "taken"
            if word is not None:
                found.append((obj, word))
        missing = [o for o in candidates if o not in [f[0] for f in found]]
        if missing and self.embeddings:
            found += self._news_by_meaning(text, scene, missing)
        return found

    def _news_by_meaning(self, text: str, scene: Scene, missing: list[Any]) -> list[tuple[Any, str]]:
        """A content word (or two) of the text nearest in meaning to an unnamed obstacle, and nearer to
        it than to every other object of the scene."""
        words = [w for w in text.split() if w not in STOP and len(w) > 2 and not w.startswith("deictic")]
        grams = words + [f"{a} {b}" for a, b in itertools.pairwise(words)]
        if not grams:
            return []
        out = []
        every = {o.name: self._names(o.name) for o in scene.objects.values()}
        for obj in missing:
            match = embedding.nearest(grams, {obj.name: every[obj.name]}, embedding.OBJECT_THRESHOLD)
            if match is None:
                continue
            word = match.query
            rival = embedding.nearest([word], {k: v for k, v in every.items() if k != obj.name}, match.score)
            if rival is None:
                out.append((obj, word))
        return out

    def _where(self, obj: Any, scene: Scene, task: dict[str, Any]) -> str:
        """``above`` the hands, ``on_surface`` (on the work surface or at the goal) or ``in_path``."""
        half = obj.size[2] if obj.shape == "box" else obj.size[1]
        if obj.pos[2] - half > scene.start.pos[:, 2].max():
            return "above"
        if "surface" in task:
            box = np.asarray(scene.regions[task["surface"]])
            if np.all(obj.pos[:2] >= box[0, :2] - 0.02) and np.all(obj.pos[:2] <= box[1, :2] + 0.02):
                return "on_surface"
        if "goal" in task and np.linalg.norm(obj.pos[:2] - scene.keypoints[task["goal"]][:2]) < 0.12:
            return "on_surface"
        return "in_path"

    def _away(self, obj: Any, scene: Scene, task: dict[str, Any]) -> str:
        """The side of the work surface (or goal) away from the obstacle."""
        if "surface" in task:
            centre = np.asarray(scene.regions[task["surface"]]).mean(axis=0)
        else:
            centre = scene.keypoints.get(task.get("goal", ""), obj.pos)
        d = obj.pos[:2] - centre[:2]
        if abs(d[0]) >= abs(d[1]):
            return "near" if d[0] > 0 else "far"
        return "right" if d[1] > 0 else "left"

    def _sides(self, text: str) -> list[str]:
        """The sides the words name (left, right, near, far), in the order they are said."""
        found = []
        for side, words in self.data["general"]["sides"].items():
            for w in words:
                for m in re.finditer(r"\b" + re.escape(w) + r"\b", text):
                    found.append((m.start(), side))
        return [side for _, side in sorted(found)]

    def _second_side(self, text: str, scopes: list[tuple[int, int]], task: dict[str, Any], sides: list[str],
                     first: str, terms: list[dict[str, Any]], understood: list[str],
                     said: list[str]) -> list[dict[str, Any]]:  # fmt: skip
        """A second side, not the first's opposite: said beside it ("the far left corner") the work stays
        where both are (each side's terms); said as a part of its own ("the left half and then the far
        half") it covers both, staying in neither half alone."""
        words = self.data["general"]["sides"]
        nouns = "|".join(self.data["general"]["side_nouns"])
        for side in dict.fromkeys(sides):
            if side in (first, OPPOSITE[first]) or not task.get("sides", {}).get(side):
                continue
            for w in words[side]:
                m = re.search(rf"\b{re.escape(w)}\b", text)
                if m is None or negation.negated(scopes, m.start()):
                    continue
                beside = any(re.search(rf"\b{re.escape(a)}\s+{re.escape(b)}\b", text)
                             for a, b in ((w, v) for v in words[first]))  # fmt: skip
                beside |= any(re.search(rf"\b{re.escape(v)}\s+{re.escape(w)}\b", text) for v in words[first])
                own = re.match(rf"(?:\s+\w+)?\s+(?:{nouns})\b", text[m.end() :]) is not None
                if not beside and not own:
                    continue
                extra = [t for t in self._side_terms(task, side) if not any(_same(t, u) for u in terms)]
                if not beside:  # both halves: a stay in either alone would leave the other unwiped
                    terms = [t for t in terms if not (t.get("side") and t.get("kind") == "stay_in_region")]
                    extra = [t for t in extra if t.get("kind") != "stay_in_region"]
                understood.append(side)
                said.append(f"{'and where it meets' if beside else 'and'} the {side} side")
                return terms + extra
        return terms

    def _side_terms(self, task: dict[str, Any], side: str) -> list[dict[str, Any]]:
        template = task.get("sides", {}).get(side)
        if template is None:
            return []
        direction = self.data["general"]["side_directions"][side]
        return [{**t, "side": True} for t in fill(template, {"side": side, "direction": direction})]

    def _arms(self, text: str) -> str | None:
        for category, words in self.data["general"]["arms"].items():
            if any(has(text, w) for w in words):
                return category
        return None

    def _steps(
        self, feedback: str, scene: Scene, task: dict[str, Any], said: list[str], objective: Objective, perceived: dict
    ) -> dict:
        names = {n for t in objective.terms for n in (getattr(t, "target", None), getattr(t, "obstacle", None),
                                                      getattr(t, "region", None)) if n}  # fmt: skip
        points = []
        for n in sorted(names):
            p = scene.keypoints.get(n)
            if p is None and n in scene.regions:
                p = np.asarray(scene.regions[n]).mean(axis=0)
            if p is None and n in scene.objects:
                p = scene.objects[n].pos
            if p is not None:
                points.append(f"{n} at ({p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f})")
        for n in sorted(names):  # what the cameras saw of the objects the terms name
            for suffix in ("top", "highest"):
                p = perceived.get(f"{n}.{suffix}")
                if p is not None:
                    points.append(f"perceived {n}.{suffix} at ({p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f})")
        hands = zip(("left", "right"), scene.start.pos, strict=True)
        ee = ", ".join(f"{side} hand at ({p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f})" for side, p in hands)
        if deixis.PERSON in scene.keypoints:
            p = scene.keypoints[deixis.PERSON]
            ee += f", the person at ({p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f})"
        return {
            "intent": f"the user says {feedback.strip()!r}: " + "; ".join(said),
            "context": f"{scene.task}: {task['context']}; coordination {objective.coordination}",
            "augmentation": "; ".join([ee, *points]),
            "objective": objective.rationale,
        }
