"""``gisynth solve``: compile a spec, solve its game for the task's objective, show the winning initial states."""

from __future__ import annotations

import json
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from gisynth.cli.app import app, as_option, console, progress, quiet, read_spec, user_errors
from gisynth.errors import GisynthError
from gisynth.limits import DEFAULT_MAX_STATES

if TYPE_CHECKING:
    from gisynth.explain.spoiling import Spoiling
    from gisynth.solve.solution import Solution


class RequireChoice(str, Enum):
    any = "any"
    all = "all"


class BackendChoice(str, Enum):
    auto = "auto"
    explicit = "explicit"
    symbolic = "symbolic"
BackendOption = Annotated[BackendChoice, typer.Option(help="explicit, symbolic (the agent's model as BDDs, reach tasks: "
                                                        "docs/symbolic.md) or auto (as solve picks).")]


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
                                                                     "changes that win each lost state: environment actions to "
                                                                     "forbid, visit_all targets to drop, avoided states to allow, "
                                                                     "world doors to add, environment moves at one state to switch "
                                                                     "off (docs/explain.md).")] = None,
    backend: Annotated[BackendChoice, typer.Option(help="explicit (every state), symbolic (BDDs, docs/symbolic.md) "
                                                   "or auto (symbolic for large products it supports).")] = BackendChoice.auto,
) -> None:
    """Compile SPEC, solve its game (reach, safety, Büchi, co-Büchi or parity, as the task says),
    show the winning initial states and a winning play (fastest for reach, a lasso otherwise)."""
    from gisynth import pipeline
    from gisynth.files import write_atomic
    from gisynth.report.explanation import explained, explanations_json, show_explanations
    from gisynth.report.solution import show_solution, solution_json_chunks
    from gisynth.solve.solution import Solution
    from gisynth.symbolic import report as symbolic_report
    from gisynth.symbolic.choice import Choice, choose_backend
    from gisynth.report.symbolic_play import play_document, play_lines
    from gisynth.symbolic.play import SymbolicPlay, play_from
    from gisynth.symbolic.solution import SymbolicSolution, solve_symbolic

    with user_errors(), as_option("start", "--from"):
        with progress("reading the spec") as advance:
            loaded = read_spec(spec)
            if explain and backend.value == "symbolic":
                raise GisynthError("--explain needs the explicit backend: the symbolic one does not explain lost states yet",
                                   hint="gisynth solve --backend explicit --explain (or leave --backend auto)")
            choice = choose_backend(loaded, backend.value)
            if explain and choice.backend == "symbolic":
                choice = Choice("explicit", choice.reason.replace("backend: symbolic", "backend: explicit, for --explain", 1))
            plays: list[tuple[int, Spoiling | None]] | None = None
            fixes = None
            symbolic_play: SymbolicPlay | None = None
            if choice.backend == "symbolic" and start is not None:
                advance(0, "solving symbolically")
                solution: Solution | SymbolicSolution
                solution, symbolic_play = play_from(loaded, start)
            elif choice.backend == "symbolic":
                advance(0, "solving symbolically")
                solution = solve_symbolic(loaded)
            else:
                solution = pipeline.solve_spec(loaded, start=start, max_states=max_states,
                                               on_stage=lambda name: advance(0, name))
            if repairs is not None and not explain:
                raise GisynthError("--repairs needs --explain (the repairs are of the lost states it explains)",
                                   hint="gisynth solve --explain --repairs N")
            if explain and isinstance(solution, Solution):
                plays, fixes = explained(solution, start, repairs, lambda name: advance(0, name), max_states)
        if json_out is not None:
            if isinstance(solution, SymbolicSolution) and symbolic_play is not None:
                document = {**symbolic_report.solution_document(solution), "play": play_document(symbolic_play)}
                write_atomic(json_out, [(json.dumps(document, ensure_ascii=False) + "\n").encode("utf-8")])
            elif isinstance(solution, SymbolicSolution):
                write_atomic(json_out, [symbolic_report.solution_json(solution)])
            else:
                write_atomic(json_out, solution_json_chunks(
                    solution, explanations_json(solution, plays, fixes) if plays is not None else None))
    if not (quiet() or (json_out is not None and str(json_out) == "-")):
        if isinstance(solution, SymbolicSolution):
            symbolic_report.show_symbolic_solution(console, solution, choice.reason, symbolic_play is None)
            for line in play_lines(symbolic_play) if symbolic_play is not None else []:
                console.print(line, markup=False, soft_wrap=True)
        else:  # the explicit report's first line stays the game's; the choice comes last
            show_solution(console, solution)
            if plays is not None:
                show_explanations(console, solution, plays, fixes)
            console.print(choice.reason, markup=False)
    if require is not None and not realized(solution.winning_fraction, require.value):
        raise typer.Exit(UNREALIZABLE)


def realized(winning_fraction: float, require: str) -> bool:
    """Whether ``any`` (some) or ``all`` initial states are winning.

    >>> realized(0.25, "any"), realized(0.25, "all"), realized(1.0, "all")
    (True, False, True)
    """
    return winning_fraction == 1.0 if require == "all" else winning_fraction > 0.0
