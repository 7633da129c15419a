"""The online loop (``bisail.session.Session``): each part of a round against the stage that owns it
(the offline reasoner, ``adapt``, the safety gate, the task's execution and predicates, the reward),
rounds that build on the accepted motion, accept / undo, and the history written atomically."""

import base64
import itertools
import json

import numpy as np
import pytest
import torch

from bisail.core.errors import ConfigError, ObjectiveError
from bisail.core.motion import decode_from_start
from bisail.diffusion import MotionPrior
from bisail.modulation import ModulationConfig, adapt
from bisail.reasoning.objective import Objective
from bisail.reasoning.offline import OfflineReasoner
from bisail.reasoning.rewards import objective_reward, reward
from bisail.session import SafetyConfig, SafetyGate, Session
from tinymodels import MODELS

FEEDBACK = "watch out for the lamp, keep the bowl low"  # said in lamp_above, where the scripted skill hits the lamp
TALL = "it's a taller bowl, set it down higher"
CONFIG = ModulationConfig(population=4, iterations=1)  # a small search: every candidate that fails the gate is tracked


@pytest.fixture(scope="module")
def setup():
    from bisail.tasks import get_task

    task = get_task("bowl_shelve")
    scene = task.scene(0, "tall_bowl")
    # the shipped prior: its candidates are motions the IK tracks in a few iterations (an untrained one's are not,
    # and tracking them was most of this file's time)
    return task, scene, MotionPrior.load(MODELS / "aloha-prior")


@pytest.fixture(scope="module")
def first(setup):
    task, scene, prior = setup
    session = Session(task, scene, None, prior, None, config=CONFIG, seed=3)
    return session, session.say(TALL)


def test_a_round_is_the_stages_composed_and_nothing_else(setup, first):
    task, scene, prior = setup
    session, r = first
    # reasoning: the offline reasoner's own answer
    assert r.objective == OfflineReasoner().reason(TALL, scene).objective and r.steps and r.log
    # modulation: adapt on that objective's reward, from the unadapted motion (the scripted skill), seeded
    assert torch.equal(session.original, task.demo(scene, np.random.default_rng(3)))
    direct = adapt(prior, None, objective_reward(r.objective, scene), scene, config=CONFIG, original=session.original,
                   seed=3)  # fmt: skip
    assert torch.equal(r.adaptation.motion, direct.motion) and torch.equal(r.base, session.original)
    # the gate: what was executed passes it, checked again here beside the base
    assert r.executed is not None
    verdicts, _ = SafetyGate().check_motions(task, torch.cat([r.executed, r.base]), scene)
    assert verdicts[0].ok and r.selection.verdict.ok
    # execution and outcome: the task's predicates and the Objective's reward, recomputed independently
    ex = task.execute(torch.cat([r.executed, r.base]), scene)
    ok = task.success(ex, scene)
    assert r.outcome.task_success == bool(ok.ok[0]) and r.outcome.base_task_success == bool(ok.ok[1])
    base = decode_from_start(r.base, scene.start)
    by_hand = reward(r.objective, decode_from_start(r.executed, scene.start), scene, base)
    assert r.outcome.reward == pytest.approx(float(by_hand[0]), abs=1e-4)
    assert r.outcome.base_reward == pytest.approx(float(reward(r.objective, base, scene, base)[0]), abs=1e-6)
    assert r.outcome.intent is not None  # a variation's scene: its intent predicate is evaluated
    assert r.reflection is not None and isinstance(r.reflection.success, bool)


def test_a_round_executes_the_gates_tracking_which_a_fresh_execution_reproduces(setup, first):
    task, scene, _ = setup
    _, r = first
    gate = r.selection.tracked
    assert r.execution.q is gate.q and r.execution.contacts is gate.contacts  # the gate's tracking, not a new one
    fresh = task.execute(torch.cat([r.executed, r.base]), scene)
    for name in ("q", "pos", "rot", "grip", "target_pos", "tracking_error"):
        assert np.array_equal(getattr(fresh, name), getattr(r.execution, name)), name
    assert fresh.contacts == r.execution.contacts
    # another batch (its length, or its motions), or another scene with the same start: tracked anew
    shifted = r.base.clone()
    shifted[:, 8:, 2] += 0.01  # the last half 1 cm higher (relative positions of the left arm)
    scene2 = task.scene(0, "lamp_above")
    assert np.array_equal(scene2.start.q, scene.start.q)  # the same start; the lamp is a new obstacle
    for motion, where in ((r.base, scene), (torch.cat([r.executed, shifted]), scene), (torch.cat([r.executed, r.base]),
                          scene2)):  # fmt: skip
        again = task.execute(motion, where, tracked=gate)
        assert again.q is not gate.q
        assert np.array_equal(again.q, task.execute(motion, where).q)


