"""The offline reasoning backend: a deterministic parser grounded in the scene (no model, no network).

It answers in the same four ESA-CoT steps as an LLM (intent, task context, embodied augmentation,
objective) from three sources of knowledge, all data in ``reasoning/data/lexicon.yaml``:

- general language: directions and amounts ("5 cm to the left", "higher", "closer to me"), spatial
  relations (over / above, around, away from, on, next to), negations ("don't touch the vase"), arm
  and role references ("use your left hand", "both hands", "only the right") mapped to coordination
  categories;
- the scene: every object, keypoint and region name and its synonyms; an obstacle the words mention
  becomes a keep-away term (a pass-above term with "over" / "above"), a side of the work surface
  ("the left half", "the near side") the task's side terms;
- the task: what "it" is, the task's nominal goal as reward terms (kept unless the feedback changes
  the goal) and its concepts — phrases such as "deeper", "thinner slices", "top shelf" — with the
  terms they imply.

What it cannot ground it says (``understood`` and ``ungrounded`` of the result); with nothing
grounded it refuses with a one-line ``ReasoningError`` instead of guessing.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from bisail.core.errors import ObjectiveError
from bisail.core.files import read_data
from bisail.reasoning.objective import Objective

LEXICON = Path(__file__).parent / "data" / "lexicon.yaml"
STOP = set(
    "the a an it its is this that please to of and you your i me my so be there there's it's on in at for with just "
    "one now".split()
)


OPPOSITE = {"left": "right", "right": "left", "near": "far", "far": "near"}


class ReasoningError(ObjectiveError):
    """Feedback the reasoning stage cannot ground in the scene (one line: what it understood)."""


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


@cache
def lexicon() -> dict[str, Any]:
    data = read_data(LEXICON, "lexicon", "yaml", error=ReasoningError)
    if not isinstance(data, dict) or data.get("version") != 1:
        raise ReasoningError(f"{LEXICON}: expected a version 1 lexicon")
    return data


def normalise(text: str) -> str:
    text = text.lower().replace("’", "'")
    text = re.sub(r"[^a-z0-9.' ]+", " ", text)
    return " " + re.sub(r"\s+", " ", text).strip() + " "


def _has(text: str, phrase: str) -> bool:
    """``phrase`` (words, ``*`` a word prefix) occurs in the normalised ``text`` on word boundaries."""
    pattern = r"\b" + r"\s+".join(re.escape(w).replace(r"\*", r"\w*") for w in phrase.lower().split()) + r"\b"
    return re.search(pattern, text) is not None


def _amount(text: str) -> float | None:
    """A distance the words state ("5 cm", "2 centimetres", "0.1 m"), in metres."""
    m = re.search(r"(\d+(?:\.\d+)?)\s*(cm|centimet\w*|mm|millimet\w*|m|met\w*)\b", text)
    if not m:
        return None
    value, unit = float(m.group(1)), m.group(2)
    if unit.startswith("c"):
        return value / 100
    return value / 1000 if unit == "mm" or unit.startswith("mi") else value


def _fill(template: Any, values: dict[str, Any]) -> Any:
    if isinstance(template, str):
        if template.startswith("{") and template.endswith("}") and template[1:-1] in values:
            return values[template[1:-1]]
        return template.format(**values) if "{" in template else template
    if isinstance(template, list):
        return [_fill(t, values) for t in template]
    if isinstance(template, dict):
        return {k: _fill(v, values) for k, v in template.items()}
    return template


class OfflineReasoner:
    """``reason(feedback, scene) -> Reasoning`` (see the module docstring)."""

    name = "offline"

    def __init__(self, data: dict[str, Any] | None = None) -> None:
        self.data = data or lexicon()

    def _task(self, scene: Any) -> dict[str, Any]:
        tasks = self.data["tasks"]
        if scene.task not in tasks:
            raise ReasoningError(
                f"offline reasoning: no lexicon for task {scene.task!r} (expected one of {', '.join(tasks)})"
            )
        return tasks[scene.task]

    def _names(self, scene: Any, name: str) -> list[str]:
        """Words that refer to scene object ``name``: its own words and the lexicon's synonyms."""
        words = [name.replace(".", " ").replace("_", " "), name.split(".")[0]]
        return words + list(self.data["synonyms"].get(name.split(".")[0], []))

    def reason(
        self, feedback: str, scene: Any, nominal: list[str] | None = None, perceived: dict[str, Any] | None = None
    ) -> Reasoning:
        """Ground ``feedback`` in ``scene``. ``nominal`` names the objects of the unvaried scene (those
        are fixtures, not news); by default every ``obstacle``-role object counts as news."""
        if not isinstance(feedback, str) or not feedback.strip():
            raise ReasoningError("feedback: expected some words")
        if len(feedback) > 2000:
            raise ReasoningError(f"feedback: {len(feedback)} characters, more than the 2000 accepted")
        text = normalise(feedback)
        task = self._task(scene)
        general = self.data["general"]
        terms: list[dict[str, Any]] = []
        understood: list[str] = []
        said: list[str] = []
        keep_goal = True

        # the task's concepts
        news = self._news(text, scene, nominal)
        exclusive = False
        for concept in task.get("concepts", []):
            hit = next((p for p in concept["when"] if _has(text, p)), None)
            if hit is None or any(_has(text, p) for p in concept.get("unless", [])):
                continue
            if concept.get("unless_news", False) and news:
                continue
            terms += concept["terms"]
            understood.append(hit)
            said.append(concept["means"])
            keep_goal &= not concept.get("goal", False)
            exclusive |= concept.get("exclusive", False)
            if exclusive:
                break

        # obstacles: what the words name, by where they are
        sides = self._sides(text)
        side_word = sides[0] if sides else None
        for obj, word in news:
            where = self._where(obj, scene, task)
            away = self._away(obj, scene, task)
            # a side the words name for the work, not the one that says where the obstacle is
            named = [s for s in sides if s != OPPOSITE[away]]
            away = named[0] if named else away
            values = {"obstacle": obj.name, "away": away, "away_direction": general["side_directions"][away]}
            rule = task.get(f"obstacle_{where}", task.get("obstacle", []))
            for t in _fill(rule, values):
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
        if (
            side_terms
            and not exclusive
            and (task.get("bare_sides", False) or any(_has(text, w) for w in general["side_nouns"]))
        ):
            terms += side_terms
            understood.append(side_word)
            said.append(f"work on the {side_word} side")
            keep_goal &= not task.get("side_changes_goal", False)

        # a plain direction ("more to the left", "higher", "5 cm closer")
        if not terms:
            for direction, words in general["directions"].items():
                word = next((w for w in words if _has(text, w)), None)
                if word is None:
                    continue
                distance = _amount(text) or general["default_distance"]
                understood.append(word)
                terms.append({"kind": "offset", "point": task["point"], "direction": direction, "distance": distance,
                              "weight": 2.0})  # fmt: skip
                said.append(f"move {distance * 100:.0f} cm {direction}")
                break

        if not terms:
            known = [w for w in text.split() if w not in STOP]
            raise ReasoningError(
                f"offline reasoning: could not ground {feedback.strip()!r} in {scene.task} "
                f"(understood: {', '.join(known[:8]) or 'nothing'}; name an object, a side, a direction or a height)"
            )
        stated = _amount(text)
        if stated is not None:  # "3 cm to the left": a stated amount sets every offset's distance
            terms = [{**t, "distance": stated} if t.get("kind") == "offset" else t for t in terms]
            understood.append(f"{stated * 100:g} cm")
        if keep_goal:
            terms += task.get("nominal", [])
        coordination = self._coordination(text, task)
        clean = []
        seen = set()
        for t in terms:
            t = {k: v for k, v in t.items() if k != "side"}
            key = tuple(sorted((k, str(v)) for k, v in t.items() if k != "weight"))
            if key not in seen:
                seen.add(key)
                clean.append(t)
        rationale = "; ".join(said)
        objective = Objective.parse({"coordination": coordination, "terms": clean[:16], "rationale": rationale},
                                    source="offline objective").check(scene)  # fmt: skip
        steps = self._steps(feedback, scene, task, said, objective, perceived or {})
        ungrounded = [w for w in text.split() if w not in STOP and not any(w in u.split() for u in understood)]
        return Reasoning(steps, objective, understood, ungrounded)

    def _news(self, text: str, scene: Any, nominal: list[str] | None) -> list[tuple[Any, str]]:
        """The objects the skill did not know (obstacles) that the words name, with the word; an
        obstacle at the goal also counts when the words say the place is taken."""
        found = []
        for obj in scene.objects.values():
            if obj.holder is not None or not (
                obj.role == "obstacle" or (nominal is not None and obj.name not in nominal)
            ):
                continue
            word = next((w for w in self._names(scene, obj.name) if _has(text, w)), None)
            if word is None and any(_has(text, w) for w in self.data["general"]["taken"]):
                if self._where(obj, scene, self._task(scene)) == "on_surface":
                    word = "taken"
            if word is not None:
                found.append((obj, word))
        return found

    def _where(self, obj: Any, scene: Any, task: dict[str, Any]) -> str:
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

    def _away(self, obj: Any, scene: Any, task: dict[str, Any]) -> str:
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
        """The sides the words name (left, right, near, far), in the order they are said; "right"
        as in "right there" is not a side."""
        found = []
        for side, words in self.data["general"]["sides"].items():
            for w in words:
                for m in re.finditer(r"\b" + re.escape(w) + r"\b", text):
                    if not re.match(r"\s+(there|here|now|away|above|below|next|under|over)\b", text[m.end() :]):
                        found.append((m.start(), side))
        return [side for _, side in sorted(found)]

    def _side_terms(self, task: dict[str, Any], side: str) -> list[dict[str, Any]]:
        template = task.get("sides", {}).get(side)
        if template is None:
            return []
        direction = self.data["general"]["side_directions"][side]
        return [{**t, "side": True} for t in _fill(template, {"side": side, "direction": direction})]

    def _coordination(self, text: str, task: dict[str, Any]) -> str:
        for category, words in self.data["general"]["arms"].items():
            if any(_has(text, w) for w in words):
                return category
        return task["coordination"]

    def _steps(
        self, feedback: str, scene: Any, task: dict[str, Any], said: list[str], objective: Objective, perceived: dict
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
        return {
            "intent": f"the user says {feedback.strip()!r}: " + "; ".join(said),
            "context": f"{scene.task}: {task['context']}; coordination {objective.coordination}",
            "augmentation": "; ".join([ee, *points]),
            "objective": objective.rationale,
        }
