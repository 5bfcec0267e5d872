"""``gisynth view``: one self-contained HTML page of a spec's world, regions, plays and strategy."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from gisynth.cli.app import app, console, progress, quiet, read_spec, user_errors
from gisynth.game.product import DEFAULT_MAX_STATES


@app.command()
def view(
    spec: Annotated[Path | None, typer.Argument(help="Game spec (YAML, '-' for stdin); default: the built-in door-robot Opposite game.")] = None,
    output: Annotated[Path | None, typer.Option("-o", "--output", help="The HTML file to write (default: the spec's name, or its file's, with .html, in this folder).")] = None,
    start: Annotated[str | None, typer.Option("--from", help="Initial state whose play comes first, as agent,environment.")] = None,
    learn: Annotated[int, typer.Option("--learn", help="Also play this many learning games per agent and chart them.", min=0)] = 0,
    seed: Annotated[int, typer.Option(help="Seed of the learning games.")] = 0,
    max_states: Annotated[int, typer.Option(help="Refuse games with more reachable states.", min=1)] = DEFAULT_MAX_STATES,
) -> None:
    """Write one HTML page (no network needed to open it) that shows SPEC's world, which initial
    states win, the plays step by step, the strategy and, with --learn, a learning session."""
    from gisynth import pipeline
    from gisynth.report.files import write_atomic
    from gisynth.view.data import page_data
    from gisynth.view.html import page_html, page_name

    with user_errors():
        with progress("reading the spec") as advance:
            model = pipeline.build_model(read_spec(spec))
            solution = pipeline.solve_spec(model, start=start, max_states=max_states,
                                           on_stage=lambda name: advance(0, name))
            learning = None
            if learn:
                from gisynth.learn.experiment import prepare
                from gisynth.view.learning import learning_data

                advance(0, "playing the learning games")
                learning = learning_data(prepare(model.spec, max_states), learn, seed)
        target = output if output is not None else Path(f"{page_name(model.spec)}.html")
        write_atomic(target, page_html(page_data(solution, model, start, learning)))
    if not quiet():
        console.print(f"wrote {target}", markup=False)
