"""``bisail reason`` and ``bisail bench reasoning``: feedback -> Objective (paper Sec. IV-A, Table I)."""

from __future__ import annotations

import json
from typing import Annotated

import typer
from rich.markup import escape
from rich.table import Table

from bisail.cli.common import MAX_SEED, JsonOpt, app, bench_app, console, progress_bar, write_json
from bisail.core.files import check_output

BackendOpt = Annotated[str, typer.Option(help="offline (default), or openai: any OpenAI-compatible endpoint.")]
ModelOpt = Annotated[str | None, typer.Option(help="Model name (or BISAIL_LLM_MODEL).")]
BaseUrlOpt = Annotated[str | None, typer.Option(help="Endpoint base URL (or BISAIL_LLM_BASE_URL).")]


def make_backend(backend: str, model: str | None, base_url: str | None):
    """None for offline, else an ``OpenAIBackend`` (the key comes from OPENAI_API_KEY only)."""
    from bisail.core.errors import ConfigError
    from bisail.reasoning.backends import OpenAIBackend

    if backend == "offline":
        return None
    if backend != "openai":
        raise ConfigError(f"--backend {backend!r}: expected offline or openai")
    return OpenAIBackend.from_env(model=model, base_url=base_url)


def print_reasoning(result, log: list[str]) -> None:
    table = Table(title=f"ESA-CoT ({result.backend})", show_header=False)
    table.add_column("step", style="bold")
    table.add_column("")
    for step, text in result.steps.items():
        table.add_row(step, escape(text))  # words and model text are never markup
    console.print(table)
    if result.ungrounded:
        console.print(f"words not used: {escape(', '.join(result.ungrounded))}")
    for line in log:
        console.print(f"[dim]{escape(line)}[/dim]")


@app.command("reason")
def reason_cmd(
    feedback: Annotated[str, typer.Option(help="What the person says.")],
    task: Annotated[str, typer.Option(help="A task name (bisail task list).")] = "bowl_shelve",
    variation: Annotated[str | None, typer.Option(help="The scene of this variation (default: nominal).")] = None,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Scene seed.")] = 0,
    backend: BackendOpt = "offline",
    model: ModelOpt = None,
    base_url: BaseUrlOpt = None,
    variant: Annotated[
        str, typer.Option(help="Prompt: esa_cot, no_intent, no_context, no_augmentation, cot, few_shot.")
    ] = "esa_cot",
    perceive: Annotated[
        bool, typer.Option(help="Add keypoints perceived from rendered RGB-D to the augmentation.")
    ] = False,
    fallback: Annotated[
        bool, typer.Option(help="If the LLM's replies stay unusable, answer offline (said in the log).")
    ] = True,
    json_path: JsonOpt = None,
) -> None:
    """Turn feedback into an adaptation Objective: print the four reasoning steps and the Objective JSON."""
    from bisail.core.errors import ConfigError
    from bisail.reasoning.esa_cot import VARIANTS, reason
    from bisail.tasks import get_task

    if variant not in VARIANTS:
        raise ConfigError(f"--variant {variant!r}: expected one of {', '.join(VARIANTS)}")
    if json_path is not None:
        check_output(json_path, "--json")
    scene = get_task(task).scene(seed, variation)
    from bisail.tasks.perception import RenderedPerception
    from bisail.tasks.render import scene_png

    perception = RenderedPerception() if perceive else None
    llm = make_backend(backend, model, base_url)
    image = scene_png(scene) if llm is not None else None
    result, log = reason(feedback, scene, llm, variant, image_png=image, fallback=fallback, perception=perception)
    print_reasoning(result, log)
    console.print_json(result.objective.model_dump_json())
    if json_path:
        write_json(json_path, {"steps": result.steps, "objective": json.loads(result.objective.model_dump_json()),
                               "backend": result.backend, "log": log})  # fmt: skip


@bench_app.command("reasoning")
def bench_reasoning_cmd(
    backend: BackendOpt = "offline",
    model: ModelOpt = None,
    base_url: BaseUrlOpt = None,
    variants: Annotated[
        str, typer.Option(help="Prompt rows with a backend (comma-separated).")
    ] = "few_shot,cot,esa_cot,no_intent,no_context,no_augmentation",
    json_path: JsonOpt = None,
) -> None:
    """Paper Table I: Reasoning Accuracy, Executability Rate and ROUGE-L of the offline reasoner (test
    split and held-out paraphrases) and, with --backend openai, of each prompt variant."""
    from bisail.core.errors import ConfigError
    from bisail.eval.bench_reasoning import bench_reasoning
    from bisail.reasoning.esa_cot import VARIANTS

    if json_path is not None:
        check_output(json_path, "--json")
    llm = make_backend(backend, model, base_url)
    rows = tuple(v for v in variants.split(",") if v) if llm is not None else ()
    unknown = [v for v in rows if v not in VARIANTS]
    if unknown:
        raise ConfigError(f"--variants: unknown {', '.join(unknown)} (expected some of {', '.join(VARIANTS)})")
    from rich.progress import TaskID

    with progress_bar() as bar:
        jobs: dict[str, TaskID] = {}  # rich's task ids

        def progress(row: str, k: int, n: int) -> None:
            if row not in jobs:
                jobs[row] = bar.add_task(row, total=n)
            bar.update(jobs[row], completed=k)

        result = bench_reasoning(llm, rows, progress)
    table = Table(title=f"Table I: {result['test_items']} test items, {result['demonstrations']} demonstrations")
    for col in ("method", "items", "RA %", "ER %", "ROUGE-L", "term precision %", "s/phrase (median, max)"):
        table.add_column(col, justify="left" if col == "method" else "right")
    for name, row in result["rows"].items():
        table.add_row(name, f"{row['n']:.0f}", f"{row['RA']:.1f}", f"{row['ER']:.1f}", f"{row['ROUGE_L']:.3f}",
                      f"{row['precision']:.1f}", f"{row['median_s']:.3f}, {row['max_s']:.2f}")  # fmt: skip
    console.print(table)
    from bisail.eval.bench_reasoning import PATTERNS

    patterned = {name: row for name, row in result["rows"].items() if any(f"RA {p}" in row for p in PATTERNS)}
    if patterned:
        kinds = [p for p in PATTERNS if any(f"RA {p}" in row for row in patterned.values())]
        by = Table(title="RA % per kind of phrasing (items)")
        by.add_column("method")
        for p in kinds:
            by.add_column(p.replace("_", " "), justify="right")
        for name, row in patterned.items():
            by.add_row(name, *(f"{row[f'RA {p}']:.0f} ({row[f'n {p}']:.0f})" if f"RA {p}" in row else "-"
                               for p in kinds))  # fmt: skip
        console.print(by)
    if llm is None:
        console.print(
            "LLM rows: set BISAIL_LLM_MODEL (and BISAIL_LLM_BASE_URL, OPENAI_API_KEY) and pass --backend openai"
        )
    if json_path:
        write_json(json_path, result)
