"""The kitchen tasks: scripted demos succeed, failing motions fail, variations break the nominal skill
and their hand-made adaptations meet the intent, annotated Objectives rank them right."""

import json

import mujoco
import numpy as np
import pytest
import torch

from bisail.core import TaskError
from bisail.core.motion import BimanualPoses
from bisail.reasoning.objective import Objective
from bisail.reasoning.rewards import reward
from bisail.tasks import TASKS, get_task
from bisail.tasks.execution import absolute_poses
from bisail.tasks.predicates import intent_holds
from bisail.tasks.variations import KINDS
from tinymodels import MODELS

TASK_NAMES = sorted(TASKS)


def _poses(motion: torch.Tensor, scene) -> BimanualPoses:
    return BimanualPoses(*(torch.as_tensor(x) for x in absolute_poses(motion, scene)))


@pytest.mark.parametrize("name", TASK_NAMES)
def test_scripted_demos_succeed_over_25_seeds(name):
    """All but at most one of 25 seeds (the README's 50-seed figures are ``bisail task eval --seeds 50``)."""
    task = get_task(name)
    ok = []
    for seed in range(25):
        scene = task.scene(seed)
        ok.append(task.success(task.execute(task.demo(scene, np.random.default_rng(seed)), scene), scene).ok[0])
    assert np.sum(~np.asarray(ok)) <= 1


@pytest.mark.parametrize("name", TASK_NAMES)
def test_demos_are_diverse_and_start_at_the_start_state(name):
    task = get_task(name)
    scene = task.scene(3)
    demos = torch.cat([task.demo(scene, np.random.default_rng(s)) for s in range(8)])
    assert torch.allclose(demos[:, 0, [0, 1, 2, 10, 11, 12]], torch.zeros(8, 6), atol=1e-6)  # relative layout
    ends = demos[:, -1, [0, 1, 2, 10, 11, 12]]
    assert (ends - ends.mean(0)).norm(dim=-1).mean() > 1e-3  # noise makes distinct demos


def test_held_points_follow_mujoco_bodies():
    task = get_task("bowl_shelve")
    scene = task.scene(1)
    ex = task.execute(task.demo(scene, np.random.default_rng(1)), scene)
    robot = task.robot_for(scene)
    robot.set_state(ex.q[0, -1], ex.grip[0, -1])
    mujoco.mj_kinematics(robot.model, robot.data)
    bowl = robot.data.body("bowl").xpos  # MuJoCo places the attached bowl body itself
    assert np.allclose(ex.point("bowl.center")[0, -1], bowl, atol=1e-9)
    assert ex.tracking_error.max() < 1e-3


def test_scene_robots_share_the_compiled_model_but_not_the_object_poses():
    """Two scenes with the same object shapes get one cached MuJoCo model; placing the second
    scene's objects must leave the first robot's mocap poses (and its collision answers) alone."""
    task = get_task("bowl_shelve")
    first, second = task.scene(1), task.scene(2)
    assert not np.allclose(first.objects["shelf.lower"].pos, second.objects["shelf.lower"].pos)
    robot = task.robot_for(first)
    shelf = robot.model.body_mocapid[robot.model.body("shelf.lower").id]
    other = task.robot_for(second)
    assert other.model is robot.model and other.data is not robot.data
    np.testing.assert_allclose(robot.data.mocap_pos[shelf], first.objects["shelf.lower"].pos, atol=1e-12)
    np.testing.assert_allclose(other.data.mocap_pos[shelf], second.objects["shelf.lower"].pos, atol=1e-12)
    q = first.start.q[None]
    assert robot.collisions(q)[0].contacts == task.robot_for(first).collisions(q)[0].contacts


def test_hand_made_failures_fail_the_task_predicate():
    task = get_task("bowl_shelve")
    scene = task.scene(2)
    good = task.demo(scene, np.random.default_rng(2))
    drop = good.clone()
    drop[:, :, 10:13] = 0.0  # the right hand stays where it was: the bowl is dropped on one side
    collide = good.clone()
    collide[:, 8:, [2, 12]] -= torch.linspace(0, 0.12, 8)[:, None]  # both hands drive the bowl into the table
    miss = good.clone()
    miss[:, :, [0, 10]] *= 0.5  # stops half way to the shelf
    out = task.success(task.execute(torch.cat([good, drop, collide, miss]), scene), scene)
    assert out.ok.tolist() == [True, False, False, False]
    assert any("dropped" in r for r in out.reasons[1])
    assert any("contact" in r for r in out.reasons[2])
    assert any("not set down" in r for r in out.reasons[3])


