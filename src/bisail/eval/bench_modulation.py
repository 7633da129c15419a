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
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from bisail.core.errors import ShapeError
from bisail.core.files import CACHE_BYTES, read_data, write_atomic
from bisail.core.motion import BimanualPoses, decode_from_start, valid_rotations
from bisail.diffusion.policy import POSITION_CLIP
from bisail.modulation import METHODS, ModulationConfig, adapt, coordination_error, method_config
from bisail.reasoning.objective import Objective
from bisail.reasoning.rewards import objective_reward, reward
from bisail.session.loop import unadapted_motion
from bisail.tasks.base import KitchenTask
from bisail.tasks.execution import TRACK_IK
from bisail.tasks.predicates import intent_holds

QUICK_TRIALS, FULL_TRIALS = 3, 20
PARTS = ("prior", "policy", "energy", "reward", "reward_grad")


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
        """A short hash of everything a unit's numbers depend on except the method list (the models by
        their weights: two checkpoints trained with the same settings must not share results)."""
        policy = None if self.policy is None else [self.policy.meta, weights_digest(self.policy.network)]
        blob = json.dumps(
            {"version": 4, "base": self.base.to_dict(), "tol": [self.pos_tol, self.rot_tol], "task": self.task.name,
             "track": asdict(TRACK_IK),  # how motions are executed: a new tracker must not reuse old results
             "prior": [self.prior.meta, weights_digest(self.prior.network)], "policy": policy,
             "robot": self.task.placement(),  # a moved layout must not reuse old results
             "policy_clip": POSITION_CLIP},  # how far the policy's samples may go past the normaliser's range
            sort_keys=True, default=str,
        )  # fmt: skip
        return hashlib.sha1(blob.encode()).hexdigest()[:10]


def weights_digest(network: torch.nn.Module) -> str:
    """A short hash of a network's parameters and buffers."""
    digest = hashlib.sha1()
    for name, tensor in sorted(network.state_dict().items()):
        digest.update(name.encode())
        digest.update(tensor.detach().cpu().contiguous().numpy().tobytes())
    return digest.hexdigest()[:12]


def original_motion(setup: BenchSetup, scene: Any, seed: int) -> torch.Tensor:
    """The unadapted skill in this scene: one policy sample (the scripted demo without a policy)."""
    return unadapted_motion(setup.task, scene, setup.policy, seed)


def unit_inputs(setup: BenchSetup, variation: str, seed: int) -> tuple[Any, Objective, Any, torch.Tensor]:
    """A unit's variation, its annotated Objective, its scene and the unadapted motion there."""
    var = setup.task.variation(variation)
    assert var is not None
    objective = Objective.parse(var.objective, source=f"{setup.task.name}/{variation} objective")
    scene = setup.task.scene(seed, variation)
    return var, objective, scene, original_motion(setup, scene, seed)


