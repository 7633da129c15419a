"""The demonstrations a language-conditioned task policy trains on (the YAY / LATTE-style row of
Table IV): scripted demos paired with the feedback that asks for them.

- ``language_split``: a task's variations split into a training part and a held-out part, per kind
  and by sorted name: every third variation of a kind (the 3rd, 6th, ...) is held out, so each kind
  with three or more variations has both (two thirds / one third for three).
- ``generate_lang_demos``: (a) the nominal scripted demos of nominal scenes, with no feedback, and (b)
  for each *training* variation, its hand-made adapted demos (``task.demo`` with the variation's
  ``adapted`` plan and the usual noise) in its own scenes, each paired with every one of the
  variation's demonstration ``feedback`` phrasings (one row per pair). A demo is kept when the task's
  success predicate and (adapted demos) the variation's intent hold after execution. Held-out
  variations never appear; the benchmark's held-out phrasings (``reasoning/data/heldout*.yaml``) are
  never read here.

A store of kind ``bisail.lang_demos`` (``bisail.core.store``): ``data/motion (M, 16, 20)``,
``data/obs (M, O)``, ``data/seed (M,)``, ``data/text (M,)`` (an index into the ``texts`` attribute,
-1: no feedback) and ``data/variation (M,)`` (an index into the ``variations`` attribute, whose first
entry is ``nominal``); written under a temporary name and renamed, as the task policy's demos are.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from bisail.core.errors import DatasetError, TaskError
from bisail.core.store import ArraySpec, Schema, open_store, read_array, write_store
from bisail.tasks.base import KitchenTask
from bisail.tasks.demos import DEMO_ARRAYS, DEMO_ATTRS, generate_demos
from bisail.tasks.predicates import intent_holds
from bisail.tasks.variations import KINDS

NOMINAL = "nominal"
SCHEMA = Schema(
    "bisail.lang_demos",
    "language demo dataset written by 'bisail train lang-policy'",
    1,
    (*DEMO_ARRAYS, ArraySpec("data/text", "i"), ArraySpec("data/variation", "i")),
    (*DEMO_ATTRS, "texts", "variations", "split"),
)
FIRST_SEED = 1000  # scenes of the training demos: never the benchmark's seeds (0, 1, ...)


@dataclass(frozen=True)
class LanguageSplit:
    train: tuple[str, ...]
    heldout: tuple[str, ...]

    def to_dict(self) -> dict[str, list[str]]:
        return {"train": list(self.train), "heldout": list(self.heldout)}


def language_split(task: KitchenTask) -> LanguageSplit:
    """The variations the language policy trains on and those held out (see the module docstring)."""
    train: list[str] = []
    heldout: list[str] = []
    for kind in KINDS:
        names = sorted(v for v, var in task.variations.items() if var.kind == kind)
        for i, name in enumerate(names):
            (heldout if i % 3 == 2 else train).append(name)
    return LanguageSplit(tuple(sorted(train)), tuple(sorted(heldout)))


@dataclass
class LangDemos:
    motion: torch.Tensor  # (M, 16, 20)
    obs: torch.Tensor  # (M, O)
    seeds: np.ndarray  # (M,)
    text: np.ndarray  # (M,) index into texts, -1: no feedback
    variation: np.ndarray  # (M,) index into variations (0: nominal)
    texts: list[str]
    variations: list[str]
    split: LanguageSplit
    task: str
    embodiment: str
    attempts: int

    def text_of(self, row: int) -> str:
        """The feedback of ``row`` ("" for none)."""
        k = int(self.text[row])
        return "" if k < 0 else self.texts[k]

    def variation_of(self, row: int) -> str:
        return self.variations[int(self.variation[row])]


def generate_lang_demos(
    task: KitchenTask,
    seeds: int,
    per_seed: int = 4,
    first_seed: int = FIRST_SEED,
    on_progress: Callable[[int, int], None] | None = None,
    split: LanguageSplit | None = None,
) -> LangDemos:
    """``per_seed`` noisy demos in each of ``seeds`` scenes (from ``first_seed``), nominal and for each
    training variation of ``split`` (default ``language_split(task)``); see the module docstring.
    ``on_progress(done, total)`` counts scenes."""
    split = split or language_split(task)
    unknown = [v for v in split.train if v not in task.variations]
    if unknown:
        raise TaskError(f"task {task.name!r}: no variation {unknown[0]!r} to train the language policy on")
    variations = [NOMINAL, *split.train]
    total = seeds * len(variations)
    nominal = generate_demos(
        task, seeds, per_seed, first_seed, on_progress=lambda k: on_progress(k, total) if on_progress else None
    )
    motions, obs, kept_seeds = [nominal.motion], [nominal.obs], [nominal.seeds]
    text, which = [np.full(len(nominal.motion), -1)], [np.zeros(len(nominal.motion), dtype=np.int64)]
    texts: list[str] = []
    attempts = nominal.attempts
    for v_index, name in enumerate(split.train, 1):
        var = task.variations[name]
        phrasings = list(range(len(texts), len(texts) + len(var.feedback)))
        texts.extend(var.feedback)
        for k, seed in enumerate(range(first_seed, first_seed + seeds)):
            scene = task.scene(seed, name)
            rng = np.random.default_rng(20_000 + 97 * v_index + seed)
            batch = torch.cat([task.demo(scene, rng, plan=dict(var.adapted)) for _ in range(per_seed)])
            ex = task.execute(batch, scene)
            ok = task.success(ex, scene).ok & intent_holds(var.intent, ex, scene)
            attempts += per_seed
            kept = batch[ok]
            # every kept demo once per phrasing: the same motion under each way of asking for it
            motions.append(kept.repeat(len(phrasings), 1, 1))
            obs.append(torch.as_tensor(np.repeat(task.observation(scene)[None], len(kept) * len(phrasings), axis=0)))
            kept_seeds.append(np.full(len(kept) * len(phrasings), seed))
            text.append(np.repeat(np.asarray(phrasings), len(kept)))
            which.append(np.full(len(kept) * len(phrasings), v_index))
            if on_progress:
                on_progress(seeds * v_index + k + 1, total)
    counts = np.bincount(np.concatenate(which), minlength=len(variations))
    empty = [variations[i] for i in range(len(variations)) if counts[i] == 0]
    if empty:
        raise DatasetError(f"task {task.name!r}: no scripted demo of {empty[0]!r} succeeded in {seeds} seeds")
    return LangDemos(
        torch.cat(motions).float(), torch.cat(obs).float(), np.concatenate(kept_seeds), np.concatenate(text),
        np.concatenate(which), texts, variations, split, task.name, task.embodiment, attempts,
    )  # fmt: skip


def save_lang_demos(demos: LangDemos, path: str | Path, obs_names: list[str]) -> Path:
    arrays = {"data/motion": demos.motion.numpy(), "data/obs": demos.obs.numpy(),
              "data/seed": demos.seeds.astype(np.int64), "data/text": demos.text.astype(np.int64),
              "data/variation": demos.variation.astype(np.int64)}  # fmt: skip
    attrs = {"task": demos.task, "embodiment": demos.embodiment, "obs_names": obs_names, "attempts": demos.attempts,
             "texts": demos.texts, "variations": demos.variations, "split": demos.split.to_dict()}  # fmt: skip
    return write_store(path, SCHEMA, arrays, attrs)


def load_lang_demos(path: str | Path) -> LangDemos:
    group = open_store(path, SCHEMA)
    attrs: dict[str, Any] = dict(group.attrs)
    try:
        split = LanguageSplit(tuple(attrs["split"]["train"]), tuple(attrs["split"]["heldout"]))
        texts, variations = [str(t) for t in attrs["texts"]], [str(v) for v in attrs["variations"]]
        attempts = int(attrs.get("attempts", 0))
    except (KeyError, TypeError, ValueError) as exc:
        raise DatasetError(f"{path}: a malformed attribute ({type(exc).__name__}: {exc}); expected a 'split' "
                           "with train and heldout lists, 'texts' and 'variations' lists and a count of "
                           "'attempts'") from None  # fmt: skip
    return LangDemos(
        torch.as_tensor(read_array(group, "data/motion")),
        torch.as_tensor(read_array(group, "data/obs")),
        read_array(group, "data/seed"),
        read_array(group, "data/text"),
        read_array(group, "data/variation"),
        texts,
        variations,
        split,
        str(attrs["task"]),
        str(attrs["embodiment"]),
        attempts,
    )
