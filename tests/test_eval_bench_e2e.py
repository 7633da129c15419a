"""``bisail bench e2e`` (paper Table IV): the IDMP-style DMPs against the demo they are fitted to and
against goals and via points set by hand, the DSRL-style noise search on a reward whose optimum is
known, the targets read off an Objective, the unit cache, and the command's JSON and errors."""

import json
import math

import numpy as np
import pytest
import torch

from bisail.cli import main
from bisail.core.motion import decode_from_start
from bisail.eval import bench_e2e
from bisail.eval.e2e_baselines import (
    DMPTargets,
    NoiseSearchConfig,
    dmp_rollout,
    dmp_targets,
    noise_search,
    poses_to_states,
)
from bisail.reasoning.objective import Objective
from bisail.reasoning.rewards import point_path
from tinymodels import MODELS

N = 16


def demo_states() -> np.ndarray:
    """A smooth two-arm demo ``(16, 14)``: each hand moves 20 cm forward on a minimum-jerk profile with
    a 6 cm arc up, 30 cm apart, turning slowly about z (quaternions w, x, y, z)."""
    s = np.linspace(0, 1, N)
    phase = 10 * s**3 - 15 * s**4 + 6 * s**5
    out = np.zeros((N, 14))
    for arm, (base, y) in enumerate(((0, 0.15), (7, -0.15))):
        out[:, base] = 0.2 + 0.2 * phase
        out[:, base + 1] = y
        out[:, base + 2] = 0.2 + 0.06 * np.sin(np.pi * phase)
        angle = 0.3 * phase * (1 if arm == 0 else -1)
        out[:, base + 3] = np.cos(angle / 2)
        out[:, base + 6] = np.sin(angle / 2)
    return out


POS = [0, 1, 2, 7, 8, 9]


def test_the_dmps_reproduce_the_demo_when_no_goal_moves():
    demo = demo_states()
    for coordination, tol in (("uni_l", 0.01), ("sym", 0.02)):  # the coupling's damping costs a little
        rolled = dmp_rollout(demo, DMPTargets(), coordination)
        assert rolled.shape == demo.shape
        assert np.abs(rolled[:, POS] - demo[:, POS]).max() < tol, coordination
        dots = np.abs((rolled[:, [3, 4, 5, 6]] * demo[:, [3, 4, 5, 6]]).sum(1))
        assert dots.min() > math.cos(0.05 / 2), coordination  # orientation within 0.05 rad


def test_the_dmps_reach_a_moved_goal_and_a_via_point():
    demo = demo_states()
    targets = DMPTargets()
    targets.goal[0] = [0.0, 0.1, -0.05]  # the left hand ends 10 cm further left, 5 cm lower
    rolled = dmp_rollout(demo, targets, "uni_l")
    np.testing.assert_allclose(rolled[-1, 0:3], demo[-1, 0:3] + [0.0, 0.1, -0.05], atol=0.005)
    np.testing.assert_allclose(rolled[-1, 7:10], demo[-1, 7:10], atol=0.005)  # the right hand's goal is its own
    both = DMPTargets(goal=np.array([[0.0, 0.0, 0.08], [0.0, 0.0, 0.08]]), via={8: np.array([[0, 0, 0.1]] * 2)})
    rolled = dmp_rollout(demo, both, "sym")
    np.testing.assert_allclose(rolled[8, [2, 9]], demo[8, [2, 9]] + 0.1, atol=0.01)
    np.testing.assert_allclose(rolled[-1, [2, 9]], demo[-1, [2, 9]] + 0.08, atol=0.01)
    rel, rel_demo = rolled[:, 7:10] - rolled[:, 0:3], demo[:, 7:10] - demo[:, 0:3]
    assert np.abs(rel - rel_demo).max() < 0.02  # the coupled hands keep their distance on the way


@pytest.fixture(scope="module")
def bowl():
    from bisail.tasks import get_task

    task = get_task("bowl_shelve")
    scene = task.scene(0, "left_side")
    return task, scene, task.demo(scene, np.random.default_rng(0))


def test_targets_come_from_the_objectives_terms(bowl):
    _, scene, motion = bowl
    poses = decode_from_start(motion, scene.start)
    offset = Objective.parse({"coordination": "sym", "terms": [
        {"kind": "offset", "point": "bowl.center", "direction": "left", "distance": 0.07}]})  # fmt: skip
    t = dmp_targets(offset, poses, scene)
    np.testing.assert_allclose(t.goal, [[0, 0.07, 0], [0, 0.07, 0]], atol=1e-9)  # both hands hold the bowl
    assert not t.via and not t.ignored
    reach = Objective.parse({"coordination": "uni_r", "terms": [
        {"kind": "reach", "point": "right", "target": "shelf.lower.center", "tolerance": 0.01},
        {"kind": "gripper", "arm": "right", "state": "open"}]})  # fmt: skip
    t = dmp_targets(reach, poses, scene)
    end = point_path("right", poses, scene)[0, -1].double().numpy() + t.goal[1]
    target = np.asarray(scene.keypoints["shelf.lower.center"])
    assert np.linalg.norm(end - target) == pytest.approx(0.01, abs=1e-6)  # moved to the tolerance, no further
    assert np.all(t.goal[0] == 0) and t.ignored == ["gripper"]
    states = poses_to_states(poses)
    np.testing.assert_allclose(states[:, 0:3], poses.pos[0, :, 0].numpy(), atol=1e-6)


