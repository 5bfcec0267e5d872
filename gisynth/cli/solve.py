"""``gisynth solve``: compile a spec, solve its game for the task's objective, show the winning initial states."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from gisynth.cli.app import app, console, user_errors
from gisynth.game.product import DEFAULT_MAX_STATES


@app.command()
def solve(
    spec: Annotated[Path | None, typer.Argument(help="Game spec (YAML); default: the built-in door-robot Opposite game.")] = None,
    start: Annotated[str | None, typer.Option("--from", help="Initial state for the play, as agent,environment (e.g. 1,ad).")] = None,
    json_out: Annotated[Path | None, typer.Option("--json", help="Write the report as JSON ('-' for stdout).")] = None,
    max_states: Annotated[int, typer.Option(help="Refuse games with more reachable states.", min=1)] = DEFAULT_MAX_STATES,
) -> None:
    """Compile SPEC, solve its game (reach, safety, Büchi, co-Büchi or parity, as the task says),
    show the winning initial states and a winning play (fastest for reach, a lasso otherwise)."""
    from gisynth import pipeline
    from gisynth.report.files import write_atomic
    from gisynth.report.solution import show_solution, solution_json

    with user_errors():
        solution = pipeline.solve_spec(spec or pipeline.builtin_spec_path(), start=start, max_states=max_states)
        if json_out is not None:
            write_atomic(json_out, solution_json(solution))
    if json_out is not None and str(json_out) == "-":
        return
    show_solution(console, solution)