def test_rounds_build_on_the_accepted_motion_and_undo_steps_back(setup):
    task, scene, prior = setup
    session = Session(task, scene, None, prior, None, config=CONFIG, seed=3)
    with pytest.raises(ConfigError, match="accept: no round"):
        session.accept()
    with pytest.raises(ConfigError, match="undo: nothing accepted"):
        session.undo()
    one = session.say(TALL)
    assert one.executed is not None
    session.accept()
    assert one.accepted and torch.equal(session.current, one.executed)
    two = session.pursue(Objective.parse(task.variations["tall_bowl"].objective))
    assert torch.equal(two.base, one.executed)  # built on the accepted motion
    assert torch.equal(two.adaptation.original, one.executed)  # offsets and energies refer to it
    assert torch.equal(session.undo(), session.original) and not one.accepted
    session.accept(0), session.accept(0)  # accepting it twice is one acceptance: one undo withdraws it
    assert torch.equal(session.undo(), session.original) and not one.accepted
    with pytest.raises(ConfigError, match="undo: nothing accepted"):
        session.undo()
    three = session.pursue(Objective.parse(task.variations["tall_bowl"].objective))
    assert torch.equal(three.base, session.original)
    again = session.retry()
    assert again.retry_of == three.index and torch.equal(again.base, three.base)
    assert again.objective == three.reflection.objective
    assert [r.index for r in session.rounds] == [0, 1, 2, 3]
    with pytest.raises(ConfigError, match="no round 9"):
        session.accept(9)
    with pytest.raises(ConfigError, match="empty"):
        session.say("   ")
    unknown = Objective.parse({"coordination": "sym", "terms": [{"kind": "reach", "point": "bowl.center",
                                                                 "target": "shelf.middle.center"}]})  # fmt: skip
    with pytest.raises(ObjectiveError, match=r"shelf\.middle\.center"):
        session.pursue(unknown)
    assert len(session.rounds) == 4  # a refused objective adds no round


def test_the_history_is_written_atomically_and_says_what_happened(first, tmp_path):
    session, r = first
    path = session.save(tmp_path / "h" / "history.json")
    data = json.loads(path.read_text())
    assert [p.name for p in path.parent.iterdir()] == ["history.json"]  # no temporary file left
    assert data["task"] == "bowl_shelve" and data["variation"] == "tall_bowl" and data["seed"] == 3
    assert len(data["rounds"]) == len(session.rounds) and data["accepted"] == []
    entry = data["rounds"][0]
    assert entry["feedback"] == TALL and entry["steps"] == r.steps
    assert entry["objective"] == json.loads(r.objective.model_dump_json())
    assert torch.equal(torch.tensor(entry["executed_motion"]), r.executed[0])
    assert entry["safety"]["source"] == r.selection.source and entry["task_success"] == r.outcome.task_success
    assert data["original"] == session.original[0].tolist()


def test_a_round_whose_motions_all_fail_the_gate_executes_nothing(setup):
    """lamp_above: the scripted skill hits the lamp, so the gate stops it; the round executes something
    exactly when the gate (asked here on its own) passes the adapted motion, a candidate or the original.
    A gate that allows no tracking error (1 nm) passes nothing: then nothing is executed."""
    from bisail.tasks import get_task

    task, _, prior = setup
    scene = get_task("bowl_shelve").scene(0, "lamp_above")
    executed = []
    for gate in (SafetyGate(), SafetyGate(SafetyConfig(max_position_error=1e-9))):
        session = Session(task, scene, None, prior, None, config=CONFIG, seed=0, gate=gate)
        r = session.say(FEEDBACK)
        a = r.adaptation
        verdicts, _ = gate.check_motions(task, torch.cat([a.motion, a.candidates, r.base]), scene)
        assert not verdicts[-1].ok  # the original itself fails
        assert (r.executed is None) == (not any(v.ok for v in verdicts))
        executed.append(r.executed is not None)
    assert executed[-1] is False  # the strict gate's round
    assert r.outcome is None and r.reflection is None and r.execution is None and not r.done
    assert "tracking" in r.selection.line()
    with pytest.raises(ConfigError, match="executed nothing"):
        session.accept()
    # nothing to refine, but another draw may pass: a retry searches again on the round's own objective
    again = session.retry()
    assert again.retry_of == 0 and again.objective == r.objective and torch.equal(again.base, r.base)
    assert not torch.equal(again.adaptation.candidates, r.adaptation.candidates)  # the search drawn anew
    assert again.executed is None  # the 1 nm gate passes nothing, whatever the draw
    assert session.history()["rounds"][0]["executed"] is None


