"""The task policy: it learns p(motion | observation), round-trips, and refuses a foreign prior."""

import pytest
import torch

from bisail.core import CheckpointError
from bisail.core.normalizer import MotionNormalizer
from bisail.diffusion import BMPConfig, MotionPrior, NoiseSchedule
from bisail.diffusion.configuration_policy import PolicyConfig
from bisail.diffusion.policy import TaskPolicy
from bisail.diffusion.train import Conditioning, DenoiserTrainer, TrainConfig
from tinymodels import MODELS


def _conditional(n: int, seed: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Motions whose both arms end at the displacement the observation names (x, y in +-0.15 m),
    along a straight line; identity rotations, open grippers."""
    g = torch.Generator().manual_seed(seed)
    goal = (torch.rand(n, 2, generator=g) - 0.5) * 0.3
    s = torch.linspace(0, 1, 16)[None, :, None]
    x = torch.zeros(n, 16, 20)
    for arm in (0, 10):
        x[..., arm : arm + 2] = s * goal[:, None]
        x[..., arm + 3] = x[..., arm + 7] = 1.0
        x[..., arm + 9] = 1.0
    return x + 0.002 * torch.randn(x.shape, generator=g), goal


@pytest.fixture(scope="module")
def policy(tmp_path_factory):
    x, obs = _conditional(3000, 0)
    xv, obs_v = _conditional(256, 1)
    normalizer = MotionNormalizer.fit(x)
    cfg = TrainConfig(steps=500, batch=128, lr=2e-3, warmup=25, val_every=250, checkpoint_every=500,
                      lambda_diversity=0.0, lambda_smooth=0.0)  # fmt: skip
    net = PolicyConfig(obs_dim=2, width=32, layers=2, heads=2)
    out = tmp_path_factory.mktemp("policy")
    trainer = DenoiserTrainer(
        x, xv, "aloha", out, net, cfg, normalizer=normalizer, conditioning=Conditioning(obs, obs_v, "toy")
    )
    trainer.fit()
    trainer.save()
    return TaskPolicy.load(out), trainer


def test_policy_follows_its_observation(policy):
    pol, trainer = policy
    assert trainer.history[-1]["val"] < trainer.history[0]["val"]
    _, goals = _conditional(64, 2)
    end = pol.sample(goals.numpy(), generator=torch.Generator().manual_seed(0)).motion[:, -1, 0:2]
    error = (end - goals).norm(dim=-1)
    spread = (goals - goals.mean(0)).norm(dim=-1)
    assert error.median() < 0.25 * spread.median()  # it goes where it is told, not to the mean


def test_policy_round_trip_and_composability(policy, tmp_path):
    pol, _ = policy
    pol.save(tmp_path / "again")
    again = TaskPolicy.load(tmp_path / "again")
    obs = torch.tensor([[0.1, -0.05]])
    a = pol.sample(obs, n=4, generator=torch.Generator().manual_seed(3)).motion
    b = again.sample(obs, n=4, generator=torch.Generator().manual_seed(3)).motion
    assert torch.equal(a, b)
    same = MotionPrior.create(BMPConfig(width=32, layers=1, heads=2), NoiseSchedule(), pol.normalizer, "aloha")
    pol.check_composable(same)
    other = MotionPrior.create(
        BMPConfig(width=32, layers=1, heads=2), NoiseSchedule(), MotionNormalizer.fit(torch.randn(64, 16, 20)), "aloha"
    )
    with pytest.raises(CheckpointError, match="different normalisers"):
        pol.check_composable(other)
    with pytest.raises(CheckpointError, match=r"expected 'bisail\.task_policy'"):
        other.save(tmp_path / "prior")
        TaskPolicy.load(tmp_path / "prior")


@pytest.mark.parametrize(
    ("robot", "name", "folder"),
    [("aloha", "bowl_shelve", "bowl_shelve"), ("dual_panda", "plate_wiping", "dual_panda/plate_wiping")],
)
def test_a_shipped_policy_composes_with_its_robots_prior_and_does_the_task(robot, name, folder):
    import numpy as np

    from bisail.tasks import get_task

    policy = TaskPolicy.load(MODELS / "policies" / folder)
    assert policy.embodiment == robot and policy.task == name
    policy.check_composable(MotionPrior.load(MODELS / f"{robot}-prior"))
    task = get_task(name, robot)
    ok = []
    for seed in range(200, 206):  # scenes it never saw (its demos come from seeds 0-149)
        scene = task.scene(seed)
        motion = policy.sample(task.observation(scene), generator=torch.Generator().manual_seed(seed)).motion
        ok.append(task.success(task.execute(motion.float(), scene), scene).ok[0])
    assert np.mean(ok) >= 5 / 6


def test_a_policy_whose_demos_leave_the_normalisers_range_ends_where_its_scripted_skill_does(monkeypatch):
    """PotPlace's carry goes past the prior's normaliser (1.08 of it on the right hand's x): its policy's
    samples end within 1 cm of the scripted skill on scenes it never saw, as its demos do, and only because
    positions are clipped at ``POSITION_CLIP``; at the schedule's 1.0 the pot is set down 1.5 cm or more
    short in most of them (measured 1.7-2.6 cm in 5 of these 6)."""
    import numpy as np

    import bisail.diffusion.policy as policy_module
    from bisail.core.motion import decode_from_start
    from bisail.tasks import get_task

    task, policy = get_task("pot_place"), TaskPolicy.load(MODELS / "policies" / "pot_place")

    def end_errors() -> np.ndarray:
        errors = []
        for seed in range(200, 206):  # scenes it never saw (its demos come from seeds 0-149)
            scene = task.scene(seed)
            demo = decode_from_start(task.demo(scene, np.random.default_rng(0), noise=0.0), scene.start)
            got = policy.sample(task.observation(scene), n=4, generator=torch.Generator().manual_seed(seed)).motion
            end = decode_from_start(got, scene.start).pos[:, -1]
            errors.append(float((end - demo.pos[:, -1]).norm(dim=-1).amax(dim=-1).median()))
        return np.array(errors)

    assert np.all(end_errors() < 0.01)
    monkeypatch.setattr(policy_module, "POSITION_CLIP", 1.0)
    assert np.mean(end_errors() > 0.015) >= 0.5


def test_one_objective_json_adapts_on_both_robots():
    """Cross-embodiment (paper Table V, "all other components unchanged"): one Objective JSON, parsed once,
    adapts PlateWiping on ALOHA and on the dual Franka with each robot's own prior and policy, and on both the
    chosen motion scores above the unadapted one; reasoning and modulation name no robot anywhere."""
    import json
    from pathlib import Path

    from bisail.core.motion import decode_from_start
    from bisail.modulation import ModulationConfig, adapt
    from bisail.reasoning.objective import Objective
    from bisail.reasoning.rewards import objective_reward
    from bisail.session.loop import unadapted_motion
    from bisail.tasks import get_task

    text = json.dumps(get_task("plate_wiping").variations["left_half"].objective)
    objective = Objective.parse(text)
    for robot, folder in (("aloha", "plate_wiping"), ("dual_panda", "dual_panda/plate_wiping")):
        task = get_task("plate_wiping", robot)
        scene = task.scene(0, "left_half")
        prior, policy = MotionPrior.load(MODELS / f"{robot}-prior"), TaskPolicy.load(MODELS / "policies" / folder)
        original = unadapted_motion(task, scene, policy, 0)
        goal = objective_reward(objective.check(scene), scene)
        result = adapt(prior, policy, goal, scene, config=ModulationConfig(population=8, iterations=2),
                       observation=task.observation(scene), original=original, seed=0)  # fmt: skip
        base = decode_from_start(original, scene.start)
        assert result.reward > float(goal(base, base)[0]) + 1e-3, robot
    package = Path(__file__).resolve().parents[1] / "src" / "bisail"
    for stage in ("reasoning", "modulation"):
        for path in (package / stage).rglob("*.py"):
            text = path.read_text().lower()
            assert "aloha" not in text and "panda" not in text, path
