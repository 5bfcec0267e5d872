"""``gisynth view``: one self-contained HTML page of a spec's world, regions, plays and strategy."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from gisynth.cli.app import app, as_option, console, progress, quiet, read_spec, user_errors
from gisynth.limits import DEFAULT_MAX_STATES


@app.command()
def view(
    spec: Annotated[Path | None, typer.Argument(help="Game spec (YAML, '-' for stdin); default: the built-in door-robot Opposite game.")] = None,
    output: Annotated[Path | None, typer.Option("-o", "--output", help="The HTML file to write (default: the spec's name, or its file's, with .html, in this folder).")] = None,
    start: Annotated[str | None, typer.Option("--from", help="Initial state whose play comes first, as agent,environment.")] = None,
    learn: Annotated[int, typer.Option("--learn", help="Also play this many learning games per agent and chart them.", min=0)] = 0,
    seed: Annotated[int, typer.Option(help="Seed of the learning games.", min=0)] = 0,
    max_states: Annotated[int, typer.Option(help="Refuse games with more reachable states.", min=1)] = DEFAULT_MAX_STATES,
) -> None:
    """Write one HTML page (no network needed to open it) that shows SPEC's world, which initial
    states win, the plays step by step, the strategy and, with --learn, a learning session."""
    from gisynth.files import write_atomic
    from gisynth.view.html import page_name
    from gisynth.view.page import spec_page

    with user_errors(), as_option("start", "--from"):
        with progress("reading the spec") as advance:
            loaded = read_spec(spec)
            learning = None
            if learn:
                from gisynth.learn.experiment import prepare
                from gisynth.view.learning import play_learning

                advance(0, "playing the learning games")
                learning = play_learning(prepare(loaded, max_states), learn, seed)
            advance(0, "solving")
            page = spec_page(loaded, start, learning, max_states)
        target = output if output is not None else Path(f"{page_name(loaded)}.html")
        write_atomic(target, page)
    if not quiet():
        console.print(f"wrote {target}", markup=False)
