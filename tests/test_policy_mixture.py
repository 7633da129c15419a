"""The two-expert task policy (``PolicyMixture``): which expert denoises which chain, elites drawn
within an expert's chains, the margin rule and the tie-break within the winning expert, and its
checkpoint folder."""

import json
from types import SimpleNamespace

import pytest
import torch

from bisail.core import CheckpointError
from bisail.core.errors import ConfigError
from bisail.diffusion.policy import PolicyMixture, TaskPolicy, load_task_policy
from bisail.modulation import ModulationConfig
from bisail.modulation.search import Modulator, elite_rows
from bisail.reasoning.objective import Objective
from bisail.reasoning.rewards import objective_reward
from bisail.tasks import get_task
from tinymodels import tiny_normalizer, tiny_policy, tiny_prior


@pytest.fixture(scope="module")
def parts():
    task = get_task("bowl_shelve")
    scene = task.scene(0, "carry_higher")
    prior = tiny_prior()

    def policy(seed: int, mean: float) -> TaskPolicy:
        torch.manual_seed(seed)
        return tiny_policy(prior, obs_mean=mean)

    mixture = PolicyMixture(policy(1, 0.0), policy(2, 0.5), broad_share=0.25)
    reward = objective_reward(Objective.parse(task.variations["carry_higher"].objective), scene)
    return task, scene, prior, mixture, reward


def test_each_chain_is_denoised_by_its_own_expert_with_its_own_observation_standardisation(parts):
    task, scene, prior, mixture, reward = parts
    obs = task.observation(scene)
    mod = Modulator(prior, mixture, reward, scene, scene.start, ModulationConfig(population=8), obs,
                    torch.zeros(1, 16, 20), torch.Generator().manual_seed(0))  # fmt: skip
    assert mod.expert_rows == ((0, 6), (6, 8))  # a quarter of 8 chains with the broad expert
    x, tt = torch.randn(8, 16, 20), torch.full((8,), 40)
    got = mod._policy_eps(x, tt)
    nominal = mixture.nominal.eps(x[:6], tt[:6], mixture.nominal.condition(obs).expand(6, -1))
    broad = mixture.broad.eps(x[6:], tt[6:], mixture.broad.condition(obs).expand(2, -1))
    assert torch.equal(got[:6], nominal) and torch.equal(got[6:], broad)
    assert not torch.allclose(got[6:], mixture.nominal.eps(x[6:], tt[6:], mixture.nominal.condition(obs).expand(2, -1)))
    assert not torch.allclose(mixture.nominal.condition(obs), mixture.broad.condition(obs))  # each standardises
    assert torch.equal(mod._policy_eps(x[:5], tt[:5]), nominal[:5])  # a smaller batch: the first rows' experts
    # the mixture's own eps (the unadapted skill's sampler) is the nominal expert's
    cond = mixture.condition(obs).expand(8, -1)
    assert torch.equal(mixture.eps(x, tt, cond), mixture.nominal.eps(x, tt, cond))


def test_elites_are_drawn_within_each_experts_chains():
    gen = torch.Generator().manual_seed(0)
    r = torch.tensor([10.0, 9.0, 8.0, 7.0, -5.0, -6.0, -7.0, -8.0])  # the first group far better
    pooled = elite_rows(r, 10.0, gen)
    assert pooled.max() < 4  # one pool: the better group takes every row
    grouped = elite_rows(r, 10.0, gen, ((0, 4), (4, 8)))
    assert (grouped[:4] < 4).all() and (grouped[4:] >= 4).all()
    assert grouped[4:].tolist().count(4) >= 3  # within its group, the best (-5) dominates at zeta 10
    # the first round from prior samples (they belong to no expert yet): every group draws from all rows
    shared = elite_rows(r, 10.0, gen, ((0, 4), (4, 8)), shared=True)
    assert shared.shape == (8,) and (shared < 4).all()
    # at zeta 100 the best row (10) takes the broad group's every draw (the next, 9, weighs e^-13 of it)
    assert elite_rows(r, 100.0, gen, ((0, 4), (4, 8)), shared=True)[4:].tolist() == [0, 0, 0, 0]


def test_only_the_first_round_from_prior_samples_pools_the_experts_elites():
    from bisail.modulation.search import DiffusionMutation

    class Recorder:  # the sampler's denoise sees the elites (noised at level 10 - mu, not at all here)
        schedule = SimpleNamespace(noise_to_level=lambda x, start, gen, steps: x)

        def denoise(self, x, start):
            return x

    x = torch.arange(8.0)[:, None, None].expand(8, 16, 20).clone()  # row i holds the value i
    r = torch.tensor([10.0, 9.0, 8.0, 7.0, -5.0, -6.0, -7.0, -8.0])
    rows = lambda cfg, k: DiffusionMutation(Recorder(), cfg, torch.Generator().manual_seed(0),  # noqa: E731
                                            ((0, 4), (4, 8))).mutate(x, r, k)[:, 0, 0]  # fmt: skip
    assert (rows(ModulationConfig(), 0)[4:] < 4).all()  # pooled: the broad rows take the better prior samples
    assert (rows(ModulationConfig(), 1)[4:] >= 4).all()  # later rounds: each expert's own chains
    assert (rows(ModulationConfig(shared_first=False), 0)[4:] >= 4).all()
    assert (rows(ModulationConfig(first="composed"), 0)[4:] >= 4).all()  # composed chains have an expert