@pytest.mark.parametrize("name", TASK_NAMES)
def test_variations_break_the_nominal_skill_and_adaptations_meet_the_intent(name):
    task = get_task(name)
    kinds = [v.kind for v in task.variations.values()]
    assert all(kinds.count(k) >= 3 for k in KINDS)
    for k, (var_name, var) in enumerate(task.variations.items()):
        assert len(set(var.feedback)) >= 5
        seed = (0, 7)[k % 2]  # scene seeds 0 and 7 by turns: each variation once, both seeds in every task
        nominal_scene, scene = task.scene(seed), task.scene(seed, var_name)
        nominal = task.demo(nominal_scene, np.random.default_rng(seed))
        adapted = task.adapted_demo(scene, var_name)
        ex = task.execute(torch.cat([nominal, adapted]), scene)
        intent = intent_holds(var.intent, ex, scene)
        assert intent.tolist() == [False, True], (var_name, seed)
        assert task.success(ex, scene).ok[1], (var_name, seed, task.success(ex, scene).reasons[1])
        objective = Objective.parse(var.objective, source=f"{name}/{var_name}").check(scene)
        assert objective.coordination == var.coordination
        r = reward(objective, _poses(torch.cat([nominal, adapted]), scene), scene, _poses(nominal, scene))
        assert r[1] > r[0], (var_name, seed, r)


def test_steak_flip_objectives_that_move_the_flip_prefer_the_shifted_flip_to_a_shifted_end_pose():
    """Where the hand-made adaptation flips from elsewhere (a dx / dy plan), the annotated objective
    must rank it above the original with only its last pose moved as far: an offset at the end alone
    cannot tell the two apart (the annotation's earlier mistake), an offset at every step can."""
    task = get_task("steak_flip")
    shifted = {n: v for n, v in task.variations.items() if {"dx", "dy"} & set(v.adapted)}
    assert len(shifted) >= 5
    for var_name, var in shifted.items():
        scene = task.scene(0, var_name)
        nominal = _poses(task.demo(task.scene(0), np.random.default_rng(0)), scene)
        hand = _poses(task.adapted_demo(scene, var_name), scene)
        end_only = BimanualPoses(nominal.pos.clone(), nominal.rot, nominal.grip)
        end_only.pos[:, -1] = hand.pos[:, -1]  # the end pose where the shifted flip ends, the flip where it was
        objective = Objective.parse(var.objective, source=f"steak_flip/{var_name}").check(scene)
        both = BimanualPoses(*(torch.cat([a, b]) for a, b in zip(hand, end_only, strict=True)))
        r = reward(objective, both, scene, nominal)
        assert r[0] > r[1] + 0.01, (var_name, r)


def test_unknown_task_and_variation_are_one_line_errors():
    with pytest.raises(TaskError, match="unknown task 'bowl_shelf'"):
        get_task("bowl_shelf")
    with pytest.raises(TaskError, match="unknown variation 'higher_shelf'"):
        get_task("bowl_shelve").scene(0, "higher_shelf")


def test_task_cli_bad_input_is_one_line(tmp_path, capsys):
    from clitools import assert_one_line_error, run_main

    assert_one_line_error(
        run_main(capsys, "task", "show", "bowl_shelf", "--out", str(tmp_path / "x.png")), "unknown task"
    )
    assert_one_line_error(
        run_main(capsys, "task", "eval", "--policy", str(tmp_path), "--seeds", "1"), "name the task too"
    )
    missing = run_main(capsys, "task", "eval", "bowl_shelve", "--policy", str(tmp_path / "none"), "--seeds", "1",
                      "--variation", "top_shelf", "--variation-seeds", "1")  # fmt: skip
    assert_one_line_error(missing, "none")


