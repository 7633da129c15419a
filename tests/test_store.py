"""One zarr store for every dataset (``bisail.core.store``): a schema per kind, checked on open, and
stores made under a temporary name so a failure or a kill leaves what was there. Read back with zarr
itself where it matters, so the format is the one a user's own script sees."""

import os

import numpy as np
import pytest
import torch
import zarr

from bisail.core.errors import DatasetError
from bisail.core.files import TMP_MARK
from bisail.core.store import ArraySpec, Schema, create_store, open_store, read_array, write_store
from bisail.tasks.demos import SCHEMA as DEMOS
from bisail.tasks.demos import Demos, load_demos, save_demos
from bisail.tasks.lang_demos import SCHEMA as LANG_DEMOS

PAIRS = Schema("test.pairs", "pair set", 2, (ArraySpec("data/x", "f", (2,)), ArraySpec("data/k", "i")), ("name",))


def _pairs(rows: int = 3) -> dict[str, np.ndarray]:
    return {"data/x": np.arange(2 * rows, dtype=np.float32).reshape(rows, 2), "data/k": np.arange(rows)}


def test_a_written_store_is_a_plain_zarr_group_with_its_kind(tmp_path):
    path = write_store(tmp_path / "p.zarr", PAIRS, _pairs(), {"name": "a"})
    group = zarr.open_group(str(path), mode="r")
    assert dict(group.attrs) == {"name": "a", "kind": "test.pairs", "schema_version": 2}
    assert np.array_equal(np.asarray(group["data/x"][:]), _pairs()["data/x"])
    assert np.array_equal(read_array(open_store(path, PAIRS), "data/k"), [0, 1, 2])


@pytest.mark.parametrize(
    ("arrays", "attrs", "message"),
    [
        ({"data/x": np.zeros((3, 2), np.float32)}, {"name": "a"}, "not a pair set (no array data/k)"),
        ({**_pairs(), "data/x": np.zeros((3, 4), np.float32)}, {"name": "a"}, "(3, 4), expected (M, 2)"),
        ({**_pairs(), "data/k": np.zeros(3, np.float32)}, {"name": "a"}, "holds float32, expected an integer array"),
        ({**_pairs(), "data/k": np.arange(4)}, {"name": "a"}, "data/k has 4 rows, the store's other arrays 3"),
        (_pairs(), {}, "not a pair set (no attribute 'name')"),
        (_pairs(), {"name": "a", "kind": "bisail.demos"}, "not a pair set (a bisail.demos store)"),
        (_pairs(), {"name": "a", "kind": "test.pairs", "schema_version": 1}, "pair set schema 1, expected 2"),
    ],
)
def test_open_refuses_what_does_not_fit_the_schema_in_one_line(tmp_path, arrays, attrs, message):
    path = tmp_path / "bad.zarr"
    group = zarr.open_group(str(path), mode="w")
    for name, data in arrays.items():
        group.create_array(name, data=data)
    group.attrs.update(attrs)
    with pytest.raises(DatasetError) as err:
        open_store(path, PAIRS)
    assert str(err.value).startswith(str(path)) and message in str(err.value)
    assert "\n" not in str(err.value)


def test_a_store_from_before_kinds_is_read_when_its_arrays_fit(tmp_path):
    path = tmp_path / "old.zarr"
    group = zarr.open_group(str(path), mode="w")
    for name, data in _pairs().items():
        group.create_array(name, data=data)
    group.attrs["name"] = "old"
    assert open_store(path, PAIRS).attrs["name"] == "old"
    strict = Schema("test.pairs", "pair set", 2, PAIRS.arrays, legacy=False)
    with pytest.raises(DatasetError, match="names no kind"):
        open_store(path, strict)
    with pytest.raises(DatasetError, match="no zarr group there"):
        open_store(tmp_path / "missing.zarr", PAIRS)


