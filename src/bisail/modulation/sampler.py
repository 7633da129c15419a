"""The compositional sampler inside every truncated denoising level (paper Alg. 1, lines 8-15).

``LevelSampler.sample_step(x, level)`` takes a batch at DDIM level ``level`` to the next one: ``moves - 1``
unadjusted Langevin moves at the current noise level on an injected score, then one DDIM step on the
same score (the move that "advances to the next level"). Like Du et al. (2023)'s samplers it depends
only on the injected gradient function and a per-level step-size array, so the baselines each swap one
argument: guided sampling is ``moves=1`` on the guided score, prior-only denoising ``moves=1`` on the
prior's score, "w/o BMP noise" a score without the prior's term.

Step sizes follow the schedule: ``gamma_k = step_scale * beta_k`` with ``beta_k = 1 - ab(t_k) / ab(t_k+1)``
the effective beta of level ``k`` of the (coarse) DDIM chain.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import torch

from bisail.diffusion.schedule import Bound, NoiseSchedule

# (x_t (B, N, D), timestep) -> the composed score at x_t, (B, N, D)
ScoreFn = Callable[[torch.Tensor, int], torch.Tensor]


def level_betas(schedule: NoiseSchedule, steps: int) -> torch.Tensor:
    """Effective beta ``(steps,)`` of each level of the ``steps``-level DDIM chain."""
    ts = schedule.timesteps(steps)
    ab = schedule.alphas_cumprod
    nxt = [float(ab[t]) for t in ts[1:]] + [1.0]
    return torch.tensor([1 - float(ab[t]) / n for t, n in zip(ts, nxt, strict=True)], dtype=torch.float64)


class LevelSampler:
    """Annealed ULA plus a DDIM advance on an injected score (see the module docstring)."""

    def __init__(
        self,
        schedule: NoiseSchedule,
        score: ScoreFn,
        steps: int = 10,
        moves: int = 4,
        step_scale: float = 0.3,
        generator: torch.Generator | None = None,
        clip_range: Bound | None = None,
    ) -> None:
        self.schedule, self.score, self.moves, self.generator = schedule, score, moves, generator
        self.clip_range = clip_range  # of x0_hat in the DDIM advance, one or per channel (None: the schedule's)
        self.timesteps = schedule.timesteps(steps)
        self.step_sizes = step_scale * level_betas(schedule, steps)

    def sample_step(self, x: torch.Tensor, level: int) -> torch.Tensor:
        """``x (B, N, D)`` at ``timesteps[level]`` -> the batch at the next level (clean after the last)."""
        t = self.timesteps[level]
        t_prev = self.timesteps[level + 1] if level + 1 < len(self.timesteps) else -1
        gamma = float(self.step_sizes[level])
        for _ in range(self.moves - 1):
            noise = torch.randn(x.shape, generator=self.generator, dtype=x.dtype, device=x.device)
            x = x + gamma * self.score(x, t) + math.sqrt(2 * gamma) * noise
        eps = -math.sqrt(1 - float(self.schedule.alphas_cumprod[t])) * self.score(x, t)
        return self.schedule.ddim_step(x, eps, t, t_prev, self.clip_range)

    def denoise(self, x: torch.Tensor, start: int) -> torch.Tensor:
        """Run levels ``start .. steps - 1``: a batch at ``timesteps[start]`` -> clean motions."""
        for level in range(start, len(self.timesteps)):
            x = self.sample_step(x, level)
        return x