def test_intent_predicates_are_typed_when_a_variation_is_read(tmp_path):
    from bisail.modulation.search import stand_still
    from bisail.tasks import intents
    from bisail.tasks.variations import load_variations

    base = {"kind": "preference", "description": "d", "feedback": ["a", "b", "c", "d", "e"],
            "coordination": "uni_r", "objective": {"coordination": "uni_r", "terms": []}}  # fmt: skip
    good = {"kind": "all", "of": [{"kind": "cuts", "spacing": [0.01, 0.02]}, {"kind": "arm_still", "arm": "left"}]}
    path = tmp_path / "t.yaml"
    path.write_text(json.dumps({"variations": {"v": {**base, "intent": good}}}))
    intent = load_variations("t", path)["v"].intent
    assert isinstance(intent, intents.All)
    cuts, still = intent.of
    assert isinstance(cuts, intents.Cuts) and (cuts.count, cuts.spacing, cuts.within) == (2, (0.01, 0.02), None)
    assert isinstance(still, intents.ArmStill) and still.tol == 0.02  # the defaults the predicates used to read
    for bad, where in [({"kind": "cuts", "spacing": [0.01]}, "cuts.spacing"), ({"kind": "gripper", "arm": "left"},
                       "gripper.state"), ({"kind": "ends_in", "point": "left", "region": "r", "tol": "x"},
                       "ends_in.tol"), ({"kind": "cut"}, "does not match")]:  # fmt: skip
        path.write_text(json.dumps({"variations": {"v": {**base, "intent": bad}}}))
        with pytest.raises(TaskError) as err:
            load_variations("t", path)
        assert str(err.value).startswith(f"{path}: variation 'v' intent: ") and where in str(err.value)
    # a mapping and its typed spec evaluate alike (the task predicates pass mappings)
    task = get_task("vegetable_cutting")
    scene = task.scene(0)
    ex = task.execute(torch.cat([task.demo(scene, np.random.default_rng(0)), stand_still(scene.start)]), scene)
    spec = {"kind": "cuts", "count": 2}
    assert intent_holds(spec, ex, scene).tolist() == intent_holds(intents.parse_intent(spec), ex, scene).tolist()
    assert intent_holds(spec, ex, scene).tolist() == [True, False]  # the scripted cuts; standing still cuts nothing


@pytest.mark.parametrize("name", [n for n in TASK_NAMES if TASKS[n].category == "asym"])
def test_asym_failures_fail_the_task_predicate(name):
    task = get_task(name)
    scene = task.scene(4)
    good = task.demo(scene, np.random.default_rng(4))
    miss = good.clone()
    miss[:, :, 12] += 0.03  # the tool works 3 cm above where it should: nothing wiped, cut or stirred
    drop = good.clone()
    drop[:, :, 2] += torch.linspace(0.0, 0.05, 16)  # the holding hand lifts away
    out = task.success(task.execute(torch.cat([good, miss, drop]), scene), scene)
    assert out.ok.tolist() == [True, False, False], out.reasons
    assert any("moved" in r for r in out.reasons[2])


def test_steak_flight_is_simulated_physics():
    """SteakFlip's steak is a free body: lifted without a roll it rides on the blade (friction) and
    lands nowhere new; rolled, it leaves the blade and ends upside down in the pan."""
    task = get_task("steak_flip")
    scene = task.scene(3)
    lift_only = task.demo(scene, np.random.default_rng(0), noise=0.0, plan={"roll": 0.0})
    flip = task.demo(scene, np.random.default_rng(0), noise=0.0)
    ex = task.execute(torch.cat([lift_only, flip]), scene)
    outcome = task.success(ex, scene)
    assert not outcome.ok[0] and "the steak is not turned over" in outcome.reasons[0]
    assert outcome.ok[1], outcome.reasons[1]
    blade_carried = ex.pos[0, -1, 1] + ex.rot[0, -1, 1] @ scene.held_points["steak.center"].offset
    np.testing.assert_allclose(ex.free["steak.center"][0, -1], blade_carried, atol=0.003)
    np.testing.assert_allclose(ex.held["steak.center"][0, -1], blade_carried, atol=1e-9)  # where the hand carried it
    assert ex.point("steak.center") is ex.free["steak.center"]  # what the predicates read: the simulated steak
    top = scene.meta.size("top") + scene.meta.steak_half[2]
    assert abs(ex.free["steak.center"][1, -1, 2] - top) < 0.002  # resting on the pan, upside down


