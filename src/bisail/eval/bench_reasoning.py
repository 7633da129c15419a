"""``bisail bench reasoning``: paper Table I — Reasoning Accuracy, Executability Rate and ROUGE-L.

Items: every task variation's feedback phrasings (``reasoning.dataset``); 20 are few-shot
demonstrations, the rest the test set; plus the held-out paraphrases (``reasoning/data/heldout.yaml``)
written after the offline lexicon and never used to tune it. Per item: RA (``dataset.score``: right
coordination and every annotated term's primitive and target), term precision, ER (the objective
validates against the scene *and* its reward evaluates to a finite number on the nominal skill's
motion), ROUGE-L F1 (``rouge-score``) of the reasoning steps against the annotated chain. A reply that
fails counts 0 for RA, ER and ROUGE-L.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import torch

from bisail.core.errors import BisailError, ConfigError
from bisail.core.files import read_data
from bisail.core.motion import decode_from_start
from bisail.reasoning.backends import EndpointError
from bisail.reasoning.dataset import ReasoningItem, reasoning_items, score, split
from bisail.reasoning.objective import Objective
from bisail.reasoning.offline.text import LANGUAGE_NAMES
from bisail.reasoning.rewards import reward

HELDOUT = Path(__file__).parents[1] / "reasoning" / "data" / "heldout.yaml"
PEOPLE = Path(__file__).parents[1] / "reasoning" / "data" / "heldout_people.yaml"
# rounds 3 to 10, written blind (issue 14): round 3 scored first with the reasoner of d5247a5 and not
# tuned on item by item since; round 4 first scored in session 29, after that session's work; round 5 first
# scored in session 30 with the reasoner of 72bdadb; rounds 6, 7 and 8 first scored in session 31, each after a
# round of that session's work; rounds 9 and 10 first scored in session 32 with the reasoners of 8b77ceb and
# 04730c8
SCORED_ROUNDS = (3, 4, 5, 6, 7, 8, 9, 10, 11)


def people_round(n: int) -> Path:
    """The held-out people file of round ``n`` (3 and later)."""
    return PEOPLE.with_name(f"heldout_people_r{n}.yaml")


PATTERNS = ("held_object", "deixis", "negation", "amount", "vocabulary", "language", "multi_clause")
AMOUNT_TOLERANCE = 0.3  # a stated amount is met when every offset along the annotated direction is within 30%


def heldout_items() -> list[ReasoningItem]:
    from bisail.tasks import get_task

    out = []
    by_key = {(it.task, it.variation): it for it in reasoning_items() if it.phrasing == 0}
    for i, raw in enumerate(read_data(HELDOUT, "held-out items", "yaml")["items"]):
        base = by_key[(raw["task"], raw["variation"])]
        get_task(raw["task"]).variation(raw["variation"])  # a typo in the file fails here, by name
        out.append(ReasoningItem(base.task, base.variation, base.kind, raw["feedback"], 100 + i, base.objective,
                                 base.chain))  # fmt: skip
    return out


def people_items(path: Path = PEOPLE) -> list[ReasoningItem]:
    """The second held-out file (issue 14): items annotated by a variation or by their own objective,
    each with its pattern, an optional stated amount and an optional expected refusal."""
    from bisail.tasks import get_task

    by_key = {(it.task, it.variation): it for it in reasoning_items() if it.phrasing == 0}
    out = []
    for i, raw in enumerate(read_data(path, "held-out items", "yaml")["items"]):
        task = get_task(raw["task"])
        variation = raw.get("variation")
        if variation is not None:
            task.variation(variation)  # a typo in the file fails here, by name
        if raw["pattern"] not in PATTERNS:
            raise BisailError(f"{path}: item {i}: pattern {raw['pattern']!r} (expected one of {', '.join(PATTERNS)})")
        if "objective" in raw or "refuse" in raw:
            objective = raw.get("objective") or {"coordination": task.coordination, "terms": [], "rationale": ""}
            chain = {"intent": raw["feedback"], "context": f"{task.name}: {task.description}",
                     "augmentation": ", ".join(sorted({str(t.get(k)) for t in objective["terms"]
                                                      for k in ("target", "obstacle", "region") if t.get(k)})),
                     "objective": objective.get("rationale", "")}  # fmt: skip
        else:
            base = by_key[(raw["task"], variation)]
            objective, chain = base.objective, base.chain
        out.append(ReasoningItem(task.name, variation, "people", raw["feedback"], 200 + i, objective, chain,
                                 raw["pattern"], raw.get("amount"), raw.get("refuse")))  # fmt: skip
    return out


def amount_met(predicted: Objective, annotated: Objective, amount: float) -> bool:
    """Every predicted offset along an annotated offset's direction moves ``amount`` (within 30%),
    and there is at least one."""
    directions = {str(t.direction) for t in annotated.terms if t.kind == "offset"}
    offsets = [t for t in predicted.terms if t.kind == "offset" and str(t.direction) in directions]
    return bool(offsets) and all(abs(abs(t.distance) - amount) <= AMOUNT_TOLERANCE * amount for t in offsets)


class SceneCache:
    """Each (task, variation)'s seed-0 scene and its scripted demo's poses, built once for every row
    of a bench (the items of all rows share a few dozen scenes; building one compiles its MuJoCo model)."""

    def __init__(self) -> None:
        self._scenes: dict[tuple[str, str | None], Any] = {}
        self._demos: dict[tuple[str, str | None], Any] = {}

    def scene(self, task: Any, variation: str | None) -> Any:
        key = (task.name, variation)
        if key not in self._scenes:
            self._scenes[key] = task.scene(0, variation)
        return self._scenes[key]

    def demo_poses(self, task: Any, variation: str | None) -> Any:
        """The scripted demo (seed 0) in the scene, as absolute poses (what ``reward`` scores)."""
        key = (task.name, variation)
        if key not in self._demos:
            scene = self.scene(task, variation)
            self._demos[key] = decode_from_start(task.demo(scene, np.random.default_rng(0)), scene.start)
        return self._demos[key]


def _executable(objective: Objective, scenes: SceneCache, task: Any, variation: str | None) -> bool:
    scene = scenes.scene(task, variation)
    try:
        objective.check(scene)
        demo = scenes.demo_poses(task, variation)  # inside: a demo that cannot be built scores 0, as before
        return bool(torch.isfinite(reward(objective, demo, scene, demo)).all())
    except BisailError:
        return False


def evaluate(
    items: list[ReasoningItem],
    answer: Callable[[str, Any], Any],
    on_progress: Callable[[int, int], None] | None = None,
    scenes: SceneCache | None = None,
) -> dict[str, float]:
    """``answer(feedback, scene) -> Reasoning`` on every item (their scenes from ``scenes``, shared
    between rows) -> {RA, ER, ROUGE_L, precision, n} (%),
    and ``RA <pattern>`` per pattern when the items have patterns. An item that expects a refusal
    (``refuse``) is right when the answer is a one-line error naming the language; it is left out of
    ER, precision and ROUGE-L, which are about objectives."""
    import time

    from rouge_score import rouge_scorer

    from bisail.tasks import get_task

    scorer = rouge_scorer.RougeScorer(["rougeL"], use_stemmer=True)
    seconds: list[float] = []
    ra: list[float] = []
    er: list[float] = []
    rouge: list[float] = []
    precision: list[float] = []
    by_pattern: dict[str, list[float]] = {}
    scenes = scenes or SceneCache()
    for k, item in enumerate(items, 1):
        task = get_task(item.task)
        scene = scenes.scene(task, item.variation)
        start = time.perf_counter()
        try:
            result = answer(item.feedback, scene)
        except EndpointError:
            raise  # the endpoint is unreachable or keeps failing: no item can be scored, so stop at the first
        except BisailError as exc:  # a reply that is not an Objective scores 0, unless a refusal was the answer
            if item.refuse is not None:
                message = str(exc)
                ra.append(float("\n" not in message and LANGUAGE_NAMES.get(item.refuse, item.refuse) in message))
            else:
                for figures in (ra, er, rouge, precision):
                    figures.append(0.0)
        else:
            if item.refuse is not None:
                ra.append(0.0)
            else:
                gold = Objective.parse(item.objective)
                correct, prec = score(result.objective, gold)
                if item.amount is not None:
                    correct = correct and amount_met(result.objective, gold, item.amount)
                ra.append(float(correct))
                precision.append(prec)
                er.append(float(_executable(result.objective, scenes, task, item.variation)))
                chain = " ".join(item.chain.values())
                rouge.append(scorer.score(chain, " ".join(result.steps.values()))["rougeL"].fmeasure)
        seconds.append(time.perf_counter() - start)
        if item.pattern:
            by_pattern.setdefault(item.pattern, []).append(ra[-1])
        if on_progress:
            on_progress(k, len(items))
    row = {"RA": 100 * float(np.mean(ra)), "ER": 100 * float(np.mean(er or [0.0])),
           "ROUGE_L": float(np.mean(rouge or [0.0])), "precision": 100 * float(np.mean(precision or [0.0])),
           "n": float(len(items)),
           # the answer's time per phrase after the first (which loads the models): median and slowest
           "median_s": float(np.median(seconds[1:] or seconds or [0.0])),
           "max_s": float(max(seconds[1:] or seconds or [0.0]))}  # fmt: skip
    for pattern in PATTERNS:
        if pattern in by_pattern:
            row[f"RA {pattern}"] = 100 * float(np.mean(by_pattern[pattern]))
            row[f"n {pattern}"] = float(len(by_pattern[pattern]))
    return row


def bench_reasoning(
    backend: Any | None = None,
    variants: tuple[str, ...] = (),
    on_progress: Callable[[str, int, int], None] | None = None,
    offline: bool = True,
) -> dict[str, Any]:
    """Table I rows: the offline reasoner on the test split and on the held-out paraphrases (unless
    ``offline`` is false); with a backend, one row per prompt ``variant`` on the test split (no offline
    fallback)."""
    from bisail.reasoning.esa_cot import reason
    from bisail.reasoning.offline import OfflineReasoner
    from bisail.tasks.render import scene_png

    _, test = split(reasoning_items())
    progress = (lambda row: lambda k, n: on_progress(row, k, n)) if on_progress else (lambda row: None)
    rows: dict[str, dict[str, float]] = {}
    scenes = SceneCache()
    if offline:
        reasoner = OfflineReasoner()
        sets = {"offline": (test, "offline"), "offline (held-out paraphrases)": (heldout_items(), "held-out"),
                "offline (held-out, people)": (people_items(), "held-out, people")}  # fmt: skip
        for n in SCORED_ROUNDS:
            name = f"held-out, people, round {n}"
            sets[f"offline ({name})"] = (people_items(people_round(n)), name)
        for row, (items, label) in sets.items():
            rows[row] = evaluate(items, reasoner.reason, progress(label), scenes)
    if variants and backend is None:
        raise ConfigError("bench reasoning: prompt variants need an LLM backend")
    for variant in variants:

        def answer(text, scene, v=variant):
            return reason(text, scene, backend, v, image_png=scene_png(scene), fallback=False)[0]

        rows[f"{getattr(backend, 'name', 'llm')}: {variant}"] = evaluate(test, answer, progress(variant), scenes)
    return {"rows": rows, "test_items": len(test), "demonstrations": len(split(reasoning_items())[0])}
