"""The agent's winning strategy as a standalone controller: one move per covered state.

Stage: ``Game`` + ``Region`` -> ``StrategyTable`` (consumed by ``report.controller``, which
writes it as JSON, a Python module or a Mealy machine). A controller does not need the whole
game, only the states a play can reach when the agent follows WS1* (eq. shortestws) from a
winning initial state and the environment does anything it can: the *covered* states. Each
covered agent state not in F gets one move (ties broken as ``solve.strategy.first_choice`` does, so the
controller plays exactly gisynth's fastest plays); each covered environment state lists where
each of its moves leads. A covered state in F, or an environment state without a move, ends the
play won (eq. attractor).

Inside Attr(F) the environment cannot leave it (Lemma Vprop), so the covered set is closed: a
controller never meets a state it has no move for, and every play ends within the start's rank.
For an infinite objective the agent's region is closed the same way (a trap for the
environment, the strategy staying in it), ranks are -1 and a play ends only where the
environment is stuck (under the paper's rule): the controller plays forever.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth.arrays import csr_positions, readonly
from gisynth.errors import SolveError
from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import Region
from gisynth.solve.objective import Outcome
from gisynth.solve.strategies import agent_moves


@dataclass(frozen=True, eq=False)
class StrategyTable:
    """The covered part of a winning strategy.

    ``move[q]`` is the edge the agent takes at covered agent state q (-1 elsewhere);
    ``covered[q]`` marks every covered state of either player; ``ends[q]`` marks the covered
    states where the play is over (in F, or an environment state without a move);
    ``starts`` are the winning initial states, in Q0 order.
    """

    game: Game
    region: Region
    move: np.ndarray
    covered: np.ndarray
    ends: np.ndarray
    starts: np.ndarray
    objective: str = "reach"
    player: int = AGENT
    """Whose strategy: the agent's, or the environment's (a counter-strategy, ``control.counter_table``)."""
    game_states: int | None = None
    """The whole game's states when ``game`` holds the covered ones only (``control.symbolic_table``)."""

    @property
    def agent_states(self) -> np.ndarray:
        """The covered states of ``player`` that have a move (not where the play is over), ascending."""
        return np.flatnonzero(self.covered & ~self.ends & (self.game.turn == self.player))

    @property
    def environment_states(self) -> np.ndarray:
        """The covered states of the other player, ascending."""
        return np.flatnonzero(self.covered & (self.game.turn != self.player))


def cover(game: Game, starts: np.ndarray, move: np.ndarray, ends: np.ndarray, enabled: np.ndarray,
          mover: np.ndarray) -> np.ndarray:
    """The states a play reaches from ``starts`` when the ``mover`` states play ``move`` and the
    others any enabled move, up to ``ends``: one BFS layer at a time."""
    covered = np.zeros(game.n_states, dtype=bool)
    covered[starts] = True
    frontier = starts
    while len(frontier):
        live = frontier[~ends[frontier]]
        chosen = move[live[mover[live]]]
        replying = live[~mover[live]]
        replies = csr_positions(game.indptr, replying)
        replies = replies[enabled[replies]]
        reached = np.concatenate([game.targets[chosen], game.targets[replies]]).astype(np.int64)
        fresh = reached[~covered[reached]]
        covered[fresh] = True
        frontier = np.unique(fresh)
    return covered


def strategy_table(game: Game, region: Region, outcome: Outcome | None = None) -> StrategyTable:
    """The covered states of the agent's strategy (WS1*, or ``outcome``'s for an objective
    other than reach: ``solve.strategies``) from the winning initial states, one BFS layer at
    a time.

    Raises
    ------
    SolveError
        When no initial state is winning: there is no strategy to hand out.
    """
    starts = game.initial[region.winning[game.initial]].astype(np.int64)
    if len(starts) == 0:
        raise SolveError("no initial state is winning: there is no winning strategy to export")
    move = agent_moves(game, region, outcome)
    enabled = np.ones(game.n_transitions, dtype=bool) if region.edge_mask is None else region.edge_mask
    agent = game.turn == AGENT
    stuck = ~agent & (np.bincount(game.source[enabled], minlength=game.n_states) == 0)
    ends = region.winning & ((region.rank == 0) | stuck)
    covered = cover(game, starts, move, ends, enabled, agent)
    objective = "reach" if outcome is None else outcome.acceptance.kind
    return StrategyTable(game, region, readonly(move), readonly(covered), readonly(ends & covered),
                         readonly(starts), objective)
