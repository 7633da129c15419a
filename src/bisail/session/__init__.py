"""The online loop's stage: the safety gate every motion passes before it is executed, and the
export of an accepted motion as a timed joint trajectory (the ``Session`` itself comes here too)."""

from bisail.session.export import write_trajectory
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
    "SafetyConfig",
    "SafetyGate",
    "Selection",
    "Verdict",
    "Violation",
    "select",
    "write_trajectory",
]
