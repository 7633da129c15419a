import pytest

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
