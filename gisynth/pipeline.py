"""The pipeline as a Python API: spec -> automata -> game -> solution. Never prints.

This is what the CLI calls and what notebooks import (re-exported by ``gisynth``).
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from gisynth.automata.interaction import Interaction, build_interaction
from gisynth.automata.semiautomaton import Semiautomaton, build_semiautomaton
from gisynth.automata.task import TaskAutomaton, build_task
from gisynth.errors import SolveError, did_you_mean
from gisynth.game.compiled import Game
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.game.product import compile_game as _compile
from gisynth.solve.attractor import Region, attractor
from gisynth.solve.strategy import Play, fastest_play
from gisynth.spec.load import load_spec
from gisynth.spec.models import Spec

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
    """Everything ``gisynth solve`` reports."""

    spec: Spec
    game: Game
    region: Region
    initial_states: tuple[InitialState, ...]
    play: Play | None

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


def find_initial_state(game: Game, rows: tuple[InitialState, ...], name: str) -> InitialState:
    """The initial state named ``agent,environment`` or ``agent,environment,task``."""
    wanted = [part.strip() for part in name.split(",")]
    for row in rows:
        full = [row.agent, row.environment, row.task]
        if wanted == full[:len(wanted)] and len(wanted) >= 2:
            return row
    names = [f"{r.agent},{r.environment}" for r in rows]
    raise SolveError(f"--from {name!r} is not an initial state (write agent,environment)", hint=did_you_mean(name, names))


def solve_spec(spec: Spec | Path | str, start: str | None = None, max_states: int = DEFAULT_MAX_STATES) -> Solution:
    """Load (if needed), compile and solve a spec; the play starts at ``start`` or at the first
    winning initial state."""
    spec = spec if isinstance(spec, Spec) else load_spec(spec)
    game = compile_game(spec, max_states)
    region = solve(game)
    rows = initial_states(game, region)
    if start is not None:
        chosen = find_initial_state(game, rows, start)
        play = fastest_play(game, region, chosen.state) if chosen.winning else None
    else:
        first = next((r for r in rows if r.winning), None)
        play = fastest_play(game, region, first.state) if first else None
    return Solution(spec, game, region, rows, play)
