"""The hardening harness (issue 15): every CLI command over a generated corpus of hostile inputs.

Each probe runs the real ``bisail`` entry point in this process (``bisail.cli.main``, the same code a
shell runs) and must end with exit code 2, exactly one stderr line starting ``bisail: error:`` that
names the input, no traceback, in bounded time, and nothing half-written left behind. The corpus is
generated: deep nesting (100,000 levels), non-UTF-8 bytes, files just over the size limit, NaN,
infinite and huge numbers, negative and zero counts and seeds, output paths that are a folder, under a
file or on a read-only filesystem, and corrupted checkpoints. Kill-at-random-moment tests check that
an interrupted ``datagen run`` always resumes to the uninterrupted dataset, and an interrupted
``train prior`` to the uninterrupted run's weights, bit for bit.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from bisail.cli import main
from bisail.core.errors import BisailError, ConfigError
from bisail.core.files import (
    MAX_DEPTH,
    MAX_MESH_BYTES,
    MAX_TEXT_BYTES,
    MAX_XML_DEPTH,
    TMP_MARK,
    loads_json,
    loads_yaml,
    read_data,
    read_xml,
    write_atomic,
    xml_depth,
)
from bisail.embodiment.spec import BUILTIN_DIR, MAX_DESCRIPTION_BYTES

DEEP = 100_000
SECONDS_PER_PROBE = 20.0  # the slowest probes build a task scene first; none may hang
READ_ONLY = Path("/proc")  # not writable even by root


@dataclass(frozen=True)
class Probe:
    args: tuple[str, ...]
    needle: str  # the input the one-line error must name


def run_main(*args: str) -> tuple[int, str, str, float]:
    """``bisail ARGS`` in this process: exit code, stdout, stderr, seconds. An exception escaping
    ``main`` is a traceback a user would see, and fails the probe."""
    out, err = io.StringIO(), io.StringIO()
    start = time.perf_counter()
    code = 0
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            main(list(args))
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else 1
    return code, out.getvalue(), err.getvalue(), time.perf_counter() - start


# -- the corpus --------------------------------------------------------------------------------------


def _aloha() -> dict:
    return yaml.safe_load((BUILTIN_DIR / "aloha.yaml").read_text())


def _descriptions(root: Path) -> dict[str, Path]:
    """Hostile robot descriptions, each one named for what is wrong with it."""
    root.mkdir()
    files: dict[str, str | bytes] = {
        "deep.json": "[" * DEEP + "]" * DEEP,
        "deep_flow.yaml": "a: " + "[" * DEEP + "]" * DEEP,
        "deep_seq.yaml": "- " * DEEP + "x",
        "deep_block.yaml": "".join(" " * i + f"k{i}:\n" for i in range(400)) + " " * 400 + "x: 1\n",
        "binary.yaml": bytes(range(256)) * 8,
        "latin1.json": '{"name": "caf\xe9"}'.encode("latin-1"),
        "oversize.yaml": "# " + "x" * MAX_DESCRIPTION_BYTES + "\nname: big\n",
        "laughs.yaml": "a: &a [x, x, x, x, x, x, x, x, x, x]\n"
        + "".join(f"{c}: &{c} [{', '.join(['*' + p] * 10)}]\n" for p, c in zip("abcdefgh", "bcdefghi", strict=True))
        + "arms: *i\n",
        "list.yaml": "- a\n- b\n",
        "empty.yaml": "",
        "nan.json": '{"name": "x", "transform": {"pos": [NaN, 0, 0]}}',
    }
    for name, text in files.items():
        (root / name).write_bytes(text if isinstance(text, bytes) else text.encode())
    desc = _aloha()
    desc["model"] = str(BUILTIN_DIR / desc["model"]) if not desc["model"].startswith("pkg://") else desc["model"]
    variants = {
        "zero_quat.yaml": lambda d: d["transform"].update(quat=[0, 0, 0, 0]),
        "zero_ee_quat.yaml": lambda d: d["arms"]["left"]["ee"].update(quat=[0.0, 0.0, 0.0, 0.0]),
        "huge_pos.yaml": lambda d: d["transform"].update(pos=[1e308, 1e308, 1e308]),
        "inf_pos.yaml": lambda d: d["transform"].update(pos=[float("inf"), 0, 0]),
        "home_99.yaml": lambda d: d["arms"]["left"].update(home=[99.0, -0.96, 1.16, 0.0, -0.3, 0.0]),
        "home_nan.yaml": lambda d: d["arms"]["right"].update(home=[float("nan")] * 6),
        "gripper_is_arm.yaml": lambda d: d["arms"]["left"]["gripper"].update(
            joints=["vx300s_left/waist", "vx300s_left/right_finger"]
        ),
        "joint_twice.yaml": lambda d: d["arms"]["left"].update(joints=["vx300s_left/waist"] * 6),
        "unknown_field.yaml": lambda d: d.update(exec="import os"),
    }
    for name, change in variants.items():
        d = _aloha()
        change(d)
        (root / name).write_text(yaml.safe_dump(d))
    return {p.name: p for p in root.iterdir()}


def _sparse(path: Path, size: int) -> Path:
    with path.open("wb") as handle:  # a hole: the size without the disk space
        handle.truncate(size)
    return path


def _models(root: Path) -> dict[str, Path]:
    """Robot descriptions naming hostile URDF / MJCF models, each named for what is wrong with its model."""
    import gym_aloha

    root.mkdir()
    aloha_xml = Path(gym_aloha.__file__).parent / "assets" / "bimanual_viperx_transfer_cube.xml"
    _sparse(root / "huge.stl", MAX_MESH_BYTES + 1)
    _sparse(root / "huge.obj", MAX_MESH_BYTES + 1)
    (root / "inner").mkdir()
    models: dict[str, str | bytes] = {
        "deep.xml": "<mujoco>" + "<body>" * DEEP + "</body>" * DEEP + "</mujoco>",
        "latin1.xml": '<mujoco model="caf\xe9"/>'.encode("latin-1"),
        "truncated.xml": aloha_xml.read_text()[: len(aloha_xml.read_text()) // 2],
        "entities.xml": '<!DOCTYPE m [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;">]><mujoco model="&b;"/>',
        "huge_mesh.xml": '<mujoco><asset><mesh name="m" file="huge.stl"/></asset><worldbody/></mujoco>',
        "includes_deep.xml": '<mujoco><include file="inner/deep_include.xml"/></mujoco>',
        "inner/deep_include.xml": "<mujoco>" + "<body>" * 1000 + "</body>" * 1000 + "</mujoco>",
        "bad_geom.xml": '<mujoco><worldbody><geom type="teapot" size="1"/></worldbody></mujoco>',
        "deep.urdf": '<robot name="r">' + "<link>" * DEEP + "</link>" * DEEP + "</robot>",
        "truncated.urdf": '<robot name="r"><link name="a"><visual><geometry><box size="1 1',
        "huge_mesh.urdf": '<robot name="r"><link name="a"><visual><geometry><mesh filename="huge.obj"/></geometry>'
        "</visual></link></robot>",
    }
    descriptions = {}
    for name, text in models.items():
        (root / name).write_bytes(text if isinstance(text, bytes) else text.encode())
        if name.startswith("inner/"):
            continue
        if name.endswith(".urdf"):  # one model per arm, as dual_panda
            desc = yaml.safe_load((BUILTIN_DIR / "dual_panda.yaml").read_text())
            for arm in desc["arms"].values():
                arm["model"] = str(root / name)
        else:
            desc = _aloha()
            desc["model"] = str(root / name)
        path = root / f"robot-{name}.yaml"
        path.write_text(yaml.safe_dump(desc))
        descriptions[name] = path
    return descriptions


def _objectives(root: Path) -> dict[str, Path]:
    root.mkdir()
    good = {"coordination": "sym", "terms": [{"kind": "offset", "point": "left", "direction": "up", "distance": 0.1}]}
    texts: dict[str, str | bytes] = {
        "deep.json": "[" * DEEP + "]" * DEEP,
        "deep_object.json": '{"a":' * DEEP + "1" + "}" * DEEP,
        "binary.json": b"\xff\xfe\x00\x81" * 100,
        "oversize.json": json.dumps({**good, "rationale": "x" * MAX_TEXT_BYTES}),
        "nan_distance.json": json.dumps(good).replace("0.1", "NaN"),
        "inf_weight.json": json.dumps({**good, "terms": [{**good["terms"][0], "weight": 1}]}).replace(
            '"weight": 1', '"weight": Infinity'
        ),
        "huge_direction.json": json.dumps(
            {**good, "terms": [{**good["terms"][0], "direction": [1e308, 1e308, 1e308]}]}
        ),
        "zero_direction.json": json.dumps({**good, "terms": [{**good["terms"][0], "direction": [0, 0, 0]}]}),
        "code.json": json.dumps({**good, "terms": [{"kind": "python", "code": "__import__('os').system('x')"}]}),
        "list.json": "[1, 2]",
        "empty.json": "",
    }
    for name, text in texts.items():
        (root / name).write_bytes(text if isinstance(text, bytes) else text.encode())
    return {p.name: p for p in root.iterdir()}


def _checkpoints(root: Path) -> tuple[Path, dict[str, Path]]:
    """A tiny valid prior, and corrupted copies of it."""
    from bisail.core.normalizer import MotionNormalizer
    from bisail.diffusion import BMPConfig, MotionPrior
    from bisail.diffusion.schedule import NoiseSchedule

    good = root / "good"
    torch.manual_seed(0)
    norm = MotionNormalizer.fit(torch.randn(64, 16, 20))
    MotionPrior.create(BMPConfig(width=16, layers=1, heads=2), NoiseSchedule(), norm, "aloha").save(good)

    def variant(name: str, config=None, weights=None) -> Path:
        path = root / name
        shutil.copytree(good, path)
        if config is not None:
            data = json.loads((good / "config.json").read_text())
            config(data)
            (path / "config.json").write_text(json.dumps(data))
        if weights is not None:
            weights(path / "model.safetensors")
        return path

    def nan_weights(p: Path) -> None:
        from safetensors.torch import load_file, save_file

        w = load_file(str(p))
        first = sorted(w)[0]
        w[first] = torch.full_like(w[first], float("nan"))
        save_file(w, str(p))

    flat = lambda d: d["normalizer"].update(high=d["normalizer"]["low"])  # noqa: E731
    out = {
        "width_1e7": variant("width_1e7", lambda d: d["network"].update(width=10**7, heads=1)),
        "layers_1e6": variant("layers_1e6", lambda d: d["network"].update(layers=10**6)),
        "horizon_1e5": variant("horizon_1e5", lambda d: d["network"].update(horizon=10**5)),
        "width_4096": variant("width_4096", lambda d: d["network"].update(width=4096)),
        "horizon_512": variant("horizon_512", lambda d: d["network"].update(horizon=512)),
        "width_text": variant("width_text", lambda d: d["network"].update(width="wide")),
        "high_eq_low": variant("high_eq_low", flat),
        "nan_normaliser": variant("nan_normaliser", lambda d: d["normalizer"].update(low=[float("nan")] * 20)),
        "no_schema": variant("no_schema", lambda d: d.pop("schema_version")),
        "other_kind": variant("other_kind", lambda d: d.update(kind="bisail.task_policy")),
        "nan_weights": variant("nan_weights", weights=nan_weights),
        "truncated": variant("truncated", weights=lambda p: p.write_bytes(p.read_bytes()[:100])),
        "garbage": variant("garbage", weights=lambda p: p.write_bytes(os.urandom(4096))),
        "huge_header": variant("huge_header", weights=lambda p: p.write_bytes((2**62).to_bytes(8, "little") + b"{}")),
    }
    for name, text in {
        "deep_config": "[" * DEEP + "]" * DEEP,
        "binary_config": b"\x80\x81\x82" * 10,
        "oversize_config": '{"a": "' + "x" * (5 << 20) + '"}',
    }.items():
        path = variant(name)
        (path / "config.json").write_bytes(text if isinstance(text, bytes) else text.encode())
        out[name] = path
    missing = root / "missing_weights"
    shutil.copytree(good, missing)
    (missing / "model.safetensors").unlink()
    out["missing_weights"] = missing
    return good, out


def _outputs(root: Path) -> dict[str, Path]:
    """Output paths that cannot be written: a folder where a file goes, a file where a folder goes,
    a parent that is a file, and a read-only filesystem."""
    (root / "a_folder").mkdir()
    (root / "a_file").write_text("x")
    return {
        "folder": root / "a_folder",
        "under_file": root / "a_file" / "out.json",
        "file_as_folder": root / "a_file",
        "read_only": READ_ONLY / "bisail-test" / "out.json",
    }


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    root = tmp_path_factory.mktemp("hostile")
    good, broken = _checkpoints(root / "checkpoints")
    (root / "checkpoints").mkdir(exist_ok=True)
    return {
        "root": root,
        "robots": _descriptions(root / "robots"),
        "models": _models(root / "models"),
        "objectives": _objectives(root / "objectives"),
        "good_prior": good,
        "checkpoints": broken,
        "outputs": _outputs(root),
    }


def _probes(c: dict) -> list[Probe]:
    work = c["root"] / "work"
    probes: list[Probe] = []
    for name, path in c["robots"].items():
        p = str(path)
        probes += [
            Probe(("robot", "info", p, "--samples", "10"), name),
            Probe(("datagen", "run", "--robot", p, "--motions", "10", "--out", str(work / f"{name}.zarr")), name),
            Probe(("datagen", "map", "--robot", p, "--out", str(work / f"{name}.npz")), name),
        ]
    for name, path in c["models"].items():  # hostile URDF / MJCF models; the error names the model file
        needle = {"includes_deep.xml": "deep_include.xml", "huge_mesh.xml": "huge.stl", "huge_mesh.urdf": "huge.obj"}
        needle = needle.get(name, name)
        probes += [
            Probe(("robot", "info", str(path), "--samples", "10"), needle),
            Probe(
                ("datagen", "run", "--robot", str(path), "--motions", "10", "--out", str(work / f"{name}.zarr")), needle
            ),
        ]
    probes.append(Probe(("robot", "render", str(c["robots"]["deep.json"]), "--out", str(work / "r.png")), "deep.json"))
    prior = str(c["good_prior"])
    for name, path in c["objectives"].items():
        probes.append(Probe(("adapt", "--objective", str(path), "--prior", prior, "--out", str(work / name)), name))
    for path in c["checkpoints"].values():
        probes.append(Probe(("prior", "sample", "--checkpoint", str(path)), str(path)))
    for name in ("width_1e7", "nan_weights", "high_eq_low", "deep_config"):
        path = str(c["checkpoints"][name])
        probes += [
            Probe(("adapt", "--variation", "top_shelf", "--prior", path, "--out", str(work / f"a-{name}")), path),
            Probe(("prior", "plot", "--checkpoint", path, "--out", str(work / f"{name}.png")), path),
        ]
    probes.append(
        Probe(
            (
                "adapt",
                "--variation",
                "top_shelf",
                "--prior",
                prior,
                "--policy",
                str(c["checkpoints"]["width_1e7"]),
                "--out",
                str(work / "policy"),
            ),
            "width_1e7",
        )
    )
    # seeds and counts, where each command declares them
    seeded = [
        ("task", "show", "bowl_shelve"),
        ("task", "demo", "bowl_shelve"),
        ("adapt", "--variation", "top_shelf", "--prior", prior),
        ("reason", "--feedback", "higher"),
        ("datagen", "run", "--motions", "10", "--out", str(work / "seed.zarr")),
        ("prior", "sample", "--checkpoint", prior),
        ("prior", "plot", "--checkpoint", prior),
        ("train", "prior"),
        ("train", "encoder"),
        ("train", "policy", "bowl_shelve"),
        ("export", "--out", str(work / "seed.json")),
    ]
    for args in seeded:
        for seed in ("-1", str(2**63), str(2**64 + 1), "one", "1.5"):
            probes.append(Probe((*args, "--seed", seed), "--seed"))
    counts = [
        (("robot", "info", "aloha"), "--samples", ("0", "-1", "many")),
        (("datagen", "run"), "--workers", ("0", "-3")),
        (("datagen", "run"), "--motions", ("0", "-1")),
        (("datagen", "run"), "--chunk-size", ("0", "-5")),
        (("datagen", "map"), "--directions", ("0",)),
        (("datagen", "map"), "--rolls", ("-1",)),
        (("bench", "datagen"), "--repeats", ("0",)),
        (("bench", "datagen"), "--workers", ("-3",)),
        (("prior", "sample"), "--n", ("0", "-1", "1000000000")),
        (("train", "prior"), "--steps", ("0",)),
        (("train", "prior"), "--batch", ("1",)),
        (("train", "prior"), "--width", ("0",)),
        (("train", "prior"), "--limit", ("0",)),
        (("adapt",), "--retries", ("-1",)),
        (("task", "eval"), "--seeds", ("0",)),
        (("bench", "safety"), "--seeds", ("0", "-1", "1000")),
        (("robot", "render", "aloha"), "--width", ("0", "100000")),
    ]
    for args, option, values in counts:
        probes += [Probe((*args, option, v), option) for v in values]
    floats = [
        (("robot", "render", "aloha"), "--elevation", ("nan", "inf", "1e308", "-91")),
        (("robot", "render", "aloha"), "--azimuth", ("nan", "-inf")),
        (("datagen", "run"), "--voxel", ("nan", "0", "-1")),
        (("datagen", "run"), "--radius-max", ("nan", "-0.1")),
        (("datagen", "run"), "--via-fraction", ("nan", "2", "-1")),
        (("datagen", "map"), "--voxel", ("inf",)),
        (("train", "prior"), "--lr", ("nan", "0", "-1")),
        (("train", "prior"), "--lambda-smooth", ("nan", "-1")),
        (("train", "policy", "bowl_shelve"), "--lr", ("inf",)),
        (("train", "policy", "plate_wiping"), "--shapes", ("nan", "2", "-1")),
        (("train", "policy", "bowl_shelve"), "--broad", ("nan",)),
        (("export", "--out", str(work / "d.json")), "--duration", ("nan", "0", "-1", "inf")),
        (("adapt", "--variation", "top_shelf", "--prior", prior), "--duration", ("nan", "0")),
        (("bench", "safety"), "--duration", ("inf",)),
    ]
    for args, option, values in floats:
        probes += [Probe((*args, option, v), option) for v in values]
    # outputs: every --out / --json / --plot / --work, checked before the work
    writers = [
        (("robot", "info", "aloha", "--samples", "10"), "--json", "file"),
        (("robot", "render", "aloha"), "--out", "file"),
        (("datagen", "map"), "--out", "file"),
        (("datagen", "map", "--out", str(work / "m.npz")), "--plot", "file"),
        (("datagen", "run", "--motions", "10"), "--out", "folder"),
        (("datagen", "stats", str(work / "none.zarr")), "--json", "file"),
        (("datagen", "stats", str(work / "none.zarr")), "--plot", "file"),
        (("bench", "datagen"), "--json", "file"),
        (("bench", "prior"), "--json", "file"),
        (("bench", "prior"), "--work", "folder"),
        (("bench", "modulation", "--prior", prior), "--json", "file"),
        (("bench", "reasoning"), "--json", "file"),
        (("prior", "sample", "--checkpoint", prior), "--out", "file"),
        (("prior", "plot", "--checkpoint", prior), "--out", "file"),
        (("train", "prior"), "--out", "folder"),
        (("train", "encoder"), "--out", "folder"),
        (("train", "policy", "bowl_shelve", "--prior", prior), "--out", "folder"),
        (("adapt", "--variation", "top_shelf", "--prior", prior), "--out", "folder"),
        (("reason", "--feedback", "higher"), "--json", "file"),
        (("task", "show", "bowl_shelve"), "--out", "file"),
        (("task", "demo", "bowl_shelve"), "--out", "file"),
        (("task", "eval", "bowl_shelve"), "--json", "file"),
        (("export",), "--out", "file"),
        (("bench", "safety"), "--json", "file"),
        (("bench", "safety", "--adapted", "--prior", prior), "--work", "folder"),
        (("adapt", "--variation", "top_shelf", "--prior", prior), "--export", "file"),
    ]
    for args, option, kind in writers:
        bad = ["under_file", "read_only", "folder" if kind == "file" else "file_as_folder"]
        probes += [Probe((*args, option, str(c["outputs"][b])), option) for b in bad]
    # unknown names and malformed arguments
    probes += [
        Probe(("robot", "info", "r2d2"), "r2d2"),
        Probe(("task", "show", "juggling"), "juggling"),
        Probe(("adapt", "--task", "bowl_shelve", "--variation", "nope", "--prior", prior), "nope"),
        Probe(("adapt", "--method", "magic", "--prior", prior), "magic"),
        Probe(("adapt", "--set", "steps=abc", "--prior", prior, "--variation", "top_shelf"), "steps"),
        Probe(("reason", "--feedback", "x", "--variant", "telepathy"), "telepathy"),
        Probe(("reason", "--feedback", "x", "--backend", "oracle"), "oracle"),
        Probe(("reason",), "--feedback"),
        Probe(("robot", "nope"), "nope"),
        Probe(("task", "show", "bowl_shelve", "--sed", "3"), "--sed"),
        Probe(("datagen", "stats", str(c["robots"]["deep.json"])), "deep.json"),
        Probe(("export", "--out", str(work / "e.json"), "--task", "juggling"), "juggling"),
        Probe(("export", "--out", str(work / "e.json"), "--report", str(c["robots"]["deep.json"])), "deep.json"),
        Probe(("export", "--out", str(work / "e.json"), "--report", str(Path(prior) / "config.json")), "--report"),
        Probe(("export", "--out", str(work / "e.txt")), "--out"),
        Probe(("bench", "safety", "--tasks", "juggling"), "juggling"),
        Probe(("bench", "safety", "--adapted", "--tasks", "juggling"), "juggling"),
        Probe(("bench", "safety", "--adapted", "--prior", str(c["checkpoints"]["truncated"])), "truncated"),
    ]
    # commands with a progress bar, failing on their input inside it or just before it
    missing = str(work / "missing.zarr")
    probes += [
        Probe(("bench", "prior", "--quick", "--data", missing, "--work", str(work / "bp")), "missing.zarr"),
        Probe(
            ("bench", "modulation", "--prior", str(c["checkpoints"]["truncated"]), "--work", str(work / "bm")),
            "truncated",
        ),
        Probe(("train", "prior", "--data", missing, "--out", str(work / "tp")), "missing.zarr"),
        Probe(("train", "encoder", "--data", missing, "--out", str(work / "te")), "missing.zarr"),
        Probe(
            ("train", "policy", "bowl_shelve", "--prior", str(c["checkpoints"]["garbage"]), "--out", str(work / "pp")),
            "garbage",
        ),
        Probe(("task", "eval", "bowl_shelve", "--policy", str(c["checkpoints"]["width_1e7"])), "width_1e7"),
    ]
    return probes


def _blank_or_bar(stdout: str) -> bool:
    """Whether a failed command's stdout holds a blank line or a progress bar's remains."""
    return any(not line.strip() for line in stdout.splitlines()) or "━" in stdout


def _leftovers(root: Path) -> list[Path]:
    return [p for p in root.rglob("*") if TMP_MARK in p.name or p.name.endswith(".tmp")]


def test_every_hostile_input_is_one_line_exit_2_with_nothing_half_written(corpus, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # default output paths (out/, data/, models/) land here, if anywhere
    probes = _probes(corpus)
    assert len(probes) >= 250  # the corpus is the figure the README reports
    rss_before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    failures = []
    for probe in probes:
        try:
            code, _out, err, seconds = run_main(*probe.args)
        except Exception as exc:  # escaped main: the user would see a traceback
            failures.append(f"{probe.args}: traceback {type(exc).__name__}: {str(exc)[:200]}")
            continue
        lines = err.splitlines()  # a blank line (a progress bar's stop) is a line too
        if code != 2 or len(lines) != 1 or not lines[0].startswith("bisail: error: ") or "Traceback" in err:
            failures.append(f"{probe.args}: exit {code}, stderr {err[:300]!r}")
        elif _blank_or_bar(_out):
            failures.append(f"{probe.args}: stdout before the error holds {_out[-300:]!r}")
        elif probe.needle not in lines[0]:
            failures.append(f"{probe.args}: the error does not name {probe.needle!r}: {lines[0][:300]}")
        elif seconds > SECONDS_PER_PROBE:
            failures.append(f"{probe.args}: {seconds:.1f} s")
    assert not failures, f"{len(failures)} of {len(probes)} probes failed:\n" + "\n".join(failures)
    assert not _leftovers(corpus["root"]) and not _leftovers(tmp_path), _leftovers(corpus["root"])
    assert not any(tmp_path.iterdir()), list(tmp_path.iterdir())  # no failed command left anything behind
    assert not (corpus["root"] / "work").exists() or not any((corpus["root"] / "work").rglob("*.zarr"))
    grown_mb = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss_before) / 1024
    assert grown_mb < 1500, f"the probes raised peak memory by {grown_mb:.0f} MB"
    print(f"\nhardening harness: {len(probes)} hostile inputs, 0 failures")


def test_the_silent_acceptances_are_refused_with_the_reason(corpus, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    """Inputs that used to exit 0: each is now refused, and says why."""
    robots, objectives, ckpt = corpus["robots"], corpus["objectives"], corpus["checkpoints"]
    expected = [
        (("robot", "info", str(robots["zero_quat.yaml"])), "must not be zero"),
        (("robot", "info", str(robots["home_99.yaml"])), "outside its limits"),
        (("robot", "info", str(robots["gripper_is_arm.yaml"])), "both an arm joint and a gripper joint"),
        (("robot", "info", str(robots["deep_flow.yaml"])), f"nested deeper than {MAX_DEPTH} levels"),
        (("robot", "info", str(robots["binary.yaml"])), "not UTF-8"),
        (("robot", "info", str(robots["oversize.yaml"])), "larger than the 1 MiB accepted"),
        (("robot", "info", str(robots["laughs.yaml"])), "aliases are expanded"),
        (("prior", "sample", "--checkpoint", str(ckpt["high_eq_low"])), "high == low"),
        (("prior", "sample", "--checkpoint", str(ckpt["nan_weights"])), "NaN or infinite"),
        (("prior", "sample", "--checkpoint", str(ckpt["width_1e7"])), "width 10000000 outside 1..16384"),
        (("prior", "sample", "--checkpoint", str(ckpt["width_4096"])), "do not fit the network"),
        (("prior", "sample", "--checkpoint", str(ckpt["horizon_512"])), "horizon"),
        (("robot", "render", "aloha", "--elevation", "nan"), "--elevation"),
        (
            ("prior", "sample", "--checkpoint", str(corpus["good_prior"]), "--out", str(corpus["outputs"]["folder"])),
            "is a folder",
        ),
    ]
    for args, needle in expected:
        code, _, err, _ = run_main(*args)
        assert code == 2 and needle in err, (args, err)
    for name in ("huge_direction.json", "nan_distance.json", "inf_weight.json"):
        code, _, err, _ = run_main("adapt", "--objective", str(objectives[name]), "--prior", str(corpus["good_prior"]))
        assert code == 2 and name in err, err


def test_prior_sample_writes_exactly_the_path_it_names(corpus, tmp_path):
    out = tmp_path / "motions"  # no .npy suffix: np.save would have written motions.npy
    code, stdout, err, _ = run_main("prior", "sample", "--checkpoint", str(corpus["good_prior"]), "--n", "2",
                                    "--out", str(out))  # fmt: skip
    assert code == 0, err
    assert out.is_file() and not (tmp_path / "motions.npy").exists() and f"wrote {out}" in stdout
    assert np.load(out).shape == (2, 16, 20)
    assert [p.name for p in tmp_path.iterdir()] == ["motions"]


# -- progress bars: nothing of a bar is left before a command's error ---------------------------------


def _progress_then_fail(report):
    """A stand-in for a command's work: reports progress twice through the callback ``report`` picks
    out of its arguments, then fails as real work does on bad input."""

    def work(*args, **kwargs):
        for done in (1, 2):
            report(done, *args, **kwargs)
        raise ConfigError("input.zarr: broken half-way through the work")

    return work


def _datagen_progress(done, *args, on_progress, **kwargs):
    from bisail.datagen.run import Progress

    on_progress(Progress(valid=done, attempts=2 * done, target=10))


_FAILING_WORK = [  # (the command, the module and name of its work, how the work reports progress)
    (("datagen", "run", "--motions", "10", "--out", "{tmp}/d.zarr"), "bisail.datagen", "run_datagen",
     _datagen_progress),
    (("datagen", "map", "--out", "{tmp}/m.npz"), "bisail.datagen", "build_dexterity_map",
     lambda done, arm, cfg, progress: progress("left", done, 10)),
    (("bench", "prior", "--work", "{tmp}/bp"), "bisail.eval.bench_prior", "bench_prior",
     lambda done, *args: args[-1]("bmp", done, 10)),
    (("bench", "reasoning"), "bisail.eval.bench_reasoning", "bench_reasoning",
     lambda done, llm, rows, progress: progress("offline", done, 10)),
    (("task", "eval", "bowl_shelve", "--policy", "none"), "bisail.eval.task_eval", "evaluate_task",
     lambda done, *args: args[-1](done, 10)),
]  # fmt: skip


@pytest.mark.parametrize(
    "command, module, name, report", _FAILING_WORK, ids=lambda v: v[1] if isinstance(v, tuple) else None
)
def test_a_command_failing_under_its_progress_bar_prints_only_the_error(command, module, name, report, tmp_path,
                                                                         monkeypatch):  # fmt: skip
    import importlib

    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(importlib.import_module(module), name, _progress_then_fail(report))
    code, out, err, _ = run_main(*(arg.format(tmp=tmp_path) for arg in command))
    assert code == 2 and err == "bisail: error: input.zarr: broken half-way through the work\n", err
    assert not _blank_or_bar(out), f"stdout before the error: {out!r}"


def test_the_progress_bar_shows_on_success_and_only_once_work_reports(monkeypatch):
    from rich.console import Console

    from bisail.cli import common

    for work_reports in (True, False):
        sink = io.StringIO()
        monkeypatch.setattr(common, "console", Console(file=sink, width=80))  # not a terminal: printed on stop
        bar = common.progress_bar("step", "loss {task.fields[loss]:.2f}")
        with bar:
            job = bar.add_task("train", total=4, loss=0.0)
            assert not bar.live.is_started  # nothing shown before the work starts
            if work_reports:
                bar.update(job, completed=4, loss=0.25)
                assert bar.live.is_started
        assert ("4/4 loss 0.25" in sink.getvalue()) == work_reports, sink.getvalue()
        assert work_reports or sink.getvalue() == ""


# -- the reader and the writer, directly ---------------------------------------------------------------


def test_the_reader_bounds_size_encoding_and_depth_before_parsing(tmp_path):
    limit = tmp_path / "limit.json"
    limit.write_text(json.dumps({"a": "x" * 90}))
    assert read_data(limit, max_bytes=100) == {"a": "x" * 90}
    limit.write_text(json.dumps({"a": "x" * 200}))
    with pytest.raises(ConfigError, match="larger than the 100 bytes accepted"):
        read_data(limit, max_bytes=100)
    deepest = loads_json("[" * MAX_DEPTH + "]" * MAX_DEPTH, "x")  # the limit itself is accepted
    for _ in range(MAX_DEPTH - 1):
        deepest = deepest[0]
    assert deepest == []
    with pytest.raises(ConfigError, match="nested deeper"):
        loads_json("[" * (MAX_DEPTH + 1) + "]" * (MAX_DEPTH + 1), "x")
    assert loads_json('{"a": "' + "[" * 40 + '"}', "x") == {"a": "[" * 40}  # brackets in a string do not count
    with pytest.raises(ConfigError, match="NaN is not a number"):
        loads_json('{"a": NaN}', "x")
    assert loads_json('{"a": NaN}', "x", allow_nan=True)["a"] != 0
    assert loads_yaml("a: {b: [1, 2]}\n# [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[\n", "x") == {"a": {"b": [1, 2]}}
    with pytest.raises(ConfigError, match="nested deeper"):
        loads_yaml("- " * (MAX_DEPTH + 1) + "x", "x")
    with pytest.raises(ConfigError, match="not valid YAML"):
        loads_yaml("a: [", "x")


def test_the_xml_reader_bounds_size_encoding_depth_and_entities_before_parsing(tmp_path):
    assert xml_depth('<a><b/><c x="1>2"><d></d></c><!-- <e><e> --><![CDATA[<f>]]><?pi <g>?></a>') == 3
    assert xml_depth("<a>" * DEEP) == DEEP and xml_depth("<!--" * DEEP) == 0  # linear, no recursion
    path = tmp_path / "m.xml"
    path.write_text("<r>" * MAX_XML_DEPTH + "</r>" * MAX_XML_DEPTH)  # the limit itself is accepted
    assert read_xml(path).tag == "r"
    for text, needle in [
        ("<r>" * (MAX_XML_DEPTH + 1) + "</r>" * (MAX_XML_DEPTH + 1), f"nested deeper than {MAX_XML_DEPTH}"),
        ('<!DOCTYPE r [<!ENTITY a "x">]><r>&a;</r>', "declares XML entities"),
        ("<r><s></r>", "not valid XML (mismatched tag"),
        ("<r>" + "x" * 200 + "</r>", "larger than the 100 bytes accepted"),
    ]:
        path.write_text(text)
        with pytest.raises(ConfigError, match=re.escape(f"{path}: ")) as caught:
            read_xml(path, max_bytes=100 if "100 bytes" in needle else None)
        assert needle in str(caught.value) and "\n" not in str(caught.value)
    path.write_bytes(b'<r a="\xff"/>')
    with pytest.raises(ConfigError, match="not UTF-8"):
        read_xml(path)


def test_the_mesh_limit_is_a_constant_a_test_can_lower(monkeypatch, tmp_path):
    """The built-in robots load under the real limits; lowered below their meshes, both robots' meshes
    (read by MuJoCo from the MJCF, by bisail from the URDF's OBJ visuals) are refused by name."""
    import bisail.core.files as files

    monkeypatch.setattr(files, "MAX_MESH_BYTES", 4096)
    for robot, mesh in (("aloha", ".stl"), ("dual_panda", ".obj")):
        code, _, err, _ = run_main("robot", "info", robot, "--samples", "10")
        assert code == 2 and f"{mesh}: mesh larger than the 4 KiB accepted" in err and len(err.splitlines()) == 1, err
    mesh = _sparse(tmp_path / "m.obj", 5000)
    from bisail.embodiment.build import read_obj

    with pytest.raises(BisailError, match=re.escape("m.obj: mesh larger than the 4 KiB accepted")):
        read_obj(mesh)


def test_the_writer_replaces_whole_or_leaves_the_old_file(tmp_path):
    path = tmp_path / "out.json"
    write_atomic(path, "old")

    def fail(tmp: Path) -> None:
        tmp.write_text("half")
        raise RuntimeError("killed mid-write")

    with pytest.raises(RuntimeError):
        write_atomic(path, fail)
    assert path.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["out.json"]
    from bisail.core.files import write_json

    write_json(path, {"a": float("nan"), "b": [1.0, float("inf")], "c": np.float32(2.5)})
    assert json.loads(path.read_text()) == {"a": None, "b": [1.0, None], "c": 2.5}  # strict JSON
    assert "NaN" not in path.read_text()


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet='[]{}"\\:,- \n\t&*ab1.', max_size=300))
def test_fuzzed_text_is_parsed_or_refused_with_one_line(text):
    for parse in (loads_json, loads_yaml):
        try:
            parse(text, "fuzz")
        except BisailError as exc:
            assert "\n" not in str(exc)


