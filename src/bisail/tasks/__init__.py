"""The six simulated kitchen tasks: scenes, scripted demonstrations, execution, predicates and variations."""

from bisail.tasks.base import KitchenTask, Outcome, Task
from bisail.tasks.registry import TASKS, get_task
from bisail.tasks.scene import Scene, SceneObject

__all__ = ["TASKS", "KitchenTask", "Outcome", "Scene", "SceneObject", "Task", "get_task"]
