"""``gisynth sweep``: every learning session of a plan, on local processes or a Dask cluster."""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape

from gisynth.cli.app import app, console, err_console, user_errors

# sweep.summary's PLOT_AXES, spelled out for the type checker (tests/sweep checks they match); a
# literal, as "class" is no name for a class attribute.
PlotAxis = Enum("PlotAxis", {"agent": "agent", "spec": "spec", "objective": "objective", "class": "class", "k": "k",
                             "initial_hypothesis": "initial_hypothesis", "adversary": "adversary", "games": "games",
                             "max_turns_per_game": "max_turns_per_game", "max_turns": "max_turns", "seed": "seed"},
                type=str)


@app.command()
def sweep(
    plan: Annotated[Path, typer.Argument(help="Sweep plan (YAML): specs and the axes to cross (docs/sweep.md).")],
    output: Annotated[Path | None, typer.Option("--output", "-o", help="Results folder; an existing one of the same plan is resumed. Default: PLAN's name + '-sweep', here.")] = None,
    workers: Annotated[int | None, typer.Option(help="Local worker processes (default: the number of cores).", min=1)] = None,
    scheduler: Annotated[str | None, typer.Option(help="Run on the Dask scheduler at this address (tcp://host:8786) instead.")] = None,
    plot: Annotated[Path | None, typer.Option(help="Draw wins per session against --plot-axis (PNG).")] = None,
    plot_axis: Annotated[PlotAxis, typer.Option(help="The axis of the --plot.")] = PlotAxis("agent"),
    html_out: Annotated[Path | None, typer.Option("--html", help="Write the wins per agent and seed, with medians and quartiles, as a page.")] = None,
) -> None:
    """Run every learning session of PLAN, write one row per session (CSV, Parquet), print medians."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    from gisynth.check.findings import text_line
    from gisynth.errors import GisynthError
    from gisynth.sweep.engines import DaskEngine, LocalEngine, default_workers
    from gisynth.sweep.resume import PARQUET, RESULTS, TIMINGS
    from gisynth.sweep.run import run_sweep
    from gisynth.sweep.summary import plot_wins, show_summary

    folder = output or Path(f"{plan.stem}-sweep")
    with user_errors():
        if workers is not None and scheduler is not None:
            raise GisynthError("give --workers or --scheduler, not both")
        engine = DaskEngine(scheduler) if scheduler else LocalEngine(workers or default_workers())
        columns = (TextColumn("cells"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn())
        # Refreshed on each cell, not by a thread, so that local workers can be forked.
        with Progress(*columns, console=err_console, transient=True, auto_refresh=False,
                      disable=not err_console.is_terminal) as progress:
            task = progress.add_task("cells", total=None)
            outcome = run_sweep(plan, folder, engine,
                                on_progress=lambda done, total: progress.update(task, completed=done, total=total,
                                                                                refresh=True))
        if plot is not None and outcome.rows:
            plot_wins(outcome.rows, plot_axis.value, plot)
        if html_out is not None:
            from gisynth.files import write_atomic
            from gisynth.view.sweep_page import sweep_page

            write_atomic(html_out, sweep_page(outcome.rows, outcome.plan.name or plan.stem))
    for finding in outcome.warnings:
        err_console.print(escape(text_line(finding)), soft_wrap=True, emoji=False)
    if outcome.interrupted:
        err_console.print(f"interrupted: {len(outcome.rows):,} of {outcome.cells:,} cells done, written to {folder}; "
                          "run the same command again to run the rest", soft_wrap=True)
        raise typer.Exit(130)
    seeds = len({row["seed"] for row in outcome.rows})
    show_summary(console, outcome.rows, outcome.seconds,
                 f"{outcome.plan.name or plan.stem}: {outcome.cells:,} sessions, medians over {seeds:,} seeds")
    err_console.print(f"{folder}: {RESULTS}, {PARQUET}, {TIMINGS} ({outcome.ran:,} cells run now, "
                      f"{outcome.resumed:,} from an earlier run)", soft_wrap=True, highlight=False)
    for message in outcome.errors:  # each a cell's one-line diagnostic, file:line:col: error: ...
        err_console.print(escape(message), soft_wrap=True, emoji=False, highlight=False)
    if outcome.errors:
        raise typer.Exit(2)

