"""Tasks by name."""

from __future__ import annotations

from functools import cache

from bisail.core.errors import TaskError
from bisail.tasks.base import KitchenTask
from bisail.tasks.bowl_shelve import BowlShelve
from bisail.tasks.plate_wiping import PlateWiping
from bisail.tasks.pot_place import PotPlace
from bisail.tasks.steak_flip import SteakFlip
from bisail.tasks.stir_fry import StirFry
from bisail.tasks.vegetable_cutting import VegetableCutting

TASKS: dict[str, type[KitchenTask]] = {
    cls.name: cls for cls in (BowlShelve, PotPlace, PlateWiping, VegetableCutting, StirFry, SteakFlip)
}


@cache
def get_task(name: str, embodiment: str = "aloha") -> KitchenTask:
    """The task ``name`` on ``embodiment`` (one instance per pair)."""
    if name not in TASKS:
        raise TaskError(f"unknown task {name!r} (expected one of {', '.join(TASKS)})")
    return TASKS[name](embodiment)
