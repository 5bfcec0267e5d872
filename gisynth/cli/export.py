"""``gisynth export dot|json|pgsolver|hoa|strategy``: the pipeline's automata and game for other tools.

Each command loads the spec (default: the built-in door game), builds what it exports through
``gisynth.pipeline`` and writes one renderer's output atomically (``-o -``, the default, is
stdout). Formats and their conventions: docs/export.md.
"""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from gisynth.cli.app import app, progress, read_spec, user_errors
from gisynth.cli.solve import BackendChoice
from gisynth.errors import in_file
from gisynth.files import write_atomic
from gisynth.limits import DEFAULT_MAX_STATES

export_app = typer.Typer(name="export", help="Write automata and games as DOT, JSON, PGSolver or HOA.",
                         no_args_is_help=True)
app.add_typer(export_app)

class DotWhat(str, Enum):
    agent = "agent"
    environment = "environment"
    task = "task"
    product = "product"
    game = "game"
    strategy = "strategy"


class DotFormat(str, Enum):
    dot = "dot"
    svg = "svg"
    png = "png"
HoaWhat = Enum("HoaWhat", {"task": "task"}, type=str)

SpecArgument = Annotated[Path | None, typer.Argument(help="Game spec (YAML, '-' for stdin); default: the built-in door-robot Opposite game.")]
OutputOption = Annotated[Path, typer.Option("--output", "-o", help="Where to write ('-' for stdout).")]
MaxStatesOption = Annotated[int, typer.Option(help="Refuse games with more reachable states.", min=1)]


@export_app.command("dot")
def export_dot(
    spec: SpecArgument = None,
    what: Annotated[DotWhat, typer.Option(help="Which automaton to draw (the strategy: the part of Attr(F) a "
                                                "winning play visits; game: all of it).")] = DotWhat("strategy"),
    output: OutputOption = Path("-"),
    output_format: Annotated[DotFormat, typer.Option("--format", help="dot text, or svg/png rendered by Graphviz's dot.")] = DotFormat("dot"),
    max_states: Annotated[int, typer.Option(help="Refuse to draw more states than this.", min=1)] = 2_000,
) -> None:
    """Draw an automaton of the pipeline: a player, the task, the product P, the game or the strategy."""
    from gisynth.pipeline import spec_dot
    from gisynth.report.graphviz import render

    with user_errors():
        with progress("building the drawing") as advance:
            with in_file(spec or "<built-in>"):  # Graphviz's errors are not the spec's
                text = spec_dot(read_spec(spec), what.value, max_states)
            advance(0, "laying it out with Graphviz")
            data: str | bytes = text if output_format.value == "dot" else render(text, output_format.value)
        write_atomic(output, data)


@export_app.command("json")
def export_json(spec: SpecArgument = None, output: OutputOption = Path("-"),
                max_states: MaxStatesOption = DEFAULT_MAX_STATES) -> None:
    """Write the solved game as JSON (format gisynth-game v1, networkx node-link compatible)."""
    from gisynth import pipeline
    from gisynth.report.game_json import game_json_chunks

    with user_errors():
        loaded = read_spec(spec)
        solution = pipeline.solve_spec(loaded, max_states=max_states)  # the task's objective and dead-end rule
        write_atomic(output, game_json_chunks(solution.game, solution.region, loaded.name, solution.outcome))


@export_app.command("pgsolver")
def export_pgsolver(spec: SpecArgument = None, output: OutputOption = Path("-"),
                    max_states: MaxStatesOption = DEFAULT_MAX_STATES) -> None:
    """Write the game as a parity game (PGSolver format; Even's winning region is the agent's)."""
    from gisynth.automata.model import build_model
    from gisynth.game.true_game import compile_game
    from gisynth.report.pgsolver import pgsolver_chunks

    with user_errors():
        model = build_model(read_spec(spec))
        game = compile_game(model, max_states)
        write_atomic(output, pgsolver_chunks(game, model.task.condition(), dead_ends=model.spec.task.dead_ends))


@export_app.command("hoa")
def export_hoa(spec: SpecArgument = None,
               what: Annotated[HoaWhat, typer.Option(help="Which automaton to write.")] = HoaWhat("task"),
               output: OutputOption = Path("-")) -> None:
    """Write the task automaton as HOA v1 with its acceptance, state-based (docs/export.md)."""
    from gisynth.automata.model import build_model
    from gisynth.report.hoa import task_hoa

    with user_errors():
        model = build_model(read_spec(spec))
        write_atomic(output, task_hoa(model.task, model.agent.states, model.spec.name))


