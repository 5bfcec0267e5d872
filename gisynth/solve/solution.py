"""What a solve of a spec's game gives: its initial states with verdicts, and the solution.

Stage: solve. ``Game`` + ``Region`` (or an objective's ``Outcome``) -> ``InitialStates`` and the
``Solution`` that ``pipeline.solve_spec`` returns and every renderer reads (``report``,
``explain``, ``view``); its own module below them, so that they import it one way.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import overload

import numpy as np

from gisynth.automata.acceptance import Acceptance
from gisynth.errors import Location, SolveError, did_you_mean
from gisynth.game.compiled import Game
from gisynth.solve.attractor import Region
from gisynth.solve.dead_ends import without_dead_ends, won_by_dead_ends
from gisynth.solve.objective import Outcome
from gisynth.solve.strategy import Play
from gisynth.spec.models import Spec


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

    __hash__ = None  # type: ignore[assignment]  # unhashable, as the list it equals (the data model's idiom)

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
        won: np.ndarray = self._by_dead_end[self.game.initial]
        return won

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
