"""The safety gate: rates against analytic trajectories, joint limits and collisions against hand-checked
states and MuJoCo's own contact detection, fault injection (every fault stopped by its own check, every
safe motion passed), the choice of what a round executes, and the export of a timed joint trajectory."""

import csv
import json

import numpy as np
import pytest
import torch

from bisail.core.errors import ConfigError, EmbodimentError
from bisail.embodiment.spec import load_spec
from bisail.eval.bench_safety import FAULTS, cartesian_faults, run_bench
from bisail.session import JointTrajectory, Limits, SafetyConfig, SafetyGate, select
from bisail.session.export import read_trajectory, write_trajectory
from bisail.tasks import TASKS, get_task


@pytest.fixture(scope="module")
def bowl():
    task = get_task("bowl_shelve")
    scene = task.scene(0)
    return task, scene, task.robot_for(scene)


def _cosine(robot, joint: int, base: float, amplitude: float, omega: float, states: int = 801) -> JointTrajectory:
    """``q_j(t) = base + A (1 - cos(w t))`` over one period, the other joints at home: at rest at both
    ends, peak velocity ``A w``, peak acceleration ``A w^2``."""
    duration = 2 * np.pi / omega
    t = np.linspace(0.0, duration, states)
    q = np.broadcast_to(robot.home, (states, robot.nq)).copy()
    q[:, joint] = base + amplitude * (1 - np.cos(omega * t))
    return JointTrajectory(q, np.ones((states, 2)), duration)


def test_rates_match_the_analytic_peaks_and_fail_exactly_past_the_limits(aloha):
    gate, limits = SafetyGate(), Limits.of(aloha)
    waist = 0
    assert limits.velocity[waist] == 3.14 and limits.acceleration[waist] == 5.0  # the ViperX data in aloha.yaml
    # velocity 107% of its limit, acceleration 81%: only the velocity check fails, at the analytic peak
    amplitude, omega = 2.8, 1.2
    verdict = gate.check(aloha, _cosine(aloha, waist, -3.1, amplitude, omega), limits)
    rates = [v for v in verdict.violations if v.check in ("velocity", "acceleration")]
    assert [v.check for v in rates] == ["velocity"]
    assert rates[0].joint == "vx300s_left/waist"
    assert verdict.peaks["velocity"] == pytest.approx(amplitude * omega / 3.14, rel=2e-3)
    assert verdict.peaks["acceleration"] == pytest.approx(amplitude * omega**2 / 5.0, rel=5e-3)
    # it first fails where A w sin(w t) first exceeds 3.14 (the violation marks the first failing state)
    first = np.arcsin(3.14 / (amplitude * omega)) / omega
    dt = 2 * np.pi / omega / 800
    assert abs(rates[0].time - first) <= 1.5 * dt and rates[0].value > 3.14
    # acceleration 128%, velocity 25%: only the acceleration check fails
    amplitude, omega = 0.1, 8.0
    verdict = gate.check(aloha, _cosine(aloha, waist, 0.0, amplitude, omega), limits)
    assert [v.check for v in verdict.violations] == ["acceleration"]
    assert verdict.peaks["acceleration"] == pytest.approx(amplitude * omega**2 / 5.0, rel=5e-3)
    assert verdict.violations[0].state <= 2  # A w^2 cos(w t) peaks at the start
    # half that amplitude: 64% of the acceleration limit, the trajectory passes
    assert gate.check(aloha, _cosine(aloha, waist, 0.0, 0.05, omega), limits).ok


def test_min_duration_is_where_the_rate_checks_start_to_pass(aloha):
    limits = Limits.of(aloha)
    fast = _cosine(aloha, 0, 0.0, 0.3, 6.0)
    verdict = SafetyGate().check(aloha, fast, limits)
    assert {"velocity", "acceleration"} & set(verdict.failed)
    for scale, ok in ((1.01, True), (0.99, False)):
        slowed = JointTrajectory(fast.q, fast.grip, verdict.min_duration * scale)
        rates = {"velocity", "acceleration"} & set(SafetyGate().check(aloha, slowed, limits).failed)
        assert (not rates) is ok