@pytest.mark.parametrize("name", TASK_NAMES)
def test_every_task_runs_on_the_dual_franka(name):
    """The Panda-sized layouts: PlateWiping's and StirFry's as on ALOHA; the other four 20 cm further forward
    (``layout_offsets``: ALOHA's poses put the Panda's wrists into its own base), BowlShelve's shelf deeper
    and higher, the carrot held from its side (``layout_changes``); the start state solves and the scripted
    skill succeeds."""
    task = get_task(name, "dual_panda")
    for seed in range(3):
        scene = task.scene(seed)
        outcome = task.success(task.execute(task.demo(scene, np.random.default_rng(seed)), scene), scene)
        assert outcome.ok[0], (name, seed, outcome.reasons[0])


def test_a_wider_pan_leaves_the_frankas_holding_hand_where_it_was():
    """StirFry's ``big_pan`` on the Franka: the pan reaches further from the holding hand instead of pushing
    it toward its base (its start state self-collided on seeds 2, 3 and 8); on ALOHA the pan keeps its centre."""
    franka = get_task("stir_fry", "dual_panda")
    for seed in (2, 3, 8):
        big, nominal = franka.scene(seed, "big_pan"), franka.scene(seed)
        np.testing.assert_allclose(big.start.pos[0], nominal.start.pos[0], atol=1e-12)
        assert big.objects["pan"].size[0] == pytest.approx(0.15)
        assert nominal.objects["pan"].size[0] == pytest.approx(0.1)
        centre, nominal_centre = big.keypoints["pan.center"], nominal.keypoints["pan.center"]
        np.testing.assert_allclose(centre[1], nominal_centre[1] - 0.05, atol=1e-12)
    aloha = get_task("stir_fry")
    aloha_big, aloha_nominal = aloha.scene(2, "big_pan"), aloha.scene(2)
    np.testing.assert_allclose(aloha_big.keypoints["pan.center"], aloha_nominal.keypoints["pan.center"])


def test_a_shifted_layout_moves_everything_over_the_table_and_nothing_else():
    """``Layout.shifted`` against the layout itself: objects, keypoints, regions and the start poses move by
    the offset, heights, held points (hand frames), rotations and grips do not; on the Franka, PotPlace's
    scene is its ALOHA layout moved by its offset, the person where they stand."""
    task = get_task("pot_place")
    layout = task.layout(np.random.default_rng(4), {})
    moved = layout.shifted(0.2, -0.05)
    d = np.array([0.2, -0.05, 0.0])
    for name, obj in layout.objects.items():
        np.testing.assert_allclose(moved.objects[name].pos, obj.pos + d)
        assert moved.objects[name].grasp is obj.grasp or np.array_equal(moved.objects[name].grasp, obj.grasp)
    for name, point in layout.keypoints.items():
        np.testing.assert_allclose(moved.keypoints[name], point + d)
    for name, box in layout.regions.items():
        np.testing.assert_allclose(moved.regions[name], box + d)
    np.testing.assert_allclose(moved.start_pos, layout.start_pos + d)
    assert np.array_equal(moved.start_rot, layout.start_rot) and moved.held_points == layout.held_points
    franka = get_task("pot_place", "dual_panda")
    dx, dy = franka.layout_offset
    assert dx > 0.1  # forward, away from the Panda's bases
    scene = franka.scene(4)
    for name in ("pot", "burner.left"):
        np.testing.assert_allclose(scene.objects[name].pos, layout.objects[name].pos + np.array([dx, dy, 0.0]))
    np.testing.assert_allclose(scene.keypoints["person"], task.scene(4).keypoints["person"])


