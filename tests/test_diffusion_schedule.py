"""Our noise schedule against diffusers' DDPMScheduler / DDIMScheduler (an independent implementation)."""

import pytest
import torch
from diffusers import DDIMScheduler, DDPMScheduler

from bisail.diffusion.schedule import NoiseSchedule, ScheduleConfig


def _diffusers_ddim(clip: bool, clip_range: float = 1.0) -> DDIMScheduler:
    return DDIMScheduler(
        num_train_timesteps=100,
        beta_schedule="squaredcos_cap_v2",
        prediction_type="epsilon",
        clip_sample=clip,
        clip_sample_range=clip_range,
        set_alpha_to_one=True,
        steps_offset=0,
    )


def test_betas_and_forward_process_match_diffusers():
    ours = NoiseSchedule()
    ref = DDPMScheduler(num_train_timesteps=100, beta_schedule="squaredcos_cap_v2")
    torch.testing.assert_close(ours.betas.float(), ref.betas, atol=1e-6, rtol=0)
    torch.testing.assert_close(ours.alphas_cumprod.float(), ref.alphas_cumprod, atol=1e-6, rtol=0)
    gen = torch.Generator().manual_seed(0)
    x0, noise = torch.randn(8, 16, 20, generator=gen), torch.randn(8, 16, 20, generator=gen)
    t = torch.randint(0, 100, (8,), generator=gen)
    torch.testing.assert_close(ours.add_noise(x0, noise, t), ref.add_noise(x0, noise, t), atol=1e-6, rtol=0)


@pytest.mark.parametrize("clip", [False, True])
def test_ddim_steps_match_diffusers(clip):
    ours = NoiseSchedule(ScheduleConfig(clip_sample=clip))
    ref = _diffusers_ddim(clip)
    ref.set_timesteps(10)
    assert ours.timesteps() == ref.timesteps.tolist()
    gen = torch.Generator().manual_seed(1)
    x = torch.randn(4, 16, 20, generator=gen, dtype=torch.float64)
    x_ref = x.clone()
    ts = ours.timesteps()
    for k, t in enumerate(ts):
        eps = torch.randn(4, 16, 20, generator=gen, dtype=torch.float64) * 0.7
        x = ours.ddim_step(x, eps, t, ts[k + 1] if k + 1 < len(ts) else -1)
        x_ref = ref.step(eps, t, x_ref, eta=0.0).prev_sample
        torch.testing.assert_close(x, x_ref, atol=1e-6, rtol=1e-6)  # diffusers keeps alphas in float32


def test_a_wider_clip_range_per_step_matches_diffusers_clip_sample_range():
    """``ddim_step(..., clip_range=1.5)`` on a schedule configured with 1.0 is diffusers' DDIM with
    ``clip_sample_range=1.5``, and differs from the 1.0 one where x0_hat leaves [-1, 1]."""
    ours = NoiseSchedule(ScheduleConfig(clip_sample=True))
    ref = _diffusers_ddim(True, clip_range=1.5)
    ref.set_timesteps(10)
    gen = torch.Generator().manual_seed(4)
    x = 1.4 * torch.randn(4, 16, 20, generator=gen, dtype=torch.float64)
    x_ref, x_narrow = x.clone(), x.clone()
    ts = ours.timesteps()
    for k, t in enumerate(ts):
        eps = torch.randn(4, 16, 20, generator=gen, dtype=torch.float64) * 0.3
        t_prev = ts[k + 1] if k + 1 < len(ts) else -1
        x = ours.ddim_step(x, eps, t, t_prev, clip_range=1.5)
        x_narrow = ours.ddim_step(x_narrow, eps, t, t_prev)
        x_ref = ref.step(eps, t, x_ref, eta=0.0).prev_sample
        torch.testing.assert_close(x, x_ref, atol=1e-6, rtol=1e-6)
    assert x.abs().max() > 1.0 and x.abs().max() <= 1.5 and x_narrow.abs().max() <= 1.0 + 1e-12
    # one bound per channel: each channel as diffusers clips it at that channel's range
    bound = torch.linspace(0.5, 2.0, 20, dtype=torch.float64)
    gen = torch.Generator().manual_seed(5)
    x, eps = 2.5 * torch.randn(4, 16, 20, generator=gen, dtype=torch.float64), torch.randn(4, 16, 20, generator=gen)
    got = ours.ddim_step(x, eps.double(), 30, 20, clip_range=bound)
    for c in (0, 7, 19):
        ref = _diffusers_ddim(True, clip_range=float(bound[c]))
        ref.set_timesteps(10)
        want = ref.step(eps.double()[..., c], 30, x[..., c], eta=0.0).prev_sample
        torch.testing.assert_close(got[..., c], want, atol=1e-6, rtol=1e-6)


def test_x0_hat_inverts_the_forward_process_and_score_is_gaussian():
    s = NoiseSchedule()
    gen = torch.Generator().manual_seed(2)
    x0 = torch.randn(5, 16, 20, generator=gen, dtype=torch.float64)
    eps = torch.randn(5, 16, 20, generator=gen, dtype=torch.float64)
    t = torch.tensor([0, 10, 50, 90, 99])
    x_t = s.add_noise(x0, eps, t)
    torch.testing.assert_close(s.x0_hat(x_t, eps, t), x0, atol=1e-4, rtol=0)
    # For x0 = 0, x_t ~ N(0, 1 - ab): the score of that Gaussian is -x_t / (1 - ab) = -eps / sqrt(1 - ab).
    x_t0 = s.add_noise(torch.zeros_like(x0), eps, t)
    ab = s.alphas_cumprod[t].reshape(-1, 1, 1)
    torch.testing.assert_close(s.score(eps, t), -x_t0 / (1 - ab), atol=1e-5, rtol=1e-5)


def test_truncated_chain_from_level_equals_the_tail_of_the_full_chain():
    s = NoiseSchedule(ScheduleConfig(clip_sample=False))
    calls = []

    def eps_fn(x, t):
        calls.append(int(t[0]))
        return 0.1 * x

    x = torch.randn(3, 16, 20, generator=torch.Generator().manual_seed(3))
    s.sample(eps_fn, x, start=7)
    assert calls == s.timesteps()[7:] == [20, 10, 0]
    with pytest.raises(Exception, match="sample_steps"):
        NoiseSchedule(ScheduleConfig(sample_steps=0))
