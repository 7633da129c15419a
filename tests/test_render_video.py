"""The comparison video of ``bisail adapt`` (bisail.tasks.video): labels burned in, the occlusion
measure, two stacked views when one occludes, the objective's obstacle highlighted. Small frames
(160 x 120) and a few states, so it runs in seconds."""

import mujoco
import numpy as np
import pytest
import torch

from bisail.reasoning.objective import Objective
from bisail.tasks import get_task
from bisail.tasks.render import free_camera
from bisail.tasks.video import (
    HIGHLIGHT_RGBA,
    Panel,
    choose_views,
    comparison_video,
    header_height,
    highlighted,
    moving_parts,
    object_geoms,
    render_cells,
    segmentation,
    visible_fraction,
)

W, H = 160, 120


@pytest.fixture(scope="module")
def lamp():
    """BowlShelve with the lamp over the carrying path: the scene, its model, and the nominal and the
    hand-made adapted motion executed in it (``q (2, T, nq)``, ``grip (2, T, 2)``)."""
    task = get_task("bowl_shelve")
    scene = task.scene(0, "lamp_above")
    motion = torch.cat([task.demo(task.scene(0), np.random.default_rng(0)), task.adapted_demo(scene, "lamp_above")])
    ex = task.execute(motion, scene)
    return task, scene, task.robot_for(scene), ex


def _panels(ex, states) -> list[Panel]:
    return [Panel(label, ex.q[i][states], ex.grip[i][states], f"{label} outcome") for i, label in
            ((0, "original"), (1, "adapted"))]  # fmt: skip


def _at(robot, q, grip) -> None:
    robot.set_state(q, grip)
    mujoco.mj_forward(robot.model, robot.data)


