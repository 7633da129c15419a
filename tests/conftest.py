import os

import pytest
import torch

import bisail  # noqa: F401  (sets MUJOCO_GL before anything imports mujoco)
from bisail.embodiment import DualArm


@pytest.fixture(scope="session")
def aloha() -> DualArm:
    return DualArm.load("aloha")


@pytest.fixture(scope="session")
def dual_panda() -> DualArm:
    return DualArm.load("dual_panda")


@pytest.fixture(params=["aloha", "dual_panda"])
def robot(request, aloha, dual_panda) -> DualArm:
    return {"aloha": aloha, "dual_panda": dual_panda}[request.param]


def pytest_configure(config):
    """The whole suite runs torch on one thread, in one process or in each pytest-xdist worker (the
    workers share the cores rather than each spreading over all of them), and the subprocesses the
    tests start inherit OMP_NUM_THREADS: the same float reductions whichever files are run."""
    os.environ["OMP_NUM_THREADS"] = "1"
    torch.set_num_threads(1)


# The heaviest test files (seconds of work in the suite, `pytest --junitxml` per file), heaviest first.
# `make test` runs `--dist loadfile --no-loadscope-reorder`: a worker takes whole files in collection
# order, so these go first and each worker ends on short files (xdist's default order, by test count,
# handed out the six browser tests near the end and left the other worker idle for a minute).
HEAVY = ("test_app", "test_hardening", "test_tasks", "test_modulation", "test_reasoning_backends",
         "test_reasoning_offline", "test_session_safety", "test_datagen", "test_eval_e2e_lang", "test_diffusion_prior",
         "test_diffusion_policy")  # fmt: skip


def pytest_collection_modifyitems(items):
    rank = {name: i for i, name in enumerate(HEAVY)}
    items.sort(key=lambda item: rank.get(item.path.stem, len(HEAVY)))  # stable: each file keeps its order
