"""Online bimanual motion modulation (paper Sec. IV-C, Algorithm 1): ``adapt``.

A population of ``M`` motions from the prior is scored by the Objective's reward; ``M`` elites are
resampled from ``softmax(zeta R)``, forward-diffused ``mu`` levels and denoised those levels by the
compositional sampler on ``w_phi s_prior + w_theta s_policy - g grad c`` (``LevelSampler``); after
``K`` rounds the best motion of the last population is returned with its reward, its coordination
residual, the whole population and where the time went. Baselines swap the search (CEM, MPPI,
post-hoc ranking) or the sampler's score (``ModulationConfig``, ``METHODS``).

Everything is batched over the population: one network call per level and move for all ``M``.
Motions are normalised ``(M, 16, 20)`` inside; ``Adaptation.motion`` is in the relative Motion layout.

The reward arrives as a callable (``Reward``; reasoning builds one from an Objective with
``bisail.reasoning.rewards.objective_reward``), so modulation knows nothing of Objectives.
"""

from __future__ import annotations

import math
import time
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
import torch

from bisail.core.coordination import check_category
from bisail.core.errors import ConfigError, ObjectiveError, ShapeError
from bisail.core.motion import (
    ARM_DIM,
    HORIZON,
    MOTION_DIM,
    POSITION_CHANNELS,
    BimanualPoses,
    decode_from_start,
    encode,
    position_bound,
    valid_rotations,
)
from bisail.core.rotations import rot6d_to_matrix
from bisail.core.scene import Scene, StartState
from bisail.diffusion.prior import MotionPrior
from bisail.diffusion.schedule import NoiseSchedule
from bisail.modulation.clearance import Clearance
from bisail.modulation.config import ModulationConfig
from bisail.modulation.energies import coordination_energy, coordination_error, has_energy
from bisail.modulation.guidance import coordinated_gradient, polyak_factor, precondition, reward_weight, tilt
from bisail.modulation.sampler import LevelSampler, ScoreFn


@dataclass
class Adaptation:
    """The result of one ``adapt``: the chosen ``motion (1, 16, 20)`` (relative layout), its ``reward``
    (the Objective's) and coordination ``residual`` (the energy c), the last population ``candidates
    (M, 16, 20)`` with ``candidate_rewards (M,)`` (the search's score: the reward minus the clearance
    penalty), the best and mean reward after each round (``history``), seconds spent
    per part (``timings``: prior, policy, energy, reward, total) and batched network calls (``calls``)."""

    motion: torch.Tensor
    reward: float
    residual: float
    candidates: torch.Tensor
    candidate_rewards: torch.Tensor
    original: torch.Tensor
    initial: torch.Tensor | None = None  # the first population (M, 16, 20), relative layout: the search's start
    history: list[dict[str, float]] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)
    calls: dict[str, int] = field(default_factory=dict)

    def summary(self) -> dict[str, Any]:
        return {
            "reward": self.reward,
            "residual": self.residual,
            "history": self.history,
            "timings": self.timings,
            "calls": self.calls,
        }


class _Clock:
    """Accumulated wall time and call counts per part."""

    def __init__(self) -> None:
        self.seconds: dict[str, float] = defaultdict(float)
        self.calls: dict[str, int] = defaultdict(int)

    def run(self, part: str, fn: Callable[..., torch.Tensor], *args: Any) -> torch.Tensor:
        t0 = time.perf_counter()
        out = fn(*args)
        self.seconds[part] += time.perf_counter() - t0
        self.calls[part] += 1
        return out


class Reward(Protocol):
    """What modulation takes of an objective: ``reward(poses, original, softness) -> (B,)`` on absolute
    poses (``pos (B, N, 2, 3)``, ``rot (B, N, 2, 3, 3)``, ``grip (B, N, 2)``), higher is better,
    differentiable; ``original`` (batch 1 or B) is the unadapted motion offset terms measure from;
    ``softness`` (m) may change the gradient only, never the value. ``coordination`` is one of the six
    categories (``bisail.core.coordination``); ``needs_original`` says an offset term needs the original.
    A reward may also say its ``supremum`` (a float: an upper bound of its value), which caps the last
    level's reward push in the sampler (``ModulationConfig.reward_step``); one without it is not capped."""

    @property
    def coordination(self) -> str: ...

    @property
    def needs_original(self) -> bool: ...

    def __call__(
        self, poses: BimanualPoses, original: BimanualPoses | None = None, softness: float = 0.0
    ) -> torch.Tensor: ...


INVALID = -1e6  # the reward of a motion that cannot be executed (NaN, degenerate rotation channels)