# -- kills at random moments of datagen ------------------------------------------------------------------

_DATAGEN = textwrap.dedent(
    """
    import sys
    from bisail.datagen import DatagenConfig, DexterityConfig, run_datagen
    cfg = DatagenConfig(seed=3, chunk_size=20, dexterity=DexterityConfig(voxel=0.1, directions=6, rolls=2,
                        forward_samples=4000))
    run_datagen("aloha", sys.argv[1], 80, cfg, workers=1, map_path=sys.argv[2] if len(sys.argv) > 2 else None)
    """
)


@pytest.fixture(scope="module")
def reference_dataset(tmp_path_factory):
    from bisail.datagen import DatagenConfig, DexterityConfig, run_datagen

    root = tmp_path_factory.mktemp("kills")
    cfg = DatagenConfig(seed=3, chunk_size=20, dexterity=DexterityConfig(voxel=0.1, directions=6, rolls=2,
                                                                         forward_samples=4000))  # fmt: skip
    run_datagen("aloha", root / "reference.zarr", 80, cfg, workers=1)
    return root, cfg


@pytest.mark.parametrize("kill", ["created", "created+20ms", "created+50ms", "created+100ms", "random"])
def test_datagen_killed_at_any_moment_resumes_to_the_same_dataset(reference_dataset, kill):
    from bisail.datagen import MotionStore, run_datagen

    root, cfg = reference_dataset
    out = root / f"killed-{kill}.zarr"
    reference = root / "reference.zarr"
    # the first moments (store creation, the map) without a given map; later ones with it
    args = [str(out)] if kill != "random" else [str(out), str(reference / "dexterity.npz")]
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    proc = subprocess.Popen([sys.executable, "-c", _DATAGEN, *args], env=env)
    try:
        deadline = time.monotonic() + 120
        while not (out.exists() or any(root.glob(f".{out.name}{TMP_MARK}*"))):
            assert proc.poll() is None and time.monotonic() < deadline, "datagen ended before its store appeared"
            time.sleep(0.001)
        delay = {"created": 0.0, "created+20ms": 0.02, "created+50ms": 0.05, "created+100ms": 0.1}.get(kill)
        time.sleep(random.Random(0).uniform(0.0, 1.5) if delay is None else delay)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    run_datagen("aloha", out, 80, cfg, workers=1, resume=out.exists())  # a rerun or --resume always finishes
    a, b = MotionStore.open(out), MotionStore.open(reference)
    for name in ("data/motion", "data/q", "data/pairing", "meta/attempts", "meta/rejections"):
        np.testing.assert_array_equal(np.asarray(a.array(name)[:]), np.asarray(b.array(name)[:]), err_msg=name)
    assert not list(root.glob(f".{out.name}{TMP_MARK}*"))  # the killed run's temporary is gone


