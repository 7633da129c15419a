"""Modulation: the compositional sampler on closed-form Gaussians, the search on a known reward, the
coordination energies (pinocchio's SE(3) log, finite differences), and ``adapt``'s contract."""

import math

import numpy as np
import pinocchio as pin
import pytest
import torch

from bisail.core import CheckpointError
from bisail.core.errors import ConfigError, ObjectiveError, ShapeError
from bisail.core.motion import BimanualPoses, decode
from bisail.core.rotations import make_pose, se3_exp
from bisail.diffusion import MotionPrior, NoiseSchedule
from bisail.diffusion.policy import TaskPolicy
from bisail.diffusion.schedule import ScheduleConfig
from bisail.modulation import METHODS, LevelSampler, ModulationConfig, adapt, coordination_energy, method_config
from bisail.modulation.energies import coordination_residual
from bisail.modulation.search import INVALID, DiffusionMutation, search
from bisail.reasoning.objective import Objective
from bisail.reasoning.rewards import objective_reward
from tinymodels import MODELS, tiny_normalizer, tiny_policy, tiny_prior

# -- the sampler on two Gaussian "denoisers" ---------------------------------------------------------

M1, V1 = torch.tensor([0.6, -0.2]), torch.tensor([0.09, 0.25])
M2, V2 = torch.tensor([-0.3, 0.4]), torch.tensor([0.16, 0.04])


def _gaussian_score(schedule: NoiseSchedule, mean: torch.Tensor, var: torch.Tensor):
    """The exact score of N(mean, var) diffused to timestep t: N(sqrt(ab) mean, ab var + 1 - ab)."""

    def score(x: torch.Tensor, t: int) -> torch.Tensor:
        ab = float(schedule.alphas_cumprod[t])
        return -(x - math.sqrt(ab) * mean) / (ab * var + 1 - ab)

    return score


def _sample(moves: int, n: int = 4000) -> torch.Tensor:
    schedule = NoiseSchedule(ScheduleConfig(sample_steps=100, clip_sample=False))
    s1, s2 = _gaussian_score(schedule, M1, V1), _gaussian_score(schedule, M2, V2)
    gen = torch.Generator().manual_seed(0)
    sampler = LevelSampler(schedule, lambda x, t: s1(x, t) + s2(x, t), 100, moves, 2.0, gen)
    return sampler.denoise(torch.randn(n, 1, 2, generator=gen), 0)[:, 0]


def test_mcmc_composition_samples_the_product_and_guided_denoising_does_not():
    precision = 1 / V1 + 1 / V2
    mean, var = (M1 / V1 + M2 / V2) / precision, 1 / precision  # N(m1, v1) N(m2, v2), normalised
    mcmc = _sample(moves=10)
    torch.testing.assert_close(mcmc.mean(0), mean, atol=0.015, rtol=0)
    torch.testing.assert_close(mcmc.var(0), var, atol=0, rtol=0.1)
    summed = _sample(moves=1)  # reverse diffusion on the summed scores (classifier-guidance style)
    assert (summed.mean(0) - mean).abs().max() > 0.04
    assert (summed.var(0) / var).max() < 0.5  # it collapses: the sum of noised scores is not the product's


def test_the_search_climbs_a_known_reward_monotonically_in_expectation():
    """Prior N(0, 2^2) in 1-D (closed-form diffused score), reward -(x - 1.5)^2."""
    schedule = NoiseSchedule(ScheduleConfig(clip_sample=False))
    config = ModulationConfig(population=32, iterations=4, mu=2, mu_final=None, zeta=3.0)
    gen = torch.Generator().manual_seed(0)
    sampler = LevelSampler(schedule, _gaussian_score(schedule, torch.zeros(1), torch.full((1,), 4.0)), 10, 4, 0.3, gen)
    mutation = DiffusionMutation(sampler, config, gen)
    runs = [search(2 * torch.randn(32, 1, 1, generator=gen), lambda x: -((x[:, 0, 0] - 1.5) ** 2), mutation, 4)[2]
            for _ in range(200)]  # fmt: skip
    mean = np.array([[h["mean"] for h in run] for run in runs]).mean(0)
    best = np.array([[h["best"] for h in run] for run in runs]).mean(0)
    assert np.all(np.diff(mean) > 0), mean
    assert best[-1] > best[0] and mean[-1] > -0.6 and mean[0] < -3.0  # E[-(x - 1.5)^2] = -6.25 under the prior


# -- coordination energies --------------------------------------------------------------------------


