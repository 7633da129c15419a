"""Checkpoints: weights as safetensors plus a JSON file (config, normaliser, schedule, schema version).

Never pickle. Training state (optimizer, scheduler, RNG) is saved with ``torch.save`` of plain tensors
and numbers only, and read back with ``torch.load(weights_only=True)``.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import torch
from safetensors import SafetensorError
from safetensors.torch import load_file, save_file

from bisail.core.errors import CheckpointError

SCHEMA_VERSION = 1
WEIGHTS, CONFIG = "model.safetensors", "config.json"


def _atomic(path: Path, write: Any) -> None:
    tmp = path.with_name(path.name + ".tmp")
    write(tmp)
    os.replace(tmp, path)


def save_checkpoint(directory: str | Path, state_dict: dict[str, torch.Tensor], config: dict[str, Any]) -> Path:
    """Write ``model.safetensors`` and ``config.json`` (with ``schema_version``) into ``directory``."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    tensors = {k: v.detach().cpu().contiguous() for k, v in state_dict.items()}
    _atomic(directory / WEIGHTS, lambda p: save_file(tensors, str(p)))
    payload = {"schema_version": SCHEMA_VERSION, **config}
    _atomic(directory / CONFIG, lambda p: p.write_text(json.dumps(payload, indent=2)))
    return directory


def load_checkpoint(directory: str | Path, kind: str) -> tuple[dict[str, torch.Tensor], dict[str, Any]]:
    """Read a checkpoint of ``kind``; one-line ``CheckpointError`` when missing, corrupt or mismatched."""
    directory = Path(directory)
    config_path, weights_path = directory / CONFIG, directory / WEIGHTS
    if not config_path.is_file() or not weights_path.is_file():
        raise CheckpointError(f"{directory}: expected a checkpoint folder with {CONFIG} and {WEIGHTS}")
    try:
        config = json.loads(config_path.read_text())
    except json.JSONDecodeError as exc:
        raise CheckpointError(f"{config_path}: not valid JSON ({exc.msg} at line {exc.lineno})") from None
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
    return weights, config


def load_state_into(module: torch.nn.Module, weights: dict[str, torch.Tensor], where: Path) -> None:
    """Strictly load ``weights``; a missing, unexpected or misshaped tensor is a one-line error."""
    own = module.state_dict()
    missing, extra = sorted(set(own) - set(weights)), sorted(set(weights) - set(own))
    wrong = [k for k in set(own) & set(weights) if own[k].shape != weights[k].shape]
    if missing or extra or wrong:
        detail = (
            f"missing {missing[:3]}" if missing else f"unexpected {extra[:3]}" if extra else f"shape of {wrong[:3]}"
        )
        raise CheckpointError(f"{where}: weights do not fit the network in its config ({detail})")
    module.load_state_dict(weights)


def read_shared(config: dict[str, Any], directory: str | Path) -> tuple[Any, Any, str]:
    """The noise schedule, normaliser and embodiment every diffusion checkpoint carries."""
    from bisail.core.normalizer import MotionNormalizer
    from bisail.diffusion.schedule import NoiseSchedule

    try:
        schedule = NoiseSchedule.from_dict(config["schedule"])
        normalizer = MotionNormalizer.from_dict(config["normalizer"])
        return schedule, normalizer, str(config["embodiment"])
    except KeyError as exc:
        raise CheckpointError(f"{directory}: config.json lacks {exc}") from None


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
