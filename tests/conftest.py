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