def test_adapt_and_bench_e2e_run_on_the_robot_named(tmp_path, capsys):
    """``adapt --robot dual_panda`` adapts the Franka's scene with its own prior and policy: the report's
    original motion is that policy's unadapted sample on the Franka's scene (recomputed here); ``task show``
    renders either robot; ``bench e2e`` refuses ALOHA's prior for a Franka task in one line, before any work."""
    from bisail.cli import main
    from bisail.diffusion.policy import load_task_policy
    from bisail.session.loop import unadapted_motion

    out = tmp_path / "adapt"
    with pytest.raises(SystemExit) as exit_:
        main(["adapt", "--task", "plate_wiping", "--robot", "dual_panda", "--variation", "left_half", "--no-video",
              "--set", "population=8", "--set", "iterations=1", "--out", str(out)])  # fmt: skip
    assert exit_.value.code == 0
    report = json.loads((out / "report.json").read_text())
    assert report["robot"] == "dual_panda" and report["task"] == "plate_wiping"
    task = get_task("plate_wiping", "dual_panda")
    policy = load_task_policy(MODELS / "policies" / "dual_panda" / "plate_wiping")
    expected = unadapted_motion(task, task.scene(0, "left_half"), policy, 0)
    np.testing.assert_allclose(np.asarray(report["original"]), expected[0].numpy(), atol=1e-6)
    pngs = {}
    for robot in ("aloha", "dual_panda"):  # task show renders the robot named, in the scene laid out for it
        pngs[robot] = tmp_path / f"show-{robot}.png"
        with pytest.raises(SystemExit) as exit_:
            main(["task", "show", "steak_flip", "--robot", robot, "--out", str(pngs[robot])])
        assert exit_.value.code == 0
    import imageio.v3 as iio

    assert iio.imread(pngs["aloha"]).shape == iio.imread(pngs["dual_panda"]).shape
    assert np.abs(iio.imread(pngs["aloha"]).astype(float) - iio.imread(pngs["dual_panda"])).mean() > 5
    with pytest.raises(SystemExit) as exit_:
        main(["bench", "e2e", "--task", "plate_wiping", "--robot", "dual_panda", "--prior", str(MODELS / "aloha-prior"),
              "--quick", "--work", str(tmp_path / "w")])  # fmt: skip
    assert exit_.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "aloha-prior" in err[0] and "'aloha'" in err[0]


def test_the_task_commands_run_on_the_robot_named(tmp_path, capsys):
    """--robot dual_panda evaluates the Panda layout (its scripted skill, the same success predicate as
    the test above measures in-process); an unknown robot and an ALOHA prior for a Panda task are one
    line each, before any work."""
    from clitools import assert_one_line_error, run_main

    out = tmp_path / "eval.json"
    proc = run_main(capsys, "task", "eval", "plate_wiping", "--robot", "dual_panda", "--policy", "none", "--seeds", "2",
                   "--variation", "big_plate", "--variation-seeds", "1", "--json", str(out))  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    task = get_task("plate_wiping", "dual_panda")
    expected = [bool(task.success(task.execute(task.demo(task.scene(s), np.random.default_rng(s)), task.scene(s)),
                                  task.scene(s)).ok[0]) for s in range(2)]  # fmt: skip
    row = json.loads(out.read_text())["rows"]["plate_wiping"]
    assert row["success"] == pytest.approx(np.mean(expected))  # a share of the seeds
    assert_one_line_error(
        run_main(capsys, "task", "eval", "plate_wiping", "--robot", "tripod", "--seeds", "1"), "tripod"
    )
    aloha_prior = str(MODELS / "aloha-prior")
    bad = run_main(capsys, "bench", "modulation", "--task", "plate_wiping", "--robot", "dual_panda", "--prior",
                   aloha_prior, "--trials", "1", "--methods", "bmm", "--work", str(tmp_path / "w"))  # fmt: skip
    assert_one_line_error(bad, "aloha-prior")


