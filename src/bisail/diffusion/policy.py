"""``TaskPolicy``: a task's diffusion policy p_theta(tau | o) over the prior's Motion space.

It shares the prior's normaliser and noise schedule (composed scores must live in one space; the
trainer copies them from the prior checkpoint and ``check_composable`` refuses a mismatch), and
standardises its observation with the mean and std of its demonstrations. Its samples' positions are
clipped wider than the schedule's range (``POSITION_CLIP``): the normaliser spans the prior's data, and a
task's demos go further.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch

from bisail.core.errors import CheckpointError, ConfigError, ShapeError
from bisail.core.motion import MOTION_DIM, position_bound
from bisail.core.normalizer import MotionNormalizer
from bisail.diffusion.checkpoint import (
    build_for_weights,
    check_motion_shape,
    load_checkpoint,
    read_shared,
    save_checkpoint,
    write_shared,
)
from bisail.diffusion.configuration_policy import PolicyConfig
from bisail.diffusion.modeling_policy import PolicyTransformer
from bisail.diffusion.prior import PriorSample
from bisail.diffusion.schedule import NoiseSchedule

KIND = "bisail.task_policy"
# |x0_hat| bound of a task policy's DDIM steps on the position channels, in the shared normaliser's units
# (the rot6d and gripper channels keep the schedule's 1.0: they are bounded by what they are). The
# normaliser spans the prior's data (±0.30 m of travel from the start), and a task's scripted demos go
# further: PotPlace's carry reaches 1.08 of it, its hand-made adaptations 1.21. Clipped at 1.0, the policy's
# own samples were cut short there (the pot set down 1.7-2.6 cm before where its scripted skill puts it).
POSITION_CLIP = 1.5


class TaskPolicy:
    """A conditional denoiser (a ``Denoiser``: ``eps(x_t, t, cond)``) for one task."""

    kind = KIND
    config_class: type[PolicyConfig] = PolicyConfig
    network_class: type[PolicyTransformer] = PolicyTransformer

    def __init__(
        self,
        network: PolicyTransformer,
        config: PolicyConfig,
        schedule: NoiseSchedule,
        normalizer: MotionNormalizer,
        obs_mean: torch.Tensor,
        obs_std: torch.Tensor,
        task: str,
        embodiment: str,
        meta: dict[str, Any] | None = None,
    ) -> None:
        self.network, self.config, self.schedule, self.normalizer = network, config, schedule, normalizer
        self.obs_mean, self.obs_std = obs_mean.float(), obs_std.float()
        self.task, self.embodiment, self.meta = task, embodiment, meta or {}
        self.network.eval()

    @property
    def device(self) -> torch.device:
        return next(self.network.parameters()).device

    def condition(self, obs: np.ndarray | torch.Tensor) -> torch.Tensor:
        """Raw observations ``(B, obs_dim)`` or ``(obs_dim,)`` -> standardised ``(B, obs_dim)``."""
        o = torch.as_tensor(np.asarray(obs, dtype=np.float32)).to(self.device)
        o = o[None] if o.ndim == 1 else o
        if o.shape[-1] != self.config.obs_dim or not torch.isfinite(o).all():
            raise ShapeError(
                f"policy {self.task}: expected finite observations (B, {self.config.obs_dim}), got {tuple(o.shape)}"
            )
        return (o - self.obs_mean.to(o.device)) / self.obs_std.to(o.device)

    def eps(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        """Noise prediction ``(B, N, D)`` in the normalised space; ``cond`` from ``condition``."""
        return self.network.eps(x_t, t, cond)

    @torch.inference_mode()
    def sample(
        self,
        obs: np.ndarray | torch.Tensor,
        n: int = 1,
        steps: int | None = None,
        generator: torch.Generator | None = None,
    ) -> PriorSample:
        """``n`` motions per observation (DDIM, ``steps`` default 10): ``(B n, N, D)``."""
        return self.sample_condition(self.condition(obs).repeat_interleave(n, dim=0), steps, generator)

    @torch.inference_mode()
    def sample_condition(
        self, cond: torch.Tensor, steps: int | None = None, generator: torch.Generator | None = None
    ) -> PriorSample:
        """One motion per row of ``cond (B, cond_dim)`` (from ``condition``): ``(B, N, D)``."""
        noise = torch.randn((len(cond), self.config.horizon, self.config.dim), generator=generator).to(self.device)
        x0 = self.schedule.sample(lambda x, t: self.eps(x, t, cond), noise, steps, clip_range=self.clip_bound())
        return PriorSample(x0, self.normalizer.inverse(x0))

    def clip_bound(self) -> torch.Tensor | None:
        """The per-channel ``|x0_hat|`` bound of this policy's DDIM steps (``POSITION_CLIP`` on positions,
        the schedule's range elsewhere; read when sampling), or None (the schedule's) for a network of
        another width than a motion's."""
        if self.config.dim != MOTION_DIM:
            return None
        return position_bound(POSITION_CLIP, self.schedule.config.clip_range)

    def check_composable(self, prior: Any) -> None:
        """Refuse to compose with a prior of another embodiment, normaliser or schedule."""
        if prior.embodiment != self.embodiment:
            raise CheckpointError(f"policy {self.task} is for {self.embodiment!r}, the prior for {prior.embodiment!r}")
        if prior.normalizer.to_dict() != self.normalizer.to_dict():
            raise CheckpointError(
                f"policy {self.task} and the prior use different normalisers; retrain with this prior"
            )
        if prior.schedule.to_dict() != self.schedule.to_dict():
            raise CheckpointError(f"policy {self.task} and the prior use different noise schedules")

    def save(self, directory: str | Path) -> Path:
        weights = {**self.network.state_dict(), "obs_mean": self.obs_mean, "obs_std": self.obs_std}
        return save_checkpoint(
            directory,
            weights,
            {"kind": self.kind, "task": self.task, **write_shared(self)},
        )

    @classmethod
    def load(cls, directory: str | Path, device: str | torch.device = "cpu") -> TaskPolicy:
        weights, cfg = load_checkpoint(directory, cls.kind)
        schedule, normalizer, embodiment = read_shared(cfg, directory)
        missing = [k for k in ("network", "task") if k not in cfg] + [
            k for k in ("obs_mean", "obs_std") if k not in weights
        ]
        if missing:
            raise CheckpointError(f"{directory}: checkpoint lacks {', '.join(missing)}")
        try:
            config, task = cls.config_class.from_dict(cfg["network"]), str(cfg["task"])
        except ConfigError as exc:
            raise CheckpointError(f"{directory}: {exc}") from None
        obs_mean, obs_std = weights.pop("obs_mean"), weights.pop("obs_std")
        check_motion_shape(config, Path(directory))
        network = build_for_weights(lambda: cls.network_class(config), weights, Path(directory))
        return cls(
            network.to(device), config, schedule, normalizer, obs_mean, obs_std, task, embodiment, cfg.get("meta", {})
        )


