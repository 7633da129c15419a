"""``bisail bench modulation``: paper Table III — BMM against its ablations on a task's variations.

For every annotated variation (its Objective) and trial seed, every method adapts the task policy's
unadapted motion of that scene; all of them and the original are executed in one batch. Per motion:
IA = the variation's intent predicate holds; TA = the task's success predicate holds; CS = the
coordination residual of the objective's category, on the *executed* poses against the executed
original, stays within ``pos_tol`` / ``rot_tol`` at every tracked state (categories without an
energy count as satisfied); ALL = the three at once. Rates are over objectives x trials, the spread
is the standard deviation over trial seeds; latency and its parts are medians per adaptation. Each
(variation, seed) unit is written atomically under ``runs/bench-modulation/...`` and reused on a
rerun (resume).
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from bisail.core.errors import ShapeError
from bisail.modulation import METHODS, ModulationConfig, adapt, coordination_error, method_config
from bisail.reasoning.objective import Objective
from bisail.tasks.base import KitchenTask
from bisail.tasks.predicates import intent_holds

QUICK_TRIALS, FULL_TRIALS = 3, 20
PARTS = ("prior", "policy", "energy", "reward")


@dataclass(frozen=True)
class BenchSetup:
    task: KitchenTask
    prior: Any
    policy: Any | None
    methods: tuple[str, ...]
    variations: tuple[str, ...]
    trials: int
    base: ModulationConfig
    pos_tol: float = 0.01
    rot_tol: float = 0.05

    def key(self) -> str:
        """A short hash of everything a unit's numbers depend on except the method list."""
        policy = None if self.policy is None else self.policy.meta
        blob = json.dumps(
            {"version": 2, "base": self.base.to_dict(), "tol": [self.pos_tol, self.rot_tol], "task": self.task.name,
             "prior": self.prior.meta, "policy": policy},
            sort_keys=True, default=str,
        )  # fmt: skip
        return hashlib.sha1(blob.encode()).hexdigest()[:10]


def original_motion(setup: BenchSetup, scene: Any, seed: int) -> torch.Tensor:
    """The unadapted skill in this scene: one policy sample (the scripted demo without a policy)."""
    if setup.policy is None:
        return setup.task.demo(scene, np.random.default_rng(seed))
    gen = torch.Generator().manual_seed(seed)
    return setup.policy.sample(setup.task.observation(scene), generator=gen).motion.float()


def run_unit(setup: BenchSetup, variation: str, seed: int) -> dict[str, dict[str, float]]:
    """Every method on one (variation, seed): ``{method: {ia, ta, cs, latency, <part>, calls}}``."""
    task = setup.task
    var = task.variation(variation)
    assert var is not None
    objective = Objective.parse(var.objective, source=f"{task.name}/{variation} objective")
    scene = task.scene(seed, variation)
    original = original_motion(setup, scene, seed)
    results, motions = {}, []
    for method in setup.methods:
        a = adapt(setup.prior, setup.policy, objective, scene, config=method_config(method, setup.base),
                  observation=task.observation(scene), original=original, seed=seed)  # fmt: skip
        results[method] = {"latency": a.timings["total"], **{p: a.timings.get(p, 0.0) for p in PARTS},
                           "calls": float(sum(a.calls.values()))}  # fmt: skip
        motions.append(a.motion)
    batch = torch.cat([*motions, original])
    try:
        ex = task.execute(batch, scene)
    except ShapeError:  # a degenerate motion: execute one by one, failing only that one
        ex = None
    for i, method in enumerate(setup.methods):
        one = ex
        if one is None:
            try:
                one = task.execute(torch.cat([motions[i], original]), scene)
            except ShapeError:
                results[method].update(ia=0.0, ta=0.0, cs=0.0, all=0.0)
                continue
        k = i if ex is not None else 0
        ia = bool(intent_holds(var.intent, one, scene)[k])
        ta = bool(task.success(one, scene).ok[k])
        pos, rot = coordination_error(objective.coordination, one.poses(k), one.poses(one.batch - 1),
                                      setup.base.hold_other)  # fmt: skip
        cs = bool(pos[0] <= setup.pos_tol and rot[0] <= setup.rot_tol)
        results[method].update(ia=float(ia), ta=float(ta), cs=float(cs), all=float(ia and ta and cs))
    return results


def _metric(unit: dict[str, float], name: str) -> float:
    return unit["ia"] * unit["ta"] * unit["cs"] if name == "all" and "all" not in unit else unit[name]


def _write_atomic(path: Path, data: Any) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data))
    os.replace(tmp, path)


def run_bench(
    setup: BenchSetup, cache: Path | None = None, on_progress: Callable[[int, int], None] | None = None
) -> dict[str, Any]:
    """Table III: ``{"rows": {method: {IA, TA, CS, ALL (+ _std), latency_ms, <part>_ms, calls}},
    "task", "objectives", "trials", "config"}`` (rates in %, times medians in ms)."""
    units = [(v, s) for v in setup.variations for s in range(setup.trials)]
    per: dict[tuple[str, int], dict[str, dict[str, float]]] = {}
    for done, (variation, seed) in enumerate(units, 1):
        path = cache / setup.key() / f"{variation}-{seed}.json" if cache else None
        found = json.loads(path.read_text()) if path and path.is_file() else {}
        missing = tuple(m for m in setup.methods if m not in found)
        if missing:
            found.update(run_unit(BenchSetup(**{**setup.__dict__, "methods": missing}), variation, seed))
            if path:
                _write_atomic(path, found)
        per[(variation, seed)] = found
        if on_progress:
            on_progress(done, len(units))
    rows = {}
    for method in setup.methods:
        row: dict[str, float] = {}
        for metric in ("ia", "ta", "cs", "all"):
            by_seed = [np.mean([_metric(per[(v, s)][method], metric) for v in setup.variations])
                       for s in range(setup.trials)]  # fmt: skip
            row[metric.upper()] = 100 * float(np.mean(by_seed))
            row[f"{metric.upper()}_std"] = 100 * float(np.std(by_seed))
        values = [u[method] for u in per.values()]
        row["latency_ms"] = 1000 * float(np.median([u["latency"] for u in values]))
        for part in PARTS:
            row[f"{part}_ms"] = 1000 * float(np.median([u[part] for u in values]))
        row["calls"] = float(np.median([u["calls"] for u in values]))
        rows[method] = row
    return {
        "rows": rows,
        "task": setup.task.name,
        "objectives": len(setup.variations),
        "trials": setup.trials,
        "config": setup.base.to_dict(),
    }


DEFAULT_METHODS = tuple(METHODS)
