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
    """Under pytest-xdist each worker gets one torch thread: workers that each use every core
    slow one another far more than they gain (and subprocesses inherit OMP_NUM_THREADS)."""
    if os.environ.get("PYTEST_XDIST_WORKER"):
        os.environ["OMP_NUM_THREADS"] = "1"
        torch.set_num_threads(1)
