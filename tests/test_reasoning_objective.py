"""The Objective schema and the reward primitives, on hand-checked cases and against independent code."""

import json

import jsonschema
import numpy as np
import pytest
import torch

from bisail.core import ObjectiveError
from bisail.core.motion import BimanualPoses
from bisail.reasoning.objective import Objective, objective_json_schema
from bisail.reasoning.rewards import reward, target_distance
from bisail.tasks.scene import HeldPoint, Scene, SceneObject, StartState


def _scene() -> Scene:
    objects = {
        "vase": SceneObject("vase", "cylinder", (0.05, 0.1), np.array([0.3, 0.0, 0.1]), role="obstacle"),
        "crate": SceneObject("crate", "box", (0.1, 0.05, 0.02), np.array([0.0, 0.4, 0.02]), yaw=0.6),
    }
    start = StartState(
        np.zeros(12), np.array([[0.0, 0.2, 0.2], [0.0, -0.2, 0.2]]), np.tile(np.eye(3), (2, 1, 1)), np.ones(2)
    )
    return Scene(
        task="test",
        embodiment="aloha",
        objects=objects,
        keypoints={"goal": np.array([0.5, 0.0, 0.2])},
        held_points={"tool.tip": HeldPoint(1, np.array([0.0, 0.0, 0.1]))},
        regions={"pad": np.array([[0.2, -0.1, 0.0], [0.4, 0.1, 0.05]])},
        start=start,
    )


def _poses(left: torch.Tensor, right: torch.Tensor, grip: float = 1.0) -> BimanualPoses:
    """Straight-line paths ``(B, N, 3)`` per arm, identity rotations."""
    pos = torch.stack([left, right], dim=2).double()
    rot = torch.eye(3, dtype=torch.float64).expand(*pos.shape[:3], 3, 3)
    return BimanualPoses(pos, rot, torch.full(pos.shape[:3], grip, dtype=torch.float64))


def _line(a, b, n: int = 16) -> torch.Tensor:
    s = torch.linspace(0, 1, n)[:, None]
    return (torch.tensor(a) * (1 - s) + torch.tensor(b) * s)[None]


def test_objective_validates_and_refuses_with_the_field_named():
    good = {
        "coordination": "uni_r",
        "terms": [
            {"kind": "reach", "point": "right", "target": "goal"},
            {"kind": "gripper", "arm": "left", "state": "open"},
        ],
    }
    assert Objective.parse(json.dumps(good)).coordination == "uni_r"
    cases = [
        ({**good, "coordination": "both"}, "coordination"),
        (
            {**good, "terms": [{"kind": "reach", "point": "right", "target": "goal", "weight": "heavy"}]},
            "terms.0.reach.weight",
        ),
        (
            {**good, "terms": [{"kind": "keep_away", "point": "left", "obstacle": "vase", "margin": float("nan")}]},
            "margin",
        ),
        ({**good, "terms": [{"kind": "fly", "point": "left"}]}, "terms.0"),
        ({**good, "terms": [{"kind": "reach", "point": "left", "target": "goal", "exec": "import os"}]}, "exec"),
        ({**good, "terms": []}, "terms"),
    ]
    for data, field in cases:
        with pytest.raises(ObjectiveError, match=field):
            Objective.parse(data)
    with pytest.raises(ObjectiveError, match="not valid JSON"):
        Objective.parse('{"coordination": "sym", terms: }')


def test_check_names_unknown_scene_names():
    scene = _scene()
    Objective.parse({"coordination": "sym", "terms": [{"kind": "reach", "point": "tool.tip", "target": "pad"}]}).check(
        scene
    )
    bad = Objective.parse({"coordination": "sym", "terms": [{"kind": "keep_away", "point": "left", "obstacle": "cup"}]})
    with pytest.raises(ObjectiveError, match=r"terms\.0\.obstacle: unknown name 'cup'"):
        bad.check(scene)


