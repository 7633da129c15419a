"""BMP's training objective, paper Eqs. 12-15: L_diff + lambda1 L_diversity + lambda2 L_smooth.

All take the Tweedie estimate ``x0_hat (B, N, D)`` (Eq. 13) where they need a clean motion. At
high noise ``x0_hat = (x_t - sqrt(1 - ab) eps_hat) / sqrt(ab)`` divides by ``sqrt(ab) ~ 0.01``, so an
unweighted diversity term is dominated by the noisiest samples and drives the noise prediction
off (measured: the eps MSE rose above 1, worse than predicting zero). Training therefore weights the
two auxiliary terms per sample by ``ab_t`` (``aux_weighting="alpha_bar"``, the default); with
``weights=None`` the functions are the paper's equations exactly.
"""

from __future__ import annotations

import torch


def diffusion_loss(eps_pred: torch.Tensor, eps: torch.Tensor) -> torch.Tensor:
    """Mean squared error of the noise prediction."""
    return torch.mean((eps_pred - eps) ** 2)


def diversity_loss(x0_hat: torch.Tensor, weights: torch.Tensor | None = None) -> torch.Tensor:
    """``-1 / (B (B - 1)) sum_{i != j} w_i w_j ||x0_i - x0_j||^2`` (``w = 1``: paper Eq. 12)."""
    b = x0_hat.shape[0]
    if b < 2:
        return x0_hat.new_zeros(())
    flat = x0_hat.reshape(b, -1)
    w = torch.ones(b, dtype=flat.dtype, device=flat.device) if weights is None else weights.to(flat)
    # sum_{i,j} w_i w_j ||a_i - a_j||^2 = 2 (sum w)(sum_i w_i ||a_i||^2) - 2 ||sum_i w_i a_i||^2.
    total = 2 * w.sum() * (w * (flat * flat).sum(1)).sum() - 2 * ((w[:, None] * flat).sum(0) ** 2).sum()
    return -total / (b * (b - 1))


def smoothness_loss(x0_hat: torch.Tensor, weights: torch.Tensor | None = None) -> torch.Tensor:
    """``sum_{n=2}^{N-1} ||x0^n - 2 x0^{n-1} + x0^{n-2}||^2`` per motion (paper Eq. 14), times ``w``,
    averaged over the batch."""
    second = x0_hat[:, 2:] - 2 * x0_hat[:, 1:-1] + x0_hat[:, :-2]
    per_motion = (second**2).sum(dim=(1, 2))
    return (per_motion if weights is None else per_motion * weights.to(per_motion)).mean()


def prior_loss(
    eps_pred: torch.Tensor,
    eps: torch.Tensor,
    x0_hat: torch.Tensor,
    lambda_diversity: float,
    lambda_smooth: float,
    weights: torch.Tensor | None = None,
) -> tuple[torch.Tensor, dict[str, float]]:
    """Total loss (paper Eq. 15) and its logged terms; ``weights (B,)`` weight the auxiliary terms."""
    l_diff = diffusion_loss(eps_pred, eps)
    l_div = diversity_loss(x0_hat, weights) if lambda_diversity else x0_hat.new_zeros(())
    l_smooth = smoothness_loss(x0_hat, weights) if lambda_smooth else x0_hat.new_zeros(())
    total = l_diff + lambda_diversity * l_div + lambda_smooth * l_smooth
    terms = {"loss": total, "diff": l_diff, "diversity": l_div, "smooth": l_smooth}
    return total, {k: float(v.detach()) for k, v in terms.items()}
