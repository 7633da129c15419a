"""Training the motion prior with HF Accelerate (the same code on CPU, one GPU or several).

AdamW, cosine schedule with warm-up, EMA weights, a validation split, a progress bar with the loss
terms, periodic checkpoints, and ``resume`` that continues exactly: network, EMA, optimizer,
scheduler, both random generators and the step are saved (``torch.load(weights_only=True)``).
"""

from __future__ import annotations

import copy
import json
import math
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import torch

from bisail.core.errors import CheckpointError, ConfigError
from bisail.core.files import remove_temporaries, write_atomic
from bisail.core.normalizer import MotionNormalizer
from bisail.diffusion.configuration_bmp import BMPConfig
from bisail.diffusion.configuration_lang_policy import LangPolicyConfig
from bisail.diffusion.configuration_policy import PolicyConfig
from bisail.diffusion.lang_policy import LangPolicy
from bisail.diffusion.losses import prior_loss
from bisail.diffusion.modeling_policy import PolicyTransformer
from bisail.diffusion.networks import build_network
from bisail.diffusion.policy import TaskPolicy
from bisail.diffusion.prior import MotionPrior
from bisail.diffusion.schedule import NoiseSchedule, ScheduleConfig

STATE = "train_state.pt"


@dataclass(frozen=True)
class TrainConfig:
    steps: int = 100_000
    batch: int = 256
    lr: float = 1e-4
    weight_decay: float = 1e-6
    warmup: int = 500
    ema_decay: float = 0.999
    # Paper Eq. 15's lambda_1, lambda_2. On the 2-mode test distribution, 600 steps: 84% of samples in
    # a mode with 1e-3, 60% with 1e-4, 52% with 0 (measured); on ALOHA the weighted terms then start
    # near L_diff (L_div ~ -150, L_smooth ~ 700 at step 250).
    lambda_diversity: float = 1e-3
    lambda_smooth: float = 1e-3
    aux_weighting: str = "alpha_bar"  # or "none" (the paper's equations unweighted); see losses.py
    val_every: int = 1000
    val_batches: int = 8
    checkpoint_every: int = 2000
    seed: int = 0

    @classmethod
    def for_policy(cls, steps: int, batch: int, lr: float, seed: int = 0) -> TrainConfig:
        """A task policy's schedule: no diversity or smoothness terms, ten validations, four checkpoints."""
        return cls(steps=steps, batch=batch, lr=lr, warmup=max(1, min(500, steps // 10)), lambda_diversity=0.0,
                   lambda_smooth=0.0, val_every=max(1, steps // 10), checkpoint_every=max(1, steps // 4),
                   seed=seed)  # fmt: skip

    def validate(self) -> TrainConfig:
        if self.steps < 1 or self.batch < 2 or self.lr <= 0:
            raise ConfigError("training: expected steps >= 1, batch >= 2 and lr > 0")
        if self.val_every < 1 or self.checkpoint_every < 1 or self.val_batches < 1 or self.warmup < 1:
            raise ConfigError("training: expected val_every, checkpoint_every, val_batches and warmup >= 1")
        if self.aux_weighting not in ("alpha_bar", "none"):
            raise ConfigError(f"aux_weighting '{self.aux_weighting}': expected 'alpha_bar' or 'none'")
        return self


def _lr_lambda(cfg: TrainConfig) -> Callable[[int], float]:
    def factor(step: int) -> float:
        if step < cfg.warmup:
            return (step + 1) / cfg.warmup
        progress = (step - cfg.warmup) / max(1, cfg.steps - cfg.warmup)
        return 0.5 * (1 + math.cos(math.pi * min(progress, 1.0)))

    return factor


@dataclass(frozen=True)
class Conditioning:
    """What a task policy observes beside its motions: the raw conditions of the training and the
    validation rows, ``(M, C)`` each, and the task's name. For a ``PolicyConfig`` a condition is the
    observation; for a ``LangPolicyConfig`` the observation followed by the sentence embedding."""

    train: torch.Tensor
    val: torch.Tensor
    task: str


class DenoiserTrainer:
    """One training run of a denoiser in ``out`` (``out/last`` holds the resumable state, ``out`` the
    EMA model): the motion prior for a ``BMPConfig``, a task policy for a ``PolicyConfig`` (or its
    language-conditioned kind for a ``LangPolicyConfig``) with its ``conditioning``."""

    def __init__(
        self,
        train: torch.Tensor,
        val: torch.Tensor,
        embodiment: str,
        out: str | Path,
        network: BMPConfig | PolicyConfig,
        cfg: TrainConfig,
        *,
        schedule: ScheduleConfig | NoiseSchedule | None = None,
        normalizer: MotionNormalizer | None = None,
        conditioning: Conditioning | None = None,
        meta: dict[str, Any] | None = None,
        init: dict[str, torch.Tensor] | None = None,
    ) -> None:
        """A policy usually shares the prior's ``schedule`` and ``normalizer`` (without one, it is fitted
        on ``train``); of a language policy's conditions only the observations are standardised.
        ``meta`` is saved with the model (and must match on resume). ``init``: the weights to start
        from (a fine-tuning run; the EMA starts from them too), else a fresh initialisation."""
        from accelerate import Accelerator

        cond = None if conditioning is None else (conditioning.train, conditioning.val)
        task = None if conditioning is None else conditioning.task

        self.cfg, self.out = cfg.validate(), Path(out)
        self.accelerator = Accelerator(cpu=not torch.cuda.is_available())
        self.embodiment, self.net_cfg, self.task = embodiment, network.validate(), task
        if isinstance(network, PolicyConfig) and (cond is None or task is None):
            raise ConfigError("training a task policy needs observations and a task name")
        if isinstance(network, PolicyConfig) and cond is not None and cond[0].shape[1] != network.cond_dim:
            raise ConfigError(f"training a task policy: conditions of width {cond[0].shape[1]}, the network "
                              f"reads {network.cond_dim}")  # fmt: skip
        self.schedule = schedule if isinstance(schedule, NoiseSchedule) else NoiseSchedule(schedule)
        self.normalizer = normalizer or MotionNormalizer.fit(train)
        self.train_x = self.normalizer.transform(train).float()
        self.val_x = self.normalizer.transform(val).float()
        self.obs_mean = self.obs_std = None
        self.train_c = self.val_c = None
        if cond is not None:
            n = network.obs_dim if isinstance(network, PolicyConfig) else cond[0].shape[1]
            obs = cond[0].float()[:, :n]
            self.obs_mean, self.obs_std = obs.mean(0), obs.std(0).clamp_min(1e-3)
            self.train_c, self.val_c = (self._standardise(c.float(), n) for c in cond)
        torch.manual_seed(cfg.seed)
        self.policy_class = LangPolicy if isinstance(network, LangPolicyConfig) else TaskPolicy
        if isinstance(network, PolicyConfig):
            self.model: torch.nn.Module = self.policy_class.network_class(network)
        else:
            self.model = build_network(network)
        if init is not None:
            try:
                self.model.load_state_dict(init)
            except RuntimeError as exc:
                first = str(exc).splitlines()[0]
                raise ConfigError(f"the weights to start from do not fit this network ({first})") from None
        self.ema = copy.deepcopy(self.model).requires_grad_(False).to(self.accelerator.device)
        self.optimizer = torch.optim.AdamW(self.model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
        # Stepped here once per optimizer step (not prepared: Accelerate would step it once per process).
        self.scheduler = torch.optim.lr_scheduler.LambdaLR(self.optimizer, _lr_lambda(cfg))
        self.model, self.optimizer = self.accelerator.prepare(self.model, self.optimizer)
        # Batches, noise and timesteps: one stream per process, so several GPUs see different data.
        self.data_gen = torch.Generator().manual_seed(cfg.seed + 1 + 1000 * self.accelerator.process_index)
        self.run_identity = {
            "train": asdict(cfg),
            "network": network.to_dict(),
            "schedule": self.schedule.to_dict(),
            "normalizer": self.normalizer.to_dict(),
            "train_motions": len(train),
            "task": task,
            "meta": meta or {},
        }
        self.extra_meta = meta or {}
        self.step = 0
        self.history: list[dict[str, float]] = []

    def _standardise(self, cond: torch.Tensor, n: int) -> torch.Tensor:
        """``cond (M, C)`` with its first ``n`` columns (the observation) standardised."""
        assert self.obs_mean is not None and self.obs_std is not None
        return torch.cat([(cond[:, :n] - self.obs_mean) / self.obs_std, cond[:, n:]], dim=1)

    # -- one step -----------------------------------------------------------------------------

    def _batch_loss(
        self, x0: torch.Tensor, model: torch.nn.Module, gen: torch.Generator, cond: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, dict[str, float]]:
        noise = torch.randn(x0.shape, generator=gen)
        t = torch.randint(0, self.schedule.config.train_steps, (x0.shape[0],), generator=gen)
        device = self.accelerator.device
        x0, noise, t = x0.to(device), noise.to(device), t.to(device)
        x_t = self.schedule.add_noise(x0, noise, t)
        eps = model(x_t, t) if cond is None else model(x_t, t, cond.to(device))
        x0_hat = self.schedule.x0_hat(x_t, eps, t)
        weights = self.schedule.alphas_cumprod.to(device)[t] if self.cfg.aux_weighting == "alpha_bar" else None
        return prior_loss(eps, noise, x0_hat, self.cfg.lambda_diversity, self.cfg.lambda_smooth, weights)

    def train_step(self) -> dict[str, float]:
        self.model.train()
        idx = torch.randint(0, len(self.train_x), (self.cfg.batch,), generator=self.data_gen)
        cond = None if self.train_c is None else self.train_c[idx]
        loss, info = self._batch_loss(self.train_x[idx], self.model, self.data_gen, cond)
        self.optimizer.zero_grad(set_to_none=True)
        self.accelerator.backward(loss)
        self.optimizer.step()
        self.scheduler.step()
        self.step += 1
        decay = min(self.cfg.ema_decay, (1 + self.step) / (10 + self.step))
        with torch.no_grad():
            for e, p in zip(self.ema.parameters(), self.accelerator.unwrap_model(self.model).parameters(), strict=True):
                e.lerp_(p.detach().to(e.device), 1 - decay)
        info["lr"] = float(self.scheduler.get_last_lr()[0])
        return info

    @torch.no_grad()
    def validate(self) -> float:
        """Mean diffusion loss of the EMA network on the validation split (fixed noise, so comparable)."""
        self.ema.eval().to(self.accelerator.device)
        gen = torch.Generator().manual_seed(12345)
        losses = []
        for k in range(self.cfg.val_batches):
            rows = (torch.arange(self.cfg.batch) + k * self.cfg.batch) % len(self.val_x)
            _, info = self._batch_loss(
                self.val_x[rows], self.ema, gen, None if self.val_c is None else self.val_c[rows]
            )
            losses.append(info["diff"])
        return sum(losses) / len(losses)

    # -- checkpoints --------------------------------------------------------------------------

    def prior(self) -> MotionPrior | TaskPolicy:
        """The EMA model as what it is: a ``MotionPrior``, or a ``TaskPolicy`` when trained with
        observations."""
        meta = {**self.extra_meta, "train": asdict(self.cfg), "step": self.step}
        net = copy.deepcopy(self.ema).cpu()
        if isinstance(self.net_cfg, PolicyConfig):
            assert isinstance(net, PolicyTransformer)
            assert self.obs_mean is not None and self.obs_std is not None and self.task is not None
            return self.policy_class(
                net, self.net_cfg, self.schedule, self.normalizer, self.obs_mean, self.obs_std, self.task,
                self.embodiment, meta,
            )  # fmt: skip
        return MotionPrior(net, self.net_cfg, self.schedule, self.normalizer, self.embodiment, meta)

    def save(self) -> None:
        """The EMA prior to ``out`` and the resumable state to ``out/last`` (each file atomically);
        only the main process writes."""
        self.accelerator.wait_for_everyone()
        if not self.accelerator.is_main_process:
            return
        self.prior().save(self.out)
        last = self.out / "last"
        last.mkdir(parents=True, exist_ok=True)
        state = {
            "step": self.step,
            "model": self.accelerator.unwrap_model(self.model).state_dict(),
            "ema": self.ema.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "scheduler": self.scheduler.state_dict(),
            "data_gen": self.data_gen.get_state(),
            "torch_rng": torch.get_rng_state(),
            "history": json.dumps(self.history),
            "run": json.dumps(self.run_identity),
        }
        if torch.cuda.is_available():
            state["cuda_rng"] = torch.cuda.get_rng_state_all()
        # one file: state, history and run identity change together
        write_atomic(last / STATE, lambda tmp: torch.save(state, tmp), "--out")

    def load_state(self, missing_ok: bool = False) -> bool:
        """Continue from ``out/last``: network, EMA, optimizer, scheduler, generators, step and history.
        The temporaries of a save that was killed are removed first. Without a saved state (a run
        killed before its first checkpoint): ``False`` if ``missing_ok``, else a ``CheckpointError``."""
        path = self.out / "last" / STATE
        if self.accelerator.is_main_process:
            remove_temporaries(self.out)
            remove_temporaries(self.out / "last")
        if not path.is_file():
            if missing_ok:
                return False
            raise CheckpointError(f"{self.out}: nothing to resume (no last/{STATE})")
        try:
            state = torch.load(path, weights_only=True)
            run, history = json.loads(state["run"]), json.loads(state["history"])
        except Exception as exc:  # torch raises several types for a corrupt file
            raise CheckpointError(f"{path}: corrupt training state ({str(exc).splitlines()[0]})") from None
        for key in ("network", "train", "schedule", "normalizer", "train_motions", "task", "meta"):
            if run.get(key, {} if key == "meta" else None) != json.loads(json.dumps(self.run_identity[key])):
                raise CheckpointError(
                    f"{self.out}: was trained with another {key.replace('_', ' ')} (resuming needs the same "
                    "data, flags and config); nothing was changed"
                )
        self.accelerator.unwrap_model(self.model).load_state_dict(state["model"])
        self.ema.load_state_dict(state["ema"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.scheduler.load_state_dict(state["scheduler"])
        self.data_gen.set_state(state["data_gen"])
        torch.set_rng_state(state["torch_rng"])
        if "cuda_rng" in state and torch.cuda.is_available():
            torch.cuda.set_rng_state_all(state["cuda_rng"])
        self.step = int(state["step"])
        self.history = history
        return True

    # -- the loop -----------------------------------------------------------------------------

    def fit(
        self, on_step: Callable[[int, dict[str, float]], None] | None = None, until: int | None = None
    ) -> dict[str, Any]:
        """Train to ``cfg.steps`` (or ``until``), validating and checkpointing on schedule."""
        end = min(self.cfg.steps, until or self.cfg.steps)
        info: dict[str, float] = {}
        while self.step < end:
            info = self.train_step()
            due = self.step % self.cfg.val_every == 0 or self.step == self.cfg.steps
            if due and self.accelerator.is_main_process:
                info["val"] = self.validate()
                self.history.append({"step": self.step, **info})
            if self.step % self.cfg.checkpoint_every == 0 or self.step == self.cfg.steps:
                self.save()
            if on_step is not None:
                on_step(self.step, info)
        return {"step": self.step, **info}