def test_broad_cutting_plans_cut_where_they_say_within_the_cuttable_part():
    task = get_task("vegetable_cutting")
    rng = np.random.default_rng(0)
    oks, gaps = [], []
    for seed in range(3):
        scene = task.scene(seed)
        hand_y = scene.keypoints["hand.left"][1]
        lo = scene.regions["carrot.cuttable"][0, 1] - hand_y
        plans = [task.broad_plan(scene, rng) for _ in range(6)]
        ex = task.execute(torch.cat([task.demo(scene, rng, noise=0.0, plan=p) for p in plans]), scene)
        edge = ex.point("knife.edge")
        for b, (plan, ok) in enumerate(zip(plans, task.success(ex, scene).ok, strict=True)):
            a, c = plan["cuts"]
            # no nearer the hand than the skill's first cut, 8 cm (CUTS); slices up to the part's length
            # a slice no longer than where cuts may go: from 2 mm inside the tip's limit to the first cut's 8 cm
            assert lo < c < a <= -0.08 and 0.015 <= a - c <= -0.082 - lo and abs(plan["x"]) <= 0.013
            oks.append(ok)
            gaps.append(a - c)
            if ok:  # the edge's deepest points over each cut are where the plan put them
                for y in (a, c):
                    near = np.abs(edge[b, :, 1] - hand_y - y) < 0.003
                    assert near.any() and edge[b, near, 2].min() < 0.016
    assert np.mean(oks) >= 0.7  # the demo set keeps the successes
    assert min(gaps) < 0.03 and max(gaps) > 0.045  # thin slices and thick ones
    # a carrot of 12 cm has 1.1 cm between its tip's limit and the first cut's (by hand: 2 x 6 cm - 12.2 cm + 1.5)
    short = task.scene(0, shapes={"carrot_half_length": 0.06})
    with pytest.raises(TaskError, match="no room for two slices"):
        task.broad_plan(short, rng)


def test_broad_wiping_plans_wipe_the_extent_or_the_half_they_say():
    """PlateWiping's broad plans, executed: a stretched pattern's strokes span 0.12 m x its x scale and
    0.10 m x its y scale (the nominal strokes' extents, by hand from STROKES), a half's strokes lie
    between 0.15 and 0.85 of that half's extent from the plate's centre (the keyframes' squeeze); the
    geometry holds for every plan, and most of them still wipe the plate."""
    from bisail.tasks.plate_wiping import HALVES

    task = get_task("plate_wiping")
    rng = np.random.default_rng(1)
    kinds, oks = set(), []
    for seed in range(3):
        scene = task.scene(seed)
        centre = scene.keypoints["plate.center"]
        plans = [task.broad_plan(scene, rng) for _ in range(8)] + [{"half": h} for h in HALVES]
        ex = task.execute(torch.cat([task.demo(scene, rng, noise=0.0, plan=p) for p in plans]), scene)
        sponge = ex.point("sponge.bottom")
        strokes = sponge[:, round(0.15 * (sponge.shape[1] - 1)) :]  # from the first stroke's corner on
        for b, (plan, ok) in enumerate(zip(plans, task.success(ex, scene).ok, strict=True)):
            if b < 8:  # the broad plans' own kinds and success; the four named halves only for geometry
                kinds.add(next(iter(plan)))
                oks.append(ok)
            if "half" in plan:
                axis, sign = HALVES[plan["half"]]
                extent = scene.regions["plate.surface"][1, axis] - centre[axis]
                along = sign * (strokes[b, :, axis] - centre[axis]) / extent
                assert along.min() > 0.15 - 0.05 and along.max() < 0.85 + 0.05, (plan, along.min(), along.max())
            else:
                sx, sy = plan["scale"]
                assert 0.6 <= sx <= 2.0 and 0.6 <= sy <= 2.0
                extent = strokes[b, :, :2].max(axis=0) - strokes[b, :, :2].min(axis=0)
                assert np.allclose(extent, [0.12 * sx, 0.10 * sy], atol=0.002), (plan, extent)
    assert kinds == {"half", "scale"} and np.mean(oks) >= 0.6


def test_broad_carrying_plans_that_cross_rise_in_place_to_their_height_and_still_set_down():
    """PotPlace's crossing plans (a quarter of its broad plans), executed: the pot's bottom peaks at the
    plan's ``via_height`` (within 5 mm), 8 to 25 cm above its start, reached straight above where it
    started (the keyframes' rise in place), and most such demos still set the pot down; BowlShelve's
    broad plans (its shipped expert's) have none."""
    task, bowl = get_task("pot_place"), get_task("bowl_shelve")
    rng = np.random.default_rng(3)
    crossings, oks = 0, []
    for seed in range(3):
        scene = task.scene(seed)
        plans = [task.broad_plan(scene, rng) for _ in range(12)]
        shelf = bowl.scene(seed)
        assert not any("via_height" in bowl.broad_plan(shelf, rng) for _ in range(12))
        ex = task.execute(torch.cat([task.demo(scene, rng, noise=0.0, plan=p) for p in plans]), scene)
        bottom, centre = ex.point("pot.bottom"), ex.point("pot.center")
        for b, (plan, ok) in enumerate(zip(plans, task.success(ex, scene).ok, strict=True)):
            if "via_height" not in plan:
                continue
            crossings += 1
            oks.append(ok)
            assert 0.08 <= plan["via_height"] - bottom[b, 0, 2] <= 0.25
            assert abs(bottom[b, :, 2].max() - plan["via_height"]) < 0.005
            reached = int(np.argmax(bottom[b, :, 2] >= plan["via_height"] - 0.01))
            assert np.linalg.norm(centre[b, reached, :2] - centre[b, 0, :2]) < 0.005
    assert crossings >= 4 and np.mean(oks) >= 0.8


