"""``bisail task eval``: how often a skill succeeds at each task, and how often the *unadapted* skill
already meets each variation's intent (it should rarely: a variation must break the skill).

For every seed the nominal scene and each variation's scene share object poses; the unadapted motion
is the one the skill produces for the nominal scene, executed in the varied one. ``adapted`` is the
variation's hand-made adaptation (a check that the intent is reachable at all).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import torch

from bisail.core.motion import decode_from_start
from bisail.tasks.base import KitchenTask
from bisail.tasks.predicates import intent_holds
from bisail.tasks.scene import Scene
from bisail.tasks.variations import KINDS

Skill = Callable[[KitchenTask, Scene, int], torch.Tensor]  # (task, scene, seed) -> motion (1, 16, 20)


def scripted(task: KitchenTask, scene: Scene, seed: int) -> torch.Tensor:
    return task.demo(scene, np.random.default_rng(seed))


def evaluate_task(
    task: KitchenTask,
    skill: Skill = scripted,
    seeds: int = 50,
    variation_seeds: int = 10,
    variations: list[str] | None = None,
    on_progress: Callable[[int, int], None] | None = None,
) -> dict[str, Any]:
    """``{"success": ..., "variations": {name: {"kind", "unadapted_ia", "unadapted_ta", "adapted_ia"}},
    "unadapted_ia_<kind>": mean over that kind's variations}`` (rates in [0, 1])."""
    names = list(task.variations) if variations is None else variations
    total, done = seeds + variation_seeds * len(names), 0
    ok = []
    for seed in range(seeds):
        scene = task.scene(seed)
        ok.append(bool(task.success(task.execute(skill(task, scene, seed), scene), scene).ok[0]))
        done += 1
        if on_progress:
            on_progress(done, total)
    result: dict[str, Any] = {"success": float(np.mean(ok)), "seeds": seeds, "variations": {}}
    unadapted: dict[int, torch.Tensor] = {}  # the skill's motion per seed, shared by every variation
    for name in names:
        var = task.variation(name)
        assert var is not None
        ia, ta, adapted_ia = [], [], []
        for seed in range(variation_seeds):
            if seed not in unadapted:
                unadapted[seed] = skill(task, task.scene(seed), seed)
            scene = task.scene(seed, name)
            motions = torch.cat([unadapted[seed], task.adapted_demo(scene, name)])
            ex = task.execute(motions, scene)
            intent = intent_holds(var.intent, ex, scene)
            ia.append(intent[0])
            adapted_ia.append(intent[1])
            ta.append(task.success(ex, scene).ok[0])
            done += 1
            if on_progress:
                on_progress(done, total)
        result["variations"][name] = {
            "kind": var.kind,
            "unadapted_ia": float(np.mean(ia)),
            "unadapted_ta": float(np.mean(ta)),
            "adapted_ia": float(np.mean(adapted_ia)),
        }
    for kind in KINDS:
        rates = [v["unadapted_ia"] for v in result["variations"].values() if v["kind"] == kind]
        if rates:
            result[f"unadapted_ia_{kind}"] = float(np.mean(rates))
    return result


def policy_spread(policy: Any, task: KitchenTask, scenes: int = 5, samples: int = 32) -> float:
    """How broad a task policy is: the spread (m) of the hands' midpoint at the motion's end over
    ``samples`` samples of one scene — the norm of its per-axis standard deviation —, averaged over
    the first ``scenes`` nominal scenes. A policy peaked at one path has a spread near 0."""
    spreads = []
    for seed in range(scenes):
        scene = task.scene(seed)
        gen = torch.Generator().manual_seed(seed)
        motion = policy.sample(task.observation(scene), n=samples, generator=gen).motion.float()
        end = decode_from_start(motion, scene.start).pos[:, -1].mean(dim=1)  # (samples, 3)
        spreads.append(float(end.std(dim=0).norm()))
    return float(np.mean(spreads))
