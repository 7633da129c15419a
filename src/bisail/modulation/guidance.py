"""The reward's gradient, made consistent with the coordination category (the posterior of Eq. 2).

The paper samples ``exp(R) p_phi p_theta`` under the coordination constraint but, its rewards being
LLM-written code, uses ``R`` only to select. Ours are typed torch primitives, so the sampler can add
``grad R(x0_hat)`` to the composed score. A raw gradient moves whichever arm a term's point rides on
(``bowl.center`` rides on the left), so for a coupled category the energy fights it and the grasp
tears. The gradient is therefore projected, in the normalised space the sampler moves in, onto the
motions the category allows:

- ``sym``, ``asym_l``, ``asym_r``: both end effectors move by one common world translation per step
  (a rigid displacement of the pair leaves the relative pose, and the follower's pose in the leader's
  frame, unchanged); rotations and grippers get no reward push.
- ``uni_l`` / ``uni_r``: only the adapted arm moves; the other arm's channels get none.
- ``uncoord_bi``: the gradient as it is.

``grad (B, N, 20)`` and ``scale (20,)`` (normalised units per metre on position channels, the
normaliser's) in, the projected ``(B, N, 20)`` out. Projection is orthogonal in the normalised space.

Most terms act on one step (``reach ... when: end``, the highest step of a ``pass_above``), and a
truncated chain of a few levels does not carry a one-step push back through the motion: the last
step jumps. ``smooth_metric`` is CHOMP's answer (Ratliff et al. 2009): the gradient in the metric of
the motion's accelerations, ``A^-1 g`` with ``A = D2^T D2 + locality I`` (second differences, the start
fixed and at rest), which spreads a push at one step into a smooth displacement from the start.
"""

from __future__ import annotations

import math
from functools import lru_cache

import torch

from bisail.core.errors import ObjectiveError
from bisail.core.motion import ARM_DIM, POS

COUPLED = ("sym", "asym_l", "asym_r")
FRAMES = ("category", "free")
METRICS = ("smooth", "euclidean")
SCHEDULES = ("annealed", "posterior")


def reward_weight(reward_guidance: float, sigma2: float, schedule: str = "annealed") -> float:
    """The reward's weight at a level whose noise variance is ``sigma2 = 1 - ab_t``: ``lambda`` at every
    level samples the posterior ``exp(lambda R) p`` at the clean end (``posterior``); ``lambda / sigma2``
    (``annealed``, the scores' own 1 / sigma^2 scale) lowers the reward's temperature with the noise, so
    the last levels climb the reward within what the denoisers allow (the search's default)."""
    if schedule not in SCHEDULES:
        raise ObjectiveError(f"reward schedule: unknown {schedule!r} (expected one of {', '.join(SCHEDULES)})")
    return reward_guidance / sigma2 if schedule == "annealed" else reward_guidance


def polyak_factor(
    grad: torch.Tensor, push: torch.Tensor, reward: torch.Tensor, supremum: float, reach: float
) -> torch.Tensor:
    """``(B,)`` Polyak's step size on the reward's push: a cost's gradient keeps its size up to its hinge
    (a reach's distance, a keep-away's margin), so a push of a fixed size lands past the optimum. The
    largest move of a level displaces ``x0_hat`` by ``reach * push`` (``push (B, N, D)``, the projected and
    preconditioned ``grad (B, N, D)``; the DDIM advance's ``(1 - ab_t)`` times the reward's weight); its
    linear gain is ``reach * <grad, push>``. The factor shortens the push so that this gain is at most
    what is left to gain, ``supremum - reward`` (1 where it already is; 0 at the supremum)."""
    gain = reach * (grad * push).flatten(1).sum(dim=1)
    left = (supremum - reward).clamp(min=0)
    return torch.where(gain > left, left / gain.clamp(min=1e-12), torch.ones_like(gain))


def tilt(grad_x0: torch.Tensor, alpha_bar: float, weight: float) -> torch.Tensor:
    """The score of ``exp(weight R(x0_hat(x_t)))`` at ``x_t`` from ``grad R`` at the Tweedie estimate
    ``(B, N, D)``: ``weight sqrt(ab_t) grad R``. ``d x0_hat / d x_t`` is taken as for data of unit
    variance (the normalised space's scale), ``sqrt(ab_t) I``, instead of DPS's ``I / sqrt(ab_t)``,
    which ignores the denoiser and blows up at high noise; both are exact at the clean end."""
    return weight * math.sqrt(alpha_bar) * grad_x0


@lru_cache(maxsize=8)
def smooth_metric(steps: int, locality: float = 0.01) -> torch.Tensor:
    """``(steps, steps)`` the inverse of the metric ``D2^T D2 + locality I`` over steps ``1 .. steps - 1``
    (step 0 is the start, fixed, and the motion starts at rest), scaled to a unit diagonal (so a push at
    one step keeps its size there); row and column 0 are zero. ``locality`` (the displacement's own
    cost) keeps a push local: at 0.01 a push at the middle step fades to nothing at the end."""
    n = steps - 1
    ones = torch.ones(n, dtype=torch.float64)
    d2 = torch.diag(ones) - 2 * torch.diag(ones[1:], -1) + torch.diag(ones[2:], -2)
    inv = torch.linalg.inv(d2.T @ d2 + locality * torch.eye(n, dtype=torch.float64))
    diag = inv.diagonal().sqrt()
    out = torch.zeros(steps, steps, dtype=torch.float64)
    out[1:, 1:] = inv / diag[:, None] / diag[None, :]
    return out


def precondition(grad: torch.Tensor, metric: str = "smooth", locality: float = 0.01) -> torch.Tensor:
    """A gradient over time ``(B, N, D)`` in the ``metric`` (``smooth``: ``smooth_metric``; ``euclidean``:
    unchanged)."""
    if metric not in METRICS:
        raise ObjectiveError(f"reward metric: unknown {metric!r} (expected one of {', '.join(METRICS)})")
    if metric == "euclidean":
        return grad
    return torch.einsum("ij,bjd->bid", smooth_metric(grad.shape[1], locality).to(grad), grad)


def coordinated_gradient(
    category: str, grad: torch.Tensor, scale: torch.Tensor, frame: str = "category"
) -> torch.Tensor:
    """Project a reward gradient ``(B, N, 20)`` onto what ``category`` lets the arms do (see above);
    ``frame="free"`` returns it unchanged (the ablation)."""
    if frame not in FRAMES:
        raise ObjectiveError(f"reward frame: unknown {frame!r} (expected one of {', '.join(FRAMES)})")
    if frame == "free" or category == "uncoord_bi":
        return grad
    out = torch.zeros_like(grad)
    if category in ("uni_l", "uni_r"):
        arm = slice(0, ARM_DIM) if category == "uni_l" else slice(ARM_DIM, 2 * ARM_DIM)
        out[..., arm] = grad[..., arm]
        return out
    if category not in COUPLED:
        raise ObjectiveError(f"coordination: unknown category {category!r}")
    left, right = slice(POS.start, POS.stop), slice(ARM_DIM + POS.start, ARM_DIM + POS.stop)
    v_l, v_r = scale[left].to(grad), scale[right].to(grad)  # a common translation delta moves x by delta * v
    coef = (grad[..., left] * v_l + grad[..., right] * v_r) / (v_l * v_l + v_r * v_r)  # (B, N, 3)
    out[..., left] = coef * v_l
    out[..., right] = coef * v_r
    return out