def executable(r: torch.Tensor, x: torch.Tensor) -> torch.Tensor:
    """Scores ``r (B,)`` of normalised motions ``x (B, N, D)`` as the search ranks them: ``INVALID`` where
    a score is not finite or a motion's rotation channels are degenerate."""
    r = torch.nan_to_num(r.float(), nan=INVALID, posinf=INVALID, neginf=INVALID)
    return torch.where(valid_rotations(x), r, INVALID)


def stand_still(start: StartState) -> torch.Tensor:
    """The motion that stays at the start pose, ``(1, 16, 20)`` (relative layout)."""
    pos = torch.as_tensor(start.pos, dtype=torch.float32).expand(1, HORIZON, 2, 3)
    rot = torch.as_tensor(start.rot, dtype=torch.float32).expand(1, HORIZON, 2, 3, 3)
    grip = torch.as_tensor(start.grip, dtype=torch.float32).expand(1, HORIZON, 2)
    return encode(BimanualPoses(pos, rot, grip))


class Modulator:
    """The state one ``adapt`` shares between its parts: models, the start, scores and rewards."""

    def __init__(
        self,
        prior: MotionPrior,
        policy: Any | None,
        reward: Reward,
        scene: Scene,
        start: StartState,
        config: ModulationConfig,
        observation: np.ndarray | None,
        original: torch.Tensor | None,
        generator: torch.Generator,
    ) -> None:
        self.prior, self.policy, self.reward, self.scene, self.config = prior, policy, reward, scene, config
        self.schedule: NoiseSchedule = prior.schedule
        # the DDIM advance's |x0_hat| bound per channel: positions may leave the prior's range (config.position_clip)
        self.bound = position_bound(config.position_clip, self.schedule.config.clip_range)
        self.gen, self.clock = generator, _Clock()
        m = config.population
        self.start = start
        self.cond, self.observation = None, observation
        if policy is not None:
            if observation is None:
                raise ConfigError("adapt: a task policy needs the scene's observation")
            self.cond = policy.condition(observation).expand(m, -1)
        # A two-expert task policy (diffusion.PolicyMixture): the last broad_share of the chains compose with
        # its broad expert, the others with the nominal one; rows keep their expert over the rounds (the first
        # round's elites may come from any row of a prior first population: config.shared_first).
        self.experts: tuple[Any, ...] = tuple(getattr(policy, "experts", ()))
        if self.experts:
            assert policy is not None
            n_broad = min(m - 1, max(1, round(policy.broad_share * m)))
            self.expert_rows = ((0, m - n_broad), (m - n_broad, m))
            self.expert_conds = tuple(e.condition(observation).expand(m, -1) for e in self.experts)
        if original is None:
            original = self._policy_motion() if policy is not None else stand_still(start)
        self.original = original
        self.category = check_category(reward.coordination)
        self.supremum: float | None = getattr(reward, "supremum", None)  # None: the reward's push is not capped
        self.last_level = self.schedule.timesteps(config.sample_steps)[-1]  # its DDIM advance ends on clean motions
        # the reference: the original, except a uni category's holding arm exactly still (``hold_still``, with
        # ``hold_exact``); everything that reads "the original" below reads it (energies, hold, coordinated, the
        # residual, offset terms, the anchor, an "original" first population); ``Adaptation.original`` is as given
        reference = original
        if config.hold_other and config.hold_exact and config.hold_still and self.category in ("uni_l", "uni_r"):
            arm = 1 if self.category == "uni_l" else 0
            reference = held_still(original, arm, config.coordination_pos_tol, config.coordination_rot_tol)
        self.clearance = Clearance(scene) if config.clearance > 0 else None
        # the choice's check (``choose_clear``): the held objects' whole surface, at most 3 cm between points
        self.clear_check = Clearance(scene, dense=True) if config.choose_clear else None
        self._clearance_held: tuple[int, int, torch.Tensor] | None = None  # (timestep, calls, gradient)
        self.original_x = prior.normalizer.transform(reference)
        self.original_poses = self.decode(self.original_x)
        # Residual translations in the normaliser's units (its half-span of positions), so that
        # translation and rotation are equally stiff in the space the sampler moves in.
        span = prior.normalizer.high - prior.normalizer.low
        self.length = float(span[list(POSITION_CHANNELS)].mean() / 2)
        self.scale = prior.normalizer.transform(torch.ones(MOTION_DIM)) - prior.normalizer.transform(
            torch.zeros(MOTION_DIM)
        )

    # -- conversions ------------------------------------------------------------------------------

    def decode(self, x: torch.Tensor) -> BimanualPoses:
        """Normalised motions ``(B, 16, 20)`` -> absolute poses from the start."""
        return decode_from_start(self.prior.normalizer.inverse(x), self.start)

    def _policy_motion(self) -> torch.Tensor:
        assert self.policy is not None
        return self.policy.sample(self.observation, n=1, generator=self.gen).motion.float()

    # -- scores -----------------------------------------------------------------------------------

    def _eps(self, x: torch.Tensor, t: int, with_prior: bool, with_policy: bool) -> torch.Tensor:
        """The composed noise prediction: the weighted mean of the experts that take part (a geometric
        mixture of their densities), ``(B, N, D)``."""
        tt = torch.full((len(x),), t, dtype=torch.long)
        total, weight = torch.zeros_like(x), 0.0
        with torch.no_grad():
            policy_here = with_policy and self.policy is not None and self.config.policy_weight > 0
            # the prior's generic smoothness shapes the coarse levels; below prior_min_t the task policy alone
            # denoises the fine detail (a cut's depth, a grasp), where the prior would blur what the task needs
            prior_here = not policy_here or t >= self.config.prior_min_t
            if with_prior and self.config.prior_weight > 0 and prior_here:
                total = total + self.config.prior_weight * self.clock.run("prior", self.prior.eps, x, tt)
                weight += self.config.prior_weight
            if policy_here:
                total = total + self.config.policy_weight * self.clock.run("policy", self._policy_eps, x, tt)
                weight += self.config.policy_weight
        if weight == 0:
            raise ConfigError("modulation: no denoiser takes part (prior_weight is 0 and there is no policy)")
        return total / weight

    def _policy_eps(self, x: torch.Tensor, tt: torch.Tensor) -> torch.Tensor:
        """The task policy's noise prediction for a population (its first ``len(x)`` rows), each row from
        its own expert when the policy is a mixture."""
        if not self.experts:
            assert self.policy is not None and self.cond is not None
            return self.policy.eps(x, tt, self.cond[: len(x)])
        parts = []
        for expert, cond, (a, b) in zip(self.experts, self.expert_conds, self.expert_rows, strict=True):
            b = min(b, len(x))
            if a < b:
                parts.append(expert.eps(x[a:b], tt[a:b], cond[a:b]))
        return torch.cat(parts)

    def guidance_grads(
        self, x: torch.Tensor, eps_mix: torch.Tensor, t: int, energy: bool, rewarded: bool
    ) -> tuple[torch.Tensor | None, torch.Tensor | None]:
        """``grad_x c(x0_hat(x))`` and the category-projected ``grad_x R(x0_hat(x))`` (each ``(B, N, D)``
        or None when not asked), with ``x0_hat`` from the (detached) mixed noise prediction; one decode
        serves both."""
        t0 = time.perf_counter()
        ab = float(self.schedule.alphas_cumprod[t])
        grad_c = grad_r = None
        with torch.enable_grad():
            x0 = ((x - math.sqrt(1 - ab) * eps_mix) / math.sqrt(ab)).detach().requires_grad_(True)
            poses = self.decode(x0)
            if rewarded:
                held = self.config.clearance_every == "level" and self.clearance is not None
                r = torch.nan_to_num(self._guided(x0, poses, held))
                if held:  # the clearance's push once per level (its first move), held over the level's moves
                    g_clear = self._held_clearance(x0, poses, t)
                # a reward of step functions only (coverage) has no gradient of its own
                g = torch.zeros_like(x0)
                if r.requires_grad:
                    (g,) = torch.autograd.grad(r.sum(), x0, retain_graph=energy)
                if held:
                    g = g - g_clear
                raw = torch.nan_to_num(g)
                g = coordinated_gradient(self.category, raw, self.scale, self.config.reward_frame)
                g = precondition(g, self.config.reward_metric, self.config.metric_locality)
                weight = reward_weight(self.config.reward_guidance, 1 - ab, self.config.reward_schedule)
                if self.config.reward_step == "polyak" and self.supremum is not None and t == self.last_level:
                    # the last advance moves the clean motion by (1 - ab) w P g, and nothing after it corrects it (the
                    # level's Langevin moves, which move it less, get the advance's factor too)
                    g = g * self._landing_factor(x0.detach(), raw, g, r.detach(), (1 - ab) * weight, self.supremum)
                grad_r = tilt(g, ab, weight)
                t1 = time.perf_counter()
                self.clock.seconds["reward_grad"] += t1 - t0
                self.clock.calls["reward_grad"] += 1
                t0 = t1
            if energy:
                c = coordination_energy(self.category, poses, self.original_poses, self.config.hold_other, self.length)
                (g,) = torch.autograd.grad(c.sum(), x0)
                grad_c = g / math.sqrt(ab)
                self.clock.seconds["energy"] += time.perf_counter() - t0
                self.clock.calls["energy"] += 1
        return grad_c, grad_r

    def _guided(self, x0: torch.Tensor, poses: BimanualPoses, held: bool) -> torch.Tensor:
        """``(B,)`` the value whose gradient the sampler follows: the search's score (the reward alone when
        the clearance's push is ``held`` per level), less the anchor's term when there is one."""
        r = self.reward(poses, self.original_poses, self.config.coverage_softness) if held else self.score(poses)
        if self.config.anchor > 0:  # what the objective does not ask for stays as the task policy had it
            r = r - self.config.anchor / 2 * ((x0 - self.original_x) ** 2).sum(dim=(1, 2))
        return r

    def _landing_factor(
        self, x0: torch.Tensor, raw: torch.Tensor, push: torch.Tensor, r: torch.Tensor, reach: float, supremum: float
    ) -> torch.Tensor:
        """``(B, 1, 1)`` the factor on the last level's reward push ``push`` (the projected, preconditioned
        ``raw`` gradient at ``x0``, whose advance moves the clean motion by ``reach * push``): Polyak's
        (``guidance.polyak_factor``) in the rows where the clean motion it lands on (``x0 + reach f push``)
        scores better than the one the whole push lands on, else 1 (a tie keeps the whole push). A cost met
        at its hinge lands there (a bowl set down on its shelf, not pushed through it); one met anywhere
        past its hinge keeps the whole push (a spatula well inside its height band, not on its edge). The
        landings compared are the reward's alone: without the energy's push of the same advance and the
        advance's clip of ``x0_hat`` (both small beside it where the factor acts), scored as the search
        scores (with the clearance, held per level or not, and the anchor's term)."""
        f = polyak_factor(raw, push, r, supremum, reach)
        shorter = f < 1
        if shorter.any():
            with torch.no_grad():
                rows = torch.nonzero(shorter).flatten()
                step = reach * push[rows]
                landed = torch.cat([x0[rows] + step, x0[rows] + f[rows, None, None] * step])
                scores = executable(self._guided(landed, self.decode(landed), held=False), landed)
                whole, short = scores.split(len(rows))
                f = f.clone()
                f[rows] = torch.where(short > whole, f[rows], torch.ones_like(whole))
        return f[:, None, None]

    def _held_clearance(self, x0: torch.Tensor, poses: BimanualPoses, t: int) -> torch.Tensor:
        """``clearance * grad c_scene(x0)``, measured at a level's first call and reused for the rest of
        its ``mcmc_steps`` moves (a new level: another timestep, or as many calls as a level makes)."""
        held = self._clearance_held
        if held is None or held[0] != t or held[1] >= self.config.mcmc_steps or held[2].shape != x0.shape:
            assert self.clearance is not None
            c = self.config.clearance * self.clearance(poses)
            (g,) = torch.autograd.grad(c.sum(), x0, retain_graph=True)
            held = (t, 0, torch.nan_to_num(g))
        self._clearance_held = (held[0], held[1] + 1, held[2])
        return held[2]

    def score_fn(
        self, with_prior: bool = True, with_policy: bool = True, with_energy: bool = True, with_reward: bool = True
    ) -> ScoreFn:
        """The composed score ``(x_t, t) -> w_phi s_prior + w_theta s_policy - g grad c + lambda P grad R``."""
        needs_energy = with_energy and self.config.guidance > 0 and has_energy(self.category, self.config.hold_other)
        needs_reward = with_reward and self.config.reward_guidance > 0

        def score(x: torch.Tensor, t: int) -> torch.Tensor:
            eps = self._eps(x, t, with_prior, with_policy)
            s = self.schedule.score(eps, torch.full((len(x),), t, dtype=torch.long))
            if needs_energy or needs_reward:
                # The energy acts on the scores' 1 / sigma_t^2 scale (c / (1 - ab_t)), so one g contracts the
                # residual alike at every level (README, "Two scalings"); the reward's weight is
                # guidance.reward_weight's.
                sigma2 = 1 - float(self.schedule.alphas_cumprod[t])
                grad_c, grad_r = self.guidance_grads(x, eps, t, needs_energy, needs_reward)
                if grad_c is not None:
                    s = s - self.config.guidance / sigma2 * grad_c
                if grad_r is not None:
                    s = s + grad_r
            return s

        return score

    # -- rewards ----------------------------------------------------------------------------------

    def objective_reward(self, x: torch.Tensor) -> torch.Tensor:
        """The reward ``(B,)`` of normalised clean motions (without the clearance penalty, plain gradient)."""
        with torch.no_grad():
            return self.reward(self.decode(x), self.original_poses).float()

    def score(self, poses: BimanualPoses) -> torch.Tensor:
        """The search's score ``(B,)`` of absolute poses: the Objective's reward minus ``clearance`` times
        the scene penetration. The elites, the returned motion and the reward guidance all use it."""
        r = self.reward(poses, self.original_poses, self.config.coverage_softness)
        return r if self.clearance is None else r - self.config.clearance * self.clearance(poses)

    def rewards(self, x: torch.Tensor) -> torch.Tensor:
        """``score`` of normalised clean motions ``(B,)`` (``INVALID`` for one that cannot be executed)."""

        return self.clock.run("reward", lambda: executable(self.score(self.decode(x)), x))

    def task_likelihood(self, x: torch.Tensor, expert: int | None = None) -> torch.Tensor:
        """``(B,)`` a denoising estimate of ``log p_theta(x)`` for clean normalised motions (the prior's
        without a policy; ``expert``: that expert's of a mixture): minus the mean squared noise-prediction
        error at ``likelihood_levels`` timesteps, the same noise for every candidate (common random
        numbers) so they compare."""
        levels = self.config.likelihood_levels
        gen = torch.Generator().manual_seed(0)
        total = torch.zeros(len(x))
        with torch.no_grad():
            for t in levels:
                noise = torch.randn(x.shape[1:], generator=gen).expand_as(x)
                tt = torch.full((len(x),), t, dtype=torch.long)
                x_t = self.schedule.add_noise(x, noise, tt)
                if self.policy is not None:
                    net = self.policy if expert is None else self.experts[expert]
                    cond = self.cond if expert is None else self.expert_conds[expert]
                    assert cond is not None
                    cond = cond[: len(x)] if len(x) <= len(cond) else cond[:1].expand(len(x), -1)
                    eps = self.clock.run("policy", net.eps, x_t, tt, cond)
                else:
                    eps = self.clock.run("prior", self.prior.eps, x_t, tt)
                total -= ((eps - noise) ** 2).mean(dim=(1, 2))
        return total / max(len(levels), 1)

    def choose(self, x: torch.Tensor, r: torch.Tensor) -> int:
        """The index of the returned motion: among the candidates within ``reward_tie`` of the best
        reward (or that share of best - median, ``reward_tie_scale`` "spread"), the one the task policy
        finds most likely (``reward_tie`` 0: the argmax of the reward). With ``choose_coordinated``, only
        the candidates within the coordination tolerance take part, unless none is; with ``choose_clear``,
        of those only the ones clear of the scene (a clearance penalty of 0), unless none is. With a
        two-expert policy only one expert's chains take part (the nominal one's unless the broad ones beat
        them by ``nominal_margin``, or none of the nominal ones is left), judged by that expert's likelihood."""
        if self.config.choose_coordinated:
            ok = self.coordinated(x) & (r > INVALID / 2)
            if ok.any():
                r = torch.where(ok, r, torch.full_like(r, INVALID))
        if self.config.choose_clear and self.clear_check is not None:
            with torch.no_grad():
                clear = (self.clear_check(self.decode(x)) <= 0) & (r > INVALID / 2)
            if clear.any():
                r = torch.where(clear, r, torch.full_like(r, INVALID))
        expert = None
        if self.experts and len(r) == self.config.population:  # a mixture: the nominal expert's unless clearly worse
            (a, b), (c, d) = self.expert_rows
            nominal, broad = r[a:b].max(), r[c:d].max()
            margin = self.policy.nominal_margin if self.policy is not None else 0.0
            expert = 0 if nominal > INVALID / 2 and broad - nominal <= margin else 1
            # the chosen expert's chains only, and their likelihood under that expert (the tie-break below)
            keep = torch.zeros_like(r, dtype=torch.bool)
            keep[slice(a, b) if expert == 0 else slice(c, d)] = True
            r = torch.where(keep, r, torch.full_like(r, INVALID))
        best = int(torch.argmax(r))
        if self.config.reward_tie <= 0 or not self.config.likelihood_levels:
            return best
        window = self.config.reward_tie
        if self.config.reward_tie_scale == "spread":
            valid = r[r > INVALID / 2]
            window *= float(r[best] - valid.median()) if len(valid) else 0.0
        near = torch.nonzero(r >= r[best] - window).flatten()
        if len(near) == 1:
            return best
        return int(near[torch.argmax(self.task_likelihood(x[near], expert))])

    def coordinated(self, x: torch.Tensor) -> torch.Tensor:
        """``(B,)`` whether each normalised motion's worst-step coordination residual (planned, on the
        decoded poses) is within ``coordination_pos_tol`` m and ``coordination_rot_tol`` rad."""
        with torch.no_grad():
            pos, rot = coordination_error(self.category, self.decode(x), self.original_poses, self.config.hold_other)
        return (pos <= self.config.coordination_pos_tol) & (rot <= self.config.coordination_rot_tol)

    def hold(self, x: torch.Tensor) -> torch.Tensor:
        """``uni_l`` / ``uni_r`` with ``hold_other`` and ``hold_exact``: the population ``x`` with the arm
        that is not adapted set to the reference's channels (the original's; a holding arm still: each arm
        decodes from its own ten channels and its start, so its poses are the reference's exactly); other
        categories: ``x``."""
        if not (self.config.hold_other and self.config.hold_exact and self.category in ("uni_l", "uni_r")):
            return x
        arm = slice(ARM_DIM, 2 * ARM_DIM) if self.category == "uni_l" else slice(0, ARM_DIM)
        held = x.clone()
        held[..., arm] = self.original_x[..., arm].to(x)
        return held

    def residuals(self, x: torch.Tensor) -> torch.Tensor:
        with torch.no_grad():
            return coordination_energy(
                self.category, self.decode(x), self.original_poses, self.config.hold_other, self.length
            )


