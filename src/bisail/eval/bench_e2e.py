"""``bisail bench e2e``: paper Table IV in simulation — task success end to end, BiSAIL against baselines.

A unit is one (variation, feedback phrasing, seed) of a task. Its scene is the variation's scene of
that seed; its phrasings are the *held-out* ones (``reasoning/data/heldout.yaml`` and the variation
items of ``heldout_people.yaml`` without an objective of their own), never the variation file's
demonstration ``feedback`` lists, which are used only where a variation has no held-out phrasing
(``source`` says which). Rows (``METHODS``):

- ``bisail``: the session loop (``bisail.session.Session``) with the offline reasoner: ``talk(text,
  retries=2)`` — reason, modulate, safety gate, execute, reflect, and up to two more rounds on the
  reflection's refined objective (or another draw where no rule refines it). Scored on the executed
  motion of the round the reflection judges best (``Session.best``: a success, else the task done
  with the fewest unmet terms, the earliest on ties; never the intent predicate); nothing executed in
  any round: a failure.
- ``dp``: the task policy unadapted (the session's original motion, executed).
- ``idmp``: IDMP-style dual-arm DMPs fitted to that original motion, goal and via points from the
  Objective the reasoning produced in the session's first round (``bisail.eval.e2e_baselines``).
- ``dsrl``: DSRL-style CEM over the policy's initial noise toward the same Objective's reward,
  counting the evaluations it needed (``bisail.eval.e2e_baselines``).
- ``lang``: an end-to-end language-conditioned policy (YAY / LATTE style, ``bisail.eval.e2e_lang``):
  one sample given the observation and the phrasing's sentence embedding, no reasoning. Trained on the
  adapted demos of a training split of the variations; its rows also carry ``TSR_id`` and ``IA_id``
  (variations it was trained on, phrasings it was not) and ``TSR_ood`` and ``IA_ood`` (held-out
  variations) with their ``_std``, and ``units_id`` / ``units_ood``. Without a checkpoint the row is
  not run: ``unavailable`` says why.

A baseline's motion that cannot be executed at all (NaN, degenerate rotation channels) fails its unit
(``executable: 0``) instead of stopping the run.

The baselines are executed as they come (the paper's baselines have no gate); the gate's verdict on
each is reported as ``safe``. Where the reasoning refuses the text, ``idmp`` and ``dsrl`` get no
targets and execute the original. TSR = the variation's intent predicate and the task's success
predicate and the coordination of the variation's *annotated* category (its residual on the executed
poses against the executed original within ``pos_tol`` / ``rot_tol``) on the executed motion; for
``dp`` that residual is zero by construction. Rates are over a kind's units per seed, mean ± std over
seeds; ``rounds`` is the mean number of rounds, ``latency_ms`` the median time per round (bisail: the
whole round, reasoning to reflection; baselines: computing the motion). Each unit is written
atomically under ``runs/bench-e2e/...`` and reused on a rerun (resume).
"""

from __future__ import annotations

import functools
import hashlib
import json
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from bisail.core.errors import BisailError, ConfigError
from bisail.core.files import CACHE_BYTES, read_data, write_atomic
from bisail.core.motion import valid_rotations
from bisail.diffusion.policy import POSITION_CLIP
from bisail.eval.bench_modulation import weights_digest
from bisail.eval.e2e_baselines import DMPConfig, NoiseSearchConfig, dsrl_motion, idmp_motion
from bisail.modulation import ModulationConfig, coordination_error
from bisail.reasoning.objective import Objective
from bisail.reasoning.offline.lexicon import LEXICON
from bisail.session import SafetyConfig, SafetyGate, Session
from bisail.session.loop import unadapted_motion
from bisail.tasks.base import KitchenTask
from bisail.tasks.execution import TRACK_IK
from bisail.tasks.predicates import intent_holds
from bisail.tasks.variations import KINDS

METHODS = ("bisail", "dp", "idmp", "dsrl", "lang")
METHOD_TITLES = {"bisail": "BiSAIL (ours)", "dp": "DP (unadapted)", "idmp": "IDMP-style DMPs",
                 "dsrl": "DSRL-style noise search", "lang": "Language-conditioned DP"}  # fmt: skip