def test_joint_limits_take_the_tighter_of_the_model_and_the_makers(aloha):
    limits = Limits.of(aloha)
    shoulder = aloha.joint_names.index("vx300s_left/shoulder")
    model_lower = aloha.lower[shoulder]
    assert model_lower == pytest.approx(-1.85, abs=1e-3) and limits.lower[shoulder] == pytest.approx(
        np.radians(-101), abs=1e-4
    )
    states = 121
    q = np.broadcast_to(aloha.home, (states, aloha.nq)).copy()
    bump = np.sin(np.pi * np.arange(states) / (states - 1)) ** 2
    q[:, shoulder] += bump * (-1.80 - q[0, shoulder])  # inside the model's range, 2 degrees past Trossen's
    verdict = SafetyGate().check(aloha, JointTrajectory(q, np.ones((states, 2)), 12.0), limits)
    hit = [v for v in verdict.violations if v.check == "joint_limits"]
    assert hit and hit[0].joint == "vx300s_left/shoulder"
    first = int(np.argmax(q[:, shoulder] < limits.lower[shoulder] - 1e-6))
    assert hit[0].state == first and hit[0].limit == pytest.approx(limits.lower[shoulder])
    assert not {"velocity", "acceleration"} & set(verdict.failed)


def test_a_motion_through_the_table_is_stopped_where_mujoco_first_finds_the_contact(bowl):
    task, scene, robot = bowl
    nominal = task.demo(scene, np.random.default_rng(0), noise=0.0)
    fault = cartesian_faults(task, scene, nominal, np.random.default_rng(0), Limits.of(robot))["through_table"]
    verdicts, trajs = SafetyGate().check_motions(task, fault, scene)
    env = next(v for v in verdicts[0].violations if v.check == "environment_collision")
    assert "table" in env.bodies
    hits = robot.in_collision(trajs[0].q, trajs[0].grip)  # MuJoCo's fast path, not the classified contacts
    assert hits[env.state] and not hits[: env.state].any()
    assert "workspace" in verdicts[0].failed  # the hand goes below the table top, z < 0
    ws = next(v for v in verdicts[0].violations if v.check == "workspace")
    pos, _ = robot.fk(trajs[0].q)
    assert pos[ws.state, 1, 2] < 0 and (pos[: ws.state, :, 2] >= 0).all()


def test_undecodable_motions_fail_the_finite_check_with_their_place(bowl):
    task, scene, _ = bowl
    motion = task.demo(scene, np.random.default_rng(0)).repeat(3, 1, 1)
    motion[0, 7, 12] = float("nan")
    motion[1, 3, 13:19] = 0.0  # rot6d of the right arm at step 3: all zero
    verdicts, trajs = SafetyGate().check_motions(task, motion, scene)
    assert verdicts[0].failed == ("finite",) and "step 7, channel 12" in verdicts[0].line()
    assert verdicts[1].failed == ("finite",) and trajs[0] is None and trajs[1] is None
    assert verdicts[2].ok and trajs[2] is not None


def test_fault_injection_stops_every_fault_by_its_check_and_passes_every_safe_motion():
    result = run_bench(tuple(TASKS), seeds=1)
    rows = result["rows"]
    for kind in FAULTS:
        assert rows[kind]["injected"] >= len(TASKS), kind
        assert rows[kind]["stopped_pct"] == 100.0, (kind, result["missed"])
        assert rows[kind]["caught_by_check_pct"] == 100.0, (kind, result["missed"])
    assert rows["safe_motions"]["motions"] >= 6 * 4 and rows["safe_motions"]["passed_pct"] == 100.0, result[
        "rejected_safe"
    ]


def test_select_prefers_the_adapted_then_the_best_passing_candidate_then_the_original(bowl):
    task, scene, robot = bowl
    gate = SafetyGate()
    nominal = task.demo(scene, np.random.default_rng(0), noise=0.0)
    noisy = task.demo(scene, np.random.default_rng(1))
    faults = cartesian_faults(task, scene, nominal, np.random.default_rng(0), Limits.of(robot))
    bad = faults["through_table"]
    pick = select(gate, task, scene, bad, torch.cat([bad, nominal, noisy]), torch.tensor([9.0, 1.0, 2.0]), nominal)
    assert pick.source == "candidate 2" and torch.equal(pick.motion, noisy) and pick.passed == 2
    assert not pick.adapted.ok and pick.verdict.ok and "executing the candidate 2" in pick.line()
    pick = select(gate, task, scene, bad, torch.cat([bad, faults["ik_error"]]), torch.tensor([1.0, 2.0]), nominal)
    assert pick.source == "original" and torch.equal(pick.motion, nominal)
    pick = select(gate, task, scene, bad, bad, torch.tensor([1.0]), faults["workspace"])
    assert pick.source == "none" and pick.motion is None and "nothing is executed" in pick.line()
    pick = select(gate, task, scene, noisy, bad, torch.tensor([5.0]), bad)
    assert pick.source == "adapted" and pick.line().startswith("safety: pass")


