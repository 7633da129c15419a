"""The online loop (paper Fig. 1, DESIGN.md "The pipeline"): a ``Session`` holds a task scene, a
reasoning backend, the motion prior and the task policy; ``say(text)`` runs one round — reason ->
modulate -> safety gate -> execute -> reflect — and returns it as a ``Round``.

A round adapts the session's *current* motion: the task policy's (or the scripted skill's) unadapted
motion at first, then the executed motion of the last accepted round (``accept``; ``undo`` steps back).
``retry()`` runs the last round again on the same motion with the objective its reflection refined, or
its own when nothing was executed (``talk(text, retries)``: say, then retry until the reflection reports
success, at most ``retries`` times; ``best`` names the round to keep);
``pursue(objective)`` runs a round on a given Objective (no reasoning). Each motion is executed beside
the motion it adapts (``[executed, base]``), so outcome figures compare the two in one batch. The history
(every round, what was accepted) is saved as JSON, atomically (``save``).

Front ends (``bisail adapt --feedback``, benches, an app) use only this; no front end re-scores an
objective or assembles the loop itself.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from bisail.core.errors import ConfigError, ShapeError
from bisail.core.files import write_json
from bisail.core.motion import HORIZON, MOTION_DIM, decode_from_start
from bisail.core.scene import Scene
from bisail.diffusion.policy import PolicyMixture, TaskPolicy
from bisail.diffusion.prior import MotionPrior
from bisail.modulation import Adaptation, ModulationConfig, adapt, coordination_error, method_config
from bisail.reasoning.backends import LLMBackend
from bisail.reasoning.esa_cot import reason
from bisail.reasoning.objective import Objective
from bisail.reasoning.offline import Reasoning
from bisail.reasoning.reflection import Reflection, reflect
from bisail.reasoning.rewards import ObjectiveReward, objective_reward
from bisail.session.safety import SafetyGate, Selection, select
from bisail.tasks.base import KitchenTask
from bisail.tasks.execution import Execution
from bisail.tasks.predicates import intent_holds

HISTORY_VERSION = 1


@dataclass
class RoundOutcome:
    """What the executed motion did, against the motion it adapts (``base``): the Objective's reward of
    each (on the planned poses, offsets measured from the base), the task predicate with its reasons,
    the variation's intent predicate (None without a variation), and the worst-step coordination
    residual of the objective's category on the executed poses (m, rad)."""

    reward: float
    base_reward: float
    task_success: bool
    task_reasons: list[str]
    intent: bool | None
    base_intent: bool | None
    base_task_success: bool
    coordination_error: tuple[float, float]


@dataclass
class Round:
    """One round: the ``feedback`` (None for a retry or a given objective), the ``reasoning`` (its
    ESA-CoT steps; None without reasoning) and its ``log``, the ``objective``, the motion it adapts
    (``base (1, 16, 20)``), the ``adaptation``, the safety ``selection`` (what passed, and which), the
    ``execution`` of ``[executed, base]`` (None when nothing passed), the ``outcome`` and the
    ``reflection`` (None when nothing was executed)."""

    index: int
    feedback: str | None
    reasoning: Reasoning | None
    log: list[str]
    objective: Objective
    base: torch.Tensor
    adaptation: Adaptation
    selection: Selection
    execution: Execution | None = None
    outcome: RoundOutcome | None = None
    reflection: Reflection | None = None
    retry_of: int | None = None
    accepted: bool = False

    @property
    def steps(self) -> dict[str, str]:
        """The reasoning steps (intent, context, augmentation, objective), empty without reasoning."""
        return dict(self.reasoning.steps) if self.reasoning is not None else {}

    @property
    def executed(self) -> torch.Tensor | None:
        """The motion that was executed ``(1, 16, 20)``, or None when nothing passed the gate."""
        return self.selection.motion

    @property
    def done(self) -> bool:
        """Nothing more to try for this request: the reflection says success (every failure fires a rule,
        "search again" where nothing else applies). A round that executed nothing is not done either:
        another draw of the search may pass the gate."""
        r = self.reflection
        return r is not None and r.success

    def to_dict(self) -> dict[str, Any]:
        """The round as JSON-able data (the report entry of ``bisail adapt``)."""
        a, out = self.adaptation, self.outcome
        entry: dict[str, Any] = {"round": self.index, "feedback": self.feedback, "retry_of": self.retry_of,
                                 "steps": self.steps, "log": self.log, "objective": self.objective.model_dump(),
                                 **a.summary(), "safety": self.selection.to_dict(),
                                 "executed": None if self.executed is None else self.selection.source,
                                 "executed_motion": None if self.executed is None else self.executed[0].tolist(),
                                 "motion": a.motion[0].tolist(), "accepted": self.accepted}  # fmt: skip
        if out is not None:
            entry.update(original_reward=out.base_reward, executed_reward=out.reward, intent=out.intent,
                         task_success=out.task_success, task_reasons=out.task_reasons,
                         coordination_error=list(out.coordination_error))  # fmt: skip
        if self.reflection is not None:
            r = self.reflection
            entry["reflection"] = {"success": r.success, "fired": r.fired, "unmet": r.unmet}
        return entry