SPLITS = (("id", 0.0), ("ood", 1.0))  # the lang row's units by ``heldout_variation``
QUICK_SEEDS, FULL_SEEDS = 2, 5
QUICK_PHRASINGS = 1  # per variation; the full mode takes every held-out phrasing
RETRIES = 2
DATA = Path(__file__).parents[1] / "reasoning" / "data"
HELDOUT, PEOPLE = DATA / "heldout.yaml", DATA / "heldout_people.yaml"


@dataclass(frozen=True)
class Phrasing:
    """One thing a person says in a variation's scene, and where the text comes from."""

    variation: str
    kind: str
    text: str
    source: str  # "heldout", "heldout_people" or "demonstration"

    @property
    def tag(self) -> str:
        return hashlib.sha1(self.text.encode()).hexdigest()[:8]


def phrasings(task: KitchenTask, variations: tuple[str, ...] | None = None, limit: int | None = None) -> list[Phrasing]:
    """The held-out phrasings of each of ``variations`` (default: all the task's), at most ``limit`` per
    variation; the variation's demonstration phrasings only where it has no held-out one."""
    names = variations or tuple(task.variations)
    found: dict[str, list[Phrasing]] = {v: [] for v in names}
    for path, source in ((HELDOUT, "heldout"), (PEOPLE, "heldout_people")):
        for raw in read_data(path, "held-out phrasings", "yaml")["items"]:
            v = raw.get("variation")
            if raw["task"] != task.name or v not in found or "objective" in raw or "refuse" in raw:
                continue
            found[v].append(Phrasing(v, task.variations[v].kind, raw["feedback"], source))
    out = []
    for v in names:
        var = task.variation(v)
        assert var is not None
        items = found[v] or [Phrasing(v, var.kind, text, "demonstration") for text in var.feedback]
        out.extend(items[:limit] if limit else items)
    return out


@dataclass(frozen=True)
class E2ESetup:
    task: KitchenTask
    prior: Any
    policy: Any | None
    methods: tuple[str, ...]
    phrasings: tuple[Phrasing, ...]
    seeds: int
    base: ModulationConfig
    retries: int = RETRIES
    dmp: DMPConfig = field(default_factory=DMPConfig)
    search: NoiseSearchConfig = field(default_factory=NoiseSearchConfig)
    safety: SafetyConfig = field(default_factory=SafetyConfig)
    pos_tol: float = 0.01
    rot_tol: float = 0.05
    lang: Any | None = None  # a LangPolicy for the ``lang`` row
    unavailable: dict[str, str] = field(default_factory=dict)  # rows asked for but not run, and why

    def __post_init__(self) -> None:
        unknown = [m for m in self.methods if m not in METHODS]
        if unknown:
            raise ConfigError(f"--methods: unknown row {unknown[0]!r} (expected some of {', '.join(METHODS)})")
        if "dsrl" in self.methods and self.policy is None:
            raise ConfigError(f"--methods dsrl: steers a task policy's noise, and {self.task.name} has none here")
        if "lang" in self.methods and self.lang is None:
            raise ConfigError(f"--methods lang: needs a language-conditioned policy for {self.task.name}")
        if self.lang is not None and self.lang.task != self.task.name:
            raise ConfigError(f"language policy: trained for {self.lang.task!r}, not {self.task.name!r}")

    @functools.cached_property
    def lang_digest(self) -> str | None:
        """What the ``lang`` row's cached numbers depend on beyond ``key()``: its checkpoint."""
        if self.lang is None:
            return None
        return weights_digest(self.lang.network) + "-" + hashlib.sha1(
            json.dumps(self.lang.meta, sort_keys=True, default=str).encode()).hexdigest()[:8]  # fmt: skip

    def missing(self, found: dict[str, Any]) -> list[str]:
        """The methods a cached unit ``found`` lacks (``lang``: or holds for another checkpoint)."""
        stale = lambda m: m == "lang" and found[m].get("policy") != self.lang_digest  # noqa: E731
        return [m for m in self.methods if m not in found or stale(m)]

    def key(self) -> str:
        """A short hash of everything a unit's numbers depend on except the method list and phrasings
        (version 2: the loop searches again where no rule refines, and is scored on its best round)."""
        policy = None if self.policy is None else [self.policy.meta, weights_digest(self.policy.network)]
        blob = json.dumps(
            {"version": 2, "base": self.base.to_dict(), "tol": [self.pos_tol, self.rot_tol], "task": self.task.name,
             "retries": self.retries, "dmp": asdict(self.dmp), "search": asdict(self.search),
             "safety": asdict(self.safety), "track": asdict(TRACK_IK),
             "prior": [self.prior.meta, weights_digest(self.prior.network)], "policy": policy,
             "robot": self.task.placement(),  # a moved layout must not reuse old results
             "policy_clip": POSITION_CLIP,  # how far the policy's samples may go past the normaliser's range
             "lexicon": hashlib.sha256(LEXICON.read_bytes()).hexdigest()[:16]},  # nor another reasoner's words
            sort_keys=True, default=str,
        )  # fmt: skip
        return hashlib.sha1(blob.encode()).hexdigest()[:10]