def _random_poses(batch: int, steps: int, seed: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Random poses ``(B, N, 4, 4)`` of one arm."""
    g = torch.Generator().manual_seed(seed)
    return se3_exp(torch.randn(batch, steps, 6, generator=g, dtype=torch.float64) * 0.4)


def _bimanual(left: torch.Tensor, right: torch.Tensor) -> BimanualPoses:
    pos = torch.stack([left[..., :3, 3], right[..., :3, 3]], dim=2)
    rot = torch.stack([left[..., :3, :3], right[..., :3, :3]], dim=2)
    return BimanualPoses(pos, rot, torch.ones(pos.shape[:3], dtype=pos.dtype))


def test_energies_vanish_exactly_when_the_category_coordination_holds():
    moves = _random_poses(3, 16, 0)  # a rigid motion of the world, applied to both arms
    left0, right0 = _random_poses(3, 1, 1), _random_poses(3, 1, 2)
    original = _bimanual(
        torch.cat([left0, _random_poses(3, 15, 3)], 1), torch.cat([right0, _random_poses(3, 15, 4)], 1)
    )
    rigid = _bimanual(moves @ left0, moves @ right0)
    start = _bimanual(left0.expand(3, 16, 4, 4), right0.expand(3, 16, 4, 4))
    assert coordination_energy("sym", rigid, start).max() < 1e-10
    other = _bimanual(moves @ left0, _random_poses(3, 16, 5))
    assert coordination_energy("sym", other, start).min() > 1e-2
    # asym_r: the left, seen from the (freely moving) right, keeps the original's relative trajectory
    o_l, o_r = (make_pose(original.pos[:, :, a], original.rot[:, :, a]) for a in (0, 1))
    new_r = _random_poses(3, 16, 6)
    follows = _bimanual(new_r @ torch.linalg.inv(o_r) @ o_l, new_r)
    assert coordination_energy("asym_r", follows, original).max() < 1e-10
    # asym_l holds the same relation measured in the left's frame: it vanishes too, and off the relation
    # both are positive
    assert coordination_energy("asym_l", follows, original).max() < 1e-10
    assert min(float(coordination_energy(c, other, original).min()) for c in ("asym_l", "asym_r")) > 1e-2
    # uni_r: only the right changes; the left stays on the original
    assert coordination_energy("uni_r", _bimanual(o_l, new_r), original).max() < 1e-10
    assert coordination_energy("uni_r", _bimanual(new_r, new_r), original).min() > 1e-2
    assert coordination_energy("uni_r", _bimanual(new_r, new_r), original, hold_other=False).abs().max() == 0
    assert coordination_energy("uncoord_bi", other, original).abs().max() == 0


def test_the_sym_residual_is_pinocchio_log6_of_the_relative_pose_error():
    left, right = _random_poses(2, 16, 7), _random_poses(2, 16, 8)
    poses = _bimanual(left, right)
    residual = coordination_residual("sym", poses, poses)
    for b in range(2):
        ref = pin.SE3((torch.linalg.inv(left[b, 0]) @ right[b, 0]).numpy())
        for n in (0, 5, 15):
            rel = pin.SE3((torch.linalg.inv(left[b, n]) @ right[b, n]).numpy())
            expected = pin.log6(rel * ref.inverse()).vector
            np.testing.assert_allclose(residual[b, n].numpy(), expected, atol=1e-9)


def test_energy_gradient_through_decode_matches_finite_differences():
    g = torch.Generator().manual_seed(9)
    start_pos = torch.randn(2, 2, 3, generator=g, dtype=torch.float64) * 0.2
    start_rot = se3_exp(torch.randn(2, 2, 6, generator=g, dtype=torch.float64))[..., :3, :3]
    motion = torch.zeros(2, 16, 20, dtype=torch.float64)
    motion[..., [3, 7, 13, 17]] = 1.0
    motion = (motion + 0.1 * torch.randn(motion.shape, generator=g, dtype=torch.float64)).requires_grad_(True)
    original = decode(motion.detach()[:1] * 0.5, start_pos[:1], start_rot[:1])
    for category in ("sym", "asym_l", "uni_l"):
        fn = lambda m: coordination_energy(category, decode(m, start_pos, start_rot), original, length=0.3)  # noqa: B023, E731
        assert torch.autograd.gradcheck(fn, (motion,), eps=1e-6, atol=1e-5)


# -- adapt ------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def bowl():
    from bisail.tasks import get_task

    task = get_task("bowl_shelve")
    scene = task.scene(0, "carry_higher")
    objective = objective_reward(Objective.parse(task.variations["carry_higher"].objective), scene)
    torch.manual_seed(0)  # the tiny prior's weights: the same whichever tests run first
    return task, scene, tiny_prior(), objective


_policy = tiny_policy


def test_adapt_returns_the_best_of_the_last_population_with_its_report(bowl):
    from bisail.reasoning.rewards import reward
    from bisail.tasks.execution import decode_from_start

    task, scene, prior, objective = bowl
    policy = _policy(prior)
    paper = adapt(prior, policy, objective, scene, config=method_config("paper"), observation=task.observation(scene),
                  seed=1)  # fmt: skip
    assert paper.motion.shape == (1, 16, 20) and paper.candidates.shape == (32, 16, 20)
    assert paper.reward == pytest.approx(float(paper.candidate_rewards.max()))  # the reward's argmax
    assert len(paper.history) == 5 and paper.residual >= 0
    # network calls by hand: 10 levels for the first population, then mu = 4, 3, 2, 1 levels of J = 4
    assert paper.calls == {"prior": 10 + 4 * (4 + 3 + 2 + 1), "policy": 4 * (4 + 3 + 2 + 1)}
    assert {"prior", "policy", "energy", "reward", "total"} <= set(paper.timings)
    result = adapt(prior, policy, objective, scene, observation=task.observation(scene), seed=1)
    # ours: the same rounds at J = 3 moves a level, and the policy's likelihood of the near-best (2 levels) when
    # there is more than one
    assert result.calls["prior"] == 10 + 30 and result.calls["policy"] in (30, 30 + 2)
    composed = adapt(prior, policy, objective, scene, config=method_config("composed_first"),
                     observation=task.observation(scene), seed=1)  # fmt: skip
    assert composed.calls["prior"] == 10 + 30 and composed.calls["policy"] in (10 + 30, 10 + 30 + 2)  # 10 guided levels
    chosen = int(torch.nonzero((result.candidates == result.motion).flatten(1).all(1))[0])
    r = result.candidate_rewards
    valid = r[r > INVALID / 2]
    assert r[chosen] >= r.max() - 0.1 * (r.max() - valid.median()) - 1e-6  # within a tenth of best - median
    absolute = adapt(prior, policy, objective, scene, config=method_config("tie_absolute"),
                     observation=task.observation(scene), seed=1)  # fmt: skip
    chosen = int(torch.nonzero((absolute.candidates == absolute.motion).flatten(1).all(1))[0])
    assert absolute.candidate_rewards[chosen] >= absolute.candidate_rewards.max() - 0.01
    original = decode_from_start(result.original, scene.start)
    by_hand = reward(objective.objective, decode_from_start(result.motion, scene.start), scene, original)
    assert result.reward == pytest.approx(float(by_hand[0]), abs=1e-4)  # the Objective's own reward
    assert {"reward_grad", "energy"} <= set(result.timings)
    again = adapt(prior, policy, objective, scene, observation=task.observation(scene), seed=1)
    assert torch.equal(result.motion, again.motion)  # seeded


def test_a_first_population_from_the_original_starts_near_it_at_the_first_rounds_depth(bowl):
    """first="original": M copies of the original diffused to level steps - mu and denoised by the
    composition, so no prior chain from noise (10 levels fewer prior calls, mu levels of J moves more
    policy calls) and a start nearer the original than the prior's samples; "mixed": half of each."""
    task, scene, prior, objective = bowl
    policy, obs = _policy(prior), task.observation(scene)
    runs = {f: adapt(prior, policy, objective, scene, config=ModulationConfig(first=f), observation=obs, seed=3)
            for f in ("prior", "original", "mixed")}  # fmt: skip
    base = runs["prior"].calls
    assert runs["original"].calls["prior"] == base["prior"] - 10 + 4 * 3
    # (+- 2: the likelihood of the near-best, taken only when more than one candidate is near the best)
    assert runs["original"].calls["policy"] - base["policy"] in (4 * 3 - 2, 4 * 3, 4 * 3 + 2)
    x = {f: prior.normalizer.transform(a.initial) for f, a in runs.items()}
    ref = prior.normalizer.transform(runs["prior"].original)
    far = {f: (v - ref).flatten(1).norm(dim=1) for f, v in x.items()}
    assert far["original"].mean() < far["prior"].mean() - 1.0
    assert torch.unique(x["original"], dim=0).shape[0] == 32  # each copy noised on its own
    assert far["mixed"][:16].mean() < far["prior"].mean() - 1.0
    assert far["mixed"][16:].mean() > far["original"].mean() + 1.0


def test_the_prior_left_out_below_prior_min_t_only_where_a_policy_denoises(bowl):
    """prior_min_t = 20 on the timesteps 90, 80, ..., 0: the rounds start at levels 6, 7, 8, 9 (mu 4 -> 1),
    so the prior takes part at t = 30, 20 of the first round and t = 20 of the second, J = 3 moves each:
    10 (the first population) + 9 prior calls, by hand. Without a policy it stays at every level."""
    task, scene, prior, objective = bowl
    policy, obs = _policy(prior), task.observation(scene)
    cfg = ModulationConfig(prior_min_t=20)
    with_policy = adapt(prior, policy, objective, scene, config=cfg, observation=obs, seed=2)
    assert with_policy.calls["prior"] == 10 + 3 * (2 + 1)
    assert with_policy.calls["policy"] in (30, 32)
    alone = adapt(prior, None, objective, scene, config=cfg, observation=obs, seed=2)
    assert alone.calls["prior"] in (40, 42)  # 10 + 3 * (4 + 3 + 2 + 1), + 2 for the near-best's likelihood
    # the prior-only sampler (no_mcmc) has no policy in its chain either: the prior denoises every level, once
    prior_only = adapt(prior, policy, objective, scene, config=method_config("no_mcmc", cfg), observation=obs, seed=2)
    assert prior_only.calls["prior"] == 10 + (4 + 3 + 2 + 1)


@pytest.mark.parametrize("method", list(METHODS))
def test_every_baseline_returns_a_candidate_near_its_best_with_the_reward_it_reports(bowl, method):
    from bisail.core.motion import decode_from_start

    task, scene, prior, objective = bowl
    # choosing among all candidates (not the coordinated or clear ones first), so the window below is the whole rule
    config = method_config(method, ModulationConfig(population=8, choose_coordinated=False, choose_clear=False))
    if method == "no_prior_noise":  # the policy alone: refused without one, run with one
        with pytest.raises(ConfigError, match="needs a task policy"):
            adapt(prior, None, objective, scene, config=config)
        result = adapt(prior, _policy(prior), objective, scene, config=config, observation=task.observation(scene))
    else:
        result = adapt(prior, None, objective, scene, config=config)
    assert torch.isfinite(result.motion).all() and math.isfinite(result.reward)
    # the returned motion is one of the last population, within the method's tie window of its best: the
    # likelihood tie-break looks only there (reward_tie of best - median, or reward_tie itself when absolute)
    row = int(((result.candidates - result.motion) ** 2).flatten(1).sum(1).argmin())
    torch.testing.assert_close(result.candidates[row : row + 1], result.motion, rtol=0, atol=1e-6)
    r = result.candidate_rewards
    assert len(r) in (config.population, config.population * (config.iterations + 1))  # post-hoc: all its samples
    valid = r[r > INVALID / 2]
    window = config.reward_tie if config.likelihood_levels else 0.0
    if config.reward_tie_scale == "spread" and len(valid):
        window *= float(r.max() - valid.median())
    assert r[row] >= r.max() - window - 1e-6
    # and its reported reward is the Objective's on the decoded motion, or INVALID when no candidate can be
    # executed (a guidance so stiff that every chain diverges: CG at g = 300 or 500)
    if result.reward == INVALID:
        assert (r <= INVALID / 2).all() and method.startswith("cg")
        return
    poses, original = decode_from_start(result.motion, scene.start), decode_from_start(result.original, scene.start)
    assert result.reward == pytest.approx(float(objective(poses, original)[0]), abs=1e-4)


def test_adapt_refuses_bad_inputs_with_a_named_reason(bowl):
    from dataclasses import replace

    task, scene, prior, objective = bowl
    bad_start = replace(scene.start, pos=np.full((2, 3), np.nan))
    with pytest.raises(ShapeError, match="start position: contains NaN"):
        adapt(prior, None, objective, scene, bad_start)
    unknown = Objective.parse({"coordination": "sym", "terms": [{"kind": "reach", "point": "bowl.center",
                                                                 "target": "shelf.middle.center"}]})  # fmt: skip
    with pytest.raises(ObjectiveError, match=r"unknown name 'shelf.middle.center'"):
        objective_reward(unknown, scene)  # checked against the scene before adapt is called
    foreign = _policy(prior, tiny_normalizer(0.5))
    with pytest.raises(CheckpointError, match="different normalisers"):
        adapt(prior, foreign, objective, scene, observation=task.observation(scene))
    with pytest.raises(ShapeError, match="original motion"):
        adapt(prior, None, objective, scene, original=torch.full((1, 16, 20), float("nan")))


# -- with the shipped models, the benchmark and the command ------------------------------------------


def test_compositional_mcmc_keeps_the_grasp_that_prior_only_denoising_loses():
    """With the shipped prior and BowlShelve policy, the sym energy inside MCMC holds the two grippers'
    relative pose; the same search with prior-only denoising (w/o MCMC) does not."""
    from bisail.tasks import get_task

    prior, policy = MotionPrior.load(MODELS / "aloha-prior"), TaskPolicy.load(MODELS / "policies" / "bowl_shelve")
    task = get_task("bowl_shelve")
    objective = Objective.parse(task.variations["lamp_above"].objective)
    residual = {"bmm": [], "no_mcmc": []}
    for seed in range(2):
        scene = task.scene(seed, "lamp_above")
        for method in residual:
            result = adapt(prior, policy, objective_reward(objective, scene), scene, config=method_config(method),
                           observation=task.observation(scene), seed=seed)  # fmt: skip
            residual[method].append(result.residual)
    assert max(residual["bmm"]) < 0.2 * min(residual["no_mcmc"]), residual


def test_bench_unit_scores_every_method_and_resumes_from_its_cache(bowl, tmp_path):
    from bisail.eval.bench_modulation import BenchSetup, run_bench

    task, _, prior, _ = bowl
    setup = BenchSetup(task, prior, None, ("posthoc", "bmm"), ("lamp_above",), 1, ModulationConfig(population=8))
    first = run_bench(setup, tmp_path)
    assert set(first["rows"]) == {"posthoc", "bmm"}
    for row in first["rows"].values():
        assert all(0 <= row[k] <= 100 for k in ("IA", "TA", "CS")) and row["latency_ms"] > 0
    cached = next(tmp_path.rglob("lamp_above-0.json"))
    stamp = cached.stat().st_mtime_ns
    again = run_bench(setup, tmp_path)
    assert cached.stat().st_mtime_ns == stamp and again["rows"] == first["rows"]  # nothing recomputed


def test_the_bench_cache_key_changes_with_the_tracker_and_the_config(bowl, monkeypatch):
    from dataclasses import replace

    import bisail.eval.bench_modulation as bench

    task, _, prior, _ = bowl
    setup = bench.BenchSetup(task, prior, None, ("bmm",), ("lamp_above",), 1, ModulationConfig())
    key = setup.key()
    assert bench.BenchSetup(task, prior, None, ("paper",), (), 3, ModulationConfig()).key() == key  # rows, trials
    assert bench.BenchSetup(task, prior, None, ("bmm",), (), 1, ModulationConfig(mu=3)).key() != key
    monkeypatch.setattr(bench, "TRACK_IK", replace(bench.TRACK_IK, continuous=not bench.TRACK_IK.continuous))
    assert setup.key() != key  # units executed by another tracker are not reused


def test_the_adapt_command_reports_and_writes_its_files(tmp_path, capsys):
    from clitools import assert_one_line_error, run_cli, run_main

    out = tmp_path / "result"
    proc = run_cli("adapt", "--task", "bowl_shelve", "--variation", "lamp_above", "--no-video", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "intent (IA" in proc.stdout and "timings" in proc.stdout
    import json

    report = json.loads((out / "report.json").read_text())
    assert len(report["motion"]) == 16 and (out / "population.png").stat().st_size > 10_000
    assert_one_line_error(run_main(capsys, "adapt", "--task", "bowl_shelve", "--objective", str(tmp_path / "no.json")),
                          "no.json", "not found")  # fmt: skip
    bad = tmp_path / "bad.json"
    bad.write_text('{"coordination": "sym", "terms": [{"kind": "teleport"}]}')
    assert_one_line_error(run_main(capsys, "adapt", "--task", "bowl_shelve", "--objective", str(bad)), "terms.0")
    mu = run_main(capsys, "adapt", "--task", "bowl_shelve", "--variation", "lamp_above", "--set", "mu=99")
    assert_one_line_error(mu, "mu must be in")


def test_the_adapt_command_runs_on_the_tasks_own_modulation_defaults_under_a_users_set(tmp_path, capsys):
    import json

    from bisail.tasks.vegetable_cutting import VegetableCutting
    from clitools import run_main

    out = tmp_path / "cut"
    proc = run_main(capsys, "adapt", "--task", "vegetable_cutting", "--variation", "jar_beside", "--no-video",
                    "--set", "population=8", "--set", "iterations=1", "--set", "reward_guidance=0.2",
                    "--out", str(out))  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    config = json.loads((out / "report.json").read_text())["config"]
    # the task's own (the prior at coarse levels only, the reward only selecting), the user's on top: a --set
    # of one of the task's own keys wins
    assert config["prior_min_t"] == VegetableCutting.modulation["prior_min_t"]
    assert config["reward_guidance"] == 0.2 != VegetableCutting.modulation["reward_guidance"]
    assert config["population"] == 8 and config["iterations"] == 1
    assert ModulationConfig().prior_min_t != VegetableCutting.modulation["prior_min_t"]  # not the global default


def test_execution_refuses_a_motion_with_degenerate_rotations(bowl):
    task, scene, _, _ = bowl
    motion = torch.zeros(1, 16, 20)
    with pytest.raises(ShapeError, match="degenerate rotation channels"):
        task.execute(motion, scene)


def test_the_diagnosis_accounts_for_the_chosen_motion_and_tasks_combine_by_their_mean(bowl, tmp_path):
    from bisail.eval.bench_modulation import DIAGNOSIS, BenchSetup, combine_tasks, run_bench, run_diagnosis

    task, _, prior, _ = bowl
    setup = BenchSetup(task, prior, None, ("bmm",), ("lamp_above",), 1, ModulationConfig(population=6))
    found = run_diagnosis(setup, tmp_path)
    row = found["rows"]["lamp_above"]
    assert set(DIAGNOSIS) <= set(row) and all(0 <= row[k] <= 100 for k in DIAGNOSIS)
    assert row["ALL"] <= row["oracle"] and (row["oracle"] == 0) == (row["final_ALL"] == 0)
    assert row["ALL"] <= min(row["IA"], row["TA"], row["CS"])
    # the chosen motion's verdict is Table III's for the same unit
    table = run_bench(setup, tmp_path / "t3")["rows"]["bmm"]
    assert (table["IA"], table["TA"], table["CS"]) == (row["IA"], row["TA"], row["CS"])
    a = {"rows": {"bmm": {"ALL": 10.0, "IA": 50.0}}, "config": {"prior_min_t": 20}}
    b = {"rows": {"bmm": {"ALL": 30.0, "IA": 70.0}}, "config": {"prior_min_t": 0}}
    both = combine_tasks({"x": a, "y": b}, 3, {})
    assert both["rows"]["all/bmm"] == {"ALL": 20.0, "IA": 60.0} and both["rows"]["y/bmm"]["IA"] == 70.0
    # each task's own config is kept beside the run's (a task's modulation defaults differ)
    assert both["configs"] == {"x": {"prior_min_t": 20}, "y": {"prior_min_t": 0}}


def test_the_near_best_window_is_a_share_of_the_valid_spread_and_the_likeliest_in_it_is_returned():
    from types import SimpleNamespace

    from bisail.modulation.search import Modulator

    # best 10, median of the valid ones 5 (the four INVALID ones left out; with them it would be 1): the window
    # is 10 - 0.1 * (10 - 5) = 9.5, so 9.3 is outside it
    r = torch.tensor([10.0, 9.9, 9.3, 5.0, 3.0, 1.0, INVALID, INVALID, INVALID, INVALID])
    likelihood = torch.tensor([0.0, 1.0, 5.0, 9.0, 9.0, 9.0, 9.0, 9.0, 9.0, 9.0])
    seen = []

    def task_likelihood(x, expert=None):
        assert expert is None  # a single policy: its own likelihood
        seen.append(x.clone())
        return likelihood[x[:, 0, 0].long()]

    x = torch.arange(10.0)[:, None, None].expand(10, 16, 20)
    every = lambda x: torch.ones(len(x), dtype=torch.bool)  # noqa: E731 (all within the coordination tolerance)
    one = {"coordinated": every, "experts": (), "clear_check": None}  # a single task policy, no scene to clear
    fake = SimpleNamespace(config=ModulationConfig(), task_likelihood=task_likelihood, **one)
    assert ModulationConfig().reward_tie == 0.1 and ModulationConfig().reward_tie_scale == "spread"
    assert Modulator.choose(fake, x, r) == 1  # of 10 and 9.9 the likelier
    assert seen[-1][:, 0, 0].tolist() == [0.0, 1.0]
    absolute = SimpleNamespace(config=ModulationConfig().with_(reward_tie=0.8, reward_tie_scale="absolute"),
                               task_likelihood=task_likelihood, **one)  # fmt: skip
    assert Modulator.choose(absolute, x, r) == 2  # within 0.8 of 10: 10, 9.9 and 9.3
    argmax = SimpleNamespace(config=ModulationConfig().with_(reward_tie=0.0), task_likelihood=task_likelihood, **one)
    assert Modulator.choose(argmax, x, r) == 0


def test_the_returned_motion_is_chosen_among_those_that_keep_the_category_within_tolerance(bowl):
    from bisail.modulation.search import Modulator, stand_still

    _, scene, prior, objective = bowl  # carry_higher: sym
    still = stand_still(scene.start)
    moved = still.repeat(4, 1, 1)
    moved[0, 8:, 10:13] += torch.tensor([0.0, 0.02, 0.0])  # the right hand alone 2 cm aside: the grip tears (> 1 cm)
    moved[1, 8:, [0, 1, 2, 10, 11, 12]] += 0.02  # both hands 2 cm along each axis: a rigid carry, coordinated
    moved[2, 8:, 12] += 0.006  # the right hand alone 6 mm up: within 1 cm
    moved[3, 8:, 10] += 0.03  # the right hand 3 cm forward
    mod = Modulator(prior, None, objective, scene, scene.start, ModulationConfig().with_(choose_clear=False), None,
                    still, torch.Generator().manual_seed(0))  # fmt: skip
    x = prior.normalizer.transform(moved)
    assert mod.coordinated(x).tolist() == [False, True, True, False]
    r = torch.tensor([10.0, 1.0, 0.5, 9.0])
    # among the coordinated 1 and 0.5 the window is 1 - 0.1 * (1 - 0.75): only the first of them
    assert mod.choose(x, r) == 1
    mod.config = ModulationConfig().with_(choose_coordinated=False, choose_clear=False, reward_tie=0.0)
    assert mod.choose(x, r) == 0  # not held to the category: the reward's argmax
    mod.config = ModulationConfig().with_(reward_tie=0.0, choose_clear=False)
    assert mod.choose(x[[0, 3]], r[[0, 3]]) == 0  # none coordinated: the best of all
    assert method_config("paper").choose_coordinated is False


def test_with_choose_clear_the_returned_motion_is_one_clear_of_the_scene_unless_none_is(bowl):
    from bisail.modulation.search import Modulator, stand_still
    from bisail.tasks.predicates import no_collisions

    task, scene, prior, objective = bowl
    still = stand_still(scene.start)
    moved = still.repeat(2, 1, 1)
    moved[0, 8:, [2, 12]] -= 0.15  # both hands 15 cm down: the bowl into the table
    moved[1, 8:, [2, 12]] += 0.02  # both hands 2 cm up
    hits = no_collisions(task.execute(moved, scene))  # MuJoCo's contacts, independent of the clearance
    assert hits.ok.tolist() == [False, True]
    mod = Modulator(prior, None, objective, scene, scene.start, ModulationConfig().with_(reward_tie=0.0), None,
                    still, torch.Generator().manual_seed(0))  # fmt: skip
    x = prior.normalizer.transform(moved)
    assert mod.coordinated(x).all()  # both rigid: the category does not tell them apart, the scene does
    penalty = mod.clear_check(mod.decode(x))
    assert penalty[0] > 0 and penalty[1] == 0
    r = torch.tensor([10.0, 1.0])
    assert mod.choose(x, r) == 1  # the clear one, though its reward is lower
    assert mod.choose(x[:1], r[:1]) == 0  # none clear: the best of all
    mod.config = ModulationConfig().with_(reward_tie=0.0, choose_clear=False)
    assert mod.choose(x, r) == 0  # off: the reward's argmax
    no_penalty = ModulationConfig().with_(reward_tie=0.0, clearance=0.0)  # the check without the penalty's weight
    unweighted = Modulator(prior, None, objective, scene, scene.start, no_penalty, None, still,
                           torch.Generator().manual_seed(0))  # fmt: skip
    assert unweighted.clearance is None and unweighted.choose(x, r) == 1
    assert ModulationConfig().choose_clear and not method_config("any_clearance").choose_clear
    assert method_config("paper").choose_clear is False


def test_the_clearance_held_per_level_is_measured_once_a_level_instead_of_at_every_move(bowl, monkeypatch):
    from bisail.modulation.clearance import Clearance

    task, scene, prior, objective = bowl
    policy = _policy(prior)
    calls = []
    measure = Clearance.__call__
    monkeypatch.setattr(Clearance, "__call__", lambda self, poses: calls.append(len(poses.pos)) or measure(self, poses))
    counts = {}
    for every in ("move", "level"):
        calls.clear()
        # the whole push: the shortened one's landing comparison (reward_step polyak) scores landings besides
        config = ModulationConfig().with_(clearance_every=every, reward_step="fixed")
        adapt(prior, policy, objective, scene, config=config, observation=task.observation(scene), seed=1)
        counts[every] = len(calls)
    # by hand: the 5 populations are scored once each (first + K = 4 rounds); the rounds denoise mu = 4, 3, 2, 1
    # levels of J = 3 moves each: 30 guided moves, that is 30 measurements per move or 10 per level; and once
    # more for the choice (choose_clear)
    assert counts == {"move": 5 + 30 + 1, "level": 5 + 10 + 1}
    # a reward of step functions only (PlateWiping's coverage) has no gradient of its own: held clearance still runs
    from bisail.tasks import get_task

    plate = get_task("plate_wiping")
    wipe = plate.scene(0, "left_half")
    term = {"kind": "coverage", "point": "sponge.bottom", "region": "plate.surface.left", "radius": 0.03,
            "height": 0.015}  # fmt: skip
    coverage = Objective.parse({"coordination": "uni_r", "terms": [term]})
    config = ModulationConfig(population=8).with_(clearance_every="level")
    result = adapt(prior, None, objective_reward(coverage, wipe), wipe, config=config, seed=0)
    assert torch.isfinite(result.motion).all()


def test_adapt_with_the_reward_as_a_callable_is_bit_identical_to_adapt_on_the_objective(monkeypatch):
    """The outputs of three tiny-model runs (a policy-composed sym carry, coverage with the clearance held
    per level, offset terms from a given original) equal those recorded when ``adapt`` took the Objective
    itself (``tests/adapt_golden.py`` says how), to the bit on the torch that recorded them. The task
    policy's samples are clipped as they were then (its positions at the schedule's 1.0)."""
    import bisail.diffusion.policy as policy_module
    from adapt_golden import load, run_cases

    monkeypatch.setattr(policy_module, "POSITION_CLIP", 1.0)
    golden, recorded_with, configs, objectives = load()
    now, _ = run_cases(objective_reward, configs, objectives)
    assert set(now) == set(golden)
    # The first populations come before any reward is used: where they are not the recorded ones to the bit, this
    # machine's float kernels sum in another order (another torch, or another CPU's vector unit), and the search,
    # chaotic in its resampling, cannot be compared past them; they are still held to the recorded values closely.
    starts = [k for k in now if k.endswith((".initial", ".original"))]
    same_arithmetic = recorded_with == torch.__version__ and all(torch.equal(now[k], golden[k]) for k in starts)
    if same_arithmetic:
        for key, value in now.items():
            assert torch.equal(value, golden[key]), key
    else:
        for key in starts:
            torch.testing.assert_close(now[key], golden[key], rtol=1e-4, atol=1e-5, msg=key)


def test_a_plain_function_with_the_same_values_is_a_reward_adapt_takes_alike(bowl):
    """``adapt`` depends on the reward only through the callable: a hand-written one returning the
    Objective's reward gives the same motion as ``objective_reward``."""
    from bisail.reasoning.rewards import reward

    _, scene, prior, goal = bowl

    class ByHand:  # not an ObjectiveReward: only the protocol's three members
        coordination, needs_original = "sym", False

        def __call__(self, poses, original=None, softness=0.0):
            return reward(goal.objective, poses, scene, original, softness)

    plain = ByHand()
    config = ModulationConfig(population=8)
    a = adapt(prior, None, goal, scene, config=config, seed=3)
    b = adapt(prior, None, plain, scene, config=config, seed=3)
    assert torch.equal(a.motion, b.motion) and a.reward == b.reward


def test_a_uni_category_holds_the_other_arm_on_the_original_exactly_and_only_then(bowl):
    from bisail.tasks.execution import decode_from_start

    task, scene, prior, _ = bowl
    terms = [{"kind": "reach", "point": "right", "target": "shelf.lower.center", "tolerance": 0.01}]
    reward = objective_reward(Objective.parse({"coordination": "uni_r", "terms": terms}), scene)
    original = task.demo(scene, np.random.default_rng(0), noise=0.0)
    config = ModulationConfig(population=8, iterations=2)
    held = adapt(prior, None, reward, scene, config=config, original=original, seed=3)
    want = decode_from_start(original, scene.start)
    for motion in (held.motion, held.candidates, held.initial):  # the first, the last population and the choice
        got = decode_from_start(motion, scene.start)
        np.testing.assert_allclose(got.pos[:, :, 0], want.pos[:, :, 0].expand_as(got.pos[:, :, 0]), atol=1e-5)
        np.testing.assert_allclose(got.rot[:, :, 0], want.rot[:, :, 0].expand_as(got.rot[:, :, 0]), atol=1e-5)
    assert held.residual == pytest.approx(0.0, abs=1e-8)  # the uni energy is the held arm's drift
    soft = adapt(prior, None, reward, scene, config=method_config("hold_soft", config), original=original, seed=3)
    assert soft.residual > 1e-6  # the energy alone leaves some drift (the moved arm is free in both)
    sym = objective_reward(Objective.parse({"coordination": "sym", "terms": terms}), scene)
    assert adapt(prior, None, sym, scene, config=config, original=original, seed=3).residual > 1e-6  # not projected


def _jittered_holder(task, scene, dz: float, angle: float) -> torch.Tensor:
    """The scripted BowlShelve motion with its left arm replaced by a holder that stands still but for
    ``dz`` m down at the last step and ``angle`` rad about x at step 7 (pinocchio's exp: the rot6d is its
    first two columns, by hand)."""
    motion = task.demo(scene, np.random.default_rng(0), noise=0.0).clone()
    motion[..., 0:9] = torch.tensor([0.0, 0, 0, 1, 0, 0, 0, 1, 0])
    motion[0, -1, 2] = -dz
    rot = pin.exp3(np.array([angle, 0.0, 0.0]))
    motion[0, 7, 3:9] = torch.tensor(np.concatenate([rot[:, 0], rot[:, 1]]), dtype=torch.float32)
    return motion


def test_a_holding_arm_is_held_at_its_start_and_a_moving_one_on_its_motion(bowl):
    """``held_still``: a left arm that jitters 4 mm and 0.02 rad, or 0.04 rad, about its start (within
    the coordination tolerance, 1 cm and 0.05 rad) comes back exactly at the start, its gripper and the
    right arm as they were; 2 cm or 0.06 rad away it is an arm that moves, and is left as it is; each
    row of a batch on its own."""
    from bisail.modulation.search import held_still

    task, scene, _, _ = bowl
    jitter = _jittered_holder(task, scene, 0.004, 0.02)
    still = held_still(jitter, 0, 0.01, 0.05)
    assert torch.equal(still[..., 0:9], torch.tensor([0.0, 0, 0, 1, 0, 0, 0, 1, 0]).expand(1, 16, 9))
    assert torch.equal(still[..., 9:], jitter[..., 9:])  # the left gripper and the whole right arm
    near = _jittered_holder(task, scene, 0.0, 0.04)
    assert torch.equal(held_still(near, 0, 0.01, 0.05)[..., 0:9], still[..., 0:9])
    for moving in (_jittered_holder(task, scene, 0.02, 0.0), _jittered_holder(task, scene, 0.0, 0.06)):
        assert torch.equal(held_still(moving, 0, 0.01, 0.05), moving)
    both = held_still(torch.cat([jitter, moving]), 0, 0.01, 0.05)
    assert torch.equal(both[:1], still) and torch.equal(both[1:], moving)
    # the right arm of the scripted motion carries the bowl: it moves, so a uni_l adaptation keeps it
    assert torch.equal(held_still(jitter, 1, 0.01, 0.05), jitter)


def test_a_uni_adaptation_keeps_a_holding_arm_at_its_start_unless_told_to_keep_its_jitter(bowl):
    from bisail.tasks.execution import decode_from_start

    task, scene, prior, _ = bowl
    terms = [{"kind": "reach", "point": "right", "target": "shelf.lower.center", "tolerance": 0.01}]
    reward = objective_reward(Objective.parse({"coordination": "uni_r", "terms": terms}), scene)
    jitter = _jittered_holder(task, scene, 0.004, 0.02)
    config = ModulationConfig(population=8, iterations=2)
    held = adapt(prior, None, reward, scene, config=config, original=jitter, seed=3)
    sampled = adapt(prior, None, reward, scene, config=method_config("hold_sampled", config), original=jitter, seed=3)
    assert torch.equal(held.original, jitter)  # the motion it was given is reported as given
    start = torch.as_tensor(scene.start.pos[0], dtype=torch.float32)
    for motion, left in ((held.candidates, start), (sampled.candidates, start - torch.tensor([0.0, 0.0, 0.004]))):
        got = decode_from_start(motion, scene.start).pos[:, -1, 0]  # the left hand at the last step
        torch.testing.assert_close(got, left.expand_as(got), atol=1e-5, rtol=0)


def test_the_ddim_advance_clips_x0_hat_at_the_samplers_bounds_not_the_schedules():
    """A zero score leaves x0_hat = x_t / sqrt(ab_t): the last level returns it clipped, at the sampler's
    per-channel bounds where it has them (1.5 on positions, 1.0 on rot6d and grippers), else at the
    schedule's 1.0 everywhere, by hand."""
    from bisail.core.motion import POSITION_CHANNELS, position_bound

    schedule = NoiseSchedule()  # clip_sample on, at 1.0
    x = torch.full((2, 16, 20), 3.0)

    def zero(x, t):
        return torch.zeros_like(x)

    assert LevelSampler(schedule, zero, moves=1).sample_step(x, 9).abs().max() == pytest.approx(1.0)
    wide = LevelSampler(schedule, zero, moves=1, clip_range=position_bound(1.5)).sample_step(x, 9)
    positions = list(POSITION_CHANNELS)
    others = [c for c in range(20) if c not in POSITION_CHANNELS]
    assert torch.allclose(wide[..., positions], torch.tensor(1.5))
    assert torch.allclose(wide[..., others], torch.tensor(1.0))
    assert positions == [0, 1, 2, 10, 11, 12]


def test_a_position_clip_that_is_not_a_positive_number_is_refused():
    for bad in (0.0, -1.0, float("nan"), True):
        with pytest.raises(ConfigError, match="position_clip"):
            ModulationConfig(position_clip=bad).validate()


def test_adapts_candidates_are_bounded_at_position_clip_and_may_leave_the_normalisers_range(bowl):
    """The search's DDIM advance clips positions at ``position_clip``: at the normaliser's 1.0 no
    candidate leaves its range; at 1.5 the search goes past it (the untrained tiny prior drifts there,
    pushed on by a goal past the range) and never past 1.5 (the last DDIM step returns the clipped
    x0_hat)."""
    _, scene, prior, _ = bowl
    far = scene.start.pos[1] + np.array([0.6, 0.0, 0.0])

    class Forward:
        coordination, needs_original = "uni_r", False

        def __call__(self, poses, original=None, softness=0.0):
            goal = torch.as_tensor(far, dtype=poses.pos.dtype)
            return -(poses.pos[:, -1, 1] - goal).norm(dim=-1)

    config = ModulationConfig(population=8, iterations=2, reward_guidance=3.0)
    reach = {}
    for clip in (1.0, 1.5):
        a = adapt(prior, None, Forward(), scene, config=config.with_(position_clip=clip), seed=1)
        reach[clip] = float(prior.normalizer.transform(a.candidates)[..., 10].max())  # the right hand's x
    assert reach[1.0] <= 1.0 + 1e-5
    assert 1.0 + 1e-3 < reach[1.5] <= 1.5 + 1e-5


class _EndHeight:
    """A reward on the right hand's last height (a plain callable): ``-2 (|z - goal| - 5 mm)+`` two-sided
    (a bowl set down, not pushed through the shelf) or ``-2 (z - goal - 5 mm)+`` one-sided (kept low)."""

    coordination, needs_original, supremum = "uncoord_bi", False, 0.0

    def __init__(self, goal: float, two_sided: bool) -> None:
        self.goal, self.two_sided = goal, two_sided

    def __call__(self, poses, original=None, softness=0.0):
        dz = poses.pos[:, -1, 1, 2] - self.goal
        return -2 * torch.clamp((dz.abs() if self.two_sided else dz) - 0.005, min=0)


def test_the_last_levels_push_stops_at_a_two_sided_costs_hinge_and_keeps_going_past_a_one_sided_ones(bowl):
    from bisail.modulation.search import Modulator, stand_still

    _, scene, prior, _ = bowl
    still = stand_still(scene.start)
    goal = float(scene.start.pos[1][2]) - 0.03  # 3 cm below the right hand's start
    config = ModulationConfig().with_(clearance=0.0, choose_clear=False)
    for two_sided in (True, False):
        mod = Modulator(prior, None, _EndHeight(goal, two_sided), scene, scene.start, config, None, still,
                        torch.Generator().manual_seed(0))  # fmt: skip
        x0 = mod.original_x.clone().requires_grad_(True)
        r = mod.score(mod.decode(x0))
        (g,) = torch.autograd.grad(r.sum(), x0)
        left = 2 * (0.03 - 0.005)
        reach = 3 * left / float((g * g).sum())  # the whole push goes three times as far as the hinge
        f = mod._landing_factor(x0.detach(), g, g, r.detach(), reach, 0.0).flatten()
        end = lambda y, mod=mod: float(mod.decode(y).pos[0, -1, 1, 2])  # noqa: E731
        if two_sided:  # past the hinge the cost climbs again: the push stops on it, 5 mm above the goal
            assert float(f[0]) == pytest.approx(1 / 3, rel=1e-3)
            assert end(x0.detach() + reach * f * g) == pytest.approx(goal + 0.005, abs=2e-4)
        else:  # anywhere past it is as good: the whole push, 4.5 cm down
            assert float(f[0]) == 1.0
            assert end(x0.detach() + reach * g) == pytest.approx(goal - 0.045, abs=5e-4)
    assert ModulationConfig().reward_step == "polyak" and method_config("fixed_step").reward_step == "fixed"


def test_the_samplers_reward_push_is_shortened_at_the_last_level_only_and_only_with_a_supremum(bowl):
    from bisail.modulation.search import Modulator, stand_still

    _, scene, prior, _ = bowl
    still = stand_still(scene.start)
    goal = float(scene.start.pos[1][2]) - 0.03
    levels = prior.schedule.timesteps(ModulationConfig().sample_steps)

    class NoSupremum(_EndHeight):
        supremum = None

    def push(reward, step: str, t: int) -> torch.Tensor:
        config = ModulationConfig().with_(clearance=0.0, choose_clear=False, reward_guidance=3.0, reward_step=step)
        mod = Modulator(prior, None, reward, scene, scene.start, config, None, still, torch.Generator().manual_seed(0))
        ab = float(prior.schedule.alphas_cumprod[t])
        x = math.sqrt(ab) * mod.original_x  # x0_hat is the original (a zero noise prediction): 3 cm above the goal
        _, grad_r = mod.guidance_grads(x, torch.zeros_like(x), t, energy=False, rewarded=True)
        assert grad_r is not None
        return grad_r

    two_sided = _EndHeight(goal, True)
    last, before = levels[-1], levels[-2]
    shortened, whole = push(two_sided, "polyak", last), push(two_sided, "fixed", last)
    ratio = shortened.norm() / whole.norm()
    assert 0 < ratio < 1  # lambda = 3 pushes past the hinge: shortened
    torch.testing.assert_close(shortened, ratio * whole)  # the same direction, a shorter step
    torch.testing.assert_close(push(two_sided, "polyak", before), push(two_sided, "fixed", before))  # not last
    torch.testing.assert_close(push(NoSupremum(goal, True), "polyak", last), whole)  # no supremum: not capped
    torch.testing.assert_close(push(_EndHeight(goal, False), "polyak", last), whole)  # one-sided: the whole push
