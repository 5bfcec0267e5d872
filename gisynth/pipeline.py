"""The pipeline as a Python API: spec -> automata -> game -> solution. Never prints.

This is what the CLI calls and what notebooks import (re-exported by ``gisynth``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from gisynth.automata.acceptance import Acceptance
from gisynth.automata.adversary import true_environment
from gisynth.automata.model import Model, build_model
from gisynth.errors import Location, SolveError
from gisynth.game.compiled import Game
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.game.true_game import compile_game
from gisynth.solve.attractor import PAPERS_RULE, DeadEnds, Region, attractor
from gisynth.solve.objective import Outcome, lasso, region_of, solve_objective
from gisynth.solve.solution import InitialStates, Solution, find_initial_state, initial_states
from gisynth.solve.strategy import fastest_play
from gisynth.spec.load import load_spec
from gisynth.spec.models import GridSpec, Spec

if TYPE_CHECKING:
    from gisynth.hybrid.execution import Execution
    from gisynth.hybrid.obstacles import BlockedPlaces
    from gisynth.hybrid.play import Plan
    from gisynth.spec.world import World

BUILTIN_EXAMPLE = "door_robot_opposite.yaml"


def builtin_spec_path(name: str = BUILTIN_EXAMPLE) -> Path:
    """The path of a spec shipped inside the package (works from any folder after install)."""
    return Path(str(resources.files("gisynth") / "data" / name))


def solve(game: Game, edge_mask: np.ndarray | None = None, *, dead_ends: DeadEnds = PAPERS_RULE,
          keep_reverse: bool = True) -> Region:
    """Attr(F) with ranks on ``game``, under an optional edge mask (a switching function) and the
    spec's dead-end rule (``task.dead_ends``); ``keep_reverse=False`` frees the reverse
    structures the solve built (a report walks forward)."""
    return attractor(game, edge_mask=edge_mask, dead_ends=dead_ends, keep_reverse=keep_reverse)


def solve_spec(spec: Spec | Model | Path | str, start: str | None = None,
               max_states: int = DEFAULT_MAX_STATES, on_stage: Callable[[str], None] | None = None) -> Solution:
    """Load (if needed), compile and solve a spec; the play starts at ``start`` or at the first
    winning initial state, and does not rest on a dead end where a winning play that does not
    exists (docs/spec.md, "Dead ends"). ``on_stage`` hears each stage as it begins (``compiling the game``,
    ``solving``, ``finding a fastest play``), for a progress display."""
    stage = on_stage or (lambda name: None)
    if not isinstance(spec, Model):
        spec = build_model(spec if isinstance(spec, Spec) else load_spec(spec))
    stage("compiling the game")
    game = compile_game(spec, max_states)
    condition = spec.task.condition()
    spec = spec.spec
    if condition.kind != "reach":
        stage("solving")
        return _solve_objective_spec(spec, game, condition, start)
    stage("solving")
    region = solve(game, dead_ends=spec.task.dead_ends, keep_reverse=False)  # the play and the report walk forward
    stage("finding a fastest play")
    rows = initial_states(game, region)
    first = _first_start(rows, start)
    if first is None:
        return Solution(spec, game, region, rows, None)
    play = fastest_play(game, region, first)
    if play.dead_end:  # a play that does the task, where one exists: a fastest of those
        strict = _strict_start(rows, first, start is None)
        if strict is not None:
            assert isinstance(rows.strict, Region)
            play = fastest_play(game, rows.strict, strict)
    return Solution(spec, game, region, rows, play)


def _first_start(rows: InitialStates, start: str | None) -> int | None:
    """The state ``start`` names, or the first winning initial state; None when it is lost."""
    if start is not None:
        chosen = find_initial_state(rows, start)
        return chosen.state if chosen.winning else None
    won = np.flatnonzero(rows.winning)
    return int(rows.states[won[0]]) if len(won) else None


def _strict_start(rows: InitialStates, first: int, any_start: bool) -> int | None:
    """Where a winning play that does not rest on a dead end starts, preferring ``first`` (and
    only ``first`` unless ``any_start``): won under ``agent-loses`` too. None: nowhere."""
    strict = rows.strict
    if strict is None or (not any_start and not strict.winning[first]):
        return None
    if strict.winning[first]:
        return first
    won = np.flatnonzero(strict.winning[rows.states])
    return int(rows.states[won[0]]) if len(won) else None


def _solve_objective_spec(spec: Spec, game: Game, condition: Acceptance, start: str | None) -> Solution:
    """``solve_spec`` for safety, Büchi, co-Büchi and parity: the winning region and a lasso."""
    outcome = solve_objective(game, condition, dead_ends=spec.task.dead_ends)
    region = region_of(outcome, spec.task.dead_ends)
    rows = initial_states(game, region, condition)
    first = _first_start(rows, start)
    if first is None:
        return Solution(spec, game, region, rows, None, outcome)
    found = lasso(game, outcome, first)
    if found.cycle_start is None:  # it ends with the environment stuck: one that does not, if any
        strict = _strict_start(rows, first, start is None)
        if strict is not None:
            assert isinstance(rows.strict, Outcome)
            found = lasso(game, rows.strict, strict)
    return Solution(spec, game, region, rows, found.play, outcome, found.cycle_start)


def spec_dot(spec: Spec | Path | str, what: str, max_states: int) -> str:
    """Load ``spec`` (if needed), build what ``what`` names (``WHATS``) and return its DOT text."""
    from gisynth.report.export_dot import (
        WHATS,
        ExportError,
        drawing_dot,
        game_drawing,
        player_drawing,
        product_drawing,
        task_drawing,
    )

    if what not in WHATS:
        raise ExportError(f"unknown drawing {what!r} (choose from {', '.join(WHATS)})")
    model = build_model(spec if isinstance(spec, Spec) else load_spec(spec))
    if what == "agent":
        return drawing_dot(player_drawing(model.agent, "agent", max_states))
    if what == "environment":
        return drawing_dot(player_drawing(model.environment, "environment", max_states))
    if what == "task":
        return drawing_dot(task_drawing(model.task, model.agent, max_states))
    if what == "product":
        return drawing_dot(product_drawing(compile_game(model), max_states))
    solution = solve_spec(model)  # the task's objective and dead-end rule
    # Under an adversary rule the game's environment states are the true adversary's (physical
    # state, history) pairs: the drawing reads their blocks and uses from that product.
    truth = true_environment(model.spec, model.environment)
    drawn = model if truth is None else replace(model, environment=truth.environment)
    return drawing_dot(game_drawing(solution.game, solution.region, max_states, strategy_only=what == "strategy",
                                    model=drawn, outcome=solution.outcome))


def world_of(model: Model) -> World:
    """The spec's ``world:`` (generated from the agent's ``grid:`` map, or the built-in door
    world, when it has none), checked to have a door for every move of the agent."""
    from gisynth.hybrid.grid_world import grid_world
    from gisynth.spec.world import check_moves, compile_world
    from gisynth.spec.world_file import default_door_world

    spec = model.spec
    if spec.world is not None:
        world = compile_world(spec.world, spec.source.locate_path, spec.source.file)
    else:
        grid = agent_grid(spec)
        world = grid_world(grid) if grid is not None else default_door_world()
    agent = model.agent
    moves = [(agent.states[q], agent.states[int(agent.next[q, a])]) for q in range(agent.n_states) for a in agent.enabled(q)]
    check_moves(world, moves, path="agent", locate=spec.source.locate_path)
    return world


def agent_grid(spec: Spec) -> GridSpec | None:
    """The agent's ``grid:`` map, if it has one (a map written alone is read as ``{map: ...}``)."""
    grid = spec.agent.grid
    return GridSpec(map=grid) if isinstance(grid, str) else grid


