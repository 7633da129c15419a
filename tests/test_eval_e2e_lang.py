"""The language-conditioned row of ``bisail bench e2e`` (YAY / LATTE style): the train / held-out split
of the variations, the dataset that pairs adapted demos with their variation's phrasings and keeps the
held-out variations out, a network whose noise prediction depends on the sentence, a tiny training run
that lowers the loss, the checkpoint's round trip, and the bench's ID / OOD columns and its
not-available row."""

import json

import numpy as np
import pytest
import torch

from bisail.core.errors import CheckpointError, ShapeError
from bisail.core.motion import HORIZON, MOTION_DIM
from bisail.diffusion.configuration_lang_policy import TEXT_DIM, LangPolicyConfig
from bisail.diffusion.lang_policy import LangPolicy
from bisail.diffusion.modeling_lang_policy import LangPolicyTransformer
from bisail.diffusion.policy import TaskPolicy
from bisail.diffusion.train import Conditioning, DenoiserTrainer, TrainConfig
from bisail.eval import bench_e2e
from bisail.eval.e2e_lang import embed_feedback, lang_conditions
from bisail.tasks import TASKS, get_task
from bisail.tasks.lang_demos import NOMINAL, generate_lang_demos, language_split, load_lang_demos, save_lang_demos
from bisail.tasks.variations import KINDS
from tinymodels import MODELS


@pytest.fixture(scope="module")
def bowl():
    return get_task("bowl_shelve")


def test_the_split_holds_out_every_third_variation_of_each_kind(bowl):
    split = language_split(bowl)
    assert split.heldout == ("right_side", "tall_bowl", "vase_in_path")  # 3rd by name of each kind
    assert set(split.train) | set(split.heldout) == set(bowl.variations) and not set(split.train) & set(split.heldout)
    assert language_split(get_task("bowl_shelve")) == split  # deterministic
    for name in TASKS:  # every task holds out one variation of each kind and trains on the others
        task = get_task(name)
        s = language_split(task)
        for kind in KINDS:
            held = [v for v in s.heldout if task.variations[v].kind == kind]
            trained = [v for v in s.train if task.variations[v].kind == kind]
            assert len(held) == 1 and len(trained) >= 2, (name, kind)


@pytest.fixture(scope="module")
def demos(bowl):
    split = language_split(bowl)
    small = type(split)(("left_side", "ladle_in_bowl"), split.heldout)  # two training variations: quick
    return generate_lang_demos(bowl, seeds=2, per_seed=2, split=small)


def test_adapted_demos_are_paired_with_their_variations_phrasings_and_held_out_ones_stay_out(bowl, demos):
    assert demos.variations == [NOMINAL, "left_side", "ladle_in_bowl"]
    seen = {demos.variation_of(i) for i in range(len(demos.motion))}
    assert seen == set(demos.variations) and not seen & set(language_split(bowl).heldout)
    for name in ("left_side", "ladle_in_bowl"):
        rows = [i for i in range(len(demos.motion)) if demos.variation_of(i) == name]
        said = [demos.text_of(i) for i in rows]
        assert set(said) == set(bowl.variations[name].feedback)  # every demonstration phrasing, nothing else
        # each kept demo once per phrasing: as many rows per phrasing, the same motions under each
        counts = {t: said.count(t) for t in set(said)}
        assert len(set(counts.values())) == 1
        first, second = (torch.stack([demos.motion[i] for i, t in zip(rows, said, strict=True) if t == p])
                         for p in bowl.variations[name].feedback[:2])  # fmt: skip
        assert torch.equal(first, second)
        # the adapted plan, not the nominal one: left_side ends 10 cm further left than the nominal demo
        scene = bowl.scene(int(demos.seeds[rows[0]]), name)
        np.testing.assert_allclose(demos.obs[rows[0]].numpy(), bowl.observation(scene), atol=1e-6)
    nominal = [i for i in range(len(demos.motion)) if demos.variation_of(i) == NOMINAL]
    assert nominal and all(demos.text_of(i) == "" for i in nominal)
    left = [i for i in range(len(demos.motion)) if demos.variation_of(i) == "left_side"]
    dy = demos.motion[left, -1, 1].mean() - demos.motion[nominal, -1, 1].mean()  # left arm's y offset at the end
    assert float(dy) == pytest.approx(0.1, abs=0.02)
    assert (demos.seeds >= 1000).all()  # never the benchmark's scenes