def held_still(original: torch.Tensor, arm: int, pos_tol: float, rot_tol: float) -> torch.Tensor:
    """``original (B, N, D)`` with arm ``arm`` (0 left, 1 right) exactly at its start pose at every step
    (its gripper as it was) in each row where it never leaves its start by more than ``pos_tol`` m and
    ``rot_tol`` rad: a holding arm, whose sampled motion is the policy's jitter about standing still
    (millimetres at single steps). Within the coordination tolerance the two plans are the same motion
    to the category; the still one is the one the task asked for. Other rows as they are."""
    channels = original[..., arm * ARM_DIM : (arm + 1) * ARM_DIM]
    moved = channels[..., :3].norm(dim=-1).amax(dim=-1)
    rot = rot6d_to_matrix(channels[..., 3:9])
    angle = torch.arccos(((rot.diagonal(dim1=-2, dim2=-1).sum(-1) - 1) / 2).clamp(-1.0, 1.0)).amax(dim=-1)
    holding = ((moved <= pos_tol) & (angle <= rot_tol))[:, None, None]  # (B, 1, 1)
    still = original.clone()
    still[..., arm * ARM_DIM : arm * ARM_DIM + 9] = torch.tensor([0.0, 0, 0, 1, 0, 0, 0, 1, 0]).to(original)
    return torch.where(holding, still, original)


