"""The motion dataset on disk: a zarr group, written chunk by chunk, safe to kill and resume.

Layout (``M`` motions, chunk size ``C``, ``nq`` arm joints)::

    data/motion        (M, N, 20) float32   relative Motion layout (DESIGN.md)
    data/start_pose    (M, 2, 4, 4) float32 absolute start poses of the end effectors (world frame)
    data/q             (M, N, nq) float32   joint trajectories
    data/pairing       (M,) int8            symmetric / mirrored / independent
    data/gripper       (M,) int8            open / closed / open->close / close->open
    meta/chunk_done    (M / C,) bool        set last, after the chunk's data
    meta/rejections    (M / C, R) int64     rejection counts by reason, per chunk
    meta/attempts      (M / C,) int64       candidates drawn, per chunk
    dexterity.npz                           the dexterity map the motions were drawn from

Chunk ``i`` owns rows ``[i C, (i + 1) C)``, which are exactly one zarr chunk of every array, and
zarr's local store writes each chunk file atomically (temporary file, then rename); ``chunk_done``
is written only after the data, so a chunk is either whole or redone on ``--resume``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Literal

import numpy as np
import zarr

from bisail.core.errors import DatasetError
from bisail.core.motion import MOTION_DIM
from bisail.core.store import ArraySpec, Schema, create_store, open_store
from bisail.datagen.config import DatagenConfig
from bisail.datagen.pipeline import GRIPPER_PATTERNS, PAIRINGS, REASONS, ChunkResult

SCHEMA_VERSION = 1
# The motion-prior dataset's kind (``bisail.core.store``); datasets written before stores named their
# kind are read when their arrays fit.
SCHEMA = Schema(
    kind="bisail.motion_dataset",
    title="bisail motion dataset",
    version=SCHEMA_VERSION,
    arrays=(
        ArraySpec("data/motion", "f", (None, MOTION_DIM)),
        ArraySpec("data/start_pose", "f", (2, 4, 4)),
        ArraySpec("data/q", "f", (None, None)),
        ArraySpec("data/pairing", "i"),
        ArraySpec("data/gripper", "i"),
        ArraySpec("meta/chunk_done", "b"),
        ArraySpec("meta/rejections", "i", (len(REASONS),)),
        ArraySpec("meta/attempts", "i"),
    ),
    attrs=("embodiment", "n_motions", "chunk_size", "config"),
)


class MotionStore:
    """A motion dataset being written (``create``/``resume``) or read (``open``)."""

    def __init__(self, path: Path, group: zarr.Group) -> None:
        self.path, self.group = path, group
        self.attrs: dict[str, Any] = dict(group.attrs)

    @property
    def n_motions(self) -> int:
        return int(self.attrs["n_motions"])

    @property
    def chunk_size(self) -> int:
        return int(self.attrs["chunk_size"])

    @property
    def n_chunks(self) -> int:
        return math.ceil(self.n_motions / self.chunk_size)

    @property
    def embodiment(self) -> str:
        return str(self.attrs["embodiment"])

    @property
    def config(self) -> DatagenConfig:
        return DatagenConfig.from_dict(self.attrs["config"])

    @property
    def dexterity_path(self) -> Path:
        return self.path / "dexterity.npz"

    def chunk_rows(self, index: int) -> slice:
        return slice(index * self.chunk_size, min((index + 1) * self.chunk_size, self.n_motions))

    @classmethod
    def create(
        cls, path: str | Path, embodiment: str, robot_source: str, cfg: DatagenConfig, n_motions: int, nq: int
    ) -> MotionStore:
        # Built under a temporary name and renamed whole (``create_store``): a kill before the rename leaves no
        # dataset, a kill after it leaves one that --resume accepts (the issue-15 kill in the first 50 ms).
        path = create_store(path, lambda group: cls._layout(group, embodiment, robot_source, cfg, n_motions, nq))
        return cls(path, zarr.open_group(str(path), mode="r+"))

    @staticmethod
    def _layout(
        group: zarr.Group, embodiment: str, robot_source: str, cfg: DatagenConfig, n_motions: int, nq: int
    ) -> None:
        c, n, chunks = cfg.chunk_size, cfg.steps, math.ceil(n_motions / cfg.chunk_size)
        group.create_array("data/motion", shape=(n_motions, n, MOTION_DIM), chunks=(c, n, MOTION_DIM), dtype="float32")
        group.create_array("data/start_pose", shape=(n_motions, 2, 4, 4), chunks=(c, 2, 4, 4), dtype="float32")
        group.create_array("data/q", shape=(n_motions, n, nq), chunks=(c, n, nq), dtype="float32")
        group.create_array("data/pairing", shape=(n_motions,), chunks=(c,), dtype="int8", fill_value=-1)
        group.create_array("data/gripper", shape=(n_motions,), chunks=(c,), dtype="int8", fill_value=-1)
        group.create_array("meta/chunk_done", shape=(chunks,), chunks=(1,), dtype="bool", fill_value=False)
        group.create_array("meta/rejections", shape=(chunks, len(REASONS)), chunks=(1, len(REASONS)), dtype="int64")
        group.create_array("meta/attempts", shape=(chunks,), chunks=(1,), dtype="int64")
        group.attrs.update(
            {
                **SCHEMA.header,
                "embodiment": embodiment,
                "robot_source": robot_source,
                "n_motions": n_motions,
                "chunk_size": c,
                "seed": cfg.seed,
                "config": cfg.to_dict(),
                "reasons": list(REASONS),
                "pairings": list(PAIRINGS),
                "gripper_patterns": list(GRIPPER_PATTERNS),
                "layout": "motion (M,N,20): per arm [pos 3 | rot6d 6 | gripper 1], left 0:10, right 10:20, "
                "relative to the start pose",
            }
        )

    @classmethod
    def open(cls, path: str | Path, mode: Literal["r", "r+"] = "r") -> MotionStore:
        return cls(Path(path), open_store(path, SCHEMA, mode))

    @classmethod
    def resume(cls, path: str | Path, embodiment: str, cfg: DatagenConfig, n_motions: int) -> MotionStore:
        store = cls.open(path, mode="r+")
        if store.embodiment != embodiment:
            raise DatasetError(
                f"{path}: holds motions of '{store.embodiment}', not '{embodiment}'; nothing was changed"
            )
        if store.n_motions != n_motions:
            raise DatasetError(
                f"{path}: was started for {store.n_motions} motions, not {n_motions}; nothing was changed"
            )
        # through from_dict: a dataset written before a setting existed holds its default
        if _canonical(store.config.to_dict()) != _canonical(cfg.to_dict()):
            raise DatasetError(f"{path}: was started with another datagen config; nothing was changed")
        return store

    def done(self) -> np.ndarray:
        """``(n_chunks,)`` bool: chunks completely written."""
        return np.asarray(self.array("meta/chunk_done")[:])

    def write_chunk(self, result: ChunkResult, mark_done: bool = True) -> None:
        """Write one chunk's rows, then (unless told not to, for failure tests) mark it done."""
        rows = self.chunk_rows(result.index)
        if rows.stop - rows.start != len(result.motion):
            raise DatasetError(
                f"chunk {result.index}: expected {rows.stop - rows.start} motions, got {len(result.motion)}"
            )
        data = self.array
        data("data/motion")[rows] = result.motion
        data("data/start_pose")[rows] = result.start_pose
        data("data/q")[rows] = result.q
        data("data/pairing")[rows] = result.pairing
        data("data/gripper")[rows] = result.gripper
        data("meta/rejections")[result.index] = result.rejections
        data("meta/attempts")[result.index] = result.attempts
        if mark_done:
            data("meta/chunk_done")[result.index] = True

    def array(self, name: str) -> zarr.Array:
        """The array at ``name`` (``data/motion``, ``meta/chunk_done`` ...)."""
        found = self.group[name]
        if not isinstance(found, zarr.Array):
            raise DatasetError(f"{self.path}: {name} is a group, expected an array")
        return found

    def summary(self) -> dict[str, Any]:
        done = self.done()
        rejections = np.asarray(self.array("meta/rejections")[:])[done].sum(axis=0)
        attempts = int(np.asarray(self.array("meta/attempts")[:])[done].sum())
        valid = sum(self.chunk_rows(int(i)).stop - self.chunk_rows(int(i)).start for i in np.flatnonzero(done))
        return {
            "embodiment": self.embodiment,
            "n_motions": self.n_motions,
            "valid_written": int(valid),
            "chunks_done": int(done.sum()),
            "chunks": self.n_chunks,
            "attempts": attempts,
            "rejection_rate": 1 - valid / attempts if attempts else 0.0,
            "rejections": {r: int(v) for r, v in zip(REASONS, rejections, strict=True)},
        }


def is_empty_shell(path: Path) -> bool:
    """Whether ``path`` is a zarr group that an older bisail, killed while creating it, left without its
    attributes and without any data (only ``zarr.json`` metadata files): nothing to lose in redoing it."""
    if not (path / "zarr.json").is_file():
        return False
    if any(f.name != "zarr.json" for f in path.rglob("*") if f.is_file()):
        return False
    try:
        return "schema_version" not in zarr.open_group(str(path), mode="r").attrs
    except (OSError, ValueError, TypeError, KeyError):
        return False


def _canonical(data: dict) -> str:
    return json.dumps(json.loads(json.dumps(data)), sort_keys=True)
