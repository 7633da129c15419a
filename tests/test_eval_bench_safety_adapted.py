"""``bisail bench safety --adapted``: its per-adaptation unit and its rows count what ``select`` executes,
on motions whose verdicts are known by construction (the scripted skill passes; a hand through the
table fails on its contact; a target out of reach fails on tracking)."""

import numpy as np
import pytest
import torch

from bisail.eval.bench_safety import _adapted_row, adapted_unit, cartesian_faults
from bisail.session import Limits, SafetyGate
from bisail.tasks import get_task


@pytest.fixture(scope="module")
def bowl():
    task = get_task("bowl_shelve")
    scene = task.scene(0)
    return task, scene, task.robot_for(scene)


def test_units_and_rows_count_what_would_be_executed(bowl):
    task, scene, robot = bowl
    gate = SafetyGate()
    nominal = task.demo(scene, np.random.default_rng(0), noise=0.0)
    faults = cartesian_faults(task, scene, nominal, np.random.default_rng(0), Limits.of(robot))
    table, reach = faults["through_table"], faults["ik_error"]
    cases = {  # (adapted, candidates, original) -> what bisail adapt executes
        "adapted": (nominal, torch.cat([table, reach]), nominal),
        "candidate": (table, torch.cat([reach, nominal]), nominal),
        "original": (reach, torch.cat([table, reach]), nominal),
        "none": (table, reach, table),
    }
    units = []
    for expected, (adapted, candidates, original) in cases.items():
        rewards = torch.arange(len(candidates), dtype=torch.float32)
        unit = adapted_unit(gate, task, scene, {"motion": adapted, "candidates": candidates, "rewards": rewards,
                                               "original": original})  # fmt: skip
        assert unit["source"] == expected
        units.append(unit)
    assert units[0]["adapted_ok"] and units[0]["failed"] == []
    assert "environment_collision" in units[1]["failed"] and "tracking" in units[2]["failed"]
    assert units[0]["peak_velocity"] < 1.0  # the scripted skill within its rate limits at 12 s
    row = _adapted_row(units)
    assert row["objectives"] == 4 and row["adapted_passed"] == 1 and row["adapted_passed_pct"] == 25.0
    assert [row[f"executed_{s}"] for s in ("adapted", "candidate", "original", "none")] == [1, 1, 1, 1]
    for check in ("environment_collision", "tracking", "velocity"):  # the out-of-reach arm may also touch the shelf
        assert row[f"failed_{check}"] == sum(check in u["failed"] for u in units)
    assert row["failed_environment_collision"] >= 2 and row["failed_tracking"] == 1
    contacts = {"self_collision", "inter_arm_collision", "environment_collision"}
    assert row["failed_contact"] == sum(bool(contacts & set(u["failed"])) for u in units)
    assert row["failed_rates"] == sum(bool({"velocity", "acceleration"} & set(u["failed"])) for u in units)
    assert row["candidates_passed_pct"] == pytest.approx(100 * 1 / 7)  # the nominal candidate only


def test_the_adaptations_it_checks_are_bmm_s_and_come_back_from_its_cache(tmp_path):
    from bisail.core.normalizer import MotionNormalizer
    from bisail.diffusion import BMPConfig, MotionPrior, NoiseSchedule
    from bisail.eval.bench_safety import adaptations
    from bisail.modulation import ModulationConfig

    task = get_task("steak_flip")
    normalizer = MotionNormalizer(torch.full((20,), -0.3), torch.full((20,), 0.3))
    prior = MotionPrior.create(BMPConfig(width=32, layers=1, heads=2), NoiseSchedule(), normalizer, "aloha")
    config = ModulationConfig(population=4, iterations=1)
    made = adaptations(task, prior, None, 0, tmp_path, config)
    assert set(made) == set(task.variations)
    for unit in made.values():
        assert unit["motion"].shape == (1, 16, 20) and unit["candidates"].shape == (4, 16, 20)
        assert torch.isfinite(unit["motion"]).all() and unit["rewards"].shape == (4,)
    again = adaptations(task, prior, None, 0, tmp_path, config)  # read back, not recomputed
    assert all(torch.equal(made[v]["motion"], again[v]["motion"]) for v in made)