# -- the searches -------------------------------------------------------------------------------------


def _prior_samples(mod: Modulator, n: int) -> torch.Tensor:
    noise = torch.randn((n, HORIZON, MOTION_DIM), generator=mod.gen)
    with torch.no_grad():
        return mod.schedule.sample(
            lambda x, t: mod.clock.run("prior", mod.prior.eps, x, t), noise, mod.config.sample_steps
        )


def _from_original(mod: Modulator, sampler: LevelSampler, n: int) -> torch.Tensor:
    """``n`` copies of the original motion diffused to the first round's level and denoised by the
    composition (SDEdit from what the robot does now): the search starts where the skill already does
    the task, and the reward's gradient and the mutations move it from there."""
    cfg = mod.config
    start = cfg.sample_steps - cfg.mu_at(0)
    with torch.no_grad():
        noised = mod.schedule.noise_to_level(mod.original_x.expand(n, -1, -1), start, mod.gen, cfg.sample_steps)
    return sampler.denoise(noised, start)


def _standardised(r: torch.Tensor) -> torch.Tensor:
    """Rewards standardised over the valid candidates; invalid ones get -inf (weight 0 in a softmax)."""
    valid = r > INVALID / 2
    if valid.sum() < 2:
        return torch.where(valid, torch.zeros_like(r), torch.full_like(r, -torch.inf)) if valid.any() else r * 0
    mean, std = r[valid].mean(), r[valid].std()
    return torch.where(valid, (r - mean) / (std + 1e-8), torch.full_like(r, -torch.inf))


