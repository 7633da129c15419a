"""A user's own robot description, and one-line errors (exit code 2) for bad inputs."""

import json
from pathlib import Path

import numpy as np
import pybullet_data
import pytest

from bisail.core import EmbodimentError
from bisail.embodiment import DualArm, load_spec
from bisail.embodiment.describe import base_poses
from clitools import assert_one_line_error, run_cli, run_main

PANDA_URDF = Path(pybullet_data.getDataPath()) / "franka_panda" / "panda.urdf"


def _panda_description(urdf: Path, spread: float = 0.3) -> dict:
    arm = {
        "model": str(urdf),
        "joints": [f"panda_joint{i}" for i in range(1, 8)],
        "ee": {"body": "panda_hand", "pos": [0.0, 0.0, 0.1]},
        "gripper": {
            "joints": ["panda_finger_joint1", "panda_finger_joint2"],
            "open": [0.04, 0.04],
            "closed": [0.0, 0.0],
        },
        "home": [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785],
    }
    return {
        "name": "my_pandas",
        "arms": {
            "left": {**arm, "base": {"pos": [0.0, spread, 0.0]}},
            # right base turned 10 degrees about z
            "right": {**arm, "base": {"pos": [0.0, -spread, 0.0], "quat": [0.9961947, 0.0, 0.0, 0.0871557]}},
        },
        "table": {"center": [0.4, 0.0], "size": [1.0, 1.2]},
    }


def test_user_robot_from_yaml_and_json(tmp_path, dual_panda):
    import yaml

    desc = _panda_description(PANDA_URDF)
    (tmp_path / "robot.yaml").write_text(yaml.safe_dump(desc))
    (tmp_path / "robot.json").write_text(json.dumps(desc))
    for name in ("robot.yaml", "robot.json"):
        robot = DualArm.load(tmp_path / name)
        assert robot.nq == 14
        np.testing.assert_allclose(base_poses(robot)[:, :3, 3], [[0, 0.3, 0], [0, -0.3, 0]], atol=1e-9)
    # The hand + 10 cm frame is 0.5 cm short of the built-in panda_grasptarget (hand + 10.5 cm) along z.
    pos, _ = robot.fk(robot.home)
    ref_pos, ref_rot = dual_panda.fk(dual_panda.home)
    left_ref = ref_pos[0, 0] - [0, 0.4, 0] + [0, 0.3, 0]
    np.testing.assert_allclose(pos[0, 0], left_ref - 0.005 * ref_rot[0, 0][:, 2], atol=1e-9)


def test_relative_model_paths_resolve_against_the_description(tmp_path):
    import shutil

    import yaml

    shutil.copytree(PANDA_URDF.parent, tmp_path / "franka")
    desc = _panda_description(Path("franka/panda.urdf"))
    (tmp_path / "robot.yaml").write_text(yaml.safe_dump(desc))
    assert DualArm.load(tmp_path / "robot.yaml").nq == 14


def test_spec_validation_errors(tmp_path):
    desc = _panda_description(PANDA_URDF)
    desc["arms"]["left"]["home"] = [0.0]
    (tmp_path / "short_home.json").write_text(json.dumps(desc))
    with pytest.raises(EmbodimentError, match=r"short_home.json: invalid robot description at 'arms.left'"):
        load_spec(tmp_path / "short_home.json")
    desc = _panda_description(PANDA_URDF)
    desc["arms"]["left"]["joints"][0] = "no_such_joint"
    (tmp_path / "bad_joint.json").write_text(json.dumps(desc))
    with pytest.raises(EmbodimentError, match="left arm joint 'no_such_joint' is not in the model"):
        DualArm.load(tmp_path / "bad_joint.json")


def test_cli_unknown_embodiment():
    assert_one_line_error(run_cli("robot", "info", "r2d2"), "unknown embodiment 'r2d2'", "aloha", "dual_panda")


def test_cli_missing_file(tmp_path, capsys):
    assert_one_line_error(run_main(capsys, "robot", "info", str(tmp_path / "nope.yaml")), "nope.yaml", "not found")


def test_cli_urdf_with_broken_joint(tmp_path, capsys):
    text = PANDA_URDF.read_text().replace('<parent link="panda_link3"/>', '<parent link="panda_link_missing"/>')
    assert "panda_link_missing" in text
    broken = tmp_path / "broken.urdf"
    broken.write_text(text.replace("package://", str(PANDA_URDF.parent) + "/"))
    desc = _panda_description(broken)
    (tmp_path / "broken.json").write_text(json.dumps(desc))
    assert_one_line_error(
        run_main(capsys, "robot", "info", str(tmp_path / "broken.json")), "broken.urdf", "MuJoCo could not load"
    )


def test_cli_malformed_yaml(tmp_path, capsys):
    (tmp_path / "bad.yaml").write_text("name: [unclosed\n")
    assert_one_line_error(run_main(capsys, "robot", "info", str(tmp_path / "bad.yaml")), "bad.yaml", "not valid YAML")


def test_cli_info_json_and_render(tmp_path):
    proc = run_cli("robot", "info", "aloha", "--samples", "300", "--json", str(tmp_path / "info.json"))
    assert proc.returncode == 0, proc.stderr
    assert "vx300s_left/waist" in proc.stdout
    info = json.loads((tmp_path / "info.json").read_text())
    assert [a["dof"] for a in info["arms"]] == [6, 6]
    assert info["bases_distance_m"] == pytest.approx(0.938)
    proc = run_cli(
        "robot", "render", "dual_panda", "--out", str(tmp_path / "p.png"), "--width", "160", "--height", "120"
    )
    assert proc.returncode == 0, proc.stderr
    from PIL import Image

    image = np.asarray(Image.open(tmp_path / "p.png"))
    assert image.shape == (120, 160, 3)
    assert image.std() > 10  # not a blank frame


def test_missing_optional_package_names_the_extra(tmp_path, monkeypatch):
    import importlib.util

    from bisail.core import MissingDependencyError

    desc = _panda_description(PANDA_URDF)
    for side in ("left", "right"):
        desc["arms"][side]["model"] = "pkg://no_such_robot_package/robot.urdf"
    (tmp_path / "r.json").write_text(json.dumps(desc))
    with pytest.raises(MissingDependencyError, match="needs the Python package 'no_such_robot_package'"):
        DualArm.load(tmp_path / "r.json")
    # As if the franka extra were not installed: dual_panda names the extra to install.
    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util, "find_spec", lambda name, *a: None if name == "pybullet_data" else real(name, *a)
    )
    with pytest.raises(MissingDependencyError, match=r"pip install 'bisail\[franka\]'"):
        DualArm.load("dual_panda")
