"""The noise schedule shared by the motion prior and the task policy (DESIGN.md, "Noise schedule").

DDPM with 100 training steps, the ``squaredcos_cap_v2`` betas (Nichol & Dhariwal 2021), epsilon
prediction; sampling with 10 DDIM steps (eta 0, "leading" spacing, final alpha 1), as diffusers'
``DDPMScheduler`` / ``DDIMScheduler`` define them (tested against diffusers to 1e-6). Written here
rather than wrapped so the modulation can run truncated chains ("noise to level mu, denoise mu
levels"), get Tweedie estimates and scores, all batched and differentiable.

Tensors: motions ``x (B, N, D)``; timesteps ``t (B,)`` long in ``[0, train_steps)``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

import torch

from bisail.core.errors import ConfigError

EpsFn = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]  # (x_t (B,N,D), t (B,)) -> eps (B,N,D)
Bound = float | torch.Tensor  # a clip range: one for every channel, or one per channel (D,)


@dataclass(frozen=True)
class ScheduleConfig:
    train_steps: int = 100
    beta_schedule: str = "squaredcos_cap_v2"
    prediction: str = "epsilon"
    sample_steps: int = 10
    clip_sample: bool = True  # clip x0_hat to [-clip_range, clip_range] in DDIM steps (diffusers' default)
    clip_range: float = 1.0

    def validate(self) -> ScheduleConfig:
        if self.beta_schedule != "squaredcos_cap_v2" or self.prediction != "epsilon":
            raise ConfigError("schedule: only squaredcos_cap_v2 betas with epsilon prediction are supported")
        if not 1 <= self.sample_steps <= self.train_steps:
            raise ConfigError(f"schedule: sample_steps {self.sample_steps} must be in [1, {self.train_steps}]")
        return self


class NoiseSchedule:
    """DDPM forward process and DDIM reverse steps on one set of betas."""

    def __init__(self, config: ScheduleConfig | None = None) -> None:
        self.config = (config or ScheduleConfig()).validate()
        steps = self.config.train_steps

        def alpha_bar(x: float) -> float:
            return math.cos((x + 0.008) / 1.008 * math.pi / 2) ** 2

        betas = [min(1 - alpha_bar((i + 1) / steps) / alpha_bar(i / steps), 0.999) for i in range(steps)]
        self.betas = torch.tensor(betas, dtype=torch.float64)
        self.alphas_cumprod = torch.cumprod(1.0 - self.betas, dim=0)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self.config)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> NoiseSchedule:
        try:
            return cls(ScheduleConfig(**data))
        except TypeError as exc:
            raise ConfigError(f"schedule: {exc}") from None

    def __eq__(self, other: object) -> bool:
        return isinstance(other, NoiseSchedule) and self.config == other.config

    def __hash__(self) -> int:
        return hash(self.config)

    # -- per-timestep quantities, broadcast to x -------------------------------------------------

    def _ab(self, t: torch.Tensor, like: torch.Tensor) -> torch.Tensor:
        ab = self.alphas_cumprod.to(like.device)[t.long()].to(like.dtype)
        return ab.reshape(-1, *([1] * (like.ndim - 1)))

    def add_noise(self, x0: torch.Tensor, noise: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        """Forward process ``x_t = sqrt(ab_t) x0 + sqrt(1 - ab_t) eps``."""
        ab = self._ab(t, x0)
        return ab.sqrt() * x0 + (1 - ab).sqrt() * noise

    def x0_hat(self, x_t: torch.Tensor, eps: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        """Tweedie estimate of the clean motion (paper Eq. 13)."""
        ab = self._ab(t, x_t)
        return (x_t - (1 - ab).sqrt() * eps) / ab.sqrt()

    def score(self, eps: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        """Score ``grad log p_t(x_t) = -eps / sqrt(1 - ab_t)``."""
        return -eps / (1 - self._ab(t, eps)).sqrt()

    # -- DDIM ---------------------------------------------------------------------------------

    def timesteps(self, steps: int | None = None) -> list[int]:
        """DDIM timesteps, noisiest first ("leading" spacing: 90, 80, ..., 0 for 10 of 100)."""
        steps = steps or self.config.sample_steps
        ratio = self.config.train_steps // steps
        return [i * ratio for i in reversed(range(steps))]

    def ddim_step(
        self, x_t: torch.Tensor, eps: torch.Tensor, t: int, t_prev: int, clip_range: Bound | None = None
    ) -> torch.Tensor:
        """One deterministic DDIM step from timestep ``t`` to ``t_prev`` (-1: the clean end); the whole
        batch is at ``t``, so the coefficients are plain numbers (this is the sampler's hot loop).
        ``clip_range`` (a number, or one per channel ``(D,)``) overrides the configuration's where
        ``clip_sample`` is on."""
        ab = float(self.alphas_cumprod[t])
        ab_prev = float(self.alphas_cumprod[t_prev]) if t_prev >= 0 else 1.0
        x0 = (x_t - math.sqrt(1 - ab) * eps) / math.sqrt(ab)
        if self.config.clip_sample:  # as diffusers: clip x0_hat, keep the model's eps for the direction
            bound = torch.as_tensor(self.config.clip_range if clip_range is None else clip_range).to(x0)
            x0 = x0.clamp(-bound, bound)
        return math.sqrt(ab_prev) * x0 + math.sqrt(1 - ab_prev) * eps

    def sample(
        self, eps_fn: EpsFn, x: torch.Tensor, steps: int | None = None, start: int = 0, clip_range: Bound | None = None
    ) -> torch.Tensor:
        """Run the DDIM chain from level ``start`` (0: pure noise at the noisiest timestep) to the end.

        ``x (B, N, D)`` is the state at ``timesteps(steps)[start]``; returns the clean motion.
        ``clip_range``: as ``ddim_step``'s.
        """
        ts = self.timesteps(steps)
        for k in range(start, len(ts)):
            t, t_prev = ts[k], ts[k + 1] if k + 1 < len(ts) else -1
            eps = eps_fn(x, torch.full((x.shape[0],), t, dtype=torch.long, device=x.device))
            x = self.ddim_step(x, eps, t, t_prev, clip_range)
        return x

    def noise_to_level(
        self, x0: torch.Tensor, level: int, generator: torch.Generator | None = None, steps: int | None = None
    ) -> torch.Tensor:
        """Forward-diffuse clean motions to DDIM level ``level`` (its timestep), for truncated chains."""
        t = self.timesteps(steps)[level]
        noise = torch.randn(x0.shape, generator=generator, dtype=x0.dtype, device=x0.device)
        return self.add_noise(x0, noise, torch.full((x0.shape[0],), t, device=x0.device))
