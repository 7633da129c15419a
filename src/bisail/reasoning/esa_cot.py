"""ESA-CoT (paper Sec. IV-A): the prompt, its few-shot demonstrations and ``reason``.

One structured answer with four steps — user intent understanding, task context analysis, embodied
augmentation (end-effector and object keypoints in the world frame), adaptation objective reasoning —
ending in an Objective. The template is versioned package data (``prompts/esa_cot_v1.md``); the
demonstrations come from the variation dataset (``dataset.split``). ``variant`` selects Table I's
rows: ``esa_cot`` (four steps), ``no_intent`` / ``no_context`` / ``no_augmentation`` (one step
removed), ``cot`` (free reasoning, then the objective) and ``few_shot`` (the objective only).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import torch

from bisail.core.motion import decode_from_start
from bisail.core.scene import Scene
from bisail.reasoning.backends import LLMBackend, ask_objective, image_data_url
from bisail.reasoning.dataset import ReasoningItem, reasoning_items, split
from bisail.reasoning.objective import objective_json_schema
from bisail.reasoning.offline import OfflineReasoner, Reasoning
from bisail.reasoning.perception import Perception

PROMPT_VERSION = "esa_cot_v1"
PROMPTS = Path(__file__).parent / "prompts"
STEP_TEXT = {
    "intent": "intent: what the person wants changed, in one sentence",
    "context": "context: what the task is and which arm does what, and which coordination the change implies",
    "augmentation": "augmentation: the end-effector and object keypoints (world frame) the change is about",
}
VARIANTS = {
    "esa_cot": ("intent", "context", "augmentation"),
    "no_intent": ("context", "augmentation"),
    "no_context": ("intent", "augmentation"),
    "no_augmentation": ("intent", "context"),
    "cot": ("reasoning",),
    "few_shot": (),
}


def answer_schema(variant: str = "esa_cot") -> dict[str, Any]:
    """The JSON Schema of a whole answer for structured output: the variant's steps as strings and
    the Objective (its ``$defs`` lifted to the top so its references resolve)."""
    objective = objective_json_schema()
    defs = objective.pop("$defs", {})
    steps = VARIANTS[variant]
    properties: dict[str, Any] = {step: {"type": "string"} for step in steps}
    properties["objective"] = objective
    return {"type": "object", "properties": properties, "required": [*steps, "objective"],
            "additionalProperties": False, "$defs": defs}  # fmt: skip


def _fmt(v: np.ndarray) -> str:
    return "(" + ", ".join(f"{x:.2f}" for x in np.asarray(v).ravel()) + ")"


def scene_summary(scene: Scene) -> dict[str, str]:
    objects = ", ".join(f"{o.name} ({o.shape} at {_fmt(o.pos)}{', held' if o.holder is not None else ''})"
                        for o in scene.objects.values())  # fmt: skip
    return {
        "objects": objects,
        "keypoints": ", ".join(f"{k} {_fmt(v)}" for k, v in scene.keypoints.items()),
        "regions": ", ".join(f"{k} [{_fmt(v[0])} .. {_fmt(v[1])}]" for k, v in scene.regions.items()),
        "points": ", ".join(["left", "right", *scene.held_points]),
        "hands": f"left {_fmt(scene.start.pos[0])}, right {_fmt(scene.start.pos[1])}",
        "person": _fmt(scene.keypoints["person"]) if "person" in scene.keypoints else "an unknown place",
        "holding": ", ".join(f"the {('left', 'right')[o.holder]} hand holds {o.name}"
                             for o in scene.objects.values() if o.holder is not None) or "nothing",
    }  # fmt: skip


def motion_summary(motion: torch.Tensor, scene: Scene) -> str:
    """One line on a relative motion ``(1, 16, 20)``: where each hand goes from the start."""
    p = decode_from_start(motion.float(), scene.start).pos[0].numpy()  # (16, 2, 3)
    parts = [f"{side} hand from {_fmt(p[0, a])} to {_fmt(p[-1, a])} (highest z {p[:, a, 2].max():.2f})"
             for a, side in enumerate(("left", "right"))]  # fmt: skip
    return "; ".join(parts)


def _answer(item: ReasoningItem, steps: tuple[str, ...]) -> str:
    body: dict[str, Any] = {k: item.chain[k] for k in steps if k in item.chain}
    if "reasoning" in steps:
        body["reasoning"] = " ".join(item.chain[k] for k in ("intent", "context", "augmentation"))
    body["objective"] = item.objective
    return json.dumps(body)


def messages(
    feedback: str,
    scene: Scene,
    task_context: str,
    variant: str = "esa_cot",
    demonstrations: list[ReasoningItem] | None = None,
    image_png: bytes | None = None,
    motion: str = "the task's nominal skill",
    perceived: dict[str, Any] | None = None,
) -> list[dict[str, Any]]:
    """The chat messages of one request (system prompt, few-shot turns, the user's turn)."""
    steps = VARIANTS[variant]
    if steps == ("reasoning",):
        instruction = 'Think step by step in a field "reasoning", then give the "objective".'
    elif steps:
        instruction = 'Answer in these steps, each a JSON field, then the "objective":\n' + "\n".join(
            f"- {STEP_TEXT[s]}" for s in steps
        )
    else:
        instruction = 'Give only the field "objective".'
    summary = scene_summary(scene)
    if perceived:
        summary["keypoints"] += "; perceived: " + ", ".join(f"{k} {_fmt(v)}" for k, v in perceived.items())
    system = (PROMPTS / f"{PROMPT_VERSION}.md").read_text().format(
        task_context=task_context, steps_instruction=instruction, schema=json.dumps(objective_json_schema()),
        motion=motion, **summary,
    )  # fmt: skip
    out: list[dict[str, Any]] = [{"role": "system", "content": system}]
    for demo in demonstrations if demonstrations is not None else split(reasoning_items())[0]:
        out += [{"role": "user", "content": f"[{demo.task}] {demo.feedback}"},
                {"role": "assistant", "content": _answer(demo, steps)}]  # fmt: skip
    user: Any = f"[{scene.task}] {feedback}"
    if image_png is not None:
        user = [{"type": "text", "text": user}, {"type": "image_url", "image_url": {"url": image_data_url(image_png)}}]
    out.append({"role": "user", "content": user})
    return out


def reason(
    feedback: str,
    scene: Scene,
    backend: LLMBackend | None = None,
    variant: str = "esa_cot",
    image_png: bytes | None = None,
    fallback: bool = True,
    perception: Perception | None = None,
    motion: torch.Tensor | None = None,
) -> tuple[Reasoning, list[str]]:
    """Feedback -> (Reasoning, log). ``backend`` None: the offline reasoner. With a backend whose
    replies stay unusable, the offline reasoner answers if ``fallback`` (the log says so).
    ``perception`` (a ``Perception``) adds perceived keypoints to the embodied augmentation; an LLM is
    also shown ``image_png`` (a PNG of the scene, e.g. ``bisail.tasks.render.scene_png``: reasoning
    renders nothing itself) and ``motion`` (the current motion ``(1, 16, 20)``) summarised."""
    offline = OfflineReasoner()
    perceived = perception.keypoints(scene) if perception is not None else {}
    if backend is None:
        log = ["offline: grounded in the scene"] + ([f"perception: {len(perceived)} keypoints"] if perceived else [])
        return offline.reason(feedback, scene, perceived=perceived), log
    context = offline.data["tasks"].get(scene.task, {}).get("context", scene.task)
    summary = motion_summary(motion, scene) if motion is not None else "the task's nominal skill"
    msgs = messages(feedback, scene, context, variant, image_png=image_png, motion=summary, perceived=perceived)
    on_failure = (lambda reason: offline.reason(feedback, scene, perceived=perceived)) if fallback else None
    result, log = ask_objective(backend, msgs, scene, answer_schema(variant), on_failure=on_failure)
    if isinstance(result, Reasoning):
        return result, log
    steps = {**result.steps, "objective": result.objective.rationale}
    return Reasoning(steps, result.objective, backend=backend.name), log