@pytest.mark.parametrize("name", ["plate_wiping", "stir_fry", "vegetable_cutting", "steak_flip"])
def test_shaped_demo_scenes_hold_the_object_they_draw(name):
    """Demo scenes with random geometry (``--shapes``): the object has the size ``shape_changes`` drew
    (redrawn here from the same generator), the holding hand starts where the layout puts it for that
    size (by hand: the plate's rim is half its y side out, plus 5 mm; the pan's handle end is its radius
    plus the handle's 12 cm, less 2 cm, out; the food half as thick again as it rises; the carrot's
    hand 3 cm from its end, 5 mm below its top; the steak pan's grip its radius plus 10 cm out, the
    steak on the blade), and at share 0
    the scene and the demos are the nominal ones."""
    from bisail.tasks.demos import generate_demos, shaped_scene
    from bisail.tasks.stir_fry import HANDLE_HALF

    task = get_task(name)
    sizes = []
    for seed in range(6):
        rng = np.random.default_rng(20_000 + seed)
        rng.random()
        drawn = task.shape_changes(rng)
        scene = shaped_scene(task, seed, 1.0)
        if name == "plate_wiping":
            half_x, half_y = drawn["plate_half"]
            obj, reach = scene.objects["plate"], half_y + 0.005
            assert obj.shape == drawn.get("plate_shape", "cylinder") and np.isclose(obj.size[0], half_x)
            assert 0.06 <= min(half_x, half_y) and max(half_x, half_y) <= 0.22
            sizes.append(obj.size[0])
        elif name == "stir_fry":
            obj, reach = scene.objects["pan"], drawn["pan_radius"] + 2 * HANDLE_HALF[1] - 0.02
            assert np.isclose(obj.size[0], drawn["pan_radius"]) and 0.06 <= drawn["pan_radius"] <= 0.16
            assert np.isclose(obj.size[1], 0.02 + drawn["food_rise"] / 2) and 0 <= drawn["food_rise"] <= 0.03
            sizes.append(obj.size[0])
        elif name == "steak_flip":
            obj, reach = scene.objects["pan"], drawn["pan_radius"] + 0.1
            steak, blade = scene.objects["steak"], scene.objects["spatula.blade"]
            assert np.isclose(obj.size[0], drawn["pan_radius"]) and 0.065 <= drawn["pan_radius"] <= 0.15
            assert np.allclose(steak.size[::2], [drawn["steak_half_length"], drawn["steak_half_height"]])
            assert np.isclose(steak.pos[2] - steak.size[2], blade.pos[2] + blade.size[2], atol=1e-3)
            sizes.append(obj.size[0])
        else:
            obj, half, height = scene.objects["carrot"], drawn["carrot_half_length"], drawn["carrot_half_height"]
            reach = half - 0.03
            assert np.allclose(obj.size[1:], [half, height]) and 0.07 <= half <= 0.11 and 0.014 <= height <= 0.04
            assert np.isclose(scene.start.pos[0, 2], obj.pos[2] + height - 0.005, atol=1e-9)
            sizes.append(height)
        assert np.isclose(scene.start.pos[0, 1] - obj.pos[1], reach, atol=1e-9)
        nominal = shaped_scene(task, seed, 0.0)
        assert np.array_equal(nominal.start.pos, task.scene(seed).start.pos)
    # the sizes vary over a third of each task's drawn range at least (plates 6-22 cm, pans 6-16 and 6.5-15 cm,
    # carrots 1.4-4 cm half thick)
    spread = {"plate_wiping": 0.16, "stir_fry": 0.10, "steak_flip": 0.085, "vegetable_cutting": 0.026}[name]
    assert np.ptp(sizes) > spread / 3
    # the scenes a share of 0.5 leaves nominal (seeds 0, 2 and 4 of 0-5 by its own generator; 1 and 3 are
    # reshaped) give the very demos they give without it
    plain, half = generate_demos(task, 4, 2), generate_demos(task, 4, 2, shapes=0.5)
    for seed in range(4):
        kept = [torch.as_tensor(d.seeds == seed) for d in (plain, half)]
        assert torch.equal(plain.obs[kept[0]], half.obs[kept[1]]) is (seed in (0, 2)), seed
        if seed in (0, 2):
            assert torch.equal(plain.motion[kept[0]], half.motion[kept[1]])


