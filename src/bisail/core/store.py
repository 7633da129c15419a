"""One zarr store for every dataset bisail writes, with a schema per kind.

A store is a zarr group whose attributes say its ``kind`` and ``schema_version``; its rows' arrays
sit under ``data/`` (every one with the same first dimension, the rows) and bookkeeping under
``meta/``. A ``Schema`` names a kind's arrays (dtype and the sizes after the rows, ``None`` for a
size the attributes fix) and its required attributes; ``open_store`` checks a group against it, so a
store of another kind, an older schema, a missing array or a wrong shape is a one-line
``DatasetError`` that names the path, never a ``KeyError`` from deep inside a reader.

Kinds (their schemas live beside their readers): the motion-prior dataset (``datagen.store``,
written chunk by chunk and resumable), a task policy's demonstrations (``tasks.demos``) and a
language policy's (``tasks.lang_demos``), written whole. Either way a store is built under a
temporary name beside its path and renamed over it (``create_store``), so a kill never leaves a
half-made store under the real name.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import zarr

from bisail.core.errors import DatasetError
from bisail.core.files import TMP_MARK


@dataclass(frozen=True)
class ArraySpec:
    """One array of a store: ``name`` (``data/motion``), its ``dtype`` kind (``f`` float, ``i``
    signed integer, ``b`` bool) and its sizes after the first dimension (``None``: any)."""

    name: str
    dtype: str
    shape: tuple[int | None, ...] = ()


@dataclass(frozen=True)
class Schema:
    """A kind of store: what errors call it (``title``), its arrays, its required attributes, and
    whether stores written before bisail recorded kinds (no ``kind`` attribute) are read when their
    arrays fit (``legacy``)."""

    kind: str
    title: str
    version: int
    arrays: tuple[ArraySpec, ...]
    attrs: tuple[str, ...] = ()
    legacy: bool = True

    @property
    def header(self) -> dict[str, Any]:
        return {"kind": self.kind, "schema_version": self.version}

    def check(self, group: zarr.Group, path: Path) -> None:
        """Raise a ``DatasetError`` unless ``group`` is a store of this kind and version."""
        attrs = group.attrs
        kind = attrs.get("kind")
        if kind is None and not self.legacy:
            raise DatasetError(f"{path}: not a {self.title} (the store names no kind)")
        if kind is not None and kind != self.kind:
            raise DatasetError(f"{path}: not a {self.title} (a {kind} store)")
        version = attrs.get("schema_version", self.version if kind is None else None)
        if version != self.version:
            raise DatasetError(f"{path}: {self.title} schema {version}, expected {self.version}")
        missing = [a for a in self.attrs if a not in attrs]
        if missing:
            raise DatasetError(f"{path}: not a {self.title} (no attribute {missing[0]!r})")
        rows: int | None = None
        for spec in self.arrays:
            found = group.get(spec.name)
            if not isinstance(found, zarr.Array):
                raise DatasetError(f"{path}: not a {self.title} (no array {spec.name})")
            dims = tuple(found.shape)
            fits = len(dims) == 1 + len(spec.shape)
            fits = fits and all(s is None or s == d for s, d in zip(spec.shape, dims[1:], strict=True))
            if not fits:
                want = ", ".join(["M", *("*" if s is None else str(s) for s in spec.shape)])
                raise DatasetError(f"{path}: {spec.name} has shape {dims}, expected ({want})")
            if np.dtype(found.dtype).kind != spec.dtype:
                raise DatasetError(f"{path}: {spec.name} holds {found.dtype}, expected {_DTYPES[spec.dtype]} array")
            if spec.name.startswith("data/"):
                if rows is not None and dims[0] != rows:
                    raise DatasetError(f"{path}: {spec.name} has {dims[0]} rows, the store's other arrays {rows}")
                rows = dims[0]


_DTYPES = {"f": "a float", "i": "an integer", "b": "a bool"}


def create_store(path: str | Path, build: Callable[[zarr.Group], None], replace: bool = False) -> Path:
    """Make the store at ``path`` by ``build(group)`` on a new group under a temporary name beside it,
    then rename it there (over an existing store when ``replace``, else refusing one); a failure or a
    kill leaves ``path`` as it was. Temporary stores of killed creations are removed first."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}{TMP_MARK}{os.getpid()}")
    try:
        _remove_stale(path)  # first: a store a killed replacement had moved aside is back before the check
        if path.exists() and not replace:
            raise DatasetError(f"{path}: already exists; pass --resume to continue it, or choose another --out")
        path.parent.mkdir(parents=True, exist_ok=True)
        group = zarr.open_group(str(tmp), mode="w")
    except OSError as exc:
        raise DatasetError(f"{path}: cannot create the dataset here ({exc.strerror or exc})") from None
    old = path.with_name(f".{path.name}{TMP_MARK}old-{os.getpid()}")
    try:
        build(group)
        if path.exists():  # replace: the old store goes only once the new one is whole
            os.rename(path, old)
            os.rename(tmp, path)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.rename(tmp, path)
    except BaseException as exc:
        shutil.rmtree(tmp, ignore_errors=True)
        if old.exists() and not path.exists():  # moved aside, the new one not in: the old one goes back
            os.rename(old, path)
        if isinstance(exc, OSError):
            raise DatasetError(f"{path}: cannot create the dataset here ({exc.strerror or exc})") from None
        raise
    return path


