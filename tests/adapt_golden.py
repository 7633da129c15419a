"""The ``adapt`` runs whose outputs ``tests/data/adapt_golden.safetensors`` holds, recorded on commit
d2ff504 (before ``adapt`` took the reward as a callable, when it took the Objective itself) with

    PYTHONPATH=<checkout of d2ff504>/src:tests python -c \\
        "import adapt_golden as g; g.record(lambda objective, scene: objective)"

Tiny seeded networks (no shipped model needed); one run per case: a sym carry with a task policy, a
coverage reward with the soft coverage gradient (the sampler's reward-gradient calls pass
``coverage_softness``, its selection none) and the clearance held per level or measured at every move,
and offset terms measured from a given original. Each case's whole ``ModulationConfig`` is stored with
the outputs (the file's metadata) and read back by the test, so a later change of a default leaves the
comparison alone; a field added later is read back at the value that behaves as before (``load``).
Each case's Objective is stored the same way, as it was annotated at d2ff504 (SteakFlip's ``near_side``
offset was ``when: end`` then; the annotation was fixed since, which must not move this comparison).
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import torch

GOLDEN = Path(__file__).parent / "data" / "adapt_golden.safetensors"
# case -> the task and variation whose annotated Objective it adapts to
CASES = {"carry": ("bowl_shelve", "carry_higher"), "coverage": ("plate_wiping", "left_half"),
         "coverage_move": ("plate_wiping", "left_half"), "offset": ("steak_flip", "near_side")}  # fmt: skip
FIELDS = ("motion", "candidates", "candidate_rewards", "initial", "original")


def _models():
    from bisail.core.normalizer import MotionNormalizer
    from bisail.diffusion import BMPConfig, MotionPrior, NoiseSchedule
    from bisail.diffusion.configuration_policy import PolicyConfig
    from bisail.diffusion.modeling_policy import PolicyTransformer
    from bisail.diffusion.policy import TaskPolicy

    torch.manual_seed(0)
    normalizer = MotionNormalizer(torch.full((20,), -0.3), torch.full((20,), 0.3))
    prior = MotionPrior.create(BMPConfig(width=32, layers=1, heads=2), NoiseSchedule(), normalizer, "aloha")
    config = PolicyConfig(obs_dim=14, width=32, layers=1, heads=2)
    policy = TaskPolicy(PolicyTransformer(config), config, prior.schedule, normalizer, torch.zeros(14), torch.ones(14),
                        "bowl_shelve", "aloha")  # fmt: skip
    return prior, policy


def run_cases(
    wrap: Callable[[Any, Any], Any],
    configs: dict[str, dict[str, Any]] | None = None,
    objectives: dict[str, dict[str, Any]] | None = None,
) -> tuple[dict[str, torch.Tensor], dict[str, dict[str, Any]]]:
    """Every case's outputs, flat ``{"<case>.<field>": tensor}``, and its config; ``wrap(objective, scene)``
    is what ``adapt`` takes as its reward (the Objective itself before, ``objective_reward`` now);
    ``configs`` (case -> ``ModulationConfig`` fields) and ``objectives`` (case -> Objective JSON) replace
    the configs built here and the objectives annotated in the tasks today."""
    from bisail.modulation import ModulationConfig, adapt, method_config
    from bisail.reasoning.objective import Objective
    from bisail.tasks import get_task

    prior, policy = _models()
    out: dict[str, torch.Tensor] = {}
    used: dict[str, dict[str, Any]] = {}
    bowl = get_task("bowl_shelve")
    plate = get_task("plate_wiping")
    steak = get_task("steak_flip")
    cases = []
    scene = bowl.scene(0, "carry_higher")
    cases.append(("carry", bowl, scene, "carry_higher", policy, {}, "bmm", 1, None))
    scene = plate.scene(0, "left_half")
    cases.append(("coverage", plate, scene, "left_half", None, {"population": 8, "clearance_every": "level",
                                                                           "coverage_softness": 0.01}, "bmm",
                  0, None))  # fmt: skip
    cases.append(("coverage_move", plate, scene, "left_half", None, {"population": 8, "clearance_every": "move",
                                                                     "coverage_softness": 0.01}, "bmm",
                  1, None))  # fmt: skip
    scene = steak.scene(1, "near_side")
    original = steak.demo(scene, np.random.default_rng(1))
    cases.append(("offset", steak, scene, "near_side", None, {"population": 8}, "bmm", 2, original))
    for name, task, scene, variation, pol, over, method, seed, orig in cases:
        annotated = task.variations[variation].objective if objectives is None else objectives[name]
        objective = Objective.parse(annotated)
        config = method_config(method, ModulationConfig().with_(**over))
        if configs is not None:
            config = ModulationConfig(**configs[name])
        used[name] = config.to_dict()
        obs = task.observation(scene) if pol is not None else None
        a = adapt(prior, pol, wrap(objective, scene), scene, config=config, observation=obs, original=orig, seed=seed)
        for field in FIELDS:
            out[f"{name}.{field}"] = getattr(a, field).detach().clone()
        out[f"{name}.reward"] = torch.tensor([a.reward], dtype=torch.float64)
        out[f"{name}.residual"] = torch.tensor([a.residual], dtype=torch.float64)
    return out, used


def record(wrap: Callable[[Any, Any], Any]) -> None:
    from safetensors.torch import save_file

    from bisail.tasks import get_task

    out, used = run_cases(wrap)
    objectives = {case: get_task(task).variations[variation].objective for case, (task, variation) in CASES.items()}
    meta = {"torch": torch.__version__, "commit": "d2ff504", "configs": json.dumps(used),
            "objectives": json.dumps(objectives)}  # fmt: skip
    save_file(out, str(GOLDEN), metadata=meta)


def load() -> tuple[dict[str, torch.Tensor], str, dict[str, dict[str, Any]], dict[str, dict[str, Any]]]:
    """The recorded outputs, the torch version that recorded them, and the cases' configs and objectives."""
    from safetensors import safe_open
    from safetensors.torch import load_file

    with safe_open(str(GOLDEN), "pt") as f:
        meta = f.metadata()
    configs = json.loads(meta["configs"])
    for config in configs.values():  # fields added since, at the values that reproduce the recorded behaviour
        config.setdefault("hold_exact", False)
        config.setdefault("position_clip", 1.0)  # positions clipped at the schedule's range, as every channel was
        config.setdefault("choose_clear", False)  # the choice not held clear of the scene, as it was recorded
        config.setdefault("hold_still", False)  # a uni category's other arm on the original as it was given
        config.setdefault("reward_step", "fixed")  # the reward's push at lambda's size, not shortened at its optimum
    return load_file(str(GOLDEN)), meta["torch"], configs, json.loads(meta["objectives"])
