"""Every denoiser architecture keeps the Denoiser contract, trains, and round-trips through a checkpoint."""

import pytest
import torch

from bisail.core import MotionNormalizer
from bisail.diffusion import BMPConfig, MotionPrior, NoiseSchedule
from bisail.diffusion.configuration_bmp import ARCHITECTURES
from bisail.diffusion.networks import build_network


@pytest.mark.parametrize("architecture", ARCHITECTURES)
def test_contract_gradients_and_round_trip(architecture, tmp_path):
    cfg = BMPConfig(architecture=architecture, width=16, layers=1, heads=2, dropout=0.0)
    net = build_network(cfg)
    x = torch.randn(3, 16, 20)
    t = torch.tensor([0, 50, 99])
    out = net.eps(x, t)
    assert out.shape == (3, 16, 20) and torch.isfinite(out).all()
    out.pow(2).mean().backward()
    assert all(p.grad is not None for p in net.parameters() if p.requires_grad)
    # The diffusion step matters: the same input at another step gives another prediction.
    with torch.no_grad():
        assert not torch.allclose(net.eps(x, t), net.eps(x, torch.tensor([99, 0, 50])))
    prior = MotionPrior(net, cfg, NoiseSchedule(), MotionNormalizer.fit(torch.rand(10, 16, 20)), "test")
    prior.save(tmp_path / architecture)
    again = MotionPrior.load(tmp_path / architecture)
    gen = lambda: torch.Generator().manual_seed(1)  # noqa: E731
    assert torch.equal(prior.sample(4, generator=gen()).normalized, again.sample(4, generator=gen()).normalized)


def test_decoder_only_is_causal():
    net = build_network(BMPConfig(architecture="transformer_decoder", width=16, layers=2, heads=2, dropout=0.0))
    x = torch.randn(1, 16, 20)
    y = x.clone()
    y[:, 10:] += 1.0  # change only the future of step 9
    with torch.no_grad():
        a, b = net.eps(x, torch.tensor([30])), net.eps(y, torch.tensor([30]))
    torch.testing.assert_close(a[:, :10], b[:, :10])
    assert not torch.allclose(a[:, 10:], b[:, 10:])
