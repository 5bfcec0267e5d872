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
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth.arrays import csr_positions, readonly
from gisynth.errors import SolveError
from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import Region
from gisynth.solve.strategy import optimal_strategy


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

    @property
    def agent_states(self) -> np.ndarray:
        """The covered agent states that have a move (not in F), ascending."""
        return np.flatnonzero(self.covered & ~self.ends & (self.game.turn == AGENT))

    @property
    def environment_states(self) -> np.ndarray:
        """The covered environment states, ascending."""
        return np.flatnonzero(self.covered & (self.game.turn != AGENT))


def _first_move(game: Game, region: Region) -> np.ndarray:
    """The lowest-numbered WS1* edge of every agent state of Attr(F) above rank 0 (-1 elsewhere)."""
    edges = np.flatnonzero(optimal_strategy(game, region))
    move = np.full(game.n_states, -1, dtype=np.int64)
    # Edges are in CSR order, so the first edge of each source is where its source first appears.
    sources = game.source[edges]
    first = np.ones(len(edges), dtype=bool)
    first[1:] = sources[1:] != sources[:-1]
    move[sources[first]] = edges[first]
    return move


def strategy_table(game: Game, region: Region) -> StrategyTable:
    """The covered states of WS1* from the winning initial states, one BFS layer at a time.

    Raises
    ------
    SolveError
        When no initial state is winning: there is no strategy to hand out.
    """
    starts = game.initial[region.winning[game.initial]].astype(np.int64)
    if len(starts) == 0:
        raise SolveError("no initial state is winning: there is no winning strategy to export")
    move = _first_move(game, region)
    enabled = np.ones(game.n_transitions, dtype=bool) if region.edge_mask is None else region.edge_mask
    agent = game.turn == AGENT
    stuck = ~agent & (np.bincount(game.source[enabled], minlength=game.n_states) == 0)
    ends = region.winning & ((region.rank == 0) | stuck)
    covered = np.zeros(game.n_states, dtype=bool)
    covered[starts] = True
    frontier = starts
    while len(frontier):
        live = frontier[~ends[frontier]]
        chosen = move[live[agent[live]]]
        replying = live[~agent[live]]
        replies = csr_positions(game.indptr, replying)
        replies = replies[enabled[replies]]
        reached = np.concatenate([game.targets[chosen], game.targets[replies]]).astype(np.int64)
        fresh = reached[~covered[reached]]
        covered[fresh] = True
        frontier = np.unique(fresh)
    return StrategyTable(game, region, readonly(move), readonly(covered), readonly(ends & covered),
                         readonly(starts))