def run_unit(setup: BenchSetup, variation: str, seed: int) -> dict[str, dict[str, float]]:
    """Every method on one (variation, seed): ``{method: {ia, ta, cs, latency, <part>, calls}}``."""
    task = setup.task
    var, objective, scene, original = unit_inputs(setup, variation, seed)
    results, motions = {}, []
    for method in setup.methods:
        a = adapt(setup.prior, setup.policy, objective_reward(objective, scene), scene,
                  config=method_config(method, setup.base),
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
    write_atomic(path, json.dumps(data), "--work")  # a cache read back by this module (NaN kept)


def run_bench(
    setup: BenchSetup, cache: Path | None = None, on_progress: Callable[[int, int], None] | None = None
) -> dict[str, Any]:
    """Table III: ``{"rows": {method: {IA, TA, CS, ALL (+ _std), latency_ms, <part>_ms, calls}},
    "task", "objectives", "trials", "config"}`` (rates in %, times medians in ms)."""
    units = [(v, s) for v in setup.variations for s in range(setup.trials)]
    per: dict[tuple[str, int], dict[str, dict[str, float]]] = {}
    for done, (variation, seed) in enumerate(units, 1):
        path = cache / setup.key() / f"{variation}-{seed}.json" if cache else None
        found = read_data(path, "cached unit", "json", CACHE_BYTES, allow_nan=True) if path and path.is_file() else {}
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


def combine_tasks(results: dict[str, dict[str, Any]], trials: int, config: dict[str, Any]) -> dict[str, Any]:
    """Several tasks' ``run_bench`` results as one: every row as ``TASK/METHOD`` and, per method, the
    mean of each figure over the tasks as ``all/METHOD`` (each task weighs the same). ``config`` is the
    run's global one; ``configs`` holds what each task ran with (its own defaults under ``--set``)."""
    rows = {f"{task}/{m}": row for task, r in results.items() for m, row in r["rows"].items()}
    methods = list(next(iter(results.values()))["rows"])
    for m in methods:
        keys = results[next(iter(results))]["rows"][m]
        rows[f"all/{m}"] = {k: float(np.mean([r["rows"][m][k] for r in results.values()])) for k in keys}
    configs = {task: r["config"] for task, r in results.items() if "config" in r}
    return {"rows": rows, "tasks": list(results), "trials": trials, "config": config, "configs": configs}


# -- the diagnosis: where a method's adaptations are lost ---------------------------------------------

DIAGNOSIS = {
    "init_IA": "initial population meets the intent",
    "init_TA": "initial population does the task",
    "final_IA": "final population meets the intent",
    "final_TA": "final population does the task",
    "final_ALL": "final population meets all three",
    "oracle": "some final candidate meets all three",
    "IA": "chosen motion: intent",
    "TA": "chosen motion: task",
    "CS": "chosen motion: coordination",
    "ALL": "chosen motion: all three",
    "handmade_better": "the hand-made adaptation has a higher reward than the chosen motion",
}


def diagnose_unit(setup: BenchSetup, variation: str, seed: int) -> dict[str, Any]:
    """One (variation, seed) of ``setup.methods[0]``: the first and the last population, the chosen
    motion, the hand-made adaptation and the original executed in one batch; rates in [0, 1] (keys of
    ``DIAGNOSIS``) and the first reason the chosen motion fails the task (``reason``)."""
    task = setup.task
    var, objective, scene, original = unit_inputs(setup, variation, seed)
    a = adapt(setup.prior, setup.policy, objective_reward(objective, scene), scene,
              config=method_config(setup.methods[0], setup.base),
              observation=task.observation(scene), original=original, seed=seed)  # fmt: skip
    handmade = task.adapted_demo(scene, variation)
    assert a.initial is not None
    groups = {"init": a.initial, "final": a.candidates, "chosen": a.motion, "handmade": handmade}
    batch = torch.cat([*groups.values(), original])
    finite = torch.isfinite(batch).flatten(1).all(1) & valid_rotations(batch)
    safe = torch.where(finite[:, None, None], batch, original.expand_as(batch))  # a degenerate one fails below
    ex = task.execute(safe, scene)
    n = ex.batch - 1
    ia = intent_holds(var.intent, ex, scene)[:n] & finite[:n].numpy()
    outcome = task.success(ex, scene)  # once: SteakFlip's steps physics for every motion
    ta = outcome.ok[:n] & finite[:n].numpy()
    executed = BimanualPoses(*(torch.as_tensor(arr[:n]) for arr in (ex.pos, ex.rot, ex.grip)))
    pos, rot = coordination_error(objective.coordination, executed, ex.poses(n), setup.base.hold_other)
    cs = ((pos <= setup.pos_tol) & (rot <= setup.rot_tol)).numpy() & finite[:n].numpy()
    bounds, k = {}, 0
    for name, motions in groups.items():
        bounds[name] = slice(k, k + len(motions))
        k += len(motions)
    every = ia & ta & cs
    init, final, chosen = bounds["init"], bounds["final"], bounds["chosen"].start
    poses = decode_from_start(torch.cat([handmade, original]), scene.start)
    r_hand = float(reward(objective, BimanualPoses(*(x[:1] for x in poses)), scene,
                          BimanualPoses(*(x[1:] for x in poses)))[0])  # fmt: skip
    reasons = outcome.reasons[chosen]
    return {
        "init_IA": float(ia[init].mean()), "init_TA": float(ta[init].mean()),
        "final_IA": float(ia[final].mean()), "final_TA": float(ta[final].mean()),
        "final_ALL": float(every[final].mean()), "oracle": float(every[final].any()),
        "IA": float(ia[chosen]), "TA": float(ta[chosen]), "CS": float(cs[chosen]), "ALL": float(every[chosen]),
        "handmade_better": float(r_hand > a.reward), "reward": a.reward, "handmade_reward": r_hand,
        "reason": reasons[0] if reasons else "",
    }  # fmt: skip


def run_diagnosis(
    setup: BenchSetup, cache: Path | None = None, on_progress: Callable[[int, int], None] | None = None
) -> dict[str, Any]:
    """``diagnose_unit`` over every (variation, seed): ``{"rows": {variation | "all": {<DIAGNOSIS key>:
    %}}, "reasons": {variation: [the chosen motion's task failures]}}``. Units are cached like Table III's."""
    units = [(v, s) for v in setup.variations for s in range(setup.trials)]
    per: dict[str, list[dict[str, Any]]] = {v: [] for v in setup.variations}
    for done, (variation, seed) in enumerate(units, 1):
        path = cache / setup.key() / f"diagnose-{setup.methods[0]}-{variation}-{seed}.json" if cache else None
        if path and path.is_file():
            found = read_data(path, "cached unit", "json", CACHE_BYTES, allow_nan=True)
        else:
            found = diagnose_unit(setup, variation, seed)
            if path:
                _write_atomic(path, found)
        per[variation].append(found)
        if on_progress:
            on_progress(done, len(units))
    rows = {v: {k: 100 * float(np.mean([u[k] for u in us])) for k in DIAGNOSIS} for v, us in per.items()}
    everything = [u for us in per.values() for u in us]
    rows["all"] = {k: 100 * float(np.mean([u[k] for u in everything])) for k in DIAGNOSIS}
    reasons = {v: [u["reason"] for u in us if u["reason"]] for v, us in per.items()}
    return {"rows": rows, "reasons": reasons, "task": setup.task.name, "method": setup.methods[0],
            "trials": setup.trials, "config": setup.base.to_dict()}  # fmt: skip


DEFAULT_METHODS = tuple(METHODS)