def test_a_failed_write_leaves_the_store_that_was_there(tmp_path):
    path = write_store(tmp_path / "p.zarr", PAIRS, _pairs(), {"name": "first"})
    with pytest.raises(DatasetError, match="data/x has shape"):  # checked before the rename
        write_store(path, PAIRS, {**_pairs(), "data/x": np.zeros((3, 5), np.float32)}, {"name": "second"})
    assert open_store(path, PAIRS).attrs["name"] == "first"
    assert [p.name for p in tmp_path.iterdir()] == ["p.zarr"]  # no temporary store left beside it
    write_store(path, PAIRS, _pairs(5), {"name": "second"})
    assert read_array(open_store(path, PAIRS), "data/k").tolist() == [0, 1, 2, 3, 4]


def test_create_refuses_an_existing_store_and_cleans_up_after_killed_creations(tmp_path):
    path = write_store(tmp_path / "p.zarr", PAIRS, _pairs(), {"name": "kept"})
    with pytest.raises(DatasetError, match="already exists"):
        create_store(path, lambda group: None)
    dead = 2**22 + 12345  # above the kernel's default pid_max: no such process
    assert not os.path.exists(f"/proc/{dead}")
    # a replacement killed after moving the old store aside and before renaming the new one in: the old one
    # comes back on the next creation; a half-built temporary store of a killed creation is removed
    os.rename(path, tmp_path / f".p.zarr{TMP_MARK}old-{dead}")
    (tmp_path / f".p.zarr{TMP_MARK}{dead}").mkdir()
    with pytest.raises(DatasetError, match="already exists"):
        create_store(path, lambda group: None)
    assert open_store(path, PAIRS).attrs["name"] == "kept"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p.zarr"]


def test_demo_sets_are_stores_of_their_kind(tmp_path):
    demos = Demos(torch.zeros(4, 16, 20), torch.ones(4, 3), np.arange(4), "bowl_shelve", "aloha", 6)
    path = save_demos(demos, tmp_path / "d.zarr", ["a", "b", "c"])
    assert zarr.open_group(str(path), mode="r").attrs["kind"] == DEMOS.kind
    back = load_demos(path)
    assert torch.equal(back.obs, demos.obs) and back.seeds.tolist() == [0, 1, 2, 3] and back.attempts == 6
    with pytest.raises(DatasetError, match="not a language demo dataset written by 'bisail train lang-policy'"):
        open_store(path, LANG_DEMOS)  # a policy's demos lack the language columns
    group = zarr.open_group(str(path), mode="r+")
    group.attrs["kind"] = LANG_DEMOS.kind
    with pytest.raises(DatasetError, match=r"not a demo dataset .* \(a bisail.lang_demos store\)"):
        load_demos(path)


def test_a_damaged_store_is_a_one_line_error_not_a_traceback(tmp_path):
    demos = Demos(torch.zeros(2, 16, 20), torch.ones(2, 3), np.arange(2), "bowl_shelve", "aloha", 2)
    path = save_demos(demos, tmp_path / "d.zarr", ["a", "b", "c"])
    (path / "data" / "motion" / "zarr.json").write_text("{ not json")
    with pytest.raises(DatasetError, match=r"d\.zarr: not a readable demo dataset"):
        load_demos(path)
    path = save_demos(demos, tmp_path / "e.zarr", ["a", "b", "c"])
    zarr.open_group(str(path), mode="r+").attrs["attempts"] = "many"
    with pytest.raises(DatasetError, match="'attempts' attribute is 'many', expected a count"):
        load_demos(path)


def test_a_replacement_that_fails_after_moving_the_old_store_aside_puts_it_back(tmp_path, monkeypatch):
    path = write_store(tmp_path / "p.zarr", PAIRS, _pairs(), {"name": "first"})
    real = os.rename
    calls = []

    def rename(a, b):  # the second rename (the new store into place) fails, as a full disk would
        calls.append((a, b))
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        real(a, b)

    monkeypatch.setattr(os, "rename", rename)
    with pytest.raises(DatasetError, match="cannot create the dataset here"):
        write_store(path, PAIRS, _pairs(5), {"name": "second"})
    monkeypatch.setattr(os, "rename", real)
    assert open_store(path, PAIRS).attrs["name"] == "first"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p.zarr"]