def test_json_schema_export_agrees_with_pydantic():
    schema = objective_json_schema()
    good = {"coordination": "sym", "terms": [{"kind": "offset", "point": "left", "direction": "up", "distance": 0.1}]}
    jsonschema.validate(good, schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({"coordination": "sym", "terms": [{"kind": "offset", "point": "left"}]}, schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({**good, "coordination": "everything"}, schema)


def test_reach_keep_away_offset_hand_checked():
    scene = _scene()
    poses = _poses(_line([0.0, 0.2, 0.2], [0.4, 0.2, 0.2]), _line([0.0, -0.2, 0.2], [0.0, -0.2, 0.2]))
    reach = Objective.parse({"coordination": "uni_l", "terms": [{"kind": "reach", "point": "left", "target": "goal"}]})
    # Left ends at (0.4, 0.2, 0.2); goal (0.5, 0, 0.2): distance sqrt(0.01 + 0.04).
    assert reward(reach, poses, scene).item() == pytest.approx(-np.sqrt(0.05))
    # The right tool tip sits 0.1 above the right end effector, at (0, -0.2, 0.3): horizontally
    # |(0.3, 0.2)| - 0.05 from the vase's side (radius 0.05 at (0.3, 0)), and 0.1 above its top (0.2).
    tip_dist = np.hypot(np.hypot(0.3, 0.2) - 0.05, 0.1)
    d = target_distance("vase", torch.tensor([[0.0, -0.2, 0.3]], dtype=torch.float64), scene).item()
    assert d == pytest.approx(tip_dist)
    keep = Objective.parse(
        {
            "coordination": "uni_r",
            "terms": [{"kind": "keep_away", "point": "tool.tip", "obstacle": "vase", "margin": 0.5}],
        }
    )
    assert reward(keep, poses, scene).item() == pytest.approx(-(0.5 - tip_dist))
    offset = Objective.parse(
        {"coordination": "uni_l", "terms": [{"kind": "offset", "point": "left", "direction": "up", "distance": 0.1}]}
    )
    higher = _poses(_line([0.0, 0.2, 0.2], [0.4, 0.2, 0.3]), _line([0.0, -0.2, 0.2], [0.0, -0.2, 0.2]))
    assert reward(offset, higher, scene, original=poses).item() == pytest.approx(0.0, abs=1e-6)
    assert reward(offset, poses, scene, original=poses).item() == pytest.approx(-0.1)


def test_object_distance_matches_the_scene_geometry():
    scene = _scene()
    p = np.random.default_rng(0).uniform(-0.5, 0.8, size=(400, 3))
    for name, obj in scene.objects.items():
        ours = target_distance(name, torch.as_tensor(p), scene).numpy()
        assert np.allclose(ours, obj.distance(p), atol=1e-12)
    # And the rotated box against brute force: the nearest of 60^3 points sampled in the box.
    crate = scene.objects["crate"]
    u = np.stack(np.meshgrid(*[np.linspace(-s, s, 60) for s in crate.size]), -1).reshape(-1, 3)
    solid = crate.pos + u @ crate.rotation.T
    q = np.array([[0.3, 0.5, 0.1], [-0.2, 0.3, 0.0]])
    brute = np.linalg.norm(q[:, None] - solid[None], axis=-1).min(axis=1)
    assert np.allclose(crate.distance(q), brute, atol=3e-3)


def test_pass_above_orientation_gripper_and_coverage():
    scene = _scene()
    low = _poses(_line([0.1, 0.0, 0.15], [0.5, 0.0, 0.15]), _line([0.0, -0.2, 0.2], [0.0, -0.2, 0.2]), grip=0.25)
    above = Objective.parse(
        {
            "coordination": "uni_l",
            "terms": [{"kind": "pass_above", "point": "left", "obstacle": "vase", "margin": 0.05}],
        }
    )
    assert reward(above, low, scene).item() == pytest.approx(-(0.2 + 0.05 - 0.15))  # vase top 0.2
    orient = Objective.parse(
        {"coordination": "uni_l", "terms": [{"kind": "orientation", "arm": "left", "axis": "z", "direction": "down"}]}
    )
    assert reward(orient, low, scene).item() == pytest.approx(-2.0)  # identity z points up: 1 - cos(pi)
    grip = Objective.parse({"coordination": "uni_r", "terms": [{"kind": "gripper", "arm": "right", "state": "closed"}]})
    assert reward(grip, low, scene).item() == pytest.approx(-0.25)
    # Coverage: the 8 x 8 grid over the pad (x 0.2..0.4, y -0.1..0.1) has cells 2.5 cm apart; a
    # straight pass along y = 0.0125, 1 cm above the pad, radius 0.013, covers one row: 8 of 64 cells.
    wipe = _poses(_line([0.2, 0.0125, 0.01], [0.4, 0.0125, 0.01]), _line([0.0, -0.2, 0.2], [0.0, -0.2, 0.2]))
    cover = Objective.parse(
        {"coordination": "uni_l", "terms": [{"kind": "coverage", "point": "left", "region": "pad", "radius": 0.013}]}
    )
    assert reward(cover, wipe, scene).item() == pytest.approx(8 / 64)
    lifted = _poses(_line([0.2, 0.0125, 0.2], [0.4, 0.0125, 0.2]), _line([0.0, -0.2, 0.2], [0.0, -0.2, 0.2]))
    assert reward(cover, lifted, scene).item() == 0.0  # too high above the pad to wipe it


def _soft_share_numpy(path: np.ndarray, region: np.ndarray, radius: float, height: float, softness: float) -> float:
    """The soft share of ``coverage_share``'s docstring, written out cell by cell and point by point."""
    dense = [path[i] * (1 - w) + path[i + 1] * w for i in range(len(path) - 1) for w in (0, 0.25, 0.5, 0.75)]
    dense.append(path[-1])
    total = 0.0
    for i in range(8):
        for j in range(8):
            cx = region[0, 0] + (i + 0.5) / 8 * (region[1, 0] - region[0, 0])
            cy = region[0, 1] + (j + 0.5) / 8 * (region[1, 1] - region[0, 1])
            best = np.inf
            for p in dense:
                out = max(region[0, 2] - 0.01 - p[2], 0.0) + max(p[2] - region[0, 2] - height, 0.0)
                best = min(best, float(np.sqrt((p[0] - cx) ** 2 + (p[1] - cy) ** 2 + out**2)))
            total += 1 / (1 + np.exp(-(radius - best) / softness))
    return total / 64


def test_coverage_keeps_its_value_and_gets_the_gradient_of_a_soft_share():
    scene = _scene()
    cover = Objective.parse(
        {"coordination": "uni_l", "terms": [{"kind": "coverage", "point": "left", "region": "pad", "radius": 0.013}]}
    )
    g = torch.Generator().manual_seed(3)
    left = (_line([0.2, 0.0125, 0.01], [0.4, 0.0125, 0.01]) + 0.01 * torch.randn(1, 16, 3, generator=g)).double()
    left.requires_grad_(True)
    right = _line([0.0, -0.2, 0.2], [0.0, -0.2, 0.2]).double()
    hard = reward(cover, _poses(left.detach(), right), scene)
    soft = reward(cover, _poses(left, right), scene, coverage_softness=0.005)
    assert soft.item() == hard.item()  # the value is the share itself, to the bit
    (grad,) = torch.autograd.grad(soft.sum(), left)
    assert grad.abs().max() > 0  # the hard share's gradient is zero
    # a path 4.5 cm above the pad, over the 4 cm band: pulled down
    high = (left.detach() + torch.tensor([0.0, 0.0, 0.045], dtype=torch.float64)).requires_grad_(True)
    (down,) = torch.autograd.grad(reward(cover, _poses(high, right), scene, coverage_softness=0.005).sum(), high)
    assert (down[0, :, 2] < 0).sum() >= 8
    # against finite differences of the soft share written out in numpy, at a few coordinates
    region = scene.regions["pad"]
    for path, g, (step, axis) in [(left, grad, (3, 1)), (left, grad, (8, 0)), (left, grad, (12, 1)),
                                  (high, down, (3, 2)), (high, down, (9, 0))]:  # fmt: skip
        path = path.detach()[0].numpy()
        assert abs(g[0, step, axis].item()) > 1e-3
        bumped = [path.copy(), path.copy()]
        bumped[0][step, axis] += 1e-6
        bumped[1][step, axis] -= 1e-6
        fd = (_soft_share_numpy(bumped[0], region, 0.013, 0.04, 0.005)
              - _soft_share_numpy(bumped[1], region, 0.013, 0.04, 0.005)) / 2e-6  # fmt: skip
        assert g[0, step, axis].item() == pytest.approx(fd, rel=1e-4, abs=1e-6)


def test_reward_is_vectorised_over_the_batch():
    scene = _scene()
    obj = Objective.parse(
        {
            "coordination": "sym",
            "terms": [
                {"kind": "reach", "point": "tool.tip", "target": "pad", "when": "any"},
                {"kind": "keep_away", "point": "left", "obstacle": "vase", "margin": 0.1, "weight": 3},
            ],
        }
    )
    g = torch.Generator().manual_seed(0)
    left, right = torch.rand(5, 16, 3, generator=g), torch.rand(5, 16, 3, generator=g)
    batch = reward(obj, _poses(left, right), scene)
    one_by_one = torch.cat([reward(obj, _poses(left[i : i + 1], right[i : i + 1]), scene) for i in range(5)])
    assert batch.shape == (5,) and torch.allclose(batch, one_by_one)