def test_the_noise_search_climbs_a_quadratic_reward():
    centre = torch.full((1, 4, 3), 0.7)
    seen = []

    def decode(noise):
        seen.append(noise)
        return noise

    def score(x):
        return -((x - centre) ** 2).flatten(1).sum(1)

    init = torch.zeros(1, 4, 3)
    gen = torch.Generator().manual_seed(0)
    result = noise_search(decode, score, init, NoiseSearchConfig(typical=False), gen)
    assert torch.equal(seen[0][0], init[0])  # the first candidate is where the search starts
    assert result.score > result.best_per_iteration[0] and result.mean_per_iteration[-1] > result.mean_per_iteration[0]
    assert result.score == pytest.approx(float(score(result.decoded)[0]))
    assert result.evaluations == sum(len(s) for s in seen)
    # kept on the Gaussian's typical shell, every candidate has the norm of a standard draw
    seen.clear()
    noise_search(decode, score, torch.randn(1, 4, 3, generator=gen), NoiseSearchConfig(), gen)
    norms = torch.cat(seen).flatten(1).norm(dim=1)
    np.testing.assert_allclose(norms.numpy(), math.sqrt(12), rtol=1e-5)


@pytest.fixture(scope="module")
def setup(bowl):
    from bisail.diffusion import MotionPrior
    from bisail.diffusion.policy import TaskPolicy
    from bisail.modulation import ModulationConfig

    task = bowl[0]
    prior, policy = MotionPrior.load(MODELS / "aloha-prior"), TaskPolicy.load(MODELS / "policies" / "bowl_shelve")
    said = tuple(bench_e2e.phrasings(task, ("tall_bowl", "left_side"), 1))
    return bench_e2e.E2ESetup(task, prior, policy, ("dp",), said, 1, ModulationConfig())


def test_dsrl_starts_from_the_noise_the_unadapted_motion_was_decoded_from(monkeypatch):
    """DSRL's first candidate is the unadapted skill itself: its decoder clips as the policy's own sampling
    does (PotPlace's carry leaves the normaliser's range, so a decoder clipping at the schedule's 1.0 would
    set the pot down centimetres short of it)."""
    from bisail.diffusion.policy import TaskPolicy
    from bisail.eval import e2e_baselines
    from bisail.session.loop import unadapted_motion
    from bisail.tasks import get_task

    decoded = {}

    def first_only(decode, score, init, config=None, generator=None):
        decoded["motion"] = decode(init)
        return e2e_baselines.NoiseSearch(init, decoded["motion"], 0.0, [], [], 1)

    monkeypatch.setattr(e2e_baselines, "noise_search", first_only)
    task, policy = get_task("pot_place"), TaskPolicy.load(MODELS / "policies" / "pot_place")
    scene = task.scene(0, "back_of_burner")
    original = unadapted_motion(task, scene, policy, 0)
    objective = Objective.parse(task.variations["back_of_burner"].objective)
    e2e_baselines.dsrl_motion(policy, task.observation(scene), original, objective, scene, 0)
    torch.testing.assert_close(decoded["motion"], original, atol=1e-5, rtol=0)


def test_the_phrasings_are_the_held_out_ones(bowl):
    task = bowl[0]
    said = bench_e2e.phrasings(task)
    assert {p.variation for p in said} == set(task.variations)
    demonstrations = {text for v in task.variations.values() for text in v.feedback}
    assert all(p.source.startswith("heldout") and p.text not in demonstrations for p in said)
    assert all(p.kind == task.variations[p.variation].kind for p in said)


def test_units_are_cached_and_a_rerun_reads_them(setup, tmp_path, monkeypatch):
    first = bench_e2e.run_bench(setup, tmp_path)
    files = list(tmp_path.rglob("*.json"))
    assert len(files) == 2
    unit = json.loads(files[0].read_text())
    assert set(unit["dp"]) >= {"ia", "ta", "cs", "tsr", "safe", "latency"} and unit["dp"]["cs"] == 1.0

    def no_work(*args, **kwargs):
        raise AssertionError("a cached unit was run again")

    monkeypatch.setattr(bench_e2e, "run_unit", no_work)
    again = bench_e2e.run_bench(setup, tmp_path)
    assert again["rows"] == first["rows"]
    kinds = {"tall_bowl": "object", "left_side": "preference"}
    assert set(first["rows"]) == {f"bowl_shelve/{k}/dp" for k in (*kinds.values(), "all")}
    row = first["rows"]["bowl_shelve/all/dp"]
    parts = [first["rows"][f"bowl_shelve/{k}/dp"]["TSR"] for k in kinds.values()]
    assert row["TSR"] == pytest.approx(np.mean(parts))


def test_the_command_writes_rows_and_a_plot(tmp_path, capsys):
    out = tmp_path / "t4.json"
    with pytest.raises(SystemExit) as done:
        main(["bench", "e2e", "--methods", "dp", "--variations", "tall_bowl", "--seeds", "1", "--phrasings", "1",
              "--work", str(tmp_path / "work"), "--json", str(out)])  # fmt: skip
    assert done.value.code == 0
    data = json.loads(out.read_text())
    assert set(data["rows"]) == {"bowl_shelve/object/dp", "bowl_shelve/all/dp"}
    assert all(isinstance(v, float) for row in data["rows"].values() for v in row.values())
    assert out.with_suffix(".png").read_bytes()[:4] == b"\x89PNG"
    assert "Table IV, object variations" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("args", "needle"),
    [(["--methods", "dp,act"], "--methods: unknown row 'act'"),
     (["--task", "all", "--variations", "tall_bowl"], "--variations: name one task"),
     (["--variations", "nominal"], "no variation 'nominal'")],
)  # fmt: skip
def test_bad_input_is_one_line(args, needle, capsys, tmp_path):
    with pytest.raises(SystemExit) as done:
        main(["bench", "e2e", "--work", str(tmp_path), *args])
    assert done.value.code == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("bisail: error:") and needle in err and len(err.splitlines()) == 1