def write_store(path: str | Path, schema: Schema, arrays: dict[str, np.ndarray], attrs: dict[str, Any]) -> Path:
    """A whole store of ``schema``'s kind: ``arrays`` (named as in the schema) and ``attrs``, made by
    ``create_store`` over whatever was at ``path``; checked against the schema before it is renamed."""

    def build(group: zarr.Group) -> None:
        for name, data in arrays.items():
            group.create_array(name, data=data)
        group.attrs.update({**attrs, **schema.header})
        schema.check(group, Path(path))

    return create_store(path, build, replace=True)


def open_store(path: str | Path, schema: Schema, mode: Literal["r", "r+"] = "r") -> zarr.Group:
    """The store at ``path``, checked against ``schema`` (see ``Schema.check``)."""
    path = Path(path)
    if not (path / "zarr.json").is_file():
        raise DatasetError(f"{path}: not a {schema.title} (no zarr group there)")
    try:
        group = zarr.open_group(str(path), mode=mode)
        schema.check(group, path)  # reads every array's metadata: a damaged one fails here, not in a reader
    except (OSError, ValueError, TypeError, KeyError) as exc:
        raise DatasetError(f"{path}: not a readable {schema.title} ({_first_line(exc)})") from None
    return group


def read_array(group: zarr.Group, name: str) -> np.ndarray:
    """The whole array ``name`` of a checked store, as numpy; a chunk that cannot be read is a
    ``DatasetError``."""
    found = group[name]
    assert isinstance(found, zarr.Array), name  # open_store checked it
    try:
        return np.asarray(found[:])
    except (OSError, ValueError, TypeError, KeyError) as exc:
        raise DatasetError(f"{found.store_path}: cannot read {name} ({_first_line(exc)})") from None


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def _remove_stale(path: Path) -> None:
    """Remove the temporary stores of creations of ``path`` whose process is gone (killed); a store
    that a killed replacement had moved aside, with nothing renamed in its place yet, goes back."""
    for tmp in sorted(path.parent.glob(f".{path.name}{TMP_MARK}*")):
        tag = tmp.name.rsplit(TMP_MARK, 1)[-1]
        pid = tag.removeprefix("old-")
        if not pid.isdigit() or _alive(int(pid)):
            continue
        if tag.startswith("old-") and not path.exists():
            os.rename(tmp, path)
        else:
            shutil.rmtree(tmp, ignore_errors=True)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True