def level_sampler(mod: Modulator) -> LevelSampler:
    """The sampler of ``mod.config.sampler``: compositional MCMC, one guided step, or the prior alone."""
    cfg = mod.config
    if cfg.sampler == "prior":
        score, moves = mod.score_fn(with_policy=False, with_energy=False, with_reward=False), 1
    else:
        score, moves = mod.score_fn(), cfg.mcmc_steps if cfg.sampler == "mcmc" else 1
    return LevelSampler(mod.schedule, score, cfg.sample_steps, moves, cfg.step_scale, mod.gen, mod.bound)


def elite_rows(
    r: torch.Tensor,
    zeta: float,
    gen: torch.Generator,
    groups: tuple[tuple[int, int], ...] | None = None,
    shared: bool = False,
) -> torch.Tensor:
    """``(M,)`` row indices of the resampled elites, drawn from ``softmax(zeta R)``; with ``groups`` (row
    ranges ``[a, b)`` covering the population, a mixture's experts) each group's rows from its own, or
    from the whole population where ``shared``."""
    picks = []
    for a, b in groups or ((0, len(r)),):
        lo, hi = (0, len(r)) if shared else (a, b)
        q = torch.softmax(zeta * _standardised(r[lo:hi]), dim=0)
        picks.append(lo + torch.multinomial(q, b - a, replacement=True, generator=gen))
    return torch.cat(picks)


