"""The environment's counter-strategy as a standalone controller: the worst-case adversary.

Stage: ``Game`` + ``CounterStrategy`` (``solve.counter``) -> ``StrategyTable`` with ``player``
the environment, which ``report.controller`` writes in the same three forms as the agent's
(``gisynth export counterstrategy``), so a robot's controller can be tested against it. The
environment moves second: its controller starts after the agent's first move from a lost
initial state (``starts``: those environment states). Its rows are the covered environment
states with their moves; the replies are the agent's states, each with every move the agent
has (its region is a trap for the agent). A play is over, won by the environment, where the
agent cannot move or, for an avoid task, where the avoided state is entered (rank 0). Against
GR(1) the table is over the game beside the environment's counter (``solve.gr1_counter``): each
row's task column names the assumption it heads for next, and a play starts at counter 0.
"""

from __future__ import annotations

import numpy as np

from gisynth.arrays import csr_positions, readonly
from gisynth.control.strategy_table import StrategyTable, cover
from gisynth.errors import SolveError
from gisynth.game.compiled import AGENT, ENVIRONMENT, Game
from gisynth.solve.attractor import DeadEnds, Region
from gisynth.solve.counter import CounterStrategy


def counter_table(game: Game, counter: CounterStrategy, dead_ends: DeadEnds) -> StrategyTable:
    """The covered part of the environment's winning strategy from the lost initial states.

    Raises
    ------
    SolveError
        When every initial state is won by the agent: the environment has no winning strategy.
    """
    if counter.memory is not None:  # GR(1): the rows are the game's states beside the counter
        game = counter.memory.game
    lost = game.initial[counter.winning[game.initial]].astype(np.int64)
    if len(lost) == 0:
        raise SolveError("every initial state is won by the agent: the environment has no winning strategy to export")
    enabled = np.ones(game.n_transitions, dtype=bool) if counter.edge_mask is None else counter.edge_mask
    environment = game.turn != AGENT
    firsts = csr_positions(game.indptr, lost[~environment[lost]])
    firsts = firsts[enabled[firsts]]
    starts = np.unique(np.concatenate([lost[environment[lost]], game.targets[firsts]]).astype(np.int64))
    stuck = np.bincount(game.source[enabled], minlength=game.n_states) == 0
    over = (counter.rank == 0) if counter.objective == "safety" else np.zeros(game.n_states, dtype=bool)
    ends = counter.winning & (over | stuck)
    covered = cover(game, starts, counter.move.astype(np.int64), ends, enabled, environment)
    region = Region(counter.winning, counter.rank, counter.edge_mask, dead_ends)
    return StrategyTable(game, region, readonly(counter.move.astype(np.int64)), readonly(covered),
                         readonly(ends & covered), readonly(starts), counter.objective, ENVIRONMENT)
