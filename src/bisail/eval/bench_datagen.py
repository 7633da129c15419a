"""``bisail bench datagen``: valid motions per second, per-stage time split and rejection rate,
with one worker as the baseline measured in the same run."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path
from typing import Any

from bisail.datagen import DatagenConfig, run_datagen
from bisail.datagen.run import ensure_dexterity_map
from bisail.embodiment import DualArm


def bench_datagen(
    robot: str,
    motions: int,
    workers: int,
    repeats: int = 1,
    map_path: Path | None = None,
    cfg: DatagenConfig | None = None,
    log=print,
) -> dict[str, Any]:
    """Generate ``motions`` with 1 worker and with ``workers``; report the medians over ``repeats``.

    The dexterity map is computed (or read from ``map_path``) once, outside the timed runs.
    """
    cfg = cfg or DatagenConfig()
    work = Path(tempfile.mkdtemp(prefix="bisail-bench-"))
    try:
        map_file = ensure_dexterity_map(work / "dexterity.npz", DualArm.load(robot), robot, cfg, workers, map_path, log)
        rows: dict[str, dict[str, float]] = {}
        settings = [1] + ([workers] if workers > 1 else [])
        for n in settings:
            runs = []
            for r in range(repeats):
                log(f"run {r + 1}/{repeats} with {n} worker(s): {motions} motions")
                runs.append(run_datagen(robot, work / f"w{n}_r{r}.zarr", motions, cfg, workers=n, map_path=map_file))
            runs.sort(key=lambda s: s["valid_per_s"])
            median = runs[len(runs) // 2]
            stage = median["stage_seconds"]
            total = sum(stage.values()) or 1.0
            rows[f"{n} worker{'s' if n > 1 else ''}"] = {
                "valid_motions_per_s": median["valid_per_s"],
                "elapsed_s": median["elapsed_s"],
                "rejection_rate": median["rejection_rate"],
                **{f"share_{k}": v / total for k, v in stage.items()},
            }
        return {
            "robot": robot,
            "motions": motions,
            "repeats": repeats,
            "rows": rows,
            "rejections": median["rejections"],
        }
    finally:
        shutil.rmtree(work, ignore_errors=True)
