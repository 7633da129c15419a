"""``ModulationConfig``: every constant of the search and the sampler, and the baselines as presets.

Defaults (how they were chosen is in the README, "The levers, measured"): the paper's M = 32, K = 4
and 10 sampling levels, J = 3 moves per level (the paper's 4 in the ``paper`` and ``j4`` rows); ``zeta``,
``mu``, the guidance and step-size scales from a sweep of the paper's configuration, and the reward
guidance, clearance, selection and expert weights from ``bisail bench modulation --quick --diagnose``
on BowlShelve, one lever at a time.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from typing import Any, Literal, get_args

from bisail.core.errors import ConfigError
from bisail.diffusion.policy import POSITION_CLIP
from bisail.modulation.guidance import FRAMES, METRICS, SCHEDULES

Search = Literal["diffusion", "cem", "mppi", "posthoc"]
Sampler = Literal["mcmc", "guidance", "prior"]
RewardFrame = Literal["category", "free"]
RewardSchedule = Literal["annealed", "posterior"]
RewardMetric = Literal["smooth", "euclidean"]
RewardStep = Literal["polyak", "fixed"]
First = Literal["prior", "composed", "original", "mixed"]
TieScale = Literal["absolute", "spread"]
ClearanceEvery = Literal["move", "level"]


@dataclass(frozen=True)
class ModulationConfig:
    population: int = 32  # M
    iterations: int = 4  # K
    # J: Langevin moves per level, the last one advancing to the next level. The paper's 4 (the `paper` row and
    # `j4`); 3 measured as good on BowlShelve's 20 trials (87.0 against 87.5 all three) at 411 against 566 ms
    mcmc_steps: int = 3
    sample_steps: int = 10  # DDIM levels of the shared schedule
    # |x0_hat| bound of the DDIM advance on the position channels, normalised units (rot6d and grippers keep the
    # schedule's 1.0). The shared normaliser spans the prior's data (±0.30 m of travel); the task demos the
    # policies learned go beyond it (PotPlace's carry to 1.08, its hand-made adaptations to 1.21), and the
    # schedule's 1.0 (diffusers' default) cut every such motion at the prior's range. By default the task
    # policies' own bound (diffusion.policy.POSITION_CLIP)
    position_clip: float = POSITION_CLIP
    zeta: float = 10.0  # elite softmax temperature, per unit of the reward's spread (rewards are standardised)
    mu: int = 4  # levels of the truncated chain: noise the elites to level 10 - mu, denoise mu levels
    mu_final: int | None = 1  # mu shrinks linearly to this over the rounds (coarse to fine); None: fixed mu
    search: Search = "diffusion"  # how the population mutates: truncated diffusion, CEM, MPPI, or not at all
    sampler: Sampler = "mcmc"  # inside each denoising level: compositional MCMC, guided DDIM, prior-only DDIM
    # w_phi and w_theta of s = w_phi s_prior + w_theta s_policy - g grad c + lambda P grad R: the policy carries
    # the task (where to set the bowl down) that the Objective's terms do not say
    prior_weight: float = 0.3
    policy_weight: float = 0.7
    prior_min_t: int = 0  # with a task policy, the prior takes part at timesteps >= this only (0: at every level)
    guidance: float = 0.3  # g, on the energy c / (1 - ab_t) (see search.Modulator.score_fn)
    step_scale: float = 0.3  # Langevin step gamma_k = step_scale * beta_k (the level's effective beta)
    # The reward's gradient in the sampler (the posterior of Eq. 2; modulation.guidance): lambda, its level
    # schedule, the projection on the category, the metric it moves in, and how far a push spreads there.
    reward_guidance: float = 0.3  # lambda; 0: the paper's black box (the reward only selects)
    reward_schedule: RewardSchedule = "annealed"  # lambda / sigma_t^2 at level t, or lambda ("posterior")
    reward_frame: RewardFrame = "category"  # projected on what the category lets the arms do, or "free"
    reward_metric: RewardMetric = "smooth"  # in the motion's acceleration metric (CHOMP), or "euclidean"
    metric_locality: float = 0.03  # the smooth metric's cost of the displacement itself
    # "polyak": at the last level, the reward's push shortened to the one whose linear gain reaches the reward's
    # supremum (guidance.polyak_factor; a cost's gradient keeps its size up to its hinge, so a whole push overshoots
    # it), in the rows where that lands better (search.Modulator._landing_factor); "fixed": the whole push
    reward_step: RewardStep = "polyak"
    clearance: float = 1.0  # weight of the scene penetration (m) taken off the reward, in search and guidance
    # coverage terms are step functions; > 0: their gradient in the sampler is a soft share's, cells within about
    # this many metres of the path's reach counting in part (rewards.coverage_share; the value stays the exact
    # share). Off: measured no better on PlateWiping and StirFry (the row soft_coverage) and 90 ms slower.
    coverage_softness: float = 0.0
    clearance_every: ClearanceEvery = "move"  # its gradient at every move, or once per level, held over its moves
    anchor: float = 0.0  # beta of - beta / 2 |x0_hat - original|^2 beside the reward (measured: no help at 0.05)
    # Return the likeliest motion under the task policy among those within reward_tie of the best reward, as a
    # share of the last population's spread, best - median ("spread": scale-free, measured better than an absolute
    # 0.01 where all candidates score within 0.01 of each other), or in the reward's own units ("absolute").
    reward_tie: float = 0.1
    reward_tie_scale: TieScale = "spread"
    # The category is a constraint: the returned motion is chosen among the candidates whose planned worst-step
    # coordination residual is within this tolerance (the one the CS metric checks), unless none is.
    choose_coordinated: bool = True
    # Likewise the scene: among the candidates whose planned poses are clear of it (the held objects' whole surface,
    # points at most 3 cm apart, and the grippers 3 mm off every solid), unless none is: a motion that hits the scene
    # is one the safety gate refuses, however high its reward (six tasks 56.0 -> 58.4, no unit lost; any_clearance)
    choose_clear: bool = True
    coordination_pos_tol: float = 0.01  # m
    coordination_rot_tol: float = 0.05  # rad
    likelihood_levels: tuple[int, ...] = (10, 30)  # timesteps of that denoising estimate of log p_theta
    # the first population: prior samples (the paper), the composition from noise, the original motion diffused
    # mu levels and denoised by the composition ("original"), or half of each of the last two ("mixed")
    first: First = "prior"
    first_moves: int = 1  # Langevin moves per level of that first, full chain (1: one guided DDIM step per level)
    # A two-expert policy: the first round draws every expert's elites from the whole first population when it is
    # the prior's (its samples belong to no expert yet), not each expert's from its own rows
    shared_first: bool = True
    hold_other: bool = True  # uni_l / uni_r: keep the other arm on its original motion (ours; not the paper's)
    # uni_l / uni_r with hold_other: besides its energy, every population's other arm is set to the original's
    # channels (the reference's: see hold_still; a projection on that constraint; each arm decodes from its own
    # channels), so no drift remains
    hold_exact: bool = True
    # uni_l / uni_r with hold_other and hold_exact: an other arm whose original never leaves its start by more
    # than the coordination tolerance (coordination_pos_tol / _rot_tol; a holding arm) is held exactly at its
    # start, not on the policy's jitter about it
    hold_still: bool = True
    cem_elites: float = 0.25  # CEM: share of the population refitted
    mppi_sigma: float = 0.1  # MPPI / CEM floor: std of the Gaussian mutations (normalised units)

    def validate(self) -> ModulationConfig:
        ints = ("population", "iterations", "mcmc_steps", "sample_steps", "mu", "first_moves", "prior_min_t")
        for name in ints:
            if not isinstance(getattr(self, name), int) or isinstance(getattr(self, name), bool):
                raise ConfigError(f"modulation config: {name} must be an integer, got {getattr(self, name)!r}")
        if self.mu_final is not None and not isinstance(self.mu_final, int):
            raise ConfigError(f"modulation config: mu_final must be an integer or None, got {self.mu_final!r}")
        numbers = ("zeta", "position_clip", "prior_weight", "policy_weight", "guidance", "reward_guidance",
                   "metric_locality", "anchor", "clearance", "reward_tie", "step_scale", "cem_elites", "mppi_sigma",
                   "coordination_pos_tol", "coordination_rot_tol", "coverage_softness")  # fmt: skip
        for name in numbers:
            if not isinstance(getattr(self, name), (int, float)) or isinstance(getattr(self, name), bool):
                raise ConfigError(f"modulation config: {name} must be a number, got {getattr(self, name)!r}")
        levels = self.likelihood_levels
        if not isinstance(levels, (tuple, list)) or not all(isinstance(t, int) and 0 <= t < 1000 for t in levels):
            raise ConfigError(f"modulation config: likelihood_levels must be timesteps (integers), got {levels!r}")
        checks = [
            (self.population >= 2, "population must be >= 2"),
            (self.iterations >= 0, "iterations must be >= 0"),
            (self.mcmc_steps >= 1 and self.first_moves >= 1, "mcmc_steps and first_moves must be >= 1"),
            (self.first in get_args(First), f"unknown first population {self.first!r}"),
            (self.prior_min_t >= 0, "prior_min_t must be >= 0"),
            (self.reward_tie_scale in ("absolute", "spread"), f"unknown reward_tie_scale {self.reward_tie_scale!r}"),
            (self.clearance_every in ("move", "level"), f"unknown clearance_every {self.clearance_every!r}"),
            (1 <= self.mu <= self.sample_steps, f"mu must be in [1, sample_steps={self.sample_steps}]"),
            (self.mu_final is None or 1 <= self.mu_final <= self.mu, "mu_final must be in [1, mu]"),
            (self.zeta >= 0, "zeta must be >= 0"),
            (self.position_clip > 0, "position_clip must be > 0"),
            (self.prior_weight >= 0 and self.policy_weight >= 0, "prior and policy weights must be >= 0"),
            (self.prior_weight + self.policy_weight > 0, "prior and policy weights must not both be 0"),
            (self.guidance >= 0 and self.step_scale > 0, "guidance must be >= 0 and step_scale > 0"),
            (
                min(self.reward_guidance, self.anchor, self.clearance) >= 0,
                "reward_guidance, anchor, clearance must be >= 0",
            ),
            (self.metric_locality > 0, "metric_locality must be > 0"),
            (isinstance(self.choose_coordinated, bool), "choose_coordinated must be true or false"),
            (isinstance(self.choose_clear, bool), "choose_clear must be true or false"),
            (isinstance(self.hold_exact, bool), "hold_exact must be true or false"),
            (isinstance(self.hold_still, bool), "hold_still must be true or false"),
            (isinstance(self.shared_first, bool), "shared_first must be true or false"),
            (isinstance(self.hold_other, bool), "hold_other must be true or false"),
            (
                min(self.coordination_pos_tol, self.coordination_rot_tol, self.coverage_softness) >= 0,
                "coordination_pos_tol, coordination_rot_tol and coverage_softness must be >= 0",
            ),
            (self.reward_frame in FRAMES, f"unknown reward_frame {self.reward_frame!r}"),
            (self.reward_metric in METRICS, f"unknown reward_metric {self.reward_metric!r}"),
            (self.reward_schedule in SCHEDULES, f"unknown reward_schedule {self.reward_schedule!r}"),
            (self.reward_step in get_args(RewardStep), f"unknown reward_step {self.reward_step!r}"),
            (0 < self.cem_elites <= 1 and self.mppi_sigma > 0, "cem_elites must be in (0, 1], mppi_sigma > 0"),
            (self.search in ("diffusion", "cem", "mppi", "posthoc"), f"unknown search {self.search!r}"),
            (self.sampler in ("mcmc", "guidance", "prior"), f"unknown sampler {self.sampler!r}"),
        ]
        for ok, message in checks:
            if not ok:
                raise ConfigError(f"modulation config: {message}")
        return self

    def mu_at(self, k: int) -> int:
        """Truncation depth of round ``k`` (0-based)."""
        if self.mu_final is None or self.iterations <= 1:
            return self.mu
        return round(self.mu + (self.mu_final - self.mu) * k / (self.iterations - 1))

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    def with_(self, **changes: Any) -> ModulationConfig:
        try:
            return replace(self, **changes).validate()
        except TypeError as exc:
            raise ConfigError(f"modulation config: {exc}") from None


# Paper Sec. V-D, Table III: each baseline is BMM with one piece swapped.
# The paper's BMM: the reward only selects, the first population is the prior's, equal expert weights.
PAPER = {"reward_guidance": 0.0, "clearance": 0.0, "reward_tie": 0.0, "choose_coordinated": False,
         "choose_clear": False, "prior_weight": 0.5, "policy_weight": 0.5, "mcmc_steps": 4,
         "prior_min_t": 0, "hold_still": False, "shared_first": False}  # fmt: skip
# (hold_other / hold_exact stay on in the paper row, as it was measured before; hold_still, session 39's, and
# shared_first, session 41's, are off so that the row stays what it was)
# Paper Sec. V-D, Table III: each baseline is BMM with one piece swapped; then our levers, one removed at a time.
METHODS: dict[str, dict[str, Any]] = {
    "posthoc": {"search": "posthoc"},  # rank prior samples (same network budget), no mutation, no composition
    "cem": {"search": "cem"},  # Gaussian mutations refitted to the elites instead of diffusion mutations
    "mppi": {"search": "mppi"},  # reward-weighted mean plus fixed Gaussian mutations
    "no_mcmc": {"sampler": "prior"},  # truncated denoising by the prior alone
    "cg": {"sampler": "guidance"},  # one guided step per level instead of MCMC, at BMM's g
    "cg300": {"sampler": "guidance", "guidance": 300.0},  # the paper's g values (in our energy's units)
    "cg500": {"sampler": "guidance", "guidance": 500.0},
    "no_prior_noise": {"prior_weight": 0.0, "policy_weight": 1.0},  # MCMC without the prior's score
    "paper": PAPER,  # the paper's black-box reward (selection only), as this project shipped it before
    "free_gradient": {"reward_frame": "free"},  # the reward's raw gradient, not projected on the category
    "euclidean_gradient": {"reward_metric": "euclidean"},  # the gradient step by step, not spread over the motion
    "fixed_step": {"reward_step": "fixed"},  # the reward's push at lambda's size, past its optimum or not
    "no_clearance": {"clearance": 0.0},
    "clearance_per_level": {"clearance_every": "level"},  # the clearance's gradient once per level
    "anchor": {"anchor": 0.05},  # keep what the Objective does not ask for near the policy's motion
    "reward_argmax": {"reward_tie": 0.0},  # return the argmax of the reward, not the likeliest of the near-best
    "tie_absolute": {"reward_tie": 0.01, "reward_tie_scale": "absolute"},  # near-best: within 0.01 of the best
    "composed_first": {"first": "composed"},  # the first population from the composition (10 guided levels)
    "original_first": {"first": "original"},  # the first population: the original diffused and denoised (SDEdit)
    "mixed_first": {"first": "mixed"},  # half of it so, half prior samples
    "own_first_elites": {"shared_first": False},  # two experts: the first round's elites each from its own rows
    "any_coordination": {"choose_coordinated": False},  # choose among all candidates, coordinated or not
    "any_clearance": {"choose_clear": False},  # choose among all candidates, clear of the scene or not
    "soft_coverage": {"coverage_softness": 0.01},  # coverage terms with a soft share's gradient
    "even_weights": {"prior_weight": 0.5, "policy_weight": 0.5},
    "hold_soft": {"hold_exact": False},  # uni: the other arm held by the energy alone, as before
    "hold_sampled": {"hold_still": False},  # uni: a holding arm kept on its sampled jitter, not at its start
    "j4": {"mcmc_steps": 4},  # the paper's J = 4 moves per level
    "prior_coarse": {"prior_min_t": 20},  # the prior at the coarse levels only (t >= 20), the policy alone below
    "bmm": {},
}
METHOD_TITLES = {
    "posthoc": "Post-hoc ranking",
    "cem": "BMM (w/ CEM)",
    "mppi": "BMM (w/ MPPI)",
    "no_mcmc": "BMM (w/o MCMC)",
    "cg": "BMM (w/ CG, same g)",
    "cg300": "BMM (w/ CG, g=300)",
    "cg500": "BMM (w/ CG, g=500)",
    "no_prior_noise": "BMM (w/o BMP noise)",
    "paper": "BMM (paper: reward selects only)",
    "free_gradient": "BMM (raw reward gradient)",
    "euclidean_gradient": "BMM (per-step reward gradient)",
    "fixed_step": "BMM (reward push not capped at its optimum)",
    "no_clearance": "BMM (w/o scene clearance)",
    "clearance_per_level": "BMM (clearance once per level)",
    "anchor": "BMM (w/ anchor 0.05)",
    "reward_argmax": "BMM (reward argmax)",
    "tie_absolute": "BMM (tie: 0.01 of the best)",
    "composed_first": "BMM (first population composed)",
    "original_first": "BMM (first population from the original)",
    "mixed_first": "BMM (first population half original, half prior)",
    "own_first_elites": "BMM (two experts: first elites from their own rows)",
    "any_coordination": "BMM (choice not held to the category)",
    "any_clearance": "BMM (choice not held clear of the scene)",
    "soft_coverage": "BMM (soft coverage gradient)",
    "even_weights": "BMM (w_phi = w_theta = 0.5)",
    "hold_soft": "BMM (uni: other arm by the energy alone)",
    "hold_sampled": "BMM (uni: a holding arm on its sampled jitter)",
    "j4": "BMM (J = 4 moves per level)",
    "prior_coarse": "BMM (prior at t >= 20 only)",
    "bmm": "BMM (ours)",
}


def method_config(name: str, base: ModulationConfig | None = None) -> ModulationConfig:
    """The config of a Table III row (``METHODS``), on top of ``base``."""
    if name not in METHODS:
        raise ConfigError(f"modulation: unknown method {name!r} (expected one of {', '.join(METHODS)})")
    return (base or ModulationConfig()).with_(**METHODS[name])