def test_shared_first_and_hold_other_must_be_true_or_false():  # --set passes "False" as a string
    with pytest.raises(ConfigError, match="shared_first"):  # a --set shared_first=1 is refused, not truthy
        ModulationConfig(shared_first=1).validate()  # type: ignore[arg-type]
    with pytest.raises(ConfigError, match="hold_other"):
        ModulationConfig(hold_other="False").validate()  # type: ignore[arg-type]


def test_the_mixture_folder_round_trips_and_bad_specs_are_refused(parts, tmp_path):
    mixture = parts[3]
    mixture.save(tmp_path / "p")
    again = load_task_policy(tmp_path / "p")
    assert isinstance(again, PolicyMixture) and (again.broad_share, again.nominal_margin) == (0.25, 0.1)
    for mine, theirs in ((mixture.nominal, again.nominal), (mixture.broad, again.broad)):
        for (k, a), (_, b) in zip(mine.network.state_dict().items(), theirs.network.state_dict().items(), strict=True):
            assert torch.equal(a, b), k
    assert isinstance(load_task_policy(tmp_path / "p", "nominal"), TaskPolicy)
    spec = tmp_path / "p" / "mixture.json"
    for bad in ({"kind": "bisail.policy_mixture", "broad": "../elsewhere"}, {"kind": "other", "broad": "broad"},
                {"kind": "bisail.policy_mixture", "broad": "broad", "broad_share": "half"}):  # fmt: skip
        spec.write_text(json.dumps(bad))
        with pytest.raises(CheckpointError):
            load_task_policy(tmp_path / "p")
    spec.write_text(json.dumps({"kind": "bisail.policy_mixture", "broad": "broad", "broad_share": 1.0}))
    with pytest.raises(ConfigError):
        load_task_policy(tmp_path / "p")
    other = tiny_prior(tiny_normalizer(0.5))
    with pytest.raises(CheckpointError):
        mixture.check_composable(other)


def test_the_broad_chains_motion_is_returned_only_when_it_beats_the_nominal_chains_by_the_margin():
    x = torch.arange(8.0)[:, None, None].expand(8, 16, 20)
    every = lambda x: torch.ones(len(x), dtype=torch.bool)  # noqa: E731 (all within the coordination tolerance)
    config = ModulationConfig(population=8).with_(reward_tie=0.0)  # the argmax of what takes part

    def chosen(r: list[float], margin: float) -> int:
        fake = SimpleNamespace(config=config, coordinated=every, experts=(None, None), clear_check=None,
                               expert_rows=((0, 4), (4, 8)), policy=SimpleNamespace(nominal_margin=margin))  # fmt: skip
        return Modulator.choose(fake, x, torch.tensor(r))

    close = [-0.05, -0.2, -0.3, -0.4, 0.0, -0.1, -0.2, -0.3]  # the broad chains 0.05 better: within 0.1
    far = [-0.25, -0.3, -0.3, -0.4, 0.0, -0.1, -0.2, -0.3]  # 0.25 better: beyond it
    assert chosen(close, 0.1) == 0 and chosen(far, 0.1) == 4
    assert chosen(close, 0.0) == 4  # no margin: the best of all


def test_the_near_best_tie_break_stays_in_the_chosen_experts_chains_under_that_experts_likelihood():
    x = torch.arange(8.0)[:, None, None].expand(8, 16, 20)
    every = lambda x: torch.ones(len(x), dtype=torch.bool)  # noqa: E731
    asked = []

    def likelihood(rows: torch.Tensor, expert: int | None) -> torch.Tensor:
        asked.append((rows[:, 0, 0].long().tolist(), expert))
        return -rows[:, 0, 0] if expert == 0 else rows[:, 0, 0]  # the nominal expert likes low rows, the broad high

    config = ModulationConfig(population=8).with_(reward_tie=1.0, reward_tie_scale="absolute")
    fake = SimpleNamespace(config=config, coordinated=every, experts=(None, None), expert_rows=((0, 4), (4, 8)),
                           clear_check=None, policy=SimpleNamespace(nominal_margin=0.1),
                           task_likelihood=likelihood)  # fmt: skip
    far = torch.tensor([-0.5, -0.6, -2.0, -2.0, 0.0, -0.2, -0.3, -3.0])  # the broad chains 0.5 better
    assert Modulator.choose(fake, x, far) == 6 and asked[-1] == ([4, 5, 6], 1)  # rows 0, 1 are near too, but nominal
    close = torch.tensor([-0.05, -0.6, -2.0, -2.0, 0.0, -0.2, -0.3, -3.0])
    assert Modulator.choose(fake, x, close) == 0 and asked[-1] == ([0, 1], 0)