def test_an_llm_backend_is_shown_the_scene_and_its_objective_is_the_rounds(setup):
    """A backend that answers the variation's annotated Objective: the round adapts to exactly that, and
    the request carried the rendered scene as a PNG data URL (rendered once per session)."""
    task, scene, prior = setup
    annotated = task.variations["tall_bowl"].objective

    class Recorder:
        name = "recorder"

        def __init__(self):
            self.requests = []

        def complete(self, messages, schema=None):
            self.requests.append(messages)
            steps = {"intent": "set it higher", "context": "a taller bowl", "augmentation": "shelf.lower"}
            return json.dumps({**steps, "objective": annotated})

    backend = Recorder()
    session = Session(task, scene, backend, prior, None, config=CONFIG, seed=3)
    r = session.say(TALL)
    assert r.objective == Objective.parse(annotated) and r.reasoning.backend == "recorder"
    assert r.steps["intent"] == "set it higher" and any("recorder" in line for line in r.log)
    user = backend.requests[0][-1]["content"]
    urls = [part["image_url"]["url"] for part in user if part.get("type") == "image_url"]
    assert len(urls) == 1 and urls[0].startswith("data:image/png;base64,")
    assert base64.b64decode(urls[0].split(",", 1)[1])[:8] == b"\x89PNG\r\n\x1a\n"
    png = session.image_png
    session.say(TALL)
    assert session.image_png is png and len(backend.requests) == 2  # the scene is rendered once


def test_talk_retries_while_the_reflection_fires_and_at_most_retries_times(setup):
    task, scene, prior = setup
    session = Session(task, scene, None, prior, None, config=CONFIG, seed=5)
    seen = []
    # the top shelf is out of the shipped prior's reach (its data stop at 30 cm): every round leaves the reach unmet
    rounds = session.talk("put it on the top shelf", retries=2, on_round=seen.append)
    assert seen == rounds == session.rounds and len(rounds) == 3
    assert all(r.reflection is not None and r.reflection.fired for r in rounds)
    assert all(not r.done for r in rounds[:-1])  # it went on only while the reflection fired without success
    assert all(r.retry_of == 0 and torch.equal(r.base, rounds[0].base) for r in rounds[1:])
    for before, after in itertools.pairwise(rounds):
        assert after.objective == before.reflection.objective


def test_the_best_round_is_judged_by_what_the_robot_observes():
    """Hand-built rounds: a success wins; else an executed round whose task held, the fewest unmet terms
    and collisions first, the earliest on ties; a round that executed nothing only when none did. The intent predicate
    (``outcome.intent``) is set against each choice and never decides it."""
    from types import SimpleNamespace as NS

    def rnd(executed, success=False, task=False, unmet=0, intent=False, hit=0):
        if not executed:
            return NS(reflection=None, outcome=None)
        reflection = NS(success=success, unmet=["offset"] * unmet, hit=["cup"] * hit)
        return NS(reflection=reflection, outcome=NS(task_success=task, intent=intent))

    nothing, failed, won = rnd(False), rnd(True, intent=True), rnd(True, success=True, task=True)
    done2, done1 = rnd(True, task=True, unmet=2, intent=True), rnd(True, task=True, unmet=1)
    assert Session.best([failed, done2, won]) is won
    assert Session.best([failed, done2, done1]) is done1
    assert Session.best([done1, rnd(True, task=True, unmet=1)]) is done1  # the earliest of equals
    assert Session.best([nothing, failed]) is failed and Session.best([nothing, rnd(False)]) is nothing
    collided = rnd(True, task=True, hit=1, intent=True)  # a collision counts as an unmet term does
    assert Session.best([collided, done2]) is collided and Session.best([collided, done1]) is collided
    assert Session.best([rnd(True, task=True, unmet=1, hit=1), done1]) is done1


def test_a_task_runs_its_own_modulation_defaults_under_the_users_changes_and_a_methods_preset(setup):
    """``task_config``: ModulationConfig's defaults, then the task's (VegetableCutting: the prior at t >= 20
    only, the reward selecting), then the user's changes, then the method's preset (the paper's row keeps
    the prior at every level); a session without a config runs its task's."""
    from bisail.session import task_config
    from bisail.tasks import get_task

    task, scene, prior = setup
    assert task.modulation == {} and task_config(task) == ModulationConfig()
    cut = get_task("vegetable_cutting")
    own = task_config(cut)
    assert (own.prior_min_t, own.reward_guidance) == (20, 0.0)
    assert own.with_(prior_min_t=0, reward_guidance=0.3) == ModulationConfig()  # nothing else differs
    mine = task_config(cut, {"reward_guidance": 0.1})
    assert (mine.prior_min_t, mine.reward_guidance) == (20, 0.1)
    paper = task_config(cut, {"reward_guidance": 0.1}, "paper")
    assert (paper.prior_min_t, paper.reward_guidance, paper.prior_weight) == (0, 0.0, 0.5)
    with pytest.raises(ConfigError):
        task_config(cut, {"prior_min_t": -1})
    assert Session(cut, cut.scene(0), None, prior, None).config == own
    # SteakFlip's flip, like the cut, is denoised by the policy alone at the last two levels; nothing else differs
    flip = task_config(get_task("steak_flip"))
    assert flip.prior_min_t == 20 and flip.with_(prior_min_t=0) == ModulationConfig()
    assert task_config(get_task("steak_flip"), method="paper").prior_min_t == 0
    assert Session(task, scene, None, prior, None, config=CONFIG).config == CONFIG
