"""The baselines of Table IV (``bisail bench e2e``), each an honest stand-in for the paper's row:

- ``idmp_motion``: IDMP-style dual-arm DMPs. A ``DualCartesianDMP`` of the maintained
  ``movement-primitives`` library (position and quaternion per arm) is fitted to the nominal motion
  (the task policy's unadapted motion). Its goal and via points come from the targets of the same
  Objective the reasoning produced (``dmp_targets``): reach / stay-in-region / offset terms move the
  goal of the point's arm (both arms under a bimanual category: they hold one object); keep-away and
  pass-above terms add a via point where the path is closest or lowest. A via point splits the motion
  into DMP segments fitted to the demo's slices, chained start to goal. The arms are coupled by the
  library's ``CouplingTermDualCartesianTrajectory`` (the relative pose of the demo, the follower
  chosen by the category) under sym / asym categories; unimanual and uncoordinated ones run uncoupled.
  Orientation, gripper and coverage terms have no DMP counterpart here and are ignored (reported).
- ``noise_search`` / ``dsrl_motion``: DSRL-style steering of the diffusion policy's *initial noise*:
  the cross-entropy method over the noise that the policy's deterministic DDIM sampler decodes, each
  candidate scored by the Objective's reward on its decoded poses, starting from the noise of the
  unadapted motion. Every scored candidate counts as one evaluation (in DSRL each is an environment
  rollout; here the reward is evaluated on the planned motion, which is cheaper and gives it the very
  reward BiSAIL uses). The policy's weights are never changed.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import torch

from bisail.core.errors import MissingDependencyError
from bisail.core.motion import BimanualPoses, decode_from_start, encode
from bisail.core.rotations import matrix_to_quaternion, quaternion_to_matrix
from bisail.core.scene import SIDE_NAMES, Scene
from bisail.reasoning.objective import NAMED_DIRECTIONS, KeepAway, Objective, Offset, PassAbove, Reach, StayInRegion
from bisail.reasoning.rewards import objective_reward, point_path

# -- IDMP-style dual-arm DMPs ---------------------------------------------------------------------------

SUBSTEPS = 10  # DMP samples per motion step (the rollout is read back at the motion's 16 steps)
FOLLOWER = {"sym": (1.0, 1.0), "asym_l": (0.0, 1.0), "asym_r": (1.0, 0.0)}  # lf: which arm adapts to the other


@dataclass(frozen=True)
class DMPConfig:
    """The DMPs' settings: ``weights`` basis functions per dimension, integration step ``int_dt`` (in
    the DMP's time, the motion lasting 1), the coupling term's spring ``k`` and scales ``c1``, ``c2``."""

    weights: int = 10
    int_dt: float = 0.002
    k: float = 1.0
    c1: float = 1.0
    c2: float = 3.0  # the library's 30 damps the coupled arms (2 sqrt(k c2)) off the demo by 4 cm; 3: 1.6 cm


@dataclass
class DMPTargets:
    """What a DMP is asked to do: ``goal (2, 3)`` position offsets of each arm at the last step,
    ``via {step: (2, 3)}`` offsets at inner steps, and the Objective's term kinds it cannot express."""

    goal: np.ndarray = field(default_factory=lambda: np.zeros((2, 3)))
    via: dict[int, np.ndarray] = field(default_factory=dict)
    ignored: list[str] = field(default_factory=list)


def _mp():
    try:
        from movement_primitives.dmp import CouplingTermDualCartesianTrajectory, DualCartesianDMP
    except ImportError:
        raise MissingDependencyError(
            "the idmp baseline needs movement-primitives and pytransform3d: pip install movement-primitives "
            "pytransform3d"
        ) from None
    return DualCartesianDMP, CouplingTermDualCartesianTrajectory


def poses_to_states(poses: BimanualPoses) -> np.ndarray:
    """One motion's poses (batch 1) -> DMP states ``(N, 14)``: ``[p_l, q_l, p_r, q_r]`` (quaternions w, x, y, z)."""
    quat = matrix_to_quaternion(poses.rot[0].double())  # (N, 2, 4)
    pos = poses.pos[0].double()
    return torch.cat([pos[:, 0], quat[:, 0], pos[:, 1], quat[:, 1]], dim=-1).numpy()


