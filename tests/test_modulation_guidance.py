"""Reward guidance in the sampler: the tilted product on closed-form Gaussians, the category
projection (rigid displacements keep the coordination energy at zero; orthogonal, checked by least
squares), the smooth metric (against numpy's inverse), scene clearance (against MuJoCo's contacts),
and the choice among near-best candidates."""

import math

import numpy as np
import pytest
import torch

from bisail.core.motion import decode
from bisail.diffusion import NoiseSchedule
from bisail.diffusion.schedule import ScheduleConfig
from bisail.modulation import LevelSampler, coordination_energy
from bisail.modulation.clearance import Clearance
from bisail.modulation.guidance import coordinated_gradient, precondition, reward_weight, smooth_metric, tilt
from bisail.reasoning.rewards import object_distance
from bisail.tasks.execution import decode_from_start
from bisail.tasks.scene import SceneObject


@pytest.fixture(scope="module")
def bowl():
    from bisail.tasks import get_task

    return get_task("bowl_shelve")


MEAN, VAR = torch.tensor([0.6, -0.2]), torch.tensor([0.09, 0.25])
GOAL, WIDTH = torch.tensor([-0.4, 0.5]), torch.tensor([0.2, 0.1])  # R(x) = -sum (x - GOAL)^2 / (2 WIDTH)


def _tilted_samples(
    schedule_kind: str, lam: float = 1.0, levels: int = 100, moves: int = 10, step: float = 2.0, n: int = 4000
) -> torch.Tensor:
    schedule = NoiseSchedule(ScheduleConfig(sample_steps=levels, clip_sample=False))

    def score(x: torch.Tensor, t: int) -> torch.Tensor:
        ab = float(schedule.alphas_cumprod[t])
        prior = -(x - math.sqrt(ab) * MEAN) / (ab * VAR + 1 - ab)  # N(MEAN, VAR) diffused, exactly
        x0 = (x + (1 - ab) * prior) / math.sqrt(ab)  # Tweedie
        grad_r = -(x0 - GOAL) / WIDTH
        return prior + tilt(grad_r, ab, reward_weight(lam, 1 - ab, schedule_kind))

    gen = torch.Generator().manual_seed(0)
    sampler = LevelSampler(schedule, score, levels, moves, step, gen)
    return sampler.denoise(torch.randn(n, 1, 2, generator=gen), 0)[:, 0]


def test_reward_guidance_samples_the_tilted_product_and_annealing_concentrates_it():
    precision = 1 / VAR + 1 / WIDTH  # N(MEAN, VAR) exp(R): a Gaussian with this precision
    mean, var = (MEAN / VAR + GOAL / WIDTH) / precision, 1 / precision
    posterior = _tilted_samples("posterior")
    torch.testing.assert_close(posterior.mean(0), mean, atol=0.02, rtol=0)
    torch.testing.assert_close(posterior.var(0), var, atol=0, rtol=0.12)
    # the modulation's own chain (10 levels, 4 moves, step 0.3): the temperature falls with the noise, so
    # the samples sit nearer the reward's peak than the posterior's
    annealed = _tilted_samples("annealed", lam=0.3, levels=10, moves=4, step=0.3)
    assert ((annealed.mean(0) - GOAL).abs() < (posterior.mean(0) - GOAL).abs()).all()
    assert (annealed.var(0) < var).all()


