"""The pipeline as a Python API: spec -> automata -> game -> solution. Never prints.

This is what the CLI calls and what notebooks import (re-exported by ``gisynth``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from gisynth.arrays import readonly
from gisynth.automata.acceptance import Acceptance
from gisynth.automata.interaction import Interaction, build_interaction
from gisynth.automata.semiautomaton import Semiautomaton, build_semiautomaton
from gisynth.automata.task import TaskAutomaton, build_task
from gisynth.errors import SolveError, did_you_mean
from gisynth.game.compiled import Game
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.game.product import compile_game as _compile
from gisynth.solve.attractor import Region, attractor
from gisynth.solve.objective import Outcome, lasso, solve_objective
from gisynth.solve.strategy import Play, fastest_play
from gisynth.spec.load import load_spec
from gisynth.spec.models import Spec

if TYPE_CHECKING:
    from gisynth.hybrid.execution import Execution
    from gisynth.hybrid.play import Plan
    from gisynth.hybrid.world import World

BUILTIN_EXAMPLE = "door_robot_opposite.yaml"


def builtin_spec_path(name: str = BUILTIN_EXAMPLE) -> Path:
    """The path of a spec shipped inside the package (works from any folder after install)."""
    return Path(str(resources.files("gisynth") / "data" / name))


@dataclass(frozen=True, eq=False)
class Model:
    """The built automata of a spec: both players, their interaction and the task."""

    spec: Spec
    agent: Semiautomaton
    environment: Semiautomaton
    interaction: Interaction
    task: TaskAutomaton


def build_model(spec: Spec) -> Model:
    """Turn a validated spec into integer-indexed automata (checks determinism)."""
    agent = build_semiautomaton(spec.agent, "agent", spec.source)
    environment = build_semiautomaton(spec.environment, "environment", spec.source)
    return Model(spec, agent, environment, build_interaction(spec, agent, environment),
                 build_task(spec, agent, environment))


def compile_game(spec: Spec | Model, max_states: int = DEFAULT_MAX_STATES) -> Game:
    """The reachable game automaton G = (A1 ∘ A2) x A_s of a spec."""
    model = spec if isinstance(spec, Model) else build_model(spec)
    return _compile(model.agent, model.environment, model.interaction, model.task, max_states)


def solve(game: Game, edge_mask: np.ndarray | None = None) -> Region:
    """Attr(F) with ranks on ``game``, under an optional edge mask (a switching function)."""
    return attractor(game, edge_mask=edge_mask)


@dataclass(frozen=True)
class InitialState:
    """One state of Q0 with its verdict."""

    state: int
    agent: str
    environment: str
    task: str
    winning: bool
    rank: int | None


@dataclass(frozen=True, eq=False)
class Solution:
    """Everything ``gisynth solve`` reports. For an objective other than reachability
    (``outcome.acceptance.kind``) ``region`` has rank 0 on the winning states, and the play is
    a lasso: it repeats from ``play.states[cycle_start]`` (None: it ends, the environment stuck)."""

    spec: Spec
    game: Game
    region: Region
    initial_states: tuple[InitialState, ...]
    play: Play | None
    outcome: Outcome | None = None
    cycle_start: int | None = None

    @property
    def objective(self) -> str:
        return "reach" if self.outcome is None else self.outcome.acceptance.kind

    @property
    def winning_fraction(self) -> float:
        if not self.initial_states:
            return 0.0
        return sum(s.winning for s in self.initial_states) / len(self.initial_states)


def initial_states(game: Game, region: Region) -> tuple[InitialState, ...]:
    """Q0 in compile order with won/lost and ranks."""
    rows = []
    for q in game.initial:
        d = game.describe(int(q))
        win = bool(region.winning[q])
        rows.append(InitialState(int(q), str(d["agent"]), str(d["environment"]), str(d["task"]), win,
                                 int(region.rank[q]) if win else None))
    return tuple(rows)


def find_initial_state(rows: tuple[InitialState, ...], name: str) -> InitialState:
    """The initial state named ``agent,environment`` or ``agent,environment,task``."""
    wanted = [part.strip() for part in name.split(",")]
    for row in rows:
        full = [row.agent, row.environment, row.task]
        if wanted == full[:len(wanted)] and len(wanted) >= 2:
            return row
    names = [f"{r.agent},{r.environment}" for r in rows]
    raise SolveError(f"--from {name!r} is not an initial state (write agent,environment)", hint=did_you_mean(name, names))


def solve_spec(spec: Spec | Model | Path | str, start: str | None = None,
               max_states: int = DEFAULT_MAX_STATES) -> Solution:
    """Load (if needed), compile and solve a spec; the play starts at ``start`` or at the first
    winning initial state."""
    if not isinstance(spec, Model):
        spec = build_model(spec if isinstance(spec, Spec) else load_spec(spec))
    game = compile_game(spec, max_states)
    condition = spec.task.condition()
    spec = spec.spec
    if condition.kind != "reach":
        return _solve_objective_spec(spec, game, condition, start)
    region = solve(game)
    rows = initial_states(game, region)
    if start is not None:
        chosen = find_initial_state(rows, start)
        play = fastest_play(game, region, chosen.state) if chosen.winning else None
    else:
        first = next((r for r in rows if r.winning), None)
        play = fastest_play(game, region, first.state) if first else None
    return Solution(spec, game, region, rows, play)


def _solve_objective_spec(spec: Spec, game: Game, condition: Acceptance, start: str | None) -> Solution:
    """``solve_spec`` for safety, Büchi, co-Büchi and parity: the winning region and a lasso."""
    outcome = solve_objective(game, condition)
    region = Region(outcome.winning, readonly(np.where(outcome.winning, 0, -1).astype(np.int32)), None)
    rows = tuple(replace(row, rank=None) for row in initial_states(game, region))
    chosen = find_initial_state(rows, start) if start is not None else next((r for r in rows if r.winning), None)
    if chosen is None or not chosen.winning:
        return Solution(spec, game, region, rows, None, outcome)
    found = lasso(game, outcome, chosen.state)
    return Solution(spec, game, region, rows, found.play, outcome, found.cycle_start)


def world_of(model: Model) -> World:
    """The spec's ``world:`` (the built-in door world when it has none), checked to have a door
    for every move of the agent."""
    from gisynth.hybrid.world import check_moves, compile_world, default_door_world

    spec = model.spec
    world = (compile_world(spec.world, spec.source.locate_path, spec.source.file)
             if spec.world is not None else default_door_world())
    agent = model.agent
    moves = [(agent.states[q], agent.states[int(agent.next[q, a])]) for q in range(agent.n_states) for a in agent.enabled(q)]
    check_moves(world, moves, path="agent", locate=spec.source.locate_path)
    return world


def closed_doors_of(model: Model, world: World) -> Callable[[str], frozenset[str]]:
    """The doors an environment state keeps closed: the resources it blocks that are doors."""
    blocks = dict(zip(model.environment.states, model.environment.blocks))

    def closed(state: str) -> frozenset[str]:
        if state not in blocks:
            raise ValueError(f"{state!r} is not an environment state of the spec")
        return frozenset(d for d in blocks[state] if world.has_door(d))

    return closed


def plan_of(solution: Solution, world: World, model: Model) -> Plan:
    """The fastest winning play of ``solution`` as moves between rooms with their closed doors."""
    from gisynth.hybrid.play import plan_from_report
    from gisynth.report.solution import play_steps

    if solution.play is None:
        raise SolveError("the spec has no winning play to simulate")
    report = {"start": solution.game.describe(solution.play.states[0]), "play": play_steps(solution)}
    return plan_from_report(report, world, closed_doors_of(model, world), model.spec.source.file)


def spec_plan(spec: Spec | Path | str, start_room: str | None = None) -> tuple[World, Plan]:
    """The spec's world and its fastest winning play as a plan (from the first winning initial
    state, or the first with the agent in ``start_room``)."""
    model = build_model(spec if isinstance(spec, Spec) else load_spec(spec))
    world = world_of(model)
    solution = solve_spec(model)
    if start_room is not None:
        row = next((s for s in solution.initial_states if s.agent == start_room and s.winning), None)
        if row is None:
            raise SolveError(f"no winning initial state has the agent in {start_room!r}")
        solution = replace(solution, play=fastest_play(solution.game, solution.region, row.state))
    return world, plan_of(solution, world, model)


def simulate_spec(spec: Spec | Path | str, start_room: str | None = None, seed: int = 0,
                  **options: float) -> Execution:
    """Drive the hybrid robot through the spec's fastest winning play (see ``spec_plan``)."""
    from gisynth.hybrid.execution import simulate_plan

    return simulate_plan(*spec_plan(spec, start_room), seed, **options)