def states_to_poses(states: np.ndarray, grip: torch.Tensor) -> BimanualPoses:
    """DMP states ``(N, 14)`` and grippers ``(N, 2)`` -> poses (batch 1)."""
    y = torch.as_tensor(states, dtype=torch.float64)
    pos = torch.stack([y[:, 0:3], y[:, 7:10]], dim=1)
    rot = quaternion_to_matrix(torch.stack([y[:, 3:7], y[:, 10:14]], dim=1))
    return BimanualPoses(pos[None].float(), rot[None].float(), grip[None].float())


def dmp_rollout(
    states: np.ndarray, targets: DMPTargets, coordination: str, config: DMPConfig | None = None
) -> np.ndarray:
    """Fit dual Cartesian DMPs to the demo ``states (N, 14)`` and roll them out to ``targets``: one
    segment per stretch between via points, each fitted to its slice of the demo and started where the
    last ended. Returns the rollout at the demo's ``N`` steps ``(N, 14)``; without targets it reproduces
    the demo (up to the fit)."""
    cfg = config or DMPConfig()
    dual_dmp, coupling_cls = _mp()
    n = len(states)
    bounds = [0, *sorted(k for k in targets.via if 0 < k < n - 1), n - 1]
    out = [states[0]]
    start = states[0].copy()
    for a, b in itertools.pairwise(bounds):
        duration = (b - a) / (n - 1)
        t_demo = np.linspace(0.0, duration, b - a + 1)
        demo = states[a : b + 1]
        goal = demo[-1].copy()
        shift = targets.goal if b == n - 1 else targets.via[b]
        goal[0:3] += shift[0]
        goal[7:10] += shift[1]
        dmp = dual_dmp(execution_time=duration, dt=duration / ((b - a) * SUBSTEPS), n_weights_per_dim=cfg.weights,
                       int_dt=cfg.int_dt)  # fmt: skip
        dmp.imitate(t_demo, demo)
        dmp.configure(start_y=start, goal_y=goal)
        coupling = None
        if coordination in FOLLOWER:
            coupling = coupling_cls(np.zeros(7), FOLLOWER[coordination], cfg.int_dt, k=cfg.k, c1=cfg.c1, c2=cfg.c2,
                                    verbose=0)  # fmt: skip
            coupling.imitate(t_demo, demo)
        t, y = dmp.open_loop(coupling_term=coupling)
        index = [int(np.argmin(np.abs(t - s))) for s in t_demo[1:]]
        out.extend(y[index])
        start = y[index[-1]].copy()
    return np.asarray(out)


def _arm(point: str, scene: Scene) -> int:
    return SIDE_NAMES.index(point) if point in SIDE_NAMES else scene.held_points[point].arm


def _closest_in(box: np.ndarray, p: np.ndarray) -> np.ndarray:
    return np.clip(p, box[0], box[1])


def _target_point(name: str, p: np.ndarray, scene: Scene) -> np.ndarray:
    """Where ``p (3,)`` should go to reach ``name``: the keypoint, or the closest point of the region or
    of the object's bounding box."""
    if name in scene.keypoints:
        return np.asarray(scene.keypoints[name], dtype=np.float64)
    if name in scene.regions:
        return _closest_in(np.asarray(scene.regions[name]), p)
    return _closest_in(scene.objects[name].footprint(), p)


def _clearance_shift(name: str, p: np.ndarray, margin: float, scene: Scene) -> np.ndarray:
    """How far to move ``p (3,)`` to be ``margin`` from ``name``: up over an object whose footprint it is
    over, else straight away from the object's closest point or the keypoint."""
    if name in scene.objects:
        obj = scene.objects[name]
        box = obj.footprint()
        if np.all(p[:2] >= box[0, :2] - margin) and np.all(p[:2] <= box[1, :2] + margin):
            return np.array([0.0, 0.0, max(box[1, 2] + margin - p[2], 0.0)])
        near = _closest_in(box, p)
    else:
        near = np.asarray(scene.keypoints[name], dtype=np.float64)
    away = p - near
    d = float(np.linalg.norm(away))
    return away / max(d, 1e-9) * max(margin - d, 0.0) if d > 1e-9 else np.array([0.0, 0.0, margin])


