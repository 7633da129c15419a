"""The language-conditioned policy's denoiser: the task policy's transformer over
[time | observation | feedback | motion] tokens.

``eps(x_t (B, N, D), t (B,), cond (B, obs_dim + text_dim)) -> (B, N, D)``: ``cond`` is the
standardised observation followed by the feedback's sentence embedding (a zero vector: no feedback);
the embedding enters as one token made by an MLP, so every motion step attends to it.
"""

from __future__ import annotations

import torch
from torch import nn

from bisail.diffusion.configuration_lang_policy import LangPolicyConfig
from bisail.diffusion.modeling_policy import PolicyTransformer


class LangPolicyTransformer(PolicyTransformer):
    HEAD = 3  # time, observation, feedback

    def __init__(self, config: LangPolicyConfig) -> None:
        super().__init__(config)
        w = config.width
        self.text = nn.Sequential(nn.Linear(config.text_dim, w), nn.SiLU(), nn.Linear(w, w))

    def head(self, t: torch.Tensor, cond: torch.Tensor | None) -> torch.Tensor:
        assert cond is not None  # eps checked it
        n = self.config.obs_dim
        return torch.stack([self.time(t), self.observation(cond[:, :n]), self.text(cond[:, n:])], dim=1)