def test_the_dataset_round_trips_and_conditions_embed_the_phrasing(demos, tmp_path):
    back = load_lang_demos(save_lang_demos(demos, tmp_path / "lang.zarr", ["o"] * demos.obs.shape[1]))
    assert torch.equal(back.motion, demos.motion) and back.texts == demos.texts and back.split == demos.split
    assert np.array_equal(back.text, demos.text) and back.variations == demos.variations
    cond = lang_conditions(back)
    assert cond.shape == (len(demos.motion), demos.obs.shape[1] + TEXT_DIM)
    text = cond[:, demos.obs.shape[1] :]
    nominal = demos.text < 0
    assert torch.all(text[torch.as_tensor(nominal)] == 0)  # no feedback: the zero vector
    norms = text[torch.as_tensor(~nominal)].norm(dim=1)
    torch.testing.assert_close(norms, torch.ones_like(norms), atol=1e-4, rtol=0)  # MiniLM unit vectors
    k = int(np.flatnonzero(~nominal)[0])
    np.testing.assert_allclose(text[k].numpy(), embed_feedback([demos.text_of(k)])[0], atol=1e-6)


def tiny_config(obs_dim: int = 3) -> LangPolicyConfig:
    return LangPolicyConfig(obs_dim=obs_dim, width=32, layers=1, heads=2)


def test_the_noise_prediction_depends_on_the_sentence():
    torch.manual_seed(0)
    net = LangPolicyTransformer(tiny_config()).eval()
    x, t, obs = torch.randn(2, HORIZON, MOTION_DIM), torch.tensor([10, 60]), torch.randn(2, 3)
    a, b = (torch.as_tensor(e) for e in embed_feedback(["put it on the top shelf", "carry the bowl lower"]))
    eps_a = net.eps(x, t, torch.cat([obs, a.expand(2, -1)], 1))
    eps_b = net.eps(x, t, torch.cat([obs, b.expand(2, -1)], 1))
    assert eps_a.shape == (2, HORIZON, MOTION_DIM)
    assert (eps_a - eps_b).abs().max() > 1e-4
    torch.testing.assert_close(eps_a, net.eps(x, t, torch.cat([obs, a.expand(2, -1)], 1)))  # deterministic
    with pytest.raises(ShapeError, match="expected a condition"):
        net.eps(x, t, obs)  # the observation alone is not the condition


def toy_set(n: int = 64) -> tuple[torch.Tensor, torch.Tensor]:
    """Two "sentences" (orthogonal unit vectors) asking for two motions: x = +0.5 or -0.5 everywhere."""
    gen = torch.Generator().manual_seed(0)
    which = torch.arange(n) % 2
    motion = (0.5 - which.float())[:, None, None].expand(n, HORIZON, MOTION_DIM).clone()
    motion += 0.01 * torch.randn(motion.shape, generator=gen)
    text = torch.zeros(n, TEXT_DIM)
    text[which == 0, 0], text[which == 1, 1] = 1.0, 1.0
    obs = torch.randn(n, 3, generator=gen)
    return motion, torch.cat([obs, text], 1)


def test_a_tiny_run_lowers_the_loss_and_its_checkpoint_round_trips(tmp_path):
    from bisail.core.normalizer import MotionNormalizer

    motion, cond = toy_set()
    normalizer = MotionNormalizer.fit(torch.cat([motion, -motion - 0.2]))  # positions span [-0.7, 0.7]
    cfg = TrainConfig(steps=300, batch=32, lr=3e-3, warmup=20, lambda_diversity=0.0, lambda_smooth=0.0,
                      val_every=50, checkpoint_every=300, ema_decay=0.99)  # fmt: skip
    split = {"split": {"train": ["a"], "heldout": ["b"]}}
    trainer = DenoiserTrainer(motion, motion, "aloha", tmp_path / "run", tiny_config(), cfg, normalizer=normalizer,
                              conditioning=Conditioning(cond, cond, "toy"), meta=split)  # fmt: skip
    before = trainer.validate()
    trainer.fit()
    after = trainer.history[-1]["val"]
    assert after < 0.6 * before, (before, after)
    loaded = LangPolicy.load(tmp_path / "run")
    assert isinstance(loaded, TaskPolicy) and loaded.meta["split"] == split["split"] and loaded.task == "toy"
    saved = trainer.prior()
    for key, value in saved.network.state_dict().items():
        torch.testing.assert_close(loaded.network.state_dict()[key], value, rtol=0, atol=0)
    torch.testing.assert_close(loaded.obs_mean, saved.obs_mean)
    gen = lambda: torch.Generator().manual_seed(3)  # noqa: E731
    obs, text = cond[:1, :3].numpy(), cond[:1, 3:].numpy()
    a = loaded.sample(obs, generator=gen(), text=text).motion
    torch.testing.assert_close(a, saved.sample(obs, generator=gen(), text=text).motion)
    assert a.shape == (1, HORIZON, MOTION_DIM)
    with pytest.raises(ShapeError, match="embeddings"):
        loaded.condition(obs, np.zeros(5))
    with pytest.raises(CheckpointError, match=r"expected 'bisail\.task_policy'"):
        TaskPolicy.load(tmp_path / "run")  # a language policy is not read as a plain task policy
    # resuming needs the same split (meta)
    other = DenoiserTrainer(motion, motion, "aloha", tmp_path / "run", tiny_config(), cfg, normalizer=normalizer,
                            conditioning=Conditioning(cond, cond, "toy"),
                            meta={"split": {"train": ["b"], "heldout": ["a"]}})  # fmt: skip
    with pytest.raises(CheckpointError, match="another meta"):
        other.load_state()