def _scores(setup: E2ESetup, variation: Any, ex: Any, scene: Any, k: int, ref: int) -> dict[str, float]:
    ia = bool(intent_holds(variation.intent, ex, scene)[k])
    ta = bool(setup.task.success(ex, scene).ok[k])
    pos, rot = coordination_error(variation.coordination, ex.poses(k), ex.poses(ref), setup.base.hold_other)
    cs = bool(pos[0] <= setup.pos_tol and rot[0] <= setup.rot_tol)
    return {"ia": float(ia), "ta": float(ta), "cs": float(cs), "tsr": float(ia and ta and cs)}


def run_unit(setup: E2ESetup, phrasing: Phrasing, seed: int, cached: dict[str, Any]) -> dict[str, Any]:
    """The missing methods of one (phrasing, seed) beside ``cached`` (what an earlier run stored):
    ``{method: {ia, ta, cs, tsr, rounds, latency, safe, evaluations}, "objective": ..., "text": ...}``."""
    task = setup.task
    var = task.variation(phrasing.variation)
    assert var is not None
    scene = task.scene(seed, phrasing.variation)
    original = unadapted_motion(task, scene, setup.policy, seed)
    found = {**cached, "text": phrasing.text, "source": phrasing.source}
    missing = setup.missing(cached)
    gate = SafetyGate(setup.safety)
    if "bisail" in missing or ({"idmp", "dsrl"} & set(missing) and "objective" not in found):
        found.update(_run_session(setup, var, scene, original, phrasing.text, seed, gate))
    baselines = [m for m in missing if m != "bisail"]
    if not baselines:
        return found
    objective = Objective.model_validate(found["objective"]) if found.get("objective") else None
    motions, extra = {}, {}
    for m in baselines:
        t0 = time.perf_counter()
        info: dict[str, Any] = {}
        if m == "lang":
            from bisail.eval.e2e_lang import held_out_variations, lang_motion

            assert setup.lang is not None  # BenchSetup refuses the lang row without a language policy
            motion = lang_motion(setup.lang, task.observation(scene), phrasing.text, seed)
            info.update(heldout_variation=float(phrasing.variation in held_out_variations(setup.lang)),
                        policy=setup.lang_digest)  # fmt: skip
        elif m == "dp" or objective is None:
            motion = original
        elif m == "idmp":
            motion, targets = idmp_motion(original, objective, scene, setup.dmp)
            info["ignored_terms"] = float(len(targets.ignored))
        else:
            motion, search = dsrl_motion(setup.policy, task.observation(scene), original, objective, scene, seed,
                                         setup.search)  # fmt: skip
            info["evaluations"] = float(search.evaluations)
        motions[m], extra[m] = motion, {**info, "latency": time.perf_counter() - t0, "rounds": 1.0}
    # a motion that cannot be executed at all (NaN, degenerate rotations) fails its unit, not the run
    broken = [m for m, x in motions.items() if not (torch.isfinite(x).all() and valid_rotations(x).all())]
    for m in broken:
        found[m] = {"ia": 0.0, "ta": 0.0, "cs": 0.0, "tsr": 0.0, **extra[m], "safe": 0.0, "executable": 0.0}
        del motions[m]
    if not motions:
        return found
    batch = torch.cat([*motions.values(), original]).float()
    verdicts, _ = gate.check_motions(task, batch, scene)
    ex = task.execute(batch, scene)
    for i, m in enumerate(motions):
        found[m] = {**_scores(setup, var, ex, scene, i, len(batch) - 1), **extra[m], "safe": float(verdicts[i].ok)}
    return found


