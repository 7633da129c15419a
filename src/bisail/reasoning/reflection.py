"""Closed-loop reflection (paper Sec. IV-D), the offline backend's explicit rules.

After execution, ``reflect`` looks at the executed motion, the task predicate's verdict and the
objective's terms measured on the *executed* poses, and returns a refined objective with a success
flag delta and the rules that fired:

- a collision with a scene object that no term keeps away from adds a keep-away term for it
  ("collision -> keep away"); one that a term already avoids counts as that term's missed margin;
- a keep-away term whose margin the execution missed widens it by half ("missed margin -> widen");
- a reach term whose target the execution missed doubles its weight and halves its tolerance
  ("unmet target -> tighten");
- a failure that none of these explains (the task predicate fails with every term met, as when a flipped
  steak misses the pan, or an unmet term has no rule) searches again: the same objective, another
  draw of the search ("no refinement -> search again"). Where the outcome depends on what no term
  models, another candidate is the one thing left to try.

delta = 1 when the task predicate holds and every term is met (its cost within 5 mm or 0.05).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

from bisail.core.motion import BimanualPoses
from bisail.core.scene import Scene
from bisail.reasoning.objective import KeepAway, Objective, Reach
from bisail.reasoning.rewards import term_reward

MET = 0.005


@dataclass
class Reflection:
    objective: Objective
    success: bool
    fired: list[str] = field(default_factory=list)
    unmet: list[str] = field(default_factory=list)
    hit: list[str] = field(default_factory=list)  # the scene objects the execution collided with


def reflect(
    objective: Objective, execution: Any, task_ok: bool, reasons: list[str], scene: Scene, original: BimanualPoses
) -> Reflection:
    """Refine ``objective`` after one execution (motion 0 of ``execution``); see the module docstring."""
    poses = execution.poses(0)
    terms = list(objective.terms)
    fired, unmet = [], []
    for k, term in enumerate(terms):
        cost = -float(term_reward(term, poses, scene, original)[0]) / term.weight
        if cost <= MET or term.kind == "coverage":
            continue
        unmet.append(f"{term.kind} {getattr(term, 'target', None) or getattr(term, 'obstacle', None) or ''}".strip())
        if isinstance(term, KeepAway):
            wider = term.model_copy(update={"margin": min(1.0, term.margin * 1.5)})
            terms[k] = wider
            fired.append(
                f"missed margin -> widen: keep_away {term.obstacle} margin {term.margin:.3f} -> {wider.margin:.3f}"
            )
        elif isinstance(term, Reach):
            tighter = term.model_copy(update={"weight": min(100.0, term.weight * 2), "tolerance": term.tolerance / 2})
            terms[k] = tighter
            fired.append(f"unmet target -> tighten: reach {term.target} weight {term.weight:g} -> {tighter.weight:g}")
    hit = set()
    kept_away = {t.obstacle for t in terms if isinstance(t, KeepAway)}
    for reason in reasons:
        m = re.search(r"contact (\S+) - (\S+)", reason)
        if not m:
            continue
        for name in m.groups():
            if name in scene.objects and scene.objects[name].holder is None and name not in hit:
                hit.add(name)
                if name in kept_away:  # hit although kept away: that term's margin was missed
                    for k, term in enumerate(terms):
                        if (
                            isinstance(term, KeepAway)
                            and term.obstacle == name
                            and not any(f"keep_away {name} margin" in rule for rule in fired)
                        ):
                            wider = term.model_copy(update={"margin": min(1.0, term.margin * 1.5)})
                            terms[k] = wider
                            fired.append(f"missed margin -> widen: keep_away {name} margin {term.margin:.3f} -> "
                                         f"{wider.margin:.3f} (collided)")  # fmt: skip
                    continue
                point = next((p for p in scene.held_points), "right")
                terms.append(KeepAway(point=point, obstacle=name, margin=0.05, weight=2.0))
                fired.append(f"collision -> keep away: {name} (from {point}, 5 cm)")
    refined = objective.model_copy(update={"terms": terms[:16]})
    success = task_ok and not unmet and not hit
    if not success and not fired:
        why = [*(["the task failed"] if not task_ok else []), *([f"no rule for {', '.join(unmet)}"] if unmet else [])]
        fired.append(f"no refinement -> search again: {'; '.join(why)} (the same objective, another draw)")
    return Reflection(Objective.model_validate(refined.model_dump()), success, fired, unmet, sorted(hit))