def test_an_empty_shell_left_by_an_older_bisail_is_finished_by_resume(reference_dataset):
    import zarr

    from bisail.datagen import MotionStore, run_datagen

    root, cfg = reference_dataset
    shell = root / "shell.zarr"
    zarr.open_group(str(shell), mode="w-")  # top-level metadata written, attributes not yet: the old kill
    run_datagen("aloha", shell, 80, cfg, workers=1, resume=True, map_path=root / "reference.zarr" / "dexterity.npz")
    assert MotionStore.open(shell).done().all()


# -- kills at random moments of training ------------------------------------------------------------

_TRAIN = "import sys; from bisail.cli import main; main(sys.argv[1:])"  # the shell's `bisail ...`
_TRAIN_ARGS = ("--steps", "60", "--batch", "8", "--width", "16", "--layers", "1", "--heads", "2",
               "--checkpoint-every", "4", "--val-every", "6", "--seed", "7")  # fmt: skip


def _train(data: Path, out: Path, *extra: str) -> subprocess.Popen:
    env = {**os.environ, "OMP_NUM_THREADS": "1"}  # one thread in every run: the same float reductions
    args = [sys.executable, "-c", _TRAIN, "train", "prior", "--data", str(data), "--out", str(out), *_TRAIN_ARGS]
    return subprocess.Popen([*args, *extra], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _assert_whole_checkpoints(out: Path) -> int:
    """Every checkpoint file a kill left in ``out`` is whole (loads); returns the saved state's step."""
    from bisail.diffusion import MotionPrior
    from bisail.diffusion.train import STATE

    kept = {p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file() and TMP_MARK not in p.name}
    assert kept <= {"config.json", "model.safetensors", f"last/{STATE}"}, kept
    if {"config.json", "model.safetensors"} <= kept:
        MotionPrior.load(out)
    if f"last/{STATE}" not in kept:
        return 0
    step = int(torch.load(out / "last" / STATE, weights_only=True)["step"])
    assert step % 4 == 0, step  # saved only at a checkpoint
    return step


def _wait_for_checkpoint(proc: subprocess.Popen, state: Path, step: int) -> None:
    """Until the run ``proc`` has saved its state at ``step`` or later (each save is a rename)."""
    seen = None
    deadline = time.monotonic() + 120
    while True:
        assert proc.poll() is None and time.monotonic() < deadline, f"the run ended before step {step}"
        with contextlib.suppress(FileNotFoundError):
            stamp = state.stat().st_mtime_ns, state.stat().st_ino
            if stamp != seen:
                seen = stamp
                if int(torch.load(state, weights_only=True)["step"]) >= step:
                    return
        time.sleep(0.002)


def test_training_killed_at_random_moments_resumes_to_the_same_weights(reference_dataset):
    from safetensors.torch import load_file

    from bisail.diffusion.train import STATE

    root, _ = reference_dataset
    data, straight, killed = root / "reference.zarr", root / "train-straight", root / "train-killed"
    reference = _train(data, straight)  # beside the killed runs, which are timed by their own progress
    rng = random.Random(15)
    # the first kill within ~2 steps of the start (before or around the first checkpoint), then two
    # kills a random 0-30 ms (mid-step, mid-validation or mid-save) after a random checkpoint
    targets = (0, rng.randrange(8, 28, 4), rng.randrange(32, 56, 4))
    steps = []
    for target in targets:
        proc = _train(data, killed, *(("--resume",) if steps else ()))
        try:
            assert proc.stdout is not None
            while not proc.stdout.readline().startswith("training on"):  # printed just before the first step
                assert proc.poll() is None, proc.stderr.read() if proc.stderr else ""
            if target:
                _wait_for_checkpoint(proc, killed / "last" / STATE, target)
            time.sleep(rng.uniform(0.0, 0.03))
        finally:
            proc.send_signal(signal.SIGKILL)
            proc.communicate()
        assert proc.returncode == -signal.SIGKILL, "the run finished before it was killed"
        steps.append(_assert_whole_checkpoints(killed))
    assert steps[1] >= targets[1] and targets[2] <= steps[2] < 60, (targets, steps)
    final = _train(data, killed, "--resume")
    stdout, stderr = final.communicate(timeout=120)
    assert final.returncode == 0 and "step 60:" in stdout, stderr
    stdout, stderr = reference.communicate(timeout=120)
    assert reference.returncode == 0, stderr
    a, b = load_file(straight / "model.safetensors"), load_file(killed / "model.safetensors")
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a), "the EMA weights differ"
    state_a = torch.load(straight / "last" / STATE, weights_only=True)
    state_b = torch.load(killed / "last" / STATE, weights_only=True)
    for k in state_a["model"]:
        assert torch.equal(state_a["model"][k], state_b["model"][k]), k
    assert state_a["history"] == state_b["history"] and state_b["step"] == 60
    assert not [p for p in killed.rglob("*") if TMP_MARK in p.name]  # a killed save's temporary is removed
