"""The interactive web app (``bisail app``): a viser server on top of ``bisail.session``.

Every browser tab is its own ``Session`` with its own GUI: the task scene in 3D (the robot and the
objects from the task's MuJoCo scene model, regions and keypoints), a feedback box, the round's
ESA-CoT steps, Objective, candidate population, safety verdict and outcome, playback of the motion
before and after, and Accept / Undo / Try again with downloads of the history and accepted motion.
Nothing imports this package but the CLI.
"""

from bisail.app.server import App, AppSettings, serve

__all__ = ["App", "AppSettings", "serve"]