def test_the_bench_reports_id_and_ood_apart_and_reruns_only_for_another_checkpoint(bowl, tmp_path):
    from bisail.diffusion import MotionPrior
    from bisail.modulation import ModulationConfig

    prior = MotionPrior.load(MODELS / "aloha-prior")
    policy = TaskPolicy.load(MODELS / "policies" / "bowl_shelve")
    torch.manual_seed(0)
    config = LangPolicyConfig(obs_dim=len(bowl.observation_names()), width=32, layers=1, heads=2)
    lang = LangPolicy(LangPolicyTransformer(config), config, prior.schedule, prior.normalizer,
                      policy.obs_mean, policy.obs_std, "bowl_shelve", "aloha",
                      {"split": language_split(bowl).to_dict()})  # fmt: skip
    said = tuple(bench_e2e.phrasings(bowl, ("left_side", "right_side"), 1))
    small = ModulationConfig(population=8, iterations=2)  # the bookkeeping is under test, not the search
    setup = bench_e2e.E2ESetup(bowl, prior, policy, ("dp", "lang"), said, 1, small, lang=lang)
    result = bench_e2e.run_bench(setup, tmp_path)
    row = result["rows"]["bowl_shelve/preference/lang"]
    assert row["units_id"] == 1 and row["units_ood"] == 1  # left_side trained on, right_side held out
    split_keys = {f"{m}_{s}{x}" for m in ("TSR", "IA") for s in ("id", "ood") for x in ("", "_std")}
    assert {"TSR", "TSR_std", "IA", "TA", "CS"} | split_keys <= set(row)
    assert row["TSR"] == pytest.approx((row["TSR_id"] + row["TSR_ood"]) / 2)
    assert row["IA"] == pytest.approx((row["IA_id"] + row["IA_ood"]) / 2)
    assert set(result["rows"]["bowl_shelve/preference/dp"]) == set(result["rows"]["bowl_shelve/all/dp"])
    assert "TSR_id" not in result["rows"]["bowl_shelve/preference/dp"]  # the other rows keep their keys
    assert result["unavailable"] == {}
    # another checkpoint reruns the lang row only
    lang2 = LangPolicy(LangPolicyTransformer(config), config, lang.schedule, lang.normalizer, lang.obs_mean,
                       lang.obs_std, "bowl_shelve", "aloha", dict(lang.meta))  # fmt: skip
    again = bench_e2e.E2ESetup(bowl, prior, policy, ("dp", "lang"), said, 1, small, lang=lang2)
    cached = [json.loads(p.read_text()) for p in sorted(tmp_path.rglob("*.json"))]
    assert all(again.missing(u) == ["lang"] for u in cached) and all(setup.missing(u) == [] for u in cached)


def test_the_command_marks_the_lang_row_not_available_without_a_checkpoint(tmp_path, capsys, monkeypatch):
    from bisail.cli import main
    from bisail.eval import e2e_lang

    monkeypatch.setattr(e2e_lang, "LANG_POLICIES", tmp_path / "none")
    out = tmp_path / "t4.json"
    with pytest.raises(SystemExit) as done:
        main(["bench", "e2e", "--methods", "dp,lang", "--variations", "tall_bowl", "--seeds", "1", "--work",
              str(tmp_path / "work"), "--json", str(out), "--plot", str(tmp_path / "t4.png")])  # fmt: skip
    assert done.value.code == 0
    data = json.loads(out.read_text())
    assert set(data["rows"]) == {"bowl_shelve/object/dp", "bowl_shelve/all/dp"}  # no lang row, and not a zero
    assert "bisail train lang-policy bowl_shelve" in data["unavailable"]["lang"]
    text = " ".join(capsys.readouterr().out.split())
    assert "not available" in text and "n/a" in text