def test_the_burned_in_label_changes_the_pixels_in_its_box_and_nothing_far_from_the_labels(lamp):
    _, scene, robot, ex = lamp
    panels = _panels(ex, [0, 30])
    frames, choice = comparison_video(robot, scene, panels, "bowl_shelve / lamp_above", "keep it low", {}, W, H,
                                      hold=1, views=("front",))  # fmt: skip
    top = header_height(H)
    assert frames.shape == (3, top + H, 2 * W, 3) and choice.views == ("front",)
    plain = render_cells(robot, scene, panels[0], choice, "front", W, H)[0]
    labelled = frames[0, top:, :W]
    box = (slice(0, H // 5), slice(0, W // 3))  # where the "original" tag sits (top left)
    assert (labelled[box] != plain[box]).any(axis=-1).mean() > 0.2
    middle = (slice(H // 3, 2 * H // 3), slice(0, W))  # no label on the first frame
    np.testing.assert_array_equal(labelled[middle], plain[middle])
    # the outcome line on the end frames, at the bottom; the header's step counter changes
    bottom = (slice(H - H // 5, H), slice(W // 4, 3 * W // 4))
    assert (frames[-1, top:, :W][bottom] != frames[0, top:, :W][bottom]).any()
    assert (frames[0, :top] != frames[1, :top]).any()


def test_the_occlusion_measure_is_zero_for_a_hidden_object_and_positive_for_a_visible_one(lamp):
    # at the end the bowl stands on the lower board: from straight above the top board hides it; from the
    # front the lamp hides only part of it
    _, scene, robot, ex = lamp
    _at(robot, ex.q[1, -1], ex.grip[1, -1])
    parts = {"bowl": moving_parts(robot, scene)["bowl"]}
    centre = robot.data.geom_xpos[parts["bowl"][0]].copy()
    with mujoco.Renderer(robot.model, H, W) as renderer:
        renderer.enable_segmentation_rendering()
        down = free_camera(centre, "top", 1.0)
        down.elevation = -90.0
        above = visible_fraction(renderer, robot, down, parts)["bowl"]
        front = visible_fraction(renderer, robot, free_camera(centre, "front", 1.0), parts)["bowl"]
        lookaway = free_camera(centre + np.array([0.0, 0.0, 1.0]), "top", 0.6)
        lookaway.elevation = 89.0  # from 40 cm above the bowl, looking up: the bowl is off screen
        off = visible_fraction(renderer, robot, lookaway, parts)["bowl"]
    assert above == 0.0
    assert 0.0 < front < 1.0
    assert off == 0.0


def test_the_hands_and_the_held_bowl_are_the_moving_parts(lamp):
    _, scene, robot, _ = lamp
    parts = moving_parts(robot, scene)
    assert set(parts) == {"bowl", "left hand", "right hand"}
    names = {p: {robot.model.geom(g).name for g in ids} for p, ids in parts.items()}
    assert names["bowl"] == {"bowl"}
    assert all("finger" in " ".join(names[f"{s} hand"]) and "bowl" not in names[f"{s} hand"] for s in ("left", "right"))


def test_two_views_are_stacked_when_the_best_single_view_occludes(lamp):
    _, scene, robot, ex = lamp
    panels = _panels(ex, [-1])  # the bowl on the board: every view hides some of it
    never = choose_views(robot, scene, panels, ("front", "side"), max_occlusion=1.0)
    assert len(never.views) == 1 and never.visibility[never.views[0]] < 1.0
    frames_one, one = comparison_video(robot, scene, panels, "t", None, {}, W, H, 0, ("front", "side"), 1.0)
    frames_two, two = comparison_video(robot, scene, panels, "t", None, {}, W, H, 0, ("front", "side"), 0.0)
    assert one.views == never.views and len(two.views) == 2 and two.views[0] == one.views[0]
    top = header_height(H)
    assert frames_one.shape[1] == top + H and frames_two.shape[1] == top + 2 * H


def test_a_top_view_cannot_show_a_motion_carried_lower(lamp):
    _, scene, robot, ex = lamp
    choice = choose_views(robot, scene, _panels(ex, [0, 20, 40]), max_occlusion=1.0)
    assert choice.change["top"] < choice.change["front"] and choice.change["top"] < choice.change["side"]


def test_the_highlighted_obstacle_takes_the_highlight_colour_where_it_is_seen(lamp):
    _, scene, robot, ex = lamp
    _at(robot, ex.q[0, 0], ex.grip[0, 0])
    ids = object_geoms(robot, scene, ["lamp"])["lamp"]
    camera = free_camera(scene.objects["lamp"].pos, "front", 0.8)
    mask = np.isin(segmentation(robot, camera, W, H), ids)
    assert mask.sum() > 50

    def rgb() -> np.ndarray:
        with mujoco.Renderer(robot.model, H, W) as renderer:
            renderer.update_scene(robot.data, camera=camera)
            return renderer.render()[mask].astype(float).mean(axis=0)

    before = rgb()
    with highlighted(robot.model, ids):
        lit = rgb()
    after = rgb()
    np.testing.assert_array_equal(before, after)  # the shared model is restored
    target = np.array(HIGHLIGHT_RGBA[:3])
    assert np.linalg.norm(lit / lit.max() - target) < 0.25 < np.linalg.norm(before / before.max() - target)


def test_the_objective_names_its_obstacles_and_keypoints_resolve_to_their_object(lamp):
    task, scene, robot, _ = lamp
    goal = Objective.parse(task.variation("lamp_above").objective)
    assert goal.obstacles() == {"lamp": "keep away"}
    mixed = Objective.parse({"coordination": "sym", "terms": [
        {"kind": "pass_above", "point": "bowl.rim", "obstacle": "lamp"},
        {"kind": "keep_away", "point": "left", "obstacle": "lamp"},
        {"kind": "pass_above", "point": "right", "height": 0.3},
        {"kind": "keep_away", "point": "right", "obstacle": "shelf.top.center"}]})  # fmt: skip
    assert mixed.obstacles() == {"lamp": "pass above, keep away", "shelf.top.center": "keep away"}
    assert set(object_geoms(robot, scene, [*mixed.obstacles(), "person"])) == {"lamp", "shelf.top"}


def test_an_odd_sized_video_is_written_and_the_header_keeps_the_frame_even(tmp_path):
    from bisail.tasks.render import save_video

    assert all(header_height(h) % 2 == 0 for h in range(100, 800, 7))

    frames = np.zeros((2, 121, 161, 3), np.uint8)
    assert save_video(frames, tmp_path / "odd.mp4").stat().st_size > 0


def test_adapt_labels_each_side_with_its_outcome():
    from types import SimpleNamespace

    from bisail.cli.modulate import _video_panels

    q, grip = np.zeros((2, 3, 12)), np.ones((2, 3, 2))
    outcome = SimpleNamespace(intent=True, base_intent=False, task_success=True, base_task_success=True,
                              coordination_error=(0.004, 0.2))  # fmt: skip
    r = SimpleNamespace(outcome=outcome, execution=SimpleNamespace(q=q, grip=grip),
                        selection=SimpleNamespace(source="candidate 3"))  # fmt: skip
    original, executed = _video_panels(r)
    assert original.label == "original" and original.outcome == "intent no · task yes"
    assert executed.label == "candidate 3 (fallback)"
    assert executed.outcome == "intent yes · task yes · coordination no"  # 0.2 rad is over 0.05
    outcome.intent = None
    assert _video_panels(r)[0].outcome == "task yes"
