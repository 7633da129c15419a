"""The six coordination categories of the paper's taxonomy, defined once (DESIGN.md, "Coordination
energies"). The category says how the *adaptation* coordinates the arms:

- ``uni_l`` / ``uni_r``: only the left / right arm's motion changes;
- ``uncoord_bi``: both change, independently;
- ``asym_l`` / ``asym_r``: the left / right arm leads, the other follows it in its frame;
- ``sym``: both move rigidly together.
"""

from __future__ import annotations

from typing import Literal, get_args

from bisail.core.errors import ObjectiveError

Coordination = Literal["uni_l", "uni_r", "uncoord_bi", "asym_l", "asym_r", "sym"]
CATEGORIES: tuple[str, ...] = get_args(Coordination)


def check_category(category: str) -> str:
    """``category`` if it is one of the six, else ``ObjectiveError`` naming them."""
    if category not in CATEGORIES:
        raise ObjectiveError(f"coordination: unknown category {category!r} (expected one of {', '.join(CATEGORIES)})")
    return category
