"""bisail: correct a dual-arm robot's learned skill by talking to it (BiSAIL)."""

import os as _os

# MuJoCo picks its GL backend when it is first imported; without a display, render through EGL.
if not _os.environ.get("DISPLAY"):
    _os.environ.setdefault("MUJOCO_GL", "egl")

__version__ = "0.1.0"
