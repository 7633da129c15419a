"""The bar plot of Table IV (``bisail bench e2e``): TSR per variation kind and method, mean over tasks."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bisail.core.files import write_atomic


def plot_e2e(result: dict[str, Any], path: str | Path, titles: dict[str, str] | None = None) -> Path:
    """Grouped bars: for each variation kind and the average over kinds, each method's TSR (the mean
    over the result's tasks, ``all/KIND/METHOD`` rows, or the one task's rows), the std over seeds as
    error bars. Written atomically as PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = result["rows"]
    scope = "all" if len(result["tasks"]) > 1 else result["tasks"][0]
    methods = list(dict.fromkeys(k.split("/")[2] for k in rows if k.startswith(scope + "/")))
    kinds = [*result["kinds"], "all"]
    width = 0.8 / max(len(methods), 1)
    fig, ax = plt.subplots(figsize=(1.6 + 1.4 * len(kinds), 3.6))
    for i, method in enumerate(methods):
        cells = [rows.get(f"{scope}/{kind}/{method}", {}) for kind in kinds]
        xs = [j + (i - (len(methods) - 1) / 2) * width for j in range(len(kinds))]
        ax.bar(xs, [c.get("TSR", 0.0) for c in cells], width, yerr=[c.get("TSR_std", 0.0) for c in cells],
               capsize=2, label=(titles or {}).get(method, method))  # fmt: skip
    ax.set_xticks(range(len(kinds)), [k if k != "all" else "Avg." for k in kinds])
    ax.set_ylabel("TSR %")
    ax.set_ylim(0, 100)
    where = f"{len(result['tasks'])} tasks" if scope == "all" else scope
    ax.set_title(f"Table IV in simulation ({where}, {result['seeds']} seeds)", fontsize=9)
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    out = write_atomic(path, lambda tmp: fig.savefig(tmp, dpi=120, format="png"), "--plot")
    plt.close(fig)
    return out