def dmp_targets(objective: Objective, poses: BimanualPoses, scene: Scene) -> DMPTargets:
    """The goal and via-point offsets the Objective's terms ask of the nominal ``poses`` (batch 1); see
    the module docstring. Under a bimanual category an offset moves both arms (one held object)."""
    targets = DMPTargets()
    n = poses.pos.shape[1]
    both = objective.coordination in FOLLOWER  # sym / asym: the arms hold one object or follow each other

    def add(step: int, arm: int, delta: np.ndarray) -> None:
        arms = (0, 1) if both else (arm,)
        if step >= n - 1:
            slot = targets.goal
        else:
            step = int(np.clip(step, 2, n - 3))  # a segment needs a few demo steps to be fitted
            slot = targets.via.setdefault(step, np.zeros((2, 3)))
        for a in arms:
            slot[a] += delta

    for term in objective.terms:
        if not isinstance(term, Reach | StayInRegion | Offset | KeepAway | PassAbove):
            targets.ignored.append(term.kind)
            continue
        path = point_path(term.point, poses, scene)[0].double().numpy()  # (N, 3)
        arm = _arm(term.point, scene)
        if isinstance(term, Reach):
            if term.when == "any":
                dists = [np.linalg.norm(_target_point(term.target, p, scene) - p) for p in path]
                k = int(np.argmin(dists))
            else:
                k = n - 1
            gap = _target_point(term.target, path[k], scene) - path[k]
            norm = float(np.linalg.norm(gap))
            add(k, arm, gap * max(0.0, 1.0 - term.tolerance / norm) if norm > 0 else gap)
        elif isinstance(term, StayInRegion):
            box = np.asarray(scene.regions[term.region])
            add(n - 1, arm, _closest_in(box, path[-1]) - path[-1])
            if term.when == "all":
                k = int(np.argmax([np.linalg.norm(_closest_in(box, p) - p) for p in path[:-1]]))
                add(k, arm, _closest_in(box, path[k]) - path[k])
        elif isinstance(term, Offset):
            direction = _unit(term.direction)
            add(n - 1, arm, term.distance * direction)
            if term.when == "all":
                add(n // 2, arm, term.distance * direction)
        elif isinstance(term, KeepAway):
            shifts = [_clearance_shift(term.obstacle, p, term.margin, scene) for p in path]
            k = int(np.argmax([np.linalg.norm(s) for s in shifts]))
            if np.linalg.norm(shifts[k]) > 0:
                add(k, arm, shifts[k])
        else:  # PassAbove
            if term.height is not None:
                k = int(np.argmax(path[:, 2]))
                add(k, arm, np.array([0.0, 0.0, max(term.height - path[k, 2], 0.0)]))
            else:
                assert term.obstacle is not None  # a pass_above term names a height or an obstacle
                shifts = [_clearance_shift(term.obstacle, p, term.margin, scene) for p in path]
                rise = [s[2] if s[0] == 0 and s[1] == 0 else 0.0 for s in shifts]
                k = int(np.argmax(rise))
                if rise[k] > 0:
                    add(k, arm, np.array([0.0, 0.0, rise[k]]))
    return targets


def _unit(direction: str | tuple[float, float, float]) -> np.ndarray:
    v = np.asarray(NAMED_DIRECTIONS[direction] if isinstance(direction, str) else direction, dtype=np.float64)
    return v / np.linalg.norm(v)


def idmp_motion(
    original: torch.Tensor, objective: Objective, scene: Scene, config: DMPConfig | None = None
) -> tuple[torch.Tensor, DMPTargets]:
    """The IDMP-style adaptation of the nominal ``original (1, 16, 20)`` to the Objective's targets:
    the motion ``(1, 16, 20)`` (grippers as the original's) and the targets it was given."""
    poses = decode_from_start(original, scene.start)
    targets = dmp_targets(objective, poses, scene)
    rolled = dmp_rollout(poses_to_states(poses), targets, objective.coordination, config)
    motion = encode(states_to_poses(rolled, poses.grip[0]))
    return motion.float(), targets


# -- DSRL-style noise-space steering --------------------------------------------------------------------


@dataclass(frozen=True)
class NoiseSearchConfig:
    """CEM in the policy's initial-noise space: ``population`` candidates per iteration, the best
    ``elites`` refit the Gaussian (blended with the last by ``smoothing``), ``iterations`` rounds, the
    std starting at ``init_std`` and kept above ``min_std``. ``typical``: every candidate is rescaled to
    the norm a standard Gaussian draw of its size has (``sqrt(numel)``), so the policy only ever decodes
    noise like the noise it was trained on (as DSRL bounds its noise actions)."""

    population: int = 32
    elites: int = 6
    iterations: int = 8  # 256 evaluations, against BMM's 4 iterations of 32
    init_std: float = 1.0
    min_std: float = 0.05
    smoothing: float = 0.2
    typical: bool = True


@dataclass
class NoiseSearch:
    """The search's result: the best ``noise``, what it decodes to (``decoded``), its ``score``, the
    best and mean score of each iteration's population, and the ``evaluations`` (candidates scored)."""

    noise: torch.Tensor
    decoded: torch.Tensor
    score: float
    best_per_iteration: list[float]
    mean_per_iteration: list[float]
    evaluations: int


def noise_search(
    decode: Callable[[torch.Tensor], torch.Tensor],
    score: Callable[[torch.Tensor], torch.Tensor],
    init: torch.Tensor,
    config: NoiseSearchConfig | None = None,
    generator: torch.Generator | None = None,
) -> NoiseSearch:
    """CEM over noise shaped like ``init (1, ...)``, the search's first mean (its first candidate is
    ``init`` itself): ``decode (P, ...) -> (P, ...)`` turns noise into what ``score (P, ...) -> (P,)``
    rates, higher better. The best candidate ever seen is returned."""
    cfg = config or NoiseSearchConfig()
    mean, std = init.clone().float(), torch.full_like(init, cfg.init_std, dtype=torch.float32)
    best: tuple[float, torch.Tensor, torch.Tensor] | None = None
    bests, means = [], []
    for it in range(cfg.iterations):
        noise = mean + std * torch.randn((cfg.population, *init.shape[1:]), generator=generator)
        if it == 0:
            noise[0] = init[0]
        if cfg.typical:
            flat = noise.flatten(1)
            noise = (flat * (flat.shape[1] ** 0.5 / flat.norm(dim=1, keepdim=True).clamp(min=1e-9))).view_as(noise)
        decoded = decode(noise)
        s = score(decoded).detach().float()
        s = torch.where(torch.isfinite(s), s, torch.full_like(s, -torch.inf))
        top = torch.argsort(s, descending=True)[: cfg.elites]
        bests.append(float(s[top[0]]))
        means.append(float(s[torch.isfinite(s)].mean()) if torch.isfinite(s).any() else float("-inf"))
        if best is None or s[top[0]] > best[0]:
            best = (float(s[top[0]]), noise[top[0] : top[0] + 1], decoded[top[0] : top[0] + 1])
        elite = noise[top]
        mean = cfg.smoothing * mean + (1 - cfg.smoothing) * elite.mean(0, keepdim=True)
        std = (cfg.smoothing * std + (1 - cfg.smoothing) * elite.std(0, keepdim=True)).clamp(min=cfg.min_std)
    assert best is not None
    return NoiseSearch(best[1], best[2], best[0], bests, means, cfg.iterations * cfg.population)


def policy_noise(policy, seed: int) -> torch.Tensor:
    """The initial noise ``(1, 16, 20)`` from which ``unadapted_motion(task, scene, policy, seed)`` was
    decoded (``TaskPolicy.sample`` draws it first from a generator seeded so)."""
    gen = torch.Generator().manual_seed(seed)
    return torch.randn((1, policy.config.horizon, policy.config.dim), generator=gen)


def dsrl_motion(
    policy, observation: np.ndarray, original: torch.Tensor, objective: Objective, scene: Scene, seed: int,
    config: NoiseSearchConfig | None = None,
) -> tuple[torch.Tensor, NoiseSearch]:  # fmt: skip
    """Steer ``policy``'s initial noise toward the Objective's reward (offsets measured from the nominal
    ``original (1, 16, 20)``), starting from the noise of the unadapted motion of ``seed``. Returns the
    chosen motion ``(1, 16, 20)`` and the search."""
    goal = objective_reward(objective, scene)
    base = decode_from_start(original, scene.start)
    cond = policy.condition(observation)

    @torch.inference_mode()
    def decode(noise: torch.Tensor) -> torch.Tensor:
        c = cond.expand(len(noise), -1)
        x0 = policy.schedule.sample(lambda x, t: policy.eps(x, t, c), noise.to(policy.device),
                                    clip_range=policy.clip_bound())  # as TaskPolicy.sample decodes it
        return policy.normalizer.inverse(x0).float().cpu()

    @torch.inference_mode()
    def score(motion: torch.Tensor) -> torch.Tensor:
        return goal(decode_from_start(motion, scene.start), base)

    gen = torch.Generator().manual_seed(seed + 7919)  # the search's own draws, apart from the policy's noise
    result = noise_search(decode, score, policy_noise(policy, seed), config, gen)
    return result.decoded, result
