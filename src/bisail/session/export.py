"""Export of an accepted motion as a timed joint trajectory, for a real arm's controller.

The states are the ones the safety gate checked (the densified, IK-tracked trajectory), uniformly
timed. JSON (``.json``) holds the units, the joint names, the limits the gate applied, its verdict and
one point per state ``{t, q, qd, qdd, gripper}``; CSV (``.csv``) one row per state with the unit in
every column's name. Velocities and accelerations are central differences at rest before the first
state and after the last (``JointTrajectory.rates``). Only a motion that passed the gate is written,
atomically.
"""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import Any

import numpy as np

from bisail.core.errors import ConfigError
from bisail.core.files import CACHE_BYTES, finite_or_null, read_data, write_atomic
from bisail.session.safety import JointTrajectory, Limits, Verdict

FORMAT = "bisail.joint_trajectory"
VERSION = 1
UNITS = {
    "t": "s (from the motion's start)",
    "q": "rad (joint positions, in joint_names order)",
    "qd": "rad/s",
    "qdd": "rad/s^2",
    "gripper": "opening in [0, 1] (0 closed, 1 open), left then right",
}
SUFFIXES = (".json", ".csv")


def check_export_path(path: str | Path, option: str = "--export") -> Path:
    """Refuse, before any work, an export path whose format is not known by its suffix."""
    path = Path(path)
    if path.suffix.lower() not in SUFFIXES:
        raise ConfigError(f"{option} {path}: expected a .json or .csv file name (the format is read from it)")
    return path


def trajectory_document(traj: JointTrajectory, limits: Limits, verdict: Verdict, meta: dict[str, Any]) -> dict:
    """The JSON document of an accepted trajectory (see the module docstring)."""
    qd, qdd = traj.rates()
    points = [
        {"t": float(t), "q": q.tolist(), "qd": v.tolist(), "qdd": a.tolist(), "gripper": g.tolist()}
        for t, q, v, a, g in zip(traj.times, traj.q, qd, qdd, traj.grip, strict=True)
    ]
    return {
        "format": FORMAT,
        "version": VERSION,
        **meta,
        "duration_s": traj.duration,
        "period_s": traj.dt,
        "states_per_motion_step": traj.substeps,
        "units": UNITS,
        "joint_names": list(limits.joint_names),
        "limits": limits.to_dict(),
        "safety": verdict.to_dict(),
        "points": points,
    }


def trajectory_csv(traj: JointTrajectory, limits: Limits) -> str:
    """One row per state: time, positions, velocities, accelerations, grippers (units in the header)."""
    qd, qdd = traj.rates()
    names = limits.joint_names
    header = ["t [s]", *(f"{n} [rad]" for n in names), *(f"{n} velocity [rad/s]" for n in names),
              *(f"{n} acceleration [rad/s^2]" for n in names), "left gripper [0 closed..1 open]",
              "right gripper [0 closed..1 open]"]  # fmt: skip
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(header)
    rows = np.concatenate([traj.times[:, None], traj.q, qd, qdd, traj.grip], axis=1)
    writer.writerows([[repr(float(v)) for v in row] for row in rows])
    return out.getvalue()


def write_trajectory(
    path: str | Path,
    traj: JointTrajectory | None,
    limits: Limits,
    verdict: Verdict,
    meta: dict[str, Any] | None = None,
    option: str = "--export",
) -> Path:
    """Write an accepted trajectory to ``path`` (``.json`` or ``.csv``), atomically. A trajectory the
    gate failed is refused: only what passed may be sent to a robot."""
    path = check_export_path(path, option)
    if not verdict.ok or traj is None:
        raise ConfigError(
            f"{option} {path}: the motion failed the safety gate ({', '.join(verdict.failed)}); nothing written"
        )
    if path.suffix.lower() == ".json":
        text = json.dumps(finite_or_null(trajectory_document(traj, limits, verdict, meta or {})), indent=1,
                          allow_nan=False)  # fmt: skip
    else:
        text = trajectory_csv(traj, limits)
    return write_atomic(path, text, option)


def read_trajectory(path: str | Path) -> tuple[JointTrajectory, list[str]]:
    """Read an exported JSON trajectory back: the trajectory (without targets or contacts) and its
    joint names."""
    doc = read_data(path, "trajectory file", fmt="json", max_bytes=CACHE_BYTES)
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise ConfigError(f"{path}: not a {FORMAT} file (expected 'format': '{FORMAT}')")
    if doc.get("version") != VERSION:
        raise ConfigError(f"{path}: {FORMAT} version {doc.get('version')!r}, this bisail reads version {VERSION}")
    try:
        q = np.array([p["q"] for p in doc["points"]], dtype=np.float64)
        grip = np.array([p["gripper"] for p in doc["points"]], dtype=np.float64)
        traj = JointTrajectory(q, grip, float(doc["duration_s"]), int(doc["states_per_motion_step"]))
        names = [str(n) for n in doc["joint_names"]]
    except (KeyError, TypeError, ValueError) as exc:
        raise ConfigError(f"{path}: malformed {FORMAT} file ({exc})") from None
    return traj, names
