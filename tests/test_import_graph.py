"""The import graph of DESIGN.md: core -> embodiment -> {datagen, tasks} -> {diffusion, reasoning} ->
modulation -> session -> {eval, cli}; a stage imports only stages to its left (and its own), and
reasoning and modulation import no simulator (they run with MuJoCo made unavailable)."""

import ast
import json
import subprocess
import sys
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src"
RANK = {"core": 0, "embodiment": 1, "datagen": 2, "tasks": 2, "diffusion": 3, "reasoning": 3, "modulation": 4,
        "session": 5, "eval": 6, "app": 7, "cli": 8}  # fmt: skip
SIMULATORS = ("mujoco", "pybullet", "pinocchio")
# the one on-demand edge left: the reasoning dataset (few-shot demonstrations, Table I) is read from the task
# suite's annotated variations when it is asked for, never at import
ON_DEMAND = {("reasoning/dataset.py", "bisail.tasks")}


def _imports() -> list[tuple[str, str, str, bool]]:
    """(file relative to bisail/, its stage, imported module, at module level) for every absolute import."""
    root = SRC / "bisail"
    found = []
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(root).as_posix()
        stage = rel.split("/")[0].removesuffix(".py")
        tree = ast.parse(path.read_text())
        top = {id(n) for n in tree.body}
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                names = [node.module]
            elif isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            else:
                continue
            found += [(rel, stage, name, id(node) in top) for name in names]
    return found


def test_every_stage_imports_only_the_stages_to_its_left():
    stages = {p.name for p in (SRC / "bisail").iterdir() if p.is_dir() and (p / "__init__.py").exists()}
    assert stages <= set(RANK), f"a stage the graph does not place: {stages - set(RANK)}"
    wrong = []
    for rel, stage, name, _ in _imports():
        if stage not in RANK or not name.startswith("bisail."):
            continue
        target = name.split(".")[1]
        if target in RANK and target != stage and RANK[target] >= RANK[stage]:
            wrong.append(f"{rel} imports {name}")
    assert not wrong, wrong
    assert len({s for _, s, n, _ in _imports() if n.startswith("bisail.")}) >= 9  # the walk saw the stages


def test_reasoning_and_modulation_import_no_simulator_and_no_task_code():
    wrong = []
    for rel, stage, name, _ in _imports():
        if stage not in ("reasoning", "modulation"):
            continue
        simulator = name.split(".")[0] in SIMULATORS
        stage_left = name.startswith(("bisail.tasks", "bisail.embodiment", "bisail.datagen"))
        if simulator or (stage_left and (rel, ".".join(name.split(".")[:2])) not in ON_DEMAND):
            wrong.append(f"{rel} imports {name}")
    assert not wrong, wrong


_WITHOUT_MUJOCO = r"""
import importlib, json, pkgutil, sys
sys.modules["mujoco"] = None  # "import mujoco" now raises ImportError
import numpy as np, torch
import bisail.modulation, bisail.reasoning
loaded = []
for pkg in (bisail.reasoning, bisail.modulation):
    for info in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + "."):
        importlib.import_module(info.name)
        loaded.append(info.name)
from bisail.core.normalizer import MotionNormalizer
from bisail.core.scene import HeldPoint, Scene, SceneObject, StartState
from bisail.diffusion import BMPConfig, MotionPrior, NoiseSchedule
from bisail.modulation import ModulationConfig, adapt
from bisail.reasoning.objective import Objective
from bisail.reasoning.rewards import objective_reward

# a scene built by hand, as a real robot's front end would: one box to reach, start poses given
start = StartState(q=np.zeros(12), pos=np.array([[0.0, 0.2, 0.2], [0.0, -0.2, 0.2]]), rot=np.stack([np.eye(3)] * 2),
                   grip=np.ones(2))
box = SceneObject("box", "box", (0.03, 0.03, 0.03), np.array([0.3, 0.0, 0.03]))
scene = Scene("by_hand", "aloha", {"box": box}, {"box.top": np.array([0.3, 0.0, 0.06])},
              {"tip": HeldPoint(1, np.array([0.0, 0.0, 0.05]))}, {}, start)
goal = Objective.parse({"coordination": "uni_r", "terms": [{"kind": "reach", "point": "tip", "target": "box.top"}]})
torch.manual_seed(0)
prior = MotionPrior.create(BMPConfig(width=16, layers=1, heads=2), NoiseSchedule(),
                           MotionNormalizer(torch.full((20,), -0.3), torch.full((20,), 0.3)), "aloha")
a = adapt(prior, None, objective_reward(goal, scene), scene, config=ModulationConfig(population=4, iterations=1))
print(json.dumps({"loaded": loaded, "finite": bool(torch.isfinite(a.motion).all()),
                  "shape": list(a.motion.shape),
                  "simulator": sorted(m for m in sys.modules if m.split(".")[0] in ("mujoco", "pybullet", "pinocchio")
                                      and sys.modules[m] is not None),
                  "tasks": sorted(m for m in sys.modules if m.startswith(("bisail.tasks", "bisail.embodiment")))}))
"""


def test_reasoning_and_modulation_import_and_adapt_with_mujoco_unavailable():
    proc = subprocess.run([sys.executable, "-c", _WITHOUT_MUJOCO], capture_output=True, text=True, timeout=300,
                          env={"PYTHONPATH": str(SRC), "OMP_NUM_THREADS": "1", "PATH": "/usr/bin:/bin"})  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-3000:]
    report = json.loads(proc.stdout.strip().splitlines()[-1])
    assert "bisail.reasoning.offline.reasoner" in report["loaded"] and "bisail.modulation.search" in report["loaded"]
    assert report["tasks"] == [] and report["simulator"] == []
    assert report["finite"] and report["shape"] == [1, 16, 20]


def test_the_shim_really_makes_mujoco_unavailable():
    """The check above means something only if the shim refuses ``import mujoco`` and the task stage needs it."""
    code = 'import sys; sys.modules["mujoco"] = None\ntry:\n import bisail.tasks\nexcept ImportError: print("refused")'
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                          env={"PYTHONPATH": str(SRC), "PATH": "/usr/bin:/bin"})  # fmt: skip
    assert proc.stdout.strip() == "refused", proc.stderr[-2000:]
