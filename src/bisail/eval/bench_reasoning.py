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

from bisail.core.errors import BisailError
from bisail.core.files import read_data
from bisail.reasoning.backends import EndpointError
from bisail.reasoning.dataset import ReasoningItem, reasoning_items, score, split
from bisail.reasoning.objective import Objective
from bisail.reasoning.rewards import reward
from bisail.tasks.execution import decode_from_start

HELDOUT = Path(__file__).parents[1] / "reasoning" / "data" / "heldout.yaml"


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


def _executable(objective: Objective, scene: Any, task: Any) -> bool:
    try:
        objective.check(scene)
        motion = task.demo(scene, np.random.default_rng(0))
        poses = decode_from_start(motion, scene.start)
        return bool(torch.isfinite(reward(objective, poses, scene, poses)).all())
    except BisailError:
        return False


def evaluate(
    items: list[ReasoningItem],
    answer: Callable[[str, Any], Any],
    on_progress: Callable[[int, int], None] | None = None,
) -> dict[str, float]:
    """``answer(feedback, scene) -> Reasoning`` on every item -> {RA, ER, ROUGE_L, precision, n} (%)."""
    from rouge_score import rouge_scorer

    from bisail.tasks import get_task

    scorer = rouge_scorer.RougeScorer(["rougeL"], use_stemmer=True)
    ra, er, rouge, precision = [], [], [], []
    scenes: dict[tuple[str, str], Any] = {}
    for k, item in enumerate(items, 1):
        task = get_task(item.task)
        key = (item.task, item.variation)
        if key not in scenes:
            scenes[key] = task.scene(0, item.variation)
        scene = scenes[key]
        try:
            result = answer(item.feedback, scene)
        except EndpointError:
            raise  # the endpoint is unreachable or keeps failing: no item can be scored, so stop at the first
        except BisailError:  # a reply that is not an Objective scores 0
            ra.append(0.0), er.append(0.0), rouge.append(0.0), precision.append(0.0)
        else:
            correct, prec = score(result.objective, Objective.parse(item.objective))
            ra.append(float(correct))
            precision.append(prec)
            er.append(float(_executable(result.objective, scene, task)))
            gold = " ".join(item.chain.values())
            rouge.append(scorer.score(gold, " ".join(result.steps.values()))["rougeL"].fmeasure)
        if on_progress:
            on_progress(k, len(items))
    return {"RA": 100 * float(np.mean(ra)), "ER": 100 * float(np.mean(er)), "ROUGE_L": float(np.mean(rouge)),
            "precision": 100 * float(np.mean(precision)), "n": float(len(items))}  # fmt: skip


def bench_reasoning(
    backend: Any | None = None,
    variants: tuple[str, ...] = (),
    on_progress: Callable[[str, int, int], None] | None = None,
) -> dict[str, Any]:
    """Table I rows: the offline reasoner on the test split and on the held-out paraphrases; with a
    backend, one row per prompt ``variant`` on the test split (no offline fallback)."""
    from bisail.reasoning.esa_cot import reason
    from bisail.reasoning.offline import OfflineReasoner

    _, test = split(reasoning_items())
    offline = OfflineReasoner()
    progress = (lambda row: lambda k, n: on_progress(row, k, n)) if on_progress else (lambda row: None)
    rows = {
        "offline": evaluate(test, offline.reason, progress("offline")),
        "offline (held-out paraphrases)": evaluate(heldout_items(), offline.reason, progress("held-out")),
    }
    for variant in variants:
        answer = lambda text, scene, v=variant: reason(text, scene, backend, v, fallback=False)[0]  # noqa: E731
        rows[f"{backend.name}: {variant}"] = evaluate(test, answer, progress(variant))
    return {"rows": rows, "test_items": len(test), "demonstrations": len(split(reasoning_items())[0])}
