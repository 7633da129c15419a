"""The shared vocabulary: motion layout, SE(3)/rot6d maths, the normaliser, errors."""

from bisail.core.errors import (
    BisailError,
    ConfigError,
    DatasetError,
    EmbodimentError,
    MissingDependencyError,
    ShapeError,
)
from bisail.core.motion import (
    ARM_DIM,
    HORIZON,
    MOTION_DIM,
    BimanualPoses,
    arms,
    check_motion,
    decode,
    encode,
)
from bisail.core.normalizer import MotionNormalizer
from bisail.core.rotations import (
    hat,
    make_pose,
    matrix_to_quaternion,
    matrix_to_rot6d,
    pose_inverse,
    quaternion_to_matrix,
    rot6d_to_matrix,
    se3_exp,
    se3_log,
    so3_exp,
    so3_log,
)

__all__ = [
    "ARM_DIM",
    "HORIZON",
    "MOTION_DIM",
    "BimanualPoses",
    "BisailError",
    "ConfigError",
    "DatasetError",
    "EmbodimentError",
    "MissingDependencyError",
    "MotionNormalizer",
    "ShapeError",
    "arms",
    "check_motion",
    "decode",
    "encode",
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
]
