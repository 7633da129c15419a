"""The scene description now lives in ``bisail.core.scene`` (the online stages' shared vocabulary);
re-exported here so the old import path keeps working."""

from bisail.core.scene import PERSON, SIDE_NAMES, HeldPoint, Role, Scene, SceneObject, Shape, StartState

__all__ = ["PERSON", "SIDE_NAMES", "HeldPoint", "Role", "Scene", "SceneObject", "Shape", "StartState"]
