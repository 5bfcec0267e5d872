"""``gisynth export dot|json|pgsolver|hoa``: the pipeline's automata and game for other tools.

Each command loads the spec (default: the built-in door game), builds what it exports through
``gisynth.pipeline`` and writes one renderer's output atomically (``-o -``, the default, is
stdout). Formats and their conventions: docs/export.md.
"""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from gisynth.cli.app import app, user_errors
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.report.files import write_atomic

export_app = typer.Typer(name="export", help="Write automata and games as DOT, JSON, PGSolver or HOA.",
                         no_args_is_help=True)
app.add_typer(export_app)

DotWhat = Enum("DotWhat", {w: w for w in ("agent", "environment", "task", "product", "game", "strategy")}, type=str)
DotFormat = Enum("DotFormat", {f: f for f in ("dot", "svg", "png")}, type=str)
HoaWhat = Enum("HoaWhat", {"task": "task"}, type=str)

SpecArgument = Annotated[Path | None, typer.Argument(help="Game spec (YAML); default: the built-in door-robot Opposite game.")]
OutputOption = Annotated[Path, typer.Option("--output", "-o", help="Where to write ('-' for stdout).")]
MaxStatesOption = Annotated[int, typer.Option(help="Refuse games with more reachable states.", min=1)]


def _spec_path(spec: Path | None) -> Path:
    from gisynth import pipeline

    return spec or pipeline.builtin_spec_path()


@export_app.command("dot")
def export_dot(
    spec: SpecArgument = None,
    what: Annotated[DotWhat, typer.Option(help="Which automaton to draw.")] = DotWhat("game"),
    output: OutputOption = Path("-"),
    output_format: Annotated[DotFormat, typer.Option("--format", help="dot text, or svg/png rendered by Graphviz's dot.")] = DotFormat("dot"),
    max_states: Annotated[int, typer.Option(help="Refuse to draw more states than this.", min=1)] = 2_000,
) -> None:
    """Draw an automaton of the pipeline: a player, the task, the product P, the game or the strategy."""
    from gisynth.report.export_dot import render, spec_dot

    with user_errors():
        text = spec_dot(_spec_path(spec), what.value, max_states)
        data: str | bytes = text if output_format.value == "dot" else render(text, output_format.value)
        write_atomic(output, data)


@export_app.command("json")
def export_json(spec: SpecArgument = None, output: OutputOption = Path("-"),
                max_states: MaxStatesOption = DEFAULT_MAX_STATES) -> None:
    """Write the solved game as JSON (format gisynth-game v1, networkx node-link compatible)."""
    from gisynth import pipeline
    from gisynth.report.game_json import game_json

    with user_errors():
        loaded = pipeline.load_spec(_spec_path(spec))
        solution = pipeline.solve_spec(loaded, max_states=max_states)  # the task's objective
        write_atomic(output, game_json(solution.game, solution.region, loaded.name))


@export_app.command("pgsolver")
def export_pgsolver(spec: SpecArgument = None, output: OutputOption = Path("-"),
                    max_states: MaxStatesOption = DEFAULT_MAX_STATES) -> None:
    """Write the game as a parity game (PGSolver format; Even's winning region is the agent's)."""
    from gisynth import pipeline
    from gisynth.report.pgsolver import pgsolver_text

    with user_errors():
        model = pipeline.build_model(pipeline.load_spec(_spec_path(spec)))
        game = pipeline.compile_game(model, max_states)
        write_atomic(output, pgsolver_text(game, model.task.condition()))


@export_app.command("hoa")
def export_hoa(spec: SpecArgument = None,
               what: Annotated[HoaWhat, typer.Option(help="Which automaton to write.")] = HoaWhat("task"),
               output: OutputOption = Path("-")) -> None:
    """Write the task automaton as HOA v1 with its acceptance, state-based (docs/export.md)."""
    from gisynth import pipeline
    from gisynth.report.hoa import task_hoa

    with user_errors():
        model = pipeline.build_model(pipeline.load_spec(_spec_path(spec)))
        write_atomic(output, task_hoa(model.task, model.agent.states, model.spec.name))
