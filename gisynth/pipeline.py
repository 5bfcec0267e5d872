"""The pipeline as a Python API: spec -> automata -> game -> solution. Never prints.

This is what the CLI calls and what notebooks import (re-exported by ``gisynth``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import cached_property
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any, overload

import numpy as np

from gisynth.automata.acceptance import Acceptance
from gisynth.automata.interaction import Interaction, build_interaction
from gisynth.automata.semiautomaton import Semiautomaton, build_player
from gisynth.automata.task import TaskAutomaton, build_task
from gisynth.errors import Location, SolveError, did_you_mean, in_file
from gisynth.game.compiled import Game
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.game.product import compile_game as _compile
from gisynth.solve.attractor import PAPERS_RULE, DeadEnds, Region, attractor
from gisynth.solve.dead_ends import without_dead_ends, won_by_dead_ends
from gisynth.solve.objective import Outcome, lasso, region_of, solve_objective
from gisynth.solve.strategy import Play, fastest_play
from gisynth.spec.load import load_spec
from gisynth.spec.models import GridSpec, Spec

if TYPE_CHECKING:
    from gisynth.hybrid.execution import Execution
    from gisynth.hybrid.obstacles import BlockedPlaces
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
    agent = build_player(spec, "agent")
    environment = build_player(spec, "environment")
    return Model(spec, agent, environment, build_interaction(spec, agent, environment),
                 build_task(spec, agent, environment))


def compile_game(spec: Spec | Model, max_states: int = DEFAULT_MAX_STATES) -> Game:
    """The reachable game automaton G = (A1 ∘ A2) x A_s of a spec.

    When the spec writes the adversary's rule (``adversary.permitted`` / ``forbidden``), A2 is
    the true adversary: the environment's moves the rule allows (``learn.rule``).
    """
    from gisynth.learn.rule import true_environment

    model = spec if isinstance(spec, Model) else build_model(spec)
    truth = true_environment(model.spec, model.environment)
    with in_file(model.spec.source.file):
        if truth is not None:
            return _compile(model.agent, truth.environment, model.interaction, model.task, max_states,
                            environment_projection=truth.projection)
        return _compile(model.agent, model.environment, model.interaction, model.task, max_states)


def solve(game: Game, edge_mask: np.ndarray | None = None, *, dead_ends: DeadEnds = PAPERS_RULE,
          keep_reverse: bool = True) -> Region:
    """Attr(F) with ranks on ``game``, under an optional edge mask (a switching function) and the
    spec's dead-end rule (``task.dead_ends``); ``keep_reverse=False`` frees the reverse
    structures the solve built (a report walks forward)."""
    return attractor(game, edge_mask=edge_mask, dead_ends=dead_ends, keep_reverse=keep_reverse)


@dataclass(frozen=True)
class InitialState:
    """One state of Q0 with its verdict."""

    state: int
    agent: str
    environment: str
    task: str
    winning: bool
    rank: int | None
    by_dead_end: bool = False
    """Won only because the environment can get stuck: won under ``task.dead_ends: agent-wins``,
    lost under ``agent-loses`` (any objective)."""


@dataclass(frozen=True, eq=False)
class InitialStates(Sequence[InitialState]):
    """Q0 in compile order with verdicts: arrays for the whole set (``states``, ``winning``,
    ``rank``), an ``InitialState`` made on demand per item, so millions of starts cost arrays.
    ``acceptance`` is the objective ``region`` solves (None: reach F)."""

    game: Game
    region: Region
    acceptance: Acceptance | None = None

    @property
    def states(self) -> np.ndarray:
        return self.game.initial

    @property
    def winning(self) -> np.ndarray:
        return np.asarray(self.region.winning[self.game.initial], dtype=bool)

    @property
    def rank(self) -> np.ndarray:
        """Ranks of the winning ones (-1 for the others)."""
        return np.where(self.winning, self.region.rank[self.game.initial], -1)

    def __len__(self) -> int:
        return len(self.game.initial)

    def __eq__(self, other: object) -> bool:
        """Equal to any sequence of the same initial states (as the tuple it once was)."""
        if not isinstance(other, Sequence) or isinstance(other, str):
            return NotImplemented
        return len(other) == len(self) and all(a == b for a, b in zip(self, other))

    __hash__ = None  # type: ignore[assignment]

    @overload
    def __getitem__(self, index: int) -> InitialState: ...
    @overload
    def __getitem__(self, index: slice) -> tuple[InitialState, ...]: ...

    def __getitem__(self, index: int | slice) -> InitialState | tuple[InitialState, ...]:
        if isinstance(index, slice):
            return tuple(self[i] for i in range(*index.indices(len(self))))
        q = int(self.game.initial[index])
        d = self.game.describe(q)
        win = bool(self.region.winning[q])
        rank = int(self.region.rank[q])
        return InitialState(q, str(d["agent"]), str(d["environment"]), str(d["task"]), win,
                            rank if win and rank >= 0 else None, bool(self._by_dead_end[q]))

    @cached_property
    def strict(self) -> Region | Outcome | None:
        """The solution under ``task.dead_ends: agent-loses`` when it may win less (made once,
        when first asked: ``solve.dead_ends.without_dead_ends``)."""
        return without_dead_ends(self.game, self.region, self.acceptance)

    @cached_property
    def _by_dead_end(self) -> np.ndarray:
        return won_by_dead_ends(self.game, self.region, self.acceptance, self.strict)

    @property
    def by_dead_end(self) -> np.ndarray:
        """Per initial state, whether it is won only because the environment can get stuck
        (computed once for the whole of Q0: each report asks)."""
        return self._by_dead_end[self.game.initial]

    def find(self, name: str) -> int | None:
        """The position of the best initial state named ``agent,environment[,task]``, or None:
        the winning one of lowest rank, then the first in compile order.

        Names may hold commas themselves (a parametric player's ``x=0,y=0``), so every way of
        cutting ``name`` into two or three known names is tried.
        """
        parts = [part.strip() for part in name.split(",")]
        tables = (self.game.agent_states, self.game.environment_states, self.game.task_states)
        c = self.game.components[self.game.initial]
        match = np.zeros(len(self), dtype=bool)
        for i in range(1, len(parts)):
            agent, rest = ",".join(parts[:i]), parts[i:]
            cuts = [(",".join(rest), None)] + [(",".join(rest[:j]), ",".join(rest[j:])) for j in range(1, len(rest))]
            for environment, task in cuts:
                pieces = (agent, environment) if task is None else (agent, environment, task)
                if not all(piece in table for piece, table in zip(pieces, tables)):
                    continue
                hit = np.ones(len(self), dtype=bool)
                for column, table, piece in zip((0, 1, 3), tables, pieces):  # components: a, e, turn, task
                    hit &= c[:, column] == table.index(piece)
                match |= hit
        hits = np.flatnonzero(match)
        if not len(hits):
            return None
        # int64 before the sentinels, which int32 would wrap: winning (lowest rank first), then the rest
        rank, won = self.rank[hits].astype(np.int64), self.winning[hits]
        big = np.iinfo(np.int64).max
        best = np.lexsort((hits, np.where(won, np.where(rank >= 0, rank, big - 1), big)))
        return int(hits[best[0]])


@dataclass(frozen=True, eq=False)
class Solution:
    """Everything ``gisynth solve`` reports. For an objective other than reachability
    (``outcome.acceptance.kind``) ``region`` has no ranks (-1 everywhere: ``region_of``), and the play is
    a lasso: it repeats from ``play.states[cycle_start]`` (None: it ends, the environment stuck)."""

    spec: Spec
    game: Game
    region: Region
    initial_states: Sequence[InitialState]
    play: Play | None
    outcome: Outcome | None = None
    cycle_start: int | None = None

    @property
    def objective(self) -> str:
        return "reach" if self.outcome is None else self.outcome.acceptance.kind

    @property
    def winning_fraction(self) -> float:
        if not len(self.initial_states):
            return 0.0
        return float(np.count_nonzero(self.region.winning[self.game.initial])) / len(self.initial_states)


def initial_states(game: Game, region: Region, acceptance: Acceptance | None = None) -> InitialStates:
    """Q0 in compile order with won/lost and ranks (``region`` of ``acceptance``, default reach F)."""
    return InitialStates(game, region, acceptance)


def find_initial_state(rows: InitialStates, name: str) -> InitialState:
    """The initial state named ``agent,environment`` or ``agent,environment,task``.

    ``agent,environment`` may name several initial states (one per task start, the paper's I_s):
    then the winning one of lowest rank, the first in compile order among equals, else the first.
    """
    found = rows.find(name)
    if found is not None:
        return rows[found]
    names = [f"{r.agent},{r.environment}" for r in rows[:1000]]
    raise SolveError(f"{name!r} is not an initial state (write agent,environment)", Location(path="start"),
                     did_you_mean(name, names))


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


def world_of(model: Model) -> World:
    """The spec's ``world:`` (generated from the agent's ``grid:`` map, or the built-in door
    world, when it has none), checked to have a door for every move of the agent."""
    from gisynth.hybrid.grid_world import grid_world
    from gisynth.hybrid.world import check_moves, compile_world, default_door_world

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
            raise SolveError(f"no winning initial state has the agent in {start_room!r}", Location(model.spec.source.file))
        solution = replace(solution, play=fastest_play(solution.game, solution.region, row.state))
    return world, plan_of(solution, world, model)


def simulate_spec(spec: Spec | Path | str, start_room: str | None = None, seed: int = 0,
                  **options: Any) -> Execution:
    """Drive the hybrid robot through the spec's fastest winning play (see ``spec_plan``)."""
    from gisynth.hybrid.execution import simulate_plan

    world, plan = spec_plan(spec, start_room)
    return simulate_plan(world, plan, seed, **options)