class Mutation(Protocol):
    """One round of a search: the population ``x (M, 16, 20)`` (normalised) with its scores ``r (M,)``
    at round ``k`` -> the next population."""

    def mutate(self, x: torch.Tensor, r: torch.Tensor, k: int) -> torch.Tensor: ...


@dataclass
class DiffusionMutation:
    """Alg. 1 lines 4-16: resample ``M`` elites from ``softmax(zeta R)`` (per expert's rows with
    ``groups``; in round 0 after a first population of prior samples, which no expert has denoised, each
    expert's from all rows, ``config.shared_first``), forward-diffuse them to level ``steps - mu_k``,
    denoise with ``sampler``."""

    sampler: LevelSampler
    config: ModulationConfig
    gen: torch.Generator
    groups: tuple[tuple[int, int], ...] | None = None

    def mutate(self, x: torch.Tensor, r: torch.Tensor, k: int) -> torch.Tensor:
        shared = k == 0 and self.groups is not None and self.config.shared_first and self.config.first == "prior"
        elites = x[elite_rows(r, self.config.zeta, self.gen, self.groups, shared)]
        start = self.config.sample_steps - self.config.mu_at(k)
        with torch.no_grad():
            noised = self.sampler.schedule.noise_to_level(elites, start, self.gen, self.config.sample_steps)
        return self.sampler.denoise(noised, start)