def _start(seed: int) -> tuple[torch.Tensor, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    pos = torch.randn(1, 2, 3, generator=g, dtype=torch.float64) * 0.2
    q = torch.linalg.qr(torch.randn(1, 2, 3, 3, generator=g, dtype=torch.float64))[0]
    return pos, q * torch.sign(torch.linalg.det(q))[..., None, None]


def test_the_sym_projection_is_orthogonal_and_a_projected_step_keeps_the_grasp():
    g = torch.Generator().manual_seed(1)
    grad = torch.randn(4, 16, 20, generator=g, dtype=torch.float64)
    scale = 1 + torch.rand(20, generator=g, dtype=torch.float64) * 3  # different units per channel
    out = coordinated_gradient("sym", grad, scale)
    # least squares onto {x_l = delta * scale_l, x_r = delta * scale_r} per (batch, step, axis), by numpy
    for b, n, axis in [(0, 3, 0), (2, 15, 2), (3, 8, 1)]:
        basis = np.zeros(20)
        basis[axis], basis[10 + axis] = scale[axis], scale[10 + axis]
        coef = np.linalg.lstsq(basis[:, None], grad[b, n].numpy(), rcond=None)[0]
        np.testing.assert_allclose(out[b, n, [axis, 10 + axis]].numpy(), (coef * basis)[[axis, 10 + axis]], atol=1e-12)
    assert out[..., 3:10].abs().max() == 0 and out[..., 13:20].abs().max() == 0
    # a rigid pair moved by the projected step keeps its relative pose: the sym energy stays zero
    pos, rot = _start(2)
    still = torch.zeros(1, 16, 20, dtype=torch.float64)
    still[..., [3, 7, 13, 17]] = 1.0  # identity rot6d
    step = still + 0.05 * coordinated_gradient("sym", grad[:1], torch.ones(20, dtype=torch.float64))
    moved, original = decode(step, pos, rot), decode(still, pos, rot)
    assert coordination_energy("sym", moved, original) < 1e-20
    raw = decode(still + 0.05 * grad[:1], pos, rot)
    assert coordination_energy("sym", raw, original) > 1e-3
    left_only = coordinated_gradient("uni_l", grad, scale)
    assert left_only[..., 10:].abs().max() == 0 and torch.equal(left_only[..., :10], grad[..., :10])
    assert torch.equal(coordinated_gradient("uncoord_bi", grad, scale), grad)
    assert torch.equal(coordinated_gradient("sym", grad, scale, frame="free"), grad)


def test_the_smooth_metric_is_the_inverse_acceleration_metric_with_a_unit_diagonal():
    n, locality = 16, 0.01
    d2 = np.eye(n - 1) - 2 * np.eye(n - 1, k=-1) + np.eye(n - 1, k=-2)
    inv = np.linalg.inv(d2.T @ d2 + locality * np.eye(n - 1))
    expected = inv / np.sqrt(np.outer(np.diag(inv), np.diag(inv)))
    metric = smooth_metric(n, locality)
    np.testing.assert_allclose(metric[1:, 1:].numpy(), expected, atol=1e-10)
    assert metric[0].abs().max() == 0 and metric[:, 0].abs().max() == 0
    assert torch.linalg.eigvalsh(metric[1:, 1:]).min() > 0  # a metric: the push never points downhill
    push = torch.zeros(1, n, 1, dtype=torch.float64)
    push[0, -1] = 1.0  # a push at the last step only ...
    spread = precondition(push, "smooth", locality)[0, :, 0]
    assert spread[-1] == pytest.approx(1.0) and (torch.diff(spread[5:]) > 0).all()  # ... rises smoothly into it
    assert torch.equal(precondition(push, "euclidean"), push)


def test_signed_distance_is_negative_inside_a_box_and_a_cylinder():
    box = SceneObject("b", "box", (0.1, 0.2, 0.05), np.array([1.0, 0.0, 0.5]), yaw=0.3)
    cyl = SceneObject("c", "cylinder", (0.05, 0.1), np.array([0.0, 1.0, 0.2]))
    pts = torch.tensor([[1.0, 0.0, 0.5], [1.0, 0.0, 0.53], [0.0, 1.0, 0.2], [0.0, 1.03, 0.2], [0.0, 1.2, 0.2]])
    d = torch.cat([object_distance(pts[:2], box), object_distance(pts[2:], cyl)])
    torch.testing.assert_close(d, torch.tensor([-0.05, -0.02, -0.05, -0.02, 0.15]), atol=1e-6, rtol=0)
    # outside, it is the unsigned distance the scene itself measures
    far = np.array([[1.3, 0.4, 0.7], [0.2, 1.1, 0.5]])
    np.testing.assert_allclose(object_distance(torch.as_tensor(far[:1]), box).numpy(), box.distance(far[:1]), atol=1e-9)
    np.testing.assert_allclose(object_distance(torch.as_tensor(far[1:]), cyl).numpy(), cyl.distance(far[1:]), atol=1e-9)


def test_clearance_is_zero_on_clear_motions_and_leads_out_of_the_vase_mujoco_reports(bowl):
    task = bowl
    scene = task.scene(0, "vase_in_path")
    nominal = task.demo(scene, np.random.default_rng(0), noise=0.0)
    adapted = task.adapted_demo(scene, "vase_in_path")
    ex = task.execute(torch.cat([nominal, adapted]), scene)
    touched = {(a, b) for _, kind, a, b, _ in ex.contacts[0] if kind == "environment"}
    assert any("vase" in pair for pair in touched) and not ex.contacts[1]  # MuJoCo: nominal hits the vase
    clearance = Clearance(scene)
    # its batched distances are the scene's own (numpy, unsigned) outside every solid, negative inside
    pts = np.random.default_rng(0).uniform([-0.1, -0.3, 0.0], [0.6, 0.3, 0.4], (1, 1, 500, 3))
    d = clearance._distances(torch.as_tensor(pts))[0, 0].numpy()  # (500, K)
    expected = np.stack([o.distance(pts[0, 0]) for o in clearance.static], axis=1)
    np.testing.assert_allclose(np.maximum(d, 0), expected, atol=1e-9)
    assert ((d < 0) == (expected == 0)).all()
    poses = decode_from_start(torch.cat([nominal, adapted]).double(), scene.start)
    cost = clearance(poses)
    assert cost[0] > 0.005 and cost[1] == 0
    x = nominal.double().requires_grad_(True)
    (grad,) = torch.autograd.grad(clearance(decode_from_start(x, scene.start)).sum(), x)
    after = clearance(decode_from_start((x - 0.05 * grad / grad.norm()).detach(), scene.start))
    assert after[0] < cost[0]
    # the carrot resting on its board at the start is not a collision to push out of
    from bisail.tasks import get_task

    cut = get_task("vegetable_cutting")
    s = cut.scene(0)
    assert Clearance(s)(decode_from_start(cut.demo(s, np.random.default_rng(0)).double(), s.start))[0] == 0


def _every_solid(clearance, pts):
    """The autograd distances of points ``(..., 3)`` to every static solid, ``(..., K)``."""
    k = torch.arange(len(clearance.is_box))
    return clearance._signed(pts[..., None, :].expand(*pts.shape[:-1], len(k), 3), k.expand(*pts.shape[:-1], -1))


def test_clearance_measures_only_the_touching_triples_again_and_gets_the_dense_sum_and_gradient(bowl):
    scene = bowl.scene(0, "vase_in_path")
    nominal = bowl.demo(scene, np.random.default_rng(0), noise=0.0).double()
    x = nominal + 0.02 * torch.randn((8, *nominal.shape[1:]), generator=torch.Generator().manual_seed(0))
    x = x.requires_grad_(True)
    clearance = Clearance(scene)
    poses = decode_from_start(x, scene.start)
    cost = clearance(poses)
    (grad,) = torch.autograd.grad(cost.sum(), x, retain_graph=True)
    # the dense reference: every (step, point, solid) triple with autograd, and the table top
    dense = torch.zeros(8, dtype=torch.float64)
    for arm in range(2):
        world = poses.pos[:, :, arm, None] + torch.einsum("bnij,pj->bnpi", poses.rot[:, :, arm], clearance.points[arm])
        need = clearance.skin + clearance.radii[arm]
        dense = dense + (torch.clamp(need - world[..., 2], min=0) * clearance.table[arm]).sum(dim=(1, 2))
        gap = torch.clamp(need[:, None] - _every_solid(clearance, world), min=0) * clearance.masks[arm]
        dense = dense + gap.sum(dim=(1, 2, 3))
    (dense_grad,) = torch.autograd.grad(dense.sum(), x)
    assert (dense > 0).sum() >= 4  # the perturbed motions do touch the vase
    torch.testing.assert_close(cost, dense, rtol=0, atol=1e-12)  # a missed shallow triple would show
    torch.testing.assert_close(grad, dense_grad, rtol=0, atol=1e-12)
    # the graph-free pass's written-out formulas equal the dense ones on boxes only, cylinders only and both,
    # on random points, points on the cylinder's axis and points inside
    pts = torch.as_tensor(np.random.default_rng(1).uniform([-0.1, -0.3, 0.0], [0.6, 0.3, 0.4], (2, 3, 400, 3)))
    vase = clearance.static[int(torch.nonzero(~clearance.is_box)[0])]
    up = np.array([0.0, 0.0, 0.2])
    axis = np.linspace(np.asarray(vase.pos) - up, np.asarray(vase.pos) + up, 40)
    pts = torch.cat([pts, torch.as_tensor(np.broadcast_to(axis, (2, 3, 40, 3)).copy())], dim=2)
    full = (clearance.centres, clearance.rotations, clearance.sizes, clearance.is_box)
    for keep in (clearance.is_box, ~clearance.is_box, torch.ones_like(clearance.is_box)):
        clearance.centres, clearance.rotations, clearance.sizes, clearance.is_box = (t[keep] for t in full)
        exact = _every_solid(clearance, pts)
        assert (exact < 0).any()
        torch.testing.assert_close(clearance._distances(pts), exact, rtol=0, atol=1e-12)
        clearance.centres, clearance.rotations, clearance.sizes, clearance.is_box = full


def test_broad_demonstrations_reach_every_goal_surface_and_succeed(bowl):
    rng = np.random.default_rng(0)
    goals, ok = [], []
    for seed in range(3):
        scene = bowl.scene(seed)
        plans = [bowl.broad_plan(scene, rng) for _ in range(4)]
        ex = bowl.execute(torch.cat([bowl.demo(scene, rng, noise=0.0, plan=p) for p in plans]), scene)
        top = ex.point("bowl.bottom")[:, -1, 2]
        for plan, z, good in zip(plans, top, bowl.success(ex, scene).ok, strict=True):
            goals.append(plan["goal"])
            ok.append(good)
            board = scene.keypoints[plan["goal"]][2]
            assert not good or 0 <= z - board <= 0.02  # a success sits on the board it was aimed at
    assert set(goals) == {"shelf.lower.center", "shelf.top.center"} and np.mean(ok) >= 0.75


def test_clearance_is_zero_on_every_tasks_nominal_motion_and_hand_made_adaptation():
    from bisail.tasks import TASKS, get_task

    for name in TASKS:
        task = get_task(name)
        nominal = task.scene(0)
        motion = task.demo(nominal, np.random.default_rng(0), noise=0.0)
        assert Clearance(nominal)(decode_from_start(motion.double(), nominal.start))[0] == 0, name
        for variation in task.variations:
            scene = task.scene(0, variation)
            adapted = task.adapted_demo(scene, variation)
            assert Clearance(scene)(decode_from_start(adapted.double(), scene.start))[0] == 0, (name, variation)


def test_policy_spread_is_the_norm_of_the_end_point_std(bowl):
    from types import SimpleNamespace

    from bisail.core.motion import encode
    from bisail.eval.task_eval import policy_spread
    from bisail.tasks.execution import decode_from_start as decode_poses

    sigma = torch.tensor([0.01, 0.02, 0.04])

    class Gaussian:  # ends N(start, diag(sigma^2)) per sample: the spread is |sigma| (both hands move together)
        def sample(self, obs, n, generator):
            scene = bowl.scene(0)
            still = decode_poses(torch.zeros(1, 16, 20).index_fill(2, torch.tensor([3, 7, 13, 17]), 1.0), scene.start)
            pos = still.pos.expand(n, -1, -1, -1).clone()
            pos[:, -1] += (torch.randn(n, 3, generator=generator) * sigma)[:, None]
            return SimpleNamespace(motion=encode(type(still)(pos, still.rot.expand(n, -1, -1, -1, -1),
                                                             still.grip.expand(n, -1, -1))))  # fmt: skip

    spread = policy_spread(Gaussian(), bowl, scenes=1, samples=4000)
    assert spread == pytest.approx(float(sigma.norm()), rel=0.05)
def test_dense_object_points_cover_a_held_solids_surface_to_within_half_a_cell_of_the_spacing():
    """Every point of a solid's surface lies within half a 3 cm cell's diagonal (2.1 cm, by hand) of one of
    its dense clearance points (the choice's check), for a pot-sized cylinder and a platter-sized thin box:
    a kettle 4 cm across does not pass between them (it did between the 8 cm gaps of a 6-point rim)."""
    from bisail.core.scene import SceneObject
    from bisail.modulation.clearance import POINT_SPACING, dense_object_points, object_points

    rng = np.random.default_rng(0)
    pot = SceneObject("pot", "cylinder", (0.08, 0.05), np.zeros(3))
    a, z = rng.uniform(0, 2 * np.pi, 4000), rng.uniform(-0.05, 0.05, 4000)
    r = 0.08 * np.sqrt(rng.uniform(0, 1, 4000))  # uniform over a face
    side = np.stack([0.08 * np.cos(a), 0.08 * np.sin(a), z], 1)
    faces = np.stack([r * np.cos(a), r * np.sin(a), np.sign(z) * 0.05], 1)
    platter = SceneObject("platter", "box", (0.2, 0.08, 0.004), np.zeros(3))
    u = rng.uniform(-1, 1, (4000, 3)) * [0.2, 0.08, 0.004]
    axis = rng.integers(0, 3, 4000)
    u[np.arange(4000), axis] = np.sign(rng.uniform(-1, 1, 4000)) * np.array([0.2, 0.08, 0.004])[axis]  # onto a face
    bound = np.sqrt(2) * POINT_SPACING / 2
    assert POINT_SPACING == 0.03
    for obj, surface in ((pot, np.concatenate([side, faces])), (platter, u)):
        points = dense_object_points(obj)
        assert len(object_points(obj)) < len(points)
        nearest = np.linalg.norm(surface[:, None] - points[None], axis=-1).min(axis=1)
        assert nearest.max() <= bound + 1e-9, (obj.name, nearest.max())
    old_rim = 2 * 0.08 * np.sin(np.pi / 6)  # six points on the pot's rim: 8 cm apart
    assert old_rim > 2 * bound


def test_polyak_factor_lands_a_hinge_cost_on_its_hinge_in_any_metric():
    from bisail.modulation.guidance import polyak_factor

    # R(x) = -2 max(<a, x> - 1, 0): the gradient keeps its size, -2 a, up to the hinge <a, x> = 1
    gen = torch.Generator().manual_seed(0)
    a = torch.randn(1, 4, 3, generator=gen)
    noise = torch.randn(5, 4, 3, generator=gen)
    noise = noise - (a * noise).flatten(1).sum(1)[:, None, None] * a / (a * a).sum()  # orthogonal to a
    level = torch.tensor([2.0, 3.0, 1.5, 4.0, 0.5])  # <a, x>: four past the hinge, the last one within it
    x = noise + level[:, None, None] * a / (a * a).sum()
    reward = lambda y: -2 * torch.clamp((a * y).flatten(1).sum(1) - 1, min=0)  # noqa: E731
    grad = torch.where((a * x).flatten(1).sum(1)[:, None, None] > 1, -2 * a, torch.zeros_like(x))
    metric = torch.tensor([[2.0, 0.5, 0.0], [0.5, 1.0, 0.0], [0.0, 0.0, 3.0]])  # any SPD metric on the channels
    for push in (grad, grad @ metric):
        reach = 10.0 / (grad * push).flatten(1).sum(1).clamp(min=1e-9)[:4].min()  # the whole push overshoots
        f = polyak_factor(grad, push, reward(x), 0.0, float(reach))
        landed = x + float(reach) * f[:, None, None] * push
        inner = (a * landed).flatten(1).sum(1)
        torch.testing.assert_close(inner[:4], torch.ones(4), atol=1e-5, rtol=0)  # on the hinge, not past it
        assert (f[:4] < 1).all() and float(f[4]) == 1.0  # no push where there is none to shorten
    # a push that falls short of the hinge is left as it is
    short = polyak_factor(grad[:1], grad[:1], reward(x[:1]), 0.0, 1e-6)
    assert float(short[0]) == 1.0
    # with a supremum above the reward (a coverage term's weight), what is left to gain is measured from it
    f0 = polyak_factor(grad[:1], grad[:1], reward(x[:1]), 0.0, 1.0)
    f1 = polyak_factor(grad[:1], grad[:1], reward(x[:1]), 0.5, 1.0)
    torch.testing.assert_close(f1 / f0, (0.5 - reward(x[:1])) / (0.0 - reward(x[:1])))


def test_an_objectives_supremum_is_its_coverage_weights_and_no_motion_scores_above_it(bowl):
    from bisail.core.motion import HORIZON, MOTION_DIM
    from bisail.reasoning.objective import Objective
    from bisail.reasoning.rewards import objective_reward
    from bisail.tasks import get_task

    wiping = get_task("plate_wiping")
    scene = wiping.scene(0, "left_half")
    objective = Objective.parse(wiping.variations["left_half"].objective)  # stay_in_region 2.0, coverage 2.0
    reward = objective_reward(objective, scene)
    assert reward.supremum == 2.0
    carry = bowl.scene(0, "carry_higher")
    assert objective_reward(Objective.parse(bowl.variations["carry_higher"].objective), carry).supremum == 0.0
    gen = torch.Generator().manual_seed(0)
    motions = torch.randn(64, HORIZON, MOTION_DIM, generator=gen) * 0.05
    motions[..., 3:9] = torch.tensor([1.0, 0, 0, 0, 1, 0])
    motions[..., 13:19] = torch.tensor([1.0, 0, 0, 0, 1, 0])
    poses = decode_from_start(motions, scene.start)
    assert (reward(poses) <= reward.supremum).all()
    hand = wiping.adapted_demo(scene, "left_half")
    assert float(reward(decode_from_start(hand, scene.start))[0]) <= reward.supremum
