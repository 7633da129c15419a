"""The shared vocabulary: motion layout, SE(3)/rot6d maths, the normaliser, errors.

Names are loaded on first use (PEP 562), so code that needs only the errors (the CLI, the
embodiment stage) does not pay for importing torch.
"""

from __future__ import annotations

import importlib
from typing import Any

from bisail.core.errors import (
    BisailError,
    CheckpointError,
    ConfigError,
    DatasetError,
    EmbodimentError,
    MissingDependencyError,
    ObjectiveError,
    ShapeError,
    TaskError,
)

_LAZY = {
    "bisail.core.motion": (
        "ARM_DIM",
        "HORIZON",
        "MOTION_DIM",
        "BimanualPoses",
        "arms",
        "check_motion",
        "decode",
        "encode",
    ),
    "bisail.core.normalizer": ("MotionNormalizer",),
    "bisail.core.rotations": (
        "hat",
        "make_pose",
        "matrix_to_quaternion",
        "matrix_to_rot6d",
        "pose_inverse",
        "quaternion_to_matrix",
        "rot6d_to_matrix",
        "se3_exp",
        "se3_log",
        "so3_exp",
        "so3_log",
    ),
}
_WHERE = {name: module for module, names in _LAZY.items() for name in names}

__all__ = [
    "BisailError",
    "CheckpointError",
    "ConfigError",
    "DatasetError",
    "EmbodimentError",
    "MissingDependencyError",
    "ObjectiveError",
    "ShapeError",
    "TaskError",
    *sorted(_WHERE),
]


def __getattr__(name: str) -> Any:
    if name in _WHERE:
        value = getattr(importlib.import_module(_WHERE[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'bisail.core' has no attribute {name!r}")