MIXTURE_FILE, MIXTURE_KIND = "mixture.json", "bisail.policy_mixture"


class PolicyMixture:
    """A task policy of two experts over one Motion space: the *nominal* DP, trained on the scripted
    skill (peaked at its path), and a *broad* DP, trained with demonstrations on random plans within
    what the task means (``bisail train policy --broad``: any goal surface, carry height, ...).

    A product of densities with a peaked policy is that peak; a policy trained on broad demos alone
    lets the search trade the task's set-down for the intent (a high carry reads as a trip to the top
    board). The mixture ``(1 - s) p_nominal + s p_broad`` keeps both: modulation composes a share ``s``
    (``broad_share``) of its chains with the broad expert and the rest with the nominal one, and the
    candidates compete on the reward (each expert's chains draw their elites from their own rows, so a
    nominal chain is never handed a broad one's motion; only the first round after a first population of
    prior samples, which no expert has denoised yet, draws every expert's from all of them:
    ``ModulationConfig.shared_first``). The returned motion is the nominal chains'
    unless the broad chains' best score beats theirs by more than ``nominal_margin`` (reward units): a
    task constraint the Objective does not state (the bowl set down, not floating over the board) lives
    only in the nominal expert, so the broad one wins only where the nominal one clearly cannot do what
    was asked (the top board). The near-best tie-break then stays within the winning expert's chains,
    under that expert's likelihood (``Modulator.choose``).

    ``condition``, ``eps`` and ``sample`` are the nominal expert's: the unadapted skill is the one
    demonstrated, the broad expert only widens the search. On disk: the nominal checkpoint in a folder,
    the broad one in its ``broad/`` sub-folder and ``mixture.json`` with the share.
    """

    def __init__(
        self, nominal: TaskPolicy, broad: TaskPolicy, broad_share: float = 0.5, nominal_margin: float = 0.1
    ) -> None:
        if not 0.0 < broad_share < 1.0 or not np.isfinite(broad_share):
            raise ConfigError(f"policy mixture: broad_share {broad_share}: expected strictly between 0 and 1")
        if not (np.isfinite(nominal_margin) and nominal_margin >= 0):
            raise ConfigError(f"policy mixture: nominal_margin {nominal_margin}: expected a finite value >= 0")
        if (broad.task, broad.embodiment) != (nominal.task, nominal.embodiment):
            raise CheckpointError(f"policy mixture: the broad expert is for {broad.task}/{broad.embodiment}, "
                                  f"the nominal one for {nominal.task}/{nominal.embodiment}")  # fmt: skip
        nominal.check_composable(broad)  # one normaliser, one schedule
        self.nominal, self.broad, self.broad_share = nominal, broad, float(broad_share)
        self.nominal_margin = float(nominal_margin)
        self.task, self.embodiment = nominal.task, nominal.embodiment
        self.config, self.schedule, self.normalizer = nominal.config, nominal.schedule, nominal.normalizer
        self.network = torch.nn.ModuleDict({"nominal": nominal.network, "broad": broad.network})
        self.meta = {"nominal": nominal.meta, "broad": broad.meta, "broad_share": self.broad_share,
                     "nominal_margin": self.nominal_margin}  # fmt: skip

    @property
    def experts(self) -> tuple[TaskPolicy, TaskPolicy]:
        return self.nominal, self.broad

    @property
    def device(self) -> torch.device:
        return self.nominal.device

    def condition(self, obs: np.ndarray | torch.Tensor) -> torch.Tensor:
        return self.nominal.condition(obs)

    def eps(self, x_t: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        return self.nominal.eps(x_t, t, cond)

    def sample(self, obs: np.ndarray | torch.Tensor, n: int = 1, steps: int | None = None,
               generator: torch.Generator | None = None) -> PriorSample:  # fmt: skip
        return self.nominal.sample(obs, n, steps, generator)

    def clip_bound(self) -> torch.Tensor | None:
        return self.nominal.clip_bound()

    def check_composable(self, prior: Any) -> None:
        for expert in self.experts:
            expert.check_composable(prior)

    def save(self, directory: str | Path) -> Path:
        directory = Path(directory)
        self.nominal.save(directory)
        self.broad.save(directory / "broad")
        write_mixture_spec(directory, "broad", self.broad_share, self.nominal_margin)
        return directory


def write_mixture_spec(directory: str | Path, broad: str, broad_share: float, nominal_margin: float = 0.1) -> Path:
    """``directory/mixture.json``: the nominal policy in ``directory`` has its broad expert in ``broad/``."""
    from bisail.core.files import write_json

    spec = {"schema_version": 1, "kind": MIXTURE_KIND, "broad": broad, "broad_share": broad_share,
            "nominal_margin": nominal_margin}  # fmt: skip
    return write_json(Path(directory) / MIXTURE_FILE, spec, "--out")


def load_task_policy(directory: str | Path, experts: str = "all") -> TaskPolicy | PolicyMixture:
    """The task policy in ``directory``: a ``PolicyMixture`` where a ``mixture.json`` names a broad
    expert beside the nominal checkpoint (unless ``experts="nominal"``), else the ``TaskPolicy``."""
    from bisail.core.files import read_data

    directory = Path(directory)
    nominal = TaskPolicy.load(directory)
    spec = directory / MIXTURE_FILE
    if experts == "nominal" or not spec.is_file():
        return nominal
    data = read_data(spec, "policy mixture", "json", error=CheckpointError)
    if not isinstance(data, dict) or data.get("kind") != MIXTURE_KIND or not isinstance(data.get("broad"), str):
        raise CheckpointError(f"{spec}: expected a {MIXTURE_KIND} with a 'broad' folder")
    broad = Path(data["broad"])
    if broad.is_absolute() or ".." in broad.parts:
        raise CheckpointError(f"{spec}: 'broad' must be a folder inside {directory}, got {data['broad']!r}")
    share, margin = data.get("broad_share", 0.5), data.get("nominal_margin", 0.1)
    for name, value in (("broad_share", share), ("nominal_margin", margin)):
        if not isinstance(value, (int, float)) or isinstance(value, bool):
            raise CheckpointError(f"{spec}: {name} must be a number, got {value!r}")
    return PolicyMixture(nominal, TaskPolicy.load(directory / broad), float(share), float(margin))
