"""Checkpoints: weights as safetensors plus a JSON file (config, normaliser, schedule, schema version).

Never pickle. Training state (optimizer, scheduler, RNG) is saved with ``torch.save`` of plain tensors
and numbers only, and read back with ``torch.load(weights_only=True)``.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import torch
from safetensors import SafetensorError
from safetensors.torch import load_file, save_file

from bisail.core.errors import BisailError, CheckpointError
from bisail.core.files import read_data, write_atomic, write_json

SCHEMA_VERSION = 1
WEIGHTS, CONFIG = "model.safetensors", "config.json"
MAX_CONFIG_BYTES = 4 << 20  # config, normaliser, schedule and training meta: tens of kB
# Besides the weights it holds, a network may allocate buffers (masks, encodings) of at most this many
# values; a config asking for more does not describe the network its weights were trained in.
MAX_EXTRA_VALUES = 10_000_000


def save_checkpoint(directory: str | Path, state_dict: dict[str, torch.Tensor], config: dict[str, Any]) -> Path:
    """Write ``model.safetensors`` and ``config.json`` (with ``schema_version``) into ``directory``."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    tensors = {k: v.detach().cpu().contiguous() for k, v in state_dict.items()}
    write_atomic(directory / WEIGHTS, lambda p: save_file(tensors, str(p)), "--out")
    payload = {"schema_version": SCHEMA_VERSION, **config}
    write_json(directory / CONFIG, payload, "--out")
    return directory


def load_checkpoint(directory: str | Path, kind: str) -> tuple[dict[str, torch.Tensor], dict[str, Any]]:
    """Read a checkpoint of ``kind``; one-line ``CheckpointError`` when missing, corrupt or mismatched."""
    directory = Path(directory)
    config_path, weights_path = directory / CONFIG, directory / WEIGHTS
    if not config_path.is_file() or not weights_path.is_file():
        raise CheckpointError(f"{directory}: expected a checkpoint folder with {CONFIG} and {WEIGHTS}")
    # NaN is read (older writers put it in the training meta); the normaliser refuses it itself
    config = read_data(
        config_path, "checkpoint config", "json", MAX_CONFIG_BYTES, error=CheckpointError, allow_nan=True
    )
    if not isinstance(config, dict):
        raise CheckpointError(f"{config_path}: expected a JSON object")
    if config.get("schema_version") != SCHEMA_VERSION:
        raise CheckpointError(
            f"{directory}: checkpoint schema {config.get('schema_version')!r}, this bisail reads {SCHEMA_VERSION}"
        )
    if config.get("kind") != kind:
        raise CheckpointError(f"{directory}: a {config.get('kind')!r} checkpoint, expected {kind!r}")
    try:
        weights = load_file(str(weights_path))
    except (SafetensorError, OSError, ValueError) as exc:
        raise CheckpointError(f"{weights_path}: corrupt weights ({str(exc).splitlines()[0]})") from None
    for name, tensor in weights.items():
        if tensor.is_floating_point() and not bool(torch.isfinite(tensor).all()):
            raise CheckpointError(f"{weights_path}: tensor {name!r} holds NaN or infinite values")
    return weights, config


def check_motion_shape(config: Any, where: Path) -> None:
    """A diffusion checkpoint models this package's motions, ``(HORIZON, MOTION_DIM)``."""
    from bisail.core.motion import HORIZON, MOTION_DIM

    if (config.horizon, config.dim) != (HORIZON, MOTION_DIM):
        raise CheckpointError(
            f"{where}: a network for motions of horizon {config.horizon} and dim {config.dim}, "
            f"expected ({HORIZON}, {MOTION_DIM})"
        )


def build_for_weights(build: Callable[[], torch.nn.Module], weights: dict[str, torch.Tensor], where: Path) -> Any:
    """``build()`` the network a config describes and load ``weights`` into it, but only after the
    same network built on the meta device (no memory) was found to fit them: a config asking for a
    width of 10^7 is a one-line error, not a terabyte allocation."""
    try:
        with torch.device("meta"):
            probe = build()
    except CheckpointError:
        raise
    except (ValueError, TypeError, RuntimeError, BisailError) as exc:
        raise CheckpointError(
            f"{where}: the network in its config cannot be built ({str(exc).splitlines()[0]})"
        ) from None
    _check_fits(probe, weights, where)
    held = sum(t.numel() for t in weights.values())
    wanted = sum(t.numel() for t in probe.parameters()) + sum(t.numel() for t in probe.buffers())
    if wanted > held + MAX_EXTRA_VALUES:
        raise CheckpointError(f"{where}: the network in its config needs {wanted:,} values, its weights hold {held:,}")
    module = build()
    module.load_state_dict(weights)
    return module


def _check_fits(module: torch.nn.Module, weights: dict[str, torch.Tensor], where: Path) -> None:
    own = module.state_dict()
    missing, extra = sorted(set(own) - set(weights)), sorted(set(weights) - set(own))
    wrong = sorted(k for k in set(own) & set(weights) if own[k].shape != weights[k].shape)
    if missing or extra or wrong:
        detail = (
            f"missing {missing[:3]}" if missing else f"unexpected {extra[:3]}" if extra else f"shape of {wrong[:3]}"
        )
        raise CheckpointError(f"{where}: weights do not fit the network in its config ({detail})")


def read_shared(config: dict[str, Any], directory: str | Path) -> tuple[Any, Any, str]:
    """The noise schedule, normaliser and embodiment every diffusion checkpoint carries."""
    from bisail.core.motion import ARM_DIM, GRIPPER, SCALED_CHANNELS
    from bisail.core.normalizer import MotionNormalizer
    from bisail.diffusion.schedule import NoiseSchedule

    try:
        schedule = NoiseSchedule.from_dict(config["schedule"])
        normalizer = MotionNormalizer.from_dict(config["normalizer"])
        embodiment = str(config["embodiment"])
    except KeyError as exc:
        raise CheckpointError(f"{directory}: config.json lacks {exc}") from None
    except BisailError as exc:
        raise CheckpointError(f"{directory}: {exc}") from None
    # Motions move: a normaliser fitted on them spans every position channel (a gripper may stay put).
    flat = [i for i in SCALED_CHANNELS if i % ARM_DIM != GRIPPER and float(normalizer.high[i] - normalizer.low[i]) <= 0]
    if flat:
        raise CheckpointError(
            f"{directory}: normaliser position channel {flat[0]} has high == low (not fitted on motions)"
        )
    return schedule, normalizer, embodiment


def write_shared(model: Any) -> dict[str, Any]:
    """The fields ``read_shared`` reads, from a model with ``embodiment``, ``config``, ``schedule``,
    ``normalizer`` and ``meta``."""
    return {
        "embodiment": model.embodiment,
        "network": model.config.to_dict(),
        "schedule": model.schedule.to_dict(),
        "normalizer": model.normalizer.to_dict(),
        "meta": model.meta,
    }
