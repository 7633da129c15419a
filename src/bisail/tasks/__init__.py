"""The six simulated kitchen tasks: scenes, scripted demonstrations, execution, predicates and variations."""

from bisail.tasks.base import KitchenTask
from bisail.tasks.predicates import Outcome
from bisail.tasks.registry import TASKS, get_task
from bisail.tasks.scene import Scene, SceneObject

__all__ = ["TASKS", "KitchenTask", "Outcome", "Scene", "SceneObject", "get_task"]