def _run_session(setup: E2ESetup, var: Any, scene: Any, original: torch.Tensor, text: str, seed: int,
                 gate: SafetyGate) -> dict[str, Any]:  # fmt: skip
    session = Session(setup.task, scene, None, setup.prior, setup.policy, config=setup.base, gate=gate, seed=seed,
                      original=original)  # fmt: skip
    stamps = [time.perf_counter()]
    try:
        rounds = session.talk(text, setup.retries, on_round=lambda r: stamps.append(time.perf_counter()))
    except BisailError as exc:  # the reasoning refuses the text: nothing is executed
        fail = {"ia": 0.0, "ta": 0.0, "cs": 0.0, "tsr": 0.0, "rounds": 0.0, "latency": float("nan"), "safe": 0.0}
        return {"objective": None, "refused": str(exc), "bisail": fail}
    last = Session.best(rounds)  # the round the reflection judges best, as a front end would keep
    result: dict[str, Any] = {"rounds": float(len(rounds)), "latency": float(np.mean(np.diff(stamps))),
                              "safe": float(last.execution is not None), "executed": last.selection.source}  # fmt: skip
    if last.execution is None:
        result.update(ia=0.0, ta=0.0, cs=0.0, tsr=0.0)
    else:
        result.update(_scores(setup, var, last.execution, scene, 0, 1))
    return {"objective": rounds[0].objective.model_dump(mode="json"), "bisail": result}


def _write_atomic(path: Path, data: Any) -> None:
    write_atomic(path, json.dumps(data), "--work")  # a cache read back by this module (NaN kept)


ROW_KEYS = ("TSR", "IA", "TA", "CS")


def run_bench(
    setup: E2ESetup, cache: Path | None = None, on_progress: Callable[[int, int], None] | None = None
) -> dict[str, Any]:
    """Table IV on one task: ``{"rows": {"TASK/KIND/METHOD": {TSR, IA, TA, CS (+ _std), rounds,
    latency_ms, safe, evaluations, units}}, "per_seed": {row: [TSR per seed]}, ...}``; ``TASK/all/METHOD``
    averages the kinds (each kind weighs the same). Rates in %, latency in ms."""
    units = [(p, s) for p in setup.phrasings for s in range(setup.seeds)]
    per: dict[tuple[Phrasing, int], dict[str, Any]] = {}
    folder = cache / setup.key() if cache else None  # the key hashes the weights and the lexicon: once
    for done, (phrasing, seed) in enumerate(units, 1):
        path = folder / f"{phrasing.variation}-{phrasing.tag}-{seed}.json" if folder else None
        found = read_data(path, "cached unit", "json", CACHE_BYTES, allow_nan=True) if path and path.is_file() else {}
        if setup.missing(found):
            found = run_unit(setup, phrasing, seed, found)
            if path:
                _write_atomic(path, found)
        per[(phrasing, seed)] = found
        if on_progress:
            on_progress(done, len(units))
    name = setup.task.name
    rows: dict[str, dict[str, float]] = {}
    per_seed: dict[str, list[float]] = {}
    kinds = [k for k in KINDS if any(p.kind == k for p in setup.phrasings)]
    for method in setup.methods:
        for kind in kinds:
            mine = {k: v[method] for k, v in per.items() if k[0].kind == kind}
            row: dict[str, float] = {}
            for metric in ROW_KEYS:
                by_seed = [100 * float(np.mean([u[metric.lower()] for (p, s), u in mine.items() if s == seed]))
                           for seed in range(setup.seeds)]  # fmt: skip
                row[metric], row[f"{metric}_std"] = float(np.mean(by_seed)), float(np.std(by_seed))
                if metric == "TSR":
                    per_seed[f"{name}/{kind}/{method}"] = by_seed
            values = list(mine.values())
            row["rounds"] = float(np.mean([u["rounds"] for u in values]))
            latency = [u["latency"] for u in values if np.isfinite(u["latency"])]
            row["latency_ms"] = 1000 * float(np.median(latency)) if latency else float("nan")
            row["safe"] = 100 * float(np.mean([u["safe"] for u in values]))
            row["evaluations"] = float(np.median([u.get("evaluations", 0.0) for u in values]))
            row["units"] = float(len(values))
            if method == "lang":
                for split, flag in SPLITS:
                    part = {k: u for k, u in mine.items() if u["heldout_variation"] == flag}
                    for metric in ("TSR", "IA"):
                        by_seed = [100 * _mean([u[metric.lower()] for (p, s), u in part.items() if s == seed])
                                   for seed in range(setup.seeds)]  # fmt: skip
                        row[f"{metric}_{split}"], row[f"{metric}_{split}_std"] = _mean(by_seed), _std(by_seed)
                        if metric == "TSR":
                            per_seed[f"{name}/{kind}/{method}/{split}"] = by_seed
                    row[f"units_{split}"] = float(len(part))
            rows[f"{name}/{kind}/{method}"] = row
        _average(rows, per_seed, [f"{name}/{k}/{method}" for k in kinds], f"{name}/all/{method}")
    return {"rows": rows, "per_seed": per_seed, "tasks": [name], "kinds": kinds, "seeds": setup.seeds,
            "phrasings": sorted({p.source for p in setup.phrasings}), "units": len(units),
            "retries": setup.retries, "config": setup.base.to_dict(),
            "unavailable": dict(setup.unavailable)}  # fmt: skip


