"""``gisynth solve``: compile a spec, solve its game for the task's objective, show the winning initial states."""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from gisynth.cli.app import app, console, progress, quiet, read_spec, user_errors
from gisynth.errors import GisynthError
from gisynth.game.product import DEFAULT_MAX_STATES

class RequireChoice(str, Enum):
    any = "any"
    all = "all"
UNREALIZABLE = 1  # Spot's ltlsynt: 0 realizable, 1 unrealizable, 2 error


@app.command()
def solve(
    spec: Annotated[Path | None, typer.Argument(help="Game spec (YAML, '-' for stdin); default: the built-in door-robot Opposite game.")] = None,
    start: Annotated[str | None, typer.Option("--from", help="Initial state for the play, as agent,environment (e.g. 1,ad).")] = None,
    json_out: Annotated[Path | None, typer.Option("--json", help="Write the report as JSON ('-' for stdout).")] = None,
    require: Annotated[RequireChoice | None, typer.Option(help="Exit 1 unless any (or all) initial states are winning "
                                                           "(as ltlsynt: 0 realizable, 1 unrealizable, 2 error).")] = None,
    max_states: Annotated[int, typer.Option(help="Refuse games with more reachable states.", min=1)] = DEFAULT_MAX_STATES,
    explain: Annotated[bool, typer.Option("--explain", help="Why each lost initial state (or the --from one) is lost: "
                                                            "the environment's spoiling play and its cause (docs/explain.md).")] = False,
    repairs: Annotated[int | None, typer.Option("--repairs", min=1, help="With --explain: up to N inclusion-minimal sets of "
                                                                     "environment actions whose removal wins each lost state.")] = None,
) -> None:
    """Compile SPEC, solve its game (reach, safety, Büchi, co-Büchi or parity, as the task says),
    show the winning initial states and a winning play (fastest for reach, a lasso otherwise)."""
    from gisynth import pipeline
    from gisynth.report.files import write_atomic
    from gisynth.report.solution import show_solution, solution_json_chunks

    with user_errors():
        with progress("reading the spec") as advance:
            solution = pipeline.solve_spec(read_spec(spec), start=start, max_states=max_states,
                                           on_stage=lambda name: advance(0, name))
            if explain:
                from gisynth.explain.spoiling import explain as spoiling_plays
                from gisynth.report.explanation import explanations_json, show_explanations

                advance(0, "explaining the lost states")
                plays = spoiling_plays(solution, start)
                fixes = None
                if repairs is not None:
                    from gisynth.explain.repairs import Resolver
                    from gisynth.explain.repairs import repairs as find_repairs

                    advance(0, "searching repairs")
                    resolver = Resolver(solution)
                    fixes = {q: find_repairs(solution, q, repairs, resolver) for q, play in plays if play is not None}
            elif repairs is not None:
                raise GisynthError("--repairs needs --explain (the repairs are of the lost states it explains)",
                                   hint="gisynth solve --explain --repairs N")
        if json_out is not None:
            write_atomic(json_out, solution_json_chunks(solution, explanations_json(solution, plays, fixes) if explain else None))
    if not (quiet() or (json_out is not None and str(json_out) == "-")):
        show_solution(console, solution)
        if explain:
            show_explanations(console, solution, plays, fixes)
    if require is not None and not realized(solution.winning_fraction, require.value):
        raise typer.Exit(UNREALIZABLE)


def realized(winning_fraction: float, require: str) -> bool:
    """Whether ``any`` (some) or ``all`` initial states are winning.

    >>> realized(0.25, "any"), realized(0.25, "all"), realized(1.0, "all")
    (True, False, True)
    """
    return winning_fraction == 1.0 if require == "all" else winning_fraction > 0.0
