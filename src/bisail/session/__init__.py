"""The online loop's stage: the ``Session`` (say -> reason -> modulate -> safety gate -> execute ->
reflect; accept, undo, history), the safety gate every motion passes before it is executed, and the
export of an accepted motion as a timed joint trajectory."""

from bisail.session.export import write_trajectory
from bisail.session.loop import Round, RoundOutcome, Session, task_config, unadapted_motion
from bisail.session.safety import (
    CHECKS,
    JointTrajectory,
    Limits,
    SafetyConfig,
    SafetyGate,
    Selection,
    Verdict,
    Violation,
    select,
)

__all__ = [
    "CHECKS",
    "JointTrajectory",
    "Limits",
    "Round",
    "RoundOutcome",
    "SafetyConfig",
    "SafetyGate",
    "Selection",
    "Session",
    "Verdict",
    "Violation",
    "select",
    "task_config",
    "unadapted_motion",
    "write_trajectory",
]
