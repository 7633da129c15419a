"""Dual-arm robots in MuJoCo: loading (MJCF/URDF), FK, Jacobians, manipulability, IK, collisions."""

from bisail.embodiment.collisions import Collisions, Contact
from bisail.embodiment.dualarm import DualArm
from bisail.embodiment.ik import IKResult, IKSettings
from bisail.embodiment.spec import RobotSpec, builtin_names, load_spec

__all__ = ["Collisions", "Contact", "DualArm", "IKResult", "IKSettings", "RobotSpec", "builtin_names", "load_spec"]