def closed_doors_of(model: Model, world: World) -> Callable[[str], frozenset[str]]:
    """The doors an environment state keeps closed: the resources it blocks that are doors."""
    return blocked_places_of(model, world).closed_doors


def blocked_places_of(model: Model, world: World) -> BlockedPlaces:
    """Where the environment's blocked resources are in ``world``: closed doors, rooms it
    occupies (a grid spec's cells), and resources with no place."""
    from gisynth.hybrid.grid_world import cell_places
    from gisynth.hybrid.obstacles import blocked_places

    spec = model.spec
    grid = agent_grid(spec)
    places = cell_places(grid) if spec.world is None and grid is not None else None
    return blocked_places(model.environment, world, places)


def plan_of(solution: Solution, world: World, model: Model) -> Plan:
    """The fastest winning play of ``solution`` as moves between rooms with their closed doors."""
    from gisynth.hybrid.play import plan_from_report
    from gisynth.report.solution import play_end, play_steps

    if solution.play is None:
        raise SolveError("the spec has no winning play to simulate", Location(model.spec.source.file))
    spec = model.spec
    blocked = blocked_places_of(model, world)
    report = {"start": solution.game.describe(solution.play.states[0]), "play": play_steps(solution),
              "play_end": play_end(solution)}
    plan = plan_from_report(report, world, blocked.closed_doors, spec.source.file, blocked.occupied_rooms)
    return replace(plan, unplaced=blocked.unplaced)


def spec_plan(spec: Spec | Path | str, start_room: str | None = None) -> tuple[World, Plan]:
    """The spec's world and its fastest winning play as a plan (from the first winning initial
    state, or the first with the agent in ``start_room``)."""
    model = build_model(spec if isinstance(spec, Spec) else load_spec(spec))
    world = world_of(model)
    solution = solve_spec(model)
    if start_room is not None:
        row = next((s for s in solution.initial_states if s.agent == start_room and s.winning), None)
        if row is None:
            raise SolveError(f"no winning initial state has the agent in {start_room!r}", Location(path="start_room"))
        solution = replace(solution, play=fastest_play(solution.game, solution.region, row.state))
    return world, plan_of(solution, world, model)


def simulate_spec(spec: Spec | Path | str, start_room: str | None = None, seed: int = 0,
                  **options: Any) -> Execution:
    """Drive the hybrid robot through the spec's fastest winning play (see ``spec_plan``)."""
    from gisynth.hybrid.execution import simulate_plan

    world, plan = spec_plan(spec, start_room)
    return simulate_plan(world, plan, seed, **options)