def task_config(task: KitchenTask, changes: dict[str, Any] | None = None, method: str = "bmm") -> ModulationConfig:
    """The modulation config a session on ``task`` runs: the defaults, then the task's own
    (``KitchenTask.modulation``), then ``changes`` (a user's ``--set``), then ``method``'s preset."""
    return method_config(method, ModulationConfig().with_(**task.modulation).with_(**(changes or {})))


def unadapted_motion(
    task: KitchenTask, scene: Scene, policy: TaskPolicy | PolicyMixture | None, seed: int
) -> torch.Tensor:
    """The skill before any adaptation, ``(1, 16, 20)``: one task-policy sample (seeded), or the scripted
    demonstration without a policy."""
    if policy is None:
        return task.demo(scene, np.random.default_rng(seed))
    gen = torch.Generator().manual_seed(seed)
    return policy.sample(task.observation(scene), generator=gen).motion.float()


class Session:
    """The online loop on one task scene (see the module docstring).

    ``backend``: an ``LLMBackend`` or None (the offline reasoner); ``prior`` a ``MotionPrior``; ``policy``
    a ``TaskPolicy`` or None (then the prior and the coordination energy alone, from the scripted
    skill). ``seed`` seeds the unadapted motion and, plus the round's index, each round's sampler.
    ``original`` overrides the unadapted motion ``(1, 16, 20)``. ``image_png`` is what an LLM backend is
    shown of the scene (default: the simulator's rendering, made once on the first round). ``config``
    defaults to the task's own (``task_config``)."""

    def __init__(
        self,
        task: KitchenTask,
        scene: Scene,
        backend: LLMBackend | None,
        prior: MotionPrior,
        policy: TaskPolicy | PolicyMixture | None = None,
        *,
        config: ModulationConfig | None = None,
        gate: SafetyGate | None = None,
        seed: int = 0,
        fallback: bool = True,
        original: torch.Tensor | None = None,
        image_png: bytes | None = None,
    ) -> None:
        self.task, self.scene, self.backend, self.prior, self.policy = task, scene, backend, prior, policy
        self.config = (config or task_config(task)).validate()
        self.gate = gate or SafetyGate()
        self.seed, self.fallback, self.image_png = seed, fallback, image_png
        self.variation = task.variation(scene.meta.variation)
        if original is None:
            original = unadapted_motion(task, scene, policy, seed)
        if original.shape != (1, HORIZON, MOTION_DIM) or not torch.isfinite(original).all():
            raise ShapeError(f"original motion: expected a finite (1, 16, 20), got {tuple(original.shape)}")
        self.original = original.float()
        self.rounds: list[Round] = []
        self._accepted: list[int] = []  # indices of accepted rounds, oldest first

    # -- state ----------------------------------------------------------------------------------------

    @property
    def current(self) -> torch.Tensor:
        """The motion the next round adapts ``(1, 16, 20)``: the last accepted round's executed motion,
        else the unadapted one."""
        if not self._accepted:
            return self.original
        executed = self.rounds[self._accepted[-1]].executed
        assert executed is not None
        return executed

    @property
    def accepted(self) -> list[Round]:
        return [self.rounds[i] for i in self._accepted]

    # -- rounds ---------------------------------------------------------------------------------------

    def say(self, text: str) -> Round:
        """One round for what the person says: reason (on the current motion) -> modulate -> check ->
        execute -> reflect. Errors of the reasoning (unusable text) raise before anything runs."""
        if not isinstance(text, str) or not text.strip():
            raise ConfigError("feedback: expected what the person says, got an empty text")
        image = self.image_png
        if self.backend is not None and image is None:
            from bisail.tasks.render import scene_png

            image = self.image_png = scene_png(self.scene)
        reasoning, log = reason(text, self.scene, self.backend, fallback=self.fallback, motion=self.current,
                                image_png=image)  # fmt: skip
        return self._round(reasoning.objective, text, reasoning, list(log), self.current, None)

    def pursue(self, objective: Objective, label: str | None = None) -> Round:
        """A round on a given Objective (no reasoning), from the current motion."""
        return self._round(objective, label, None, [], self.current, None)

    def retry(self) -> Round:
        """The last round again, on the motion it adapted, with the objective its reflection refined, or
        with its own objective when it executed nothing (the safety gate stopped every motion): each round
        draws the search anew (its seed is the session's plus the round's index)."""
        if not self.rounds:
            raise ConfigError("retry: no round yet (say something first)")
        last = self.rounds[-1]
        objective = last.objective if last.reflection is None else last.reflection.objective
        origin = last.retry_of if last.retry_of is not None else last.index
        return self._round(objective, None, None, [], last.base, origin)

    def talk(self, text: str, retries: int = 0, on_round: Callable[[Round], Any] | None = None) -> list[Round]:
        """``say(text)``, then up to ``retries`` rounds on the reflection's refined objective while the
        last round is not ``done``; returns this request's rounds (``on_round`` sees each as it ends)."""
        rounds = [self.say(text)]
        while True:
            if on_round is not None:
                on_round(rounds[-1])
            if rounds[-1].done or len(rounds) > retries:
                return rounds
            rounds.append(self.retry())

    @staticmethod
    def best(rounds: list[Round]) -> Round:
        """The round of a request the reflection judges best (what ``bisail adapt --feedback`` reports
        and exports at the end of ``talk``, and the e2e bench scores): a success, else the executed
        round whose task predicate held with the fewest unmet terms and collisions, the earliest on
        ties; a round that executed nothing only when none did.
        It reads what the robot observes (the task's outcome, the terms measured on the execution),
        never the intent predicate."""

        def judged(k: int) -> tuple[bool, bool, bool, int, int]:
            r, out = rounds[k].reflection, rounds[k].outcome
            if r is None or out is None:
                return (False, False, False, 0, -k)
            return (True, r.success, out.task_success, -len(r.unmet) - len(r.hit), -k)

        return rounds[max(range(len(rounds)), key=judged)]

    def accept(self, index: int | None = None) -> Round:
        """Make round ``index`` (default: the last) the motion later rounds build on."""
        if not self.rounds:
            raise ConfigError("accept: no round yet")
        index = len(self.rounds) - 1 if index is None else index
        if not 0 <= index < len(self.rounds):
            raise ConfigError(f"accept: no round {index} (rounds 0..{len(self.rounds) - 1})")
        chosen = self.rounds[index]
        if chosen.executed is None:
            raise ConfigError(f"accept: round {index} executed nothing (no motion passed the safety gate)")
        if index in self._accepted:  # already the motion later rounds build on, or under a later one
            self._accepted.remove(index)
        chosen.accepted = True
        self._accepted.append(index)
        return chosen

    def undo(self) -> torch.Tensor:
        """Withdraw the last acceptance; returns the motion the next round adapts again."""
        if not self._accepted:
            raise ConfigError("undo: nothing accepted yet")
        self.rounds[self._accepted.pop()].accepted = False
        return self.current

    def _round(self, objective: Objective, feedback: str | None, reasoning: Reasoning | None, log: list[str],
               base: torch.Tensor, retry_of: int | None) -> Round:  # fmt: skip
        task, scene = self.task, self.scene
        goal = objective_reward(objective, scene)
        index = len(self.rounds)
        observation = task.observation(scene) if self.policy is not None else None
        result = adapt(self.prior, self.policy, goal, scene, config=self.config, observation=observation,
                       original=base, seed=self.seed + index)  # fmt: skip
        safe = select(self.gate, task, scene, result.motion, result.candidates, result.candidate_rewards, base)
        current = Round(index, feedback, reasoning, log, objective, base, result, safe, retry_of=retry_of)
        self.rounds.append(current)
        if safe.motion is None:  # nothing may be executed: the round ends here
            return current
        ex = task.execute(torch.cat([safe.motion, base]), scene, tracked=safe.tracked)  # the gate's tracking, reused
        current.execution, current.outcome = ex, self._outcome(goal, result, safe, ex)
        ok = current.outcome.task_success
        current.reflection = reflect(objective, ex, ok, current.outcome.task_reasons, scene, ex.poses(1))
        return current

    def _outcome(self, goal: ObjectiveReward, result: Adaptation, safe: Selection, ex: Execution) -> RoundOutcome:
        scene = self.scene
        assert safe.motion is not None
        base_poses = decode_from_start(result.original, scene.start)
        with torch.no_grad():
            base_reward = float(goal(base_poses, base_poses)[0])
            reward = result.reward if safe.source == "adapted" else float(
                goal(decode_from_start(safe.motion, scene.start), base_poses)[0])  # fmt: skip
        task_ok = self.task.success(ex, scene)
        intent = intent_holds(self.variation.intent, ex, scene) if self.variation is not None else None
        pos, rot = coordination_error(goal.coordination, ex.poses(0), ex.poses(1), self.config.hold_other)
        return RoundOutcome(reward=reward, base_reward=base_reward, task_success=bool(task_ok.ok[0]),
                       task_reasons=list(task_ok.reasons[0]), intent=None if intent is None else bool(intent[0]),
                       base_intent=None if intent is None else bool(intent[1]),
                       base_task_success=bool(task_ok.ok[1]),
                       coordination_error=(float(pos[0]), float(rot[0])))  # fmt: skip

    # -- history --------------------------------------------------------------------------------------

    def history(self) -> dict[str, Any]:
        """Every round and what was accepted, as JSON-able data."""
        return {"version": HISTORY_VERSION, "task": self.task.name, "embodiment": self.scene.embodiment,
                "variation": self.scene.meta.variation, "seed": self.seed, "config": self.config.to_dict(),
                "backend": "offline" if self.backend is None else getattr(self.backend, "name", "llm"),
                "original": self.original[0].tolist(), "current": self.current[0].tolist(),
                "accepted": list(self._accepted), "rounds": [r.to_dict() for r in self.rounds]}  # fmt: skip

    def save(self, path: str | Path) -> Path:
        """Write ``history()`` to ``path`` as strict JSON, atomically."""
        return write_json(path, self.history(), "history")
