"""Perception for embodied augmentation: named 3D keypoints from images, behind one protocol.

``Perception.keypoints(scene) -> {name: (3,) world point}``. The simulator's, ``RenderedPerception``,
lives in ``bisail.tasks.perception`` (reasoning imports no simulator): it renders the task scene's
RGB-D and segmentation images and names per object its visible centroid, highest point and top.

A real detector plugs in behind the same protocol: implement ``keypoints(scene)`` with, e.g.,
DINOv2 features + SAM masks on the robot's RGB-D camera, back-project each mask's pixels with the
camera's intrinsics and extrinsics the same way (``bisail.core.camera.back_project``), and name the masks with the
scene's object names (open-vocabulary detection prompted with them).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from bisail.core.camera import back_project  # noqa: F401  (a real detector back-projects its masks with it)
from bisail.core.scene import Scene


class Perception(Protocol):
    def keypoints(self, scene: Scene) -> dict[str, np.ndarray]: ...