@dataclass
class CEMMutation:
    """The CEM baseline: a diagonal Gaussian refitted to the top ``cem_elites`` share, sampled anew."""

    config: ModulationConfig
    gen: torch.Generator

    def mutate(self, x: torch.Tensor, r: torch.Tensor, k: int) -> torch.Tensor:
        noise = torch.randn(x.shape, generator=self.gen, dtype=x.dtype)
        top = x[torch.topk(r, max(2, round(self.config.cem_elites * len(x)))).indices]
        return top.mean(0) + top.std(0).clamp_min(self.config.mppi_sigma * 0.1) * noise


@dataclass
class MPPIMutation:
    """The MPPI baseline: the ``softmax(zeta R)``-weighted mean plus ``mppi_sigma`` noise."""

    config: ModulationConfig
    gen: torch.Generator

    def mutate(self, x: torch.Tensor, r: torch.Tensor, k: int) -> torch.Tensor:
        noise = torch.randn(x.shape, generator=self.gen, dtype=x.dtype)
        w = torch.softmax(self.config.zeta * _standardised(r), dim=0).reshape(-1, *([1] * (x.ndim - 1)))
        return (w * x).sum(0) + self.config.mppi_sigma * noise


@dataclass
class Held:
    """A mutation whose populations keep the arm a ``uni_*`` category does not adapt (``Modulator.hold``)."""

    inner: Mutation
    hold: Callable[[torch.Tensor], torch.Tensor]

    def mutate(self, x: torch.Tensor, r: torch.Tensor, k: int) -> torch.Tensor:
        return self.hold(self.inner.mutate(x, r, k))


def mutation_for(mod: Modulator, sampler: LevelSampler) -> Mutation:
    """The mutation of ``mod.config.search`` (``diffusion``, ``cem`` or ``mppi``; ``posthoc`` has none)."""
    cfg = mod.config
    if cfg.search == "diffusion":
        inner: Mutation = DiffusionMutation(sampler, cfg, mod.gen, mod.expert_rows if mod.experts else None)
    elif cfg.search == "cem":
        inner = CEMMutation(cfg, mod.gen)
    elif cfg.search == "mppi":
        inner = MPPIMutation(cfg, mod.gen)
    else:
        raise ConfigError(f"modulation: search {cfg.search!r} has no mutation")
    return Held(inner, mod.hold)


def first_population(mod: Modulator, sampler: LevelSampler) -> torch.Tensor:
    """The search's first ``M`` motions (normalised), as ``config.first`` says: prior samples, the
    composition from noise, the original motion re-noised and denoised, or half of it and half prior."""
    cfg = mod.config
    if cfg.first == "composed" and cfg.sampler != "prior":
        noise = torch.randn((cfg.population, HORIZON, MOTION_DIM), generator=mod.gen)
        initial = LevelSampler(mod.schedule, sampler.score, cfg.sample_steps, cfg.first_moves, cfg.step_scale,
                               mod.gen, mod.bound).denoise(noise, 0)  # fmt: skip
        diverged = ~torch.isfinite(initial).flatten(1).all(dim=1)  # a too-stiff guidance (CG at g = 300)
        if diverged.any():
            initial[diverged] = _prior_samples(mod, int(diverged.sum()))
    elif cfg.first in ("original", "mixed"):
        n = cfg.population if cfg.first == "original" else cfg.population // 2
        initial = _from_original(mod, sampler, n)
        if n < cfg.population:
            initial = torch.cat([initial, _prior_samples(mod, cfg.population - n)])
    else:
        initial = _prior_samples(mod, cfg.population)
    return mod.hold(initial)