def test_export_json_and_csv_hold_the_checked_states_with_their_units(aloha, tmp_path):
    limits = Limits.of(aloha)
    amplitude, omega = 0.2, 1.0
    traj = _cosine(aloha, 3, 0.0, amplitude, omega, states=201)
    verdict = SafetyGate().check(aloha, traj, limits)
    assert verdict.ok
    path = write_trajectory(tmp_path / "motion.json", traj, limits, verdict, {"robot": "aloha"})
    doc = json.loads(path.read_text())
    assert doc["units"]["q"].startswith("rad") and doc["units"]["qd"] == "rad/s" and doc["units"]["t"].startswith("s")
    assert doc["joint_names"] == aloha.joint_names and doc["safety"]["ok"]
    t = np.array([p["t"] for p in doc["points"]])
    qd = np.array([p["qd"][3] for p in doc["points"]])
    assert t[-1] == pytest.approx(2 * np.pi / omega) and np.allclose(np.diff(t), traj.dt)
    assert np.allclose(qd[1:-1], amplitude * omega * np.sin(omega * t[1:-1]), atol=2e-3 * amplitude * omega)
    back, names = read_trajectory(path)
    assert names == aloha.joint_names and np.array_equal(back.q, traj.q) and back.duration == traj.duration
    rows = list(csv.reader((tmp_path / "x.csv").open())) if write_trajectory(
        tmp_path / "x.csv", traj, limits, verdict) else []  # fmt: skip
    assert rows[0][0] == "t [s]" and rows[0][1] == "vx300s_left/waist [rad]" and "[rad/s]" in rows[0][1 + aloha.nq]
    assert len(rows) == 1 + traj.states
    assert np.allclose(np.array(rows[1:], dtype=float)[:, 1 : 1 + aloha.nq], traj.q)


def test_export_refuses_a_failing_motion_and_an_unknown_format(aloha, tmp_path):
    limits = Limits.of(aloha)
    fast = _cosine(aloha, 0, 0.0, 0.3, 6.0)
    verdict = SafetyGate().check(aloha, fast, limits)
    with pytest.raises(ConfigError, match="failed the safety gate"):
        write_trajectory(tmp_path / "m.json", fast, limits, verdict)
    with pytest.raises(ConfigError, match=r"expected a \.json or \.csv"):
        write_trajectory(
            tmp_path / "m.txt", fast, limits, SafetyGate().check(aloha, _cosine(aloha, 0, 0, 0.01, 1), limits)
        )
    assert not list(tmp_path.iterdir())


def test_rate_limits_are_part_of_the_robot_description(tmp_path, aloha):
    text = (load_spec("aloha").source).read_text()
    bad = tmp_path / "r.yaml"
    bad.write_text(text.replace(
        "max_velocity: [3.14, 3.14, 3.14, 3.14, 3.14, 3.14]\n", "max_velocity: [3.14, 3.14]\n", 1))  # fmt: skip
    with pytest.raises(EmbodimentError, match="max_velocity has 2 values for 6 joints"):
        load_spec(bad)
    spec = load_spec("dual_panda")
    assert spec.arms["left"].max_acceleration == [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0]  # Franka's published
    from bisail.embodiment import DualArm

    bare = aloha.spec.model_copy(update={"arms": {s: a.model_copy(update={"max_velocity": None})
                                                  for s, a in aloha.spec.arms.items()}})  # fmt: skip
    with pytest.raises(ConfigError, match=r"arms.left.max_velocity is not given"):
        Limits.of(DualArm(bare))


def test_safety_config_refuses_nonsense():
    for bad in ({"duration": 0.0}, {"duration": float("nan")}, {"velocity_scale": -1.0}, {"tolerance": float("inf")}):
        with pytest.raises(ConfigError):
            SafetyConfig(**bad)


def test_cli_export_and_bench_errors_are_one_line(tmp_path, capsys):
    from clitools import assert_one_line_error, run_main

    assert_one_line_error(run_main(capsys, "export", "--out", str(tmp_path / "t.txt")), "--out", ".json or .csv")
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert_one_line_error(run_main(capsys, "export", "--out", str(blocker / "t.json")), "--out", "not a folder")
    assert_one_line_error(run_main(capsys, "bench", "safety", "--tasks", "juggling"), "--tasks", "juggling")
    assert_one_line_error(
        run_main(
            capsys,
            "adapt",
            "--variation",
            "tall_bowl",
            "--export",
            str(tmp_path / "t.yaml"),
            "--out",
            str(tmp_path / "o"),
        ),
        "--export",
        ".json or .csv",
    )
    ok = run_main(capsys, "export", "--task", "pot_place", "--variation", "tall_pot", "--out", str(tmp_path / "t.csv"))
    assert ok.returncode == 0, ok.stderr
    assert "safety: pass" in ok.stdout and (tmp_path / "t.csv").read_text().startswith("t [s],")