class StrategyFormat(str, Enum):
    json = "json"
    python = "python"
    mealy = "mealy"
    bdd = "bdd"


@export_app.command("strategy")
def export_strategy(spec: SpecArgument = None,
                    output_format: Annotated[StrategyFormat, typer.Option("--format", help="json table, standalone Python module, Mealy machine, "
                                                                                           "or the strategy as BDDs (symbolic backend).")] = StrategyFormat("json"),
                    output: OutputOption = Path("-"),
                    max_states: MaxStatesOption = DEFAULT_MAX_STATES,
                    backend: Annotated[BackendChoice, typer.Option(help="explicit, symbolic (BDDs: docs/symbolic.md) or auto "
                                                                        "(symbolic for large products it supports; always for --format bdd).")] = BackendChoice.auto) -> None:
    """Write the agent's winning strategy as a controller that runs without gisynth (docs/control.md)."""
    from gisynth import pipeline
    from gisynth.control.strategy_table import strategy_table
    from gisynth.control.symbolic_table import symbolic_strategy_table
    from gisynth.errors import GisynthError
    from gisynth.report.controller import strategy_json, strategy_mealy, strategy_python
    from gisynth.report.strategy_bdd import strategy_bdd
    from gisynth.symbolic.choice import choose_backend
    from gisynth.symbolic.game import compile_symbolic
    from gisynth.symbolic.strategy import bounded, winning_strategy

    render = {"json": strategy_json, "python": strategy_python, "mealy": strategy_mealy}.get(output_format.value)
    with user_errors():
        loaded = read_spec(spec)
        if render is None and backend.value == "explicit":
            raise GisynthError("--format bdd writes the symbolic backend's strategy, and --backend explicit was asked for",
                               hint="leave --backend auto, or pass --backend symbolic")
        chosen = "symbolic" if render is None else choose_backend(loaded, backend.value).backend
        if render is not None and chosen == "explicit":
            solution = pipeline.solve_spec(loaded, max_states=max_states)  # the task's objective and dead-end rule
            write_atomic(output, render(strategy_table(solution.game, solution.region, solution.outcome), loaded.name))
            return
        strategy = bounded(winning_strategy, compile_symbolic(loaded))
        text = strategy_bdd(strategy, loaded.name) if render is None else render(symbolic_strategy_table(strategy, max_states), loaded.name)
        write_atomic(output, text)


CounterFormat = Enum("CounterFormat", {"json": "json", "python": "python", "mealy": "mealy", "dot": "dot"}, type=str)


@export_app.command("counterstrategy")
def export_counterstrategy(spec: SpecArgument = None,
                           output_format: Annotated[CounterFormat, typer.Option("--format", help="json table, standalone Python module, Mealy machine, or a DOT drawing.")] = CounterFormat("json"),
                           output: OutputOption = Path("-"),
                           max_states: MaxStatesOption = DEFAULT_MAX_STATES,
                           backend: Annotated[BackendChoice, typer.Option(help="explicit, symbolic (BDDs: docs/symbolic.md) or auto "
                                                                               "(symbolic for large products it supports).")] = BackendChoice.auto) -> None:
    """Write the environment's winning strategy (the worst-case adversary) as a controller (docs/explain.md)."""
    from gisynth import pipeline
    from gisynth.control.counter_table import counter_table
    from gisynth.control.symbolic_table import symbolic_strategy_table
    from gisynth.report.controller import strategy_json, strategy_mealy, strategy_python
    from gisynth.report.export_dot import table_dot
    from gisynth.solve.counter import counter_strategy
    from gisynth.symbolic.choice import choose_backend
    from gisynth.symbolic.counter import counter_strategy as symbolic_counter
    from gisynth.symbolic.game import compile_symbolic
    from gisynth.symbolic.strategy import bounded

    render = {"json": strategy_json, "python": strategy_python, "mealy": strategy_mealy,
              "dot": table_dot}[output_format.value]
    with user_errors():
        loaded = read_spec(spec)
        if choose_backend(loaded, backend.value).backend == "symbolic":
            table = symbolic_strategy_table(bounded(symbolic_counter, compile_symbolic(loaded)), max_states)
            write_atomic(output, render(table, loaded.name))
            return
        solution = pipeline.solve_spec(loaded, max_states=max_states)
        counter = counter_strategy(solution.game, solution.region, solution.outcome)
        write_atomic(output, render(counter_table(solution.game, counter, loaded.task.dead_ends), loaded.name))