def _mean(values: list[float]) -> float:
    """The mean of the finite ``values``; NaN when there is none."""
    finite = [v for v in values if np.isfinite(v)]
    return float(np.mean(finite)) if finite else float("nan")


def _std(values: list[float]) -> float:
    finite = [v for v in values if np.isfinite(v)]
    return float(np.std(finite)) if finite else float("nan")


def _average(rows: dict[str, dict[str, float]], per_seed: dict[str, list[float]], parts: list[str], name: str) -> None:
    """Row ``name`` as the mean of rows ``parts`` (each weighs the same); its TSR spread is the std
    over seeds of the per-seed means."""
    parts = [p for p in parts if p in rows]
    if not parts:
        return
    rows[name] = {k: _mean([rows[p][k] for p in parts]) for k in rows[parts[0]]}
    for k in rows[name]:
        if k.startswith("units"):
            rows[name][k] = float(sum(rows[p][k] for p in parts))
    seeds = np.mean([per_seed[p] for p in parts], axis=0)
    per_seed[name] = [float(x) for x in seeds]
    rows[name]["TSR_std"] = float(np.std(seeds))
    for split, _ in SPLITS:  # the lang row's ID / OOD spreads, over seeds of the means over parts
        if all(f"{p}/{split}" in per_seed for p in parts):
            by_seed = [_mean(list(col)) for col in zip(*(per_seed[f"{p}/{split}"] for p in parts), strict=True)]
            per_seed[f"{name}/{split}"] = by_seed
            rows[name][f"TSR_{split}_std"] = _std(by_seed)


def combine_tasks(results: list[dict[str, Any]]) -> dict[str, Any]:
    """Several tasks' ``run_bench`` results as one, with ``all/KIND/METHOD`` and ``all/all/METHOD`` the
    means over the tasks (each task weighs the same)."""
    rows = {k: v for r in results for k, v in r["rows"].items()}
    per_seed = {k: v for r in results for k, v in r["per_seed"].items()}
    tasks = [t for r in results for t in r["tasks"]]
    unavailable: dict[str, str] = {}
    for r in results:
        for m, why in r.get("unavailable", {}).items():
            unavailable[m] = f"{unavailable[m]}; {why}" if m in unavailable else why
    # a row missing in some task has no mean over the tasks (it would be a mean over fewer tasks)
    methods = [m for m in dict.fromkeys(k.split("/")[2] for k in rows) if m not in unavailable]
    for method in methods:
        for kind in (*KINDS, "all"):
            _average(rows, per_seed, [f"{t}/{kind}/{method}" for t in tasks], f"all/{kind}/{method}")
    first = results[0]
    return {**first, "rows": rows, "per_seed": per_seed, "tasks": tasks, "unavailable": unavailable,
            "kinds": [k for k in KINDS if any(k in r["kinds"] for r in results)]}  # fmt: skip