def _record(r: torch.Tensor) -> dict[str, float]:
    return {"best": float(r.max()), "mean": float(r.mean())}


def search(
    x: torch.Tensor, rewards: Callable[[torch.Tensor], torch.Tensor], mutation: Mutation, iterations: int
) -> tuple[torch.Tensor, torch.Tensor, list[dict[str, float]]]:
    """``iterations`` rounds of score-and-mutate from the population ``x``; returns the last population,
    its rewards and the best and mean reward of every population (``iterations + 1`` entries)."""
    r = rewards(x)
    history = [_record(r)]
    for k in range(iterations):
        x = mutation.mutate(x, r, k)
        r = rewards(x)
        history.append(_record(r))
    return x, r, history


def adapt(
    prior: MotionPrior,
    policy: Any | None,
    reward: Reward,
    scene: Scene,
    start: StartState | None = None,
    config: ModulationConfig | None = None,
    *,
    observation: np.ndarray | None = None,
    original: torch.Tensor | None = None,
    seed: int = 0,
) -> Adaptation:
    """Modulate a motion for ``reward`` (a ``Reward``: ``objective_reward(objective, scene)``) in ``scene``
    from ``start`` (default ``scene.start``).

    ``policy`` (a ``TaskPolicy`` or None) is conditioned on ``observation (O,)``; ``original (1, 16,
    20)`` is the unadapted motion (default: one policy sample, or standing still without a policy)
    that offset terms and the asym / uni energies refer to (a uni category's holding arm at its start
    exactly: ``ModulationConfig.hold_still``). See the module docstring.
    """
    config = (config or ModulationConfig()).validate()
    start = start or scene.start
    for name, value in (("position", start.pos), ("rotation", start.rot), ("gripper", start.grip)):
        if not np.all(np.isfinite(value)):
            raise ShapeError(f"start {name}: contains NaN or infinite values; expected a finite start pose")
    if (prior.config.horizon, prior.config.dim) != (HORIZON, MOTION_DIM):
        raise ConfigError(f"adapt: the prior models ({prior.config.horizon}, {prior.config.dim}) motions, not (16, 20)")
    if policy is not None:
        policy.check_composable(prior)
    elif config.prior_weight == 0:
        raise ConfigError("modulation: prior_weight 0 needs a task policy (no denoiser would take part)")
    if config.sample_steps > prior.schedule.config.train_steps:
        raise ConfigError(f"modulation: sample_steps {config.sample_steps} exceeds the schedule's "
                          f"{prior.schedule.config.train_steps} training steps")  # fmt: skip
    check_category(reward.coordination)
    if original is not None:
        original = original.float()
        if original.shape != (1, HORIZON, MOTION_DIM) or not torch.isfinite(original).all():
            raise ShapeError(f"original motion: expected a finite (1, 16, 20), got {tuple(original.shape)}")
    if reward.needs_original and original is None and policy is None:
        raise ObjectiveError("objective: offset terms need the original motion (pass original= or a policy)")
    t_start = time.perf_counter()
    mod = Modulator(prior, policy, reward, scene, start, config, observation, original,
                    torch.Generator().manual_seed(seed))  # fmt: skip
    if config.search == "posthoc":  # one population, as many prior samples as the search scores in all its rounds
        x = initial = mod.hold(_prior_samples(mod, config.population * (config.iterations + 1)))
        r = mod.rewards(x)
        history = [_record(r)]
    else:
        sampler = level_sampler(mod)
        initial = first_population(mod, sampler)
        x, r, history = search(initial, mod.rewards, mutation_for(mod, sampler), config.iterations)
    best = mod.choose(x, r)
    residual = float(mod.residuals(x[best : best + 1])[0])
    motions = prior.normalizer.inverse(x).detach()
    timings = {k: float(v) for k, v in mod.clock.seconds.items()}
    timings["total"] = time.perf_counter() - t_start
    return Adaptation(
        motion=motions[best : best + 1],
        reward=float(mod.objective_reward(x[best : best + 1])[0]) if r[best] > INVALID / 2 else float(r[best]),
        residual=residual,
        candidates=motions,
        candidate_rewards=r.detach(),
        original=mod.original,
        initial=prior.normalizer.inverse(initial).detach(),
        history=history,
        timings=timings,
        calls={k: v for k, v in mod.clock.calls.items() if k in ("prior", "policy")},
    )
