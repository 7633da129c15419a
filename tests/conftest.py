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
    """Under pytest-xdist each worker runs torch on one thread, so the workers share the cores
    rather than each spreading over all of them; the subprocesses the tests start inherit
    OMP_NUM_THREADS. (A whole-suite run is on one thread anyway: test_eval_e2e_lang sets it when
    collected; this holds for any subset of files too.)"""
    if os.environ.get("PYTEST_XDIST_WORKER"):
        os.environ["OMP_NUM_THREADS"] = "1"
        torch.set_num_threads(1)