def test_broad_flips_land_the_steak_where_they_aim():
    """SteakFlip's broad plans, executed with the steak's physics: each aims inside the pan (3.5 cm
    inside the rim, the blade shifted by the aim less the nominal flip's ``LANDING``), and the steak
    lands near where it was aimed, all over the pan; most flips do the task."""
    from bisail.tasks.steak_flip import LANDING

    task = get_task("steak_flip")
    rng = np.random.default_rng(3)
    oks, misses, landed = [], [], []
    for seed in range(3):
        scene = task.scene(seed)
        c, radius = scene.keypoints["pan.center"], scene.meta.size("radius")
        plans = [task.broad_plan(scene, rng) for _ in range(4)]
        ex = task.execute(torch.cat([task.demo(scene, rng, noise=0.0, plan=p) for p in plans]), scene)
        for plan, ok, land in zip(plans, task.success(ex, scene).ok, ex.point("steak.center")[:, -1], strict=True):
            aim = np.array([plan["dx"] + LANDING, plan["dy"]])
            assert np.linalg.norm(aim) <= radius - 0.035 + 1e-9
            assert 0.02 <= plan["lift"] <= 0.12 and 0.0 <= plan["away"] <= 0.06
            oks.append(ok)
            if ok:
                misses.append(np.linalg.norm(land[:2] - c[:2] - aim))
                landed.append(land[:2] - c[:2])
    assert np.mean(oks) >= 0.6 and np.median(misses) < 0.025
    assert np.all(np.ptp(np.array(landed), axis=0) > 0.04)  # over the pan, not on one spot


def test_broad_stirring_plans_stir_the_circle_or_the_half_they_say():
    """StirFry's broad plans, executed: the spatula's tip circles at the plan's radius about the plan's
    centre (a chord between keyframes 60 degrees apart sags by r (1 - cos 30) = 0.13 r), a half's circle
    is centred in that half (half the pan's radius off its centre, by the keyframes' construction)."""
    from bisail.tasks.stir_fry import SIDES

    task = get_task("stir_fry")
    rng = np.random.default_rng(2)
    kinds, oks = set(), []
    for seed in range(3):
        scene = task.scene(seed)
        pan = scene.keypoints["pan.center"][:2]
        plans = [task.broad_plan(scene, rng) for _ in range(8)]
        ex = task.execute(torch.cat([task.demo(scene, rng, noise=0.0, plan=p) for p in plans]), scene)
        tip = ex.point("spatula.tip")
        circle = tip[:, round(0.12 * (tip.shape[1] - 1)) :, :2]  # from the circle's first keyframe on
        for b, (plan, ok) in enumerate(zip(plans, task.success(ex, scene).ok, strict=True)):
            kinds.add("side" if "side" in plan else "circle")
            oks.append(ok)
            if "side" in plan:
                axis = np.array(SIDES[plan["side"]])
                centre = pan + 0.5 * scene.meta.size("radius") * axis
                assert 0.025 <= plan["radius"] <= 0.05
            else:
                centre = pan + np.asarray(plan["centre"])
                assert 0.025 <= plan["radius"] <= 0.08 and np.abs(plan["centre"]).max() <= 0.01
            r = np.linalg.norm(circle[b] - centre, axis=1)
            assert r.max() < plan["radius"] + 0.005 and r.min() > 0.85 * plan["radius"], (plan, r.min(), r.max())
    assert kinds == {"side", "circle"} and np.mean(oks) >= 0.8
