"""``LangPolicy``: a task policy conditioned on the observation and a sentence embedding of the
person's feedback, p_theta(tau | o, l) — the end-to-end language-conditioned baseline of Table IV
(YAY / LATTE style: the language goes into the network, there is no reasoning and no prior).

It is a ``TaskPolicy`` (same checkpoint format, normaliser, schedule and observation standardisation)
whose condition is ``[standardised observation | embedding]``; the embedding (unit vectors of
all-MiniLM-L6-v2, computed by the caller) is not standardised, and no feedback is the zero vector.
Its checkpoint's ``meta["split"]`` names the variations it was trained on and those held out.
"""

from __future__ import annotations

import numpy as np
import torch

from bisail.core.errors import ShapeError
from bisail.diffusion.configuration_lang_policy import LangPolicyConfig
from bisail.diffusion.modeling_lang_policy import LangPolicyTransformer
from bisail.diffusion.policy import TaskPolicy
from bisail.diffusion.prior import PriorSample

KIND = "bisail.lang_policy"


class LangPolicy(TaskPolicy):
    kind = KIND
    config_class = LangPolicyConfig
    network_class = LangPolicyTransformer

    def condition(self, obs: np.ndarray | torch.Tensor, text: np.ndarray | torch.Tensor | None = None) -> torch.Tensor:
        """Raw observations ``(B, obs_dim)`` or ``(obs_dim,)`` and embeddings ``(B, text_dim)`` or
        ``(text_dim,)`` (one row is shared by every observation; None: no feedback, zeros) ->
        ``(B, obs_dim + text_dim)``."""
        o = super().condition(obs)
        dim = self.config.text_dim  # type: ignore[attr-defined]
        e = torch.zeros(len(o), dim) if text is None else torch.as_tensor(np.asarray(text, dtype=np.float32))
        e = e[None] if e.ndim == 1 else e
        if e.shape[0] == 1:
            e = e.expand(len(o), -1)
        if e.shape != (len(o), dim) or not torch.isfinite(e).all():
            raise ShapeError(f"language policy {self.task}: expected finite embeddings ({len(o)}, {dim}), "
                             f"got {tuple(e.shape)}")  # fmt: skip
        return torch.cat([o, e.to(o.device)], dim=-1)

    @torch.inference_mode()
    def sample(
        self,
        obs: np.ndarray | torch.Tensor,
        n: int = 1,
        steps: int | None = None,
        generator: torch.Generator | None = None,
        text: np.ndarray | torch.Tensor | None = None,
    ) -> PriorSample:
        """``n`` motions per observation given the feedback's embedding ``text`` (DDIM, ``steps``
        default 10): ``(B n, N, D)``."""
        return self.sample_condition(self.condition(obs, text).repeat_interleave(n, dim=0), steps, generator)
