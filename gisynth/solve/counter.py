"""The counter-strategy: the environment's winning region and a winning strategy for it there.

Stage: ``Game`` + ``Region`` (+ the ``Outcome`` of an objective other than reach) ->
``CounterStrategy``, plain arrays over the game's states (a second solver backend could produce
the same). It comes from the dual game, whose objective is the environment's:

* reach (and LTLf, fsa, HOA tasks read as reach): outside Attr(F) the environment plays a safety
  game, keeping the play outside; no progress measure (``rank`` -1);
* safety: the environment reaches the unsafe states, or a state where the agent cannot move (or
  where it cannot itself, under ``agent-loses``): Attr_env of those, with its ranks, turns at
  most until the violation (a stuck agent is rank 1, as a stuck environment is in Attr(F));
* persist (co-Büchi): the environment plays Büchi on the states outside the persist set: inside
  its region it can always push the play out again, ``rank`` the turns it needs at most (the
  attractor to those states within its region, a trap for the agent);
* patrol (Büchi) and parity: the solver's own strategy for the environment (the opponent's
  strategy of the nested-attractor loop and of Zielonka's recursion), without ranks;
* patrol beside ``assume`` (GR(1)): the environment must see every assumption again and again
  while keeping the guarantee away, so its strategy needs a memory (the assumption it heads for
  next) that the product's states do not hold: it is memoryless on the product of the game and
  that counter (``solve.gr1_counter``), ``memory`` here, whose states its arrays index.

The environment's strategy is memoryless on the product (the task state is its memory too);
``move[q]`` is the edge it plays at its state q in its region, -1 elsewhere and where it has no
move (a dead end it wins, or a state where the play is already won: an unsafe state).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth.arrays import readonly
from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import Region, layered_ranks, stuck_environment_won
from gisynth.solve.gr1_counter import Memory, gr1_counter
from gisynth.solve.objective import Outcome, first_per_source, on_states


@dataclass(frozen=True, eq=False)
class CounterStrategy:
    """The environment's region (``winning``), its strategy there (``move``, edge ids) and its
    progress measure (``rank``: turns at most until its goal, -1 where its objective has none);
    ``objective`` is the agent's (the environment's is its dual)."""

    objective: str
    winning: np.ndarray
    move: np.ndarray
    rank: np.ndarray
    edge_mask: np.ndarray | None
    memory: Memory | None = None
    """GR(1): the game beside the environment's counter, whose states and edges the arrays index."""

    @property
    def ranked(self) -> bool:
        """Whether the dual objective has a progress measure (safety and persist tasks)."""
        return bool((self.rank >= 0).any())


def _enabled(game: Game, edge_mask: np.ndarray | None) -> np.ndarray:
    return np.ones(game.n_transitions, dtype=bool) if edge_mask is None else np.asarray(edge_mask, dtype=bool)


def _stuck(game: Game, enabled: np.ndarray) -> np.ndarray:
    stuck: np.ndarray = np.bincount(game.source[enabled], minlength=game.n_states) == 0
    return stuck


def _by_rank(game: Game, enabled: np.ndarray, winning: np.ndarray, target: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Attr_env(target) inside ``winning`` (edges between its states only): ranks, and the
    environment's moves, each one rank down (from the target: any move staying inside)."""
    inside = enabled & winning[game.source] & winning[game.targets]
    rank = layered_ranks(game, target & winning, inside, game.turn != AGENT, stuck_join=True)
    rank[~winning] = -1  # cut off from ``winning``, an agent state would look stuck
    src = game.source
    down = inside & (rank[src] >= 1) & (rank[game.targets] == rank[src] - 1)
    stay = inside & (rank[src] == 0)
    move = first_per_source(game, (down | stay) & (game.turn[src] != AGENT))
    return rank, move


def counter_strategy(game: Game, region: Region, outcome: Outcome | None = None) -> CounterStrategy:
    """The environment's winning region and strategy for the agent's objective (module docstring).

    >>> from gisynth.game.build import game_from_edges
    >>> from gisynth.solve.attractor import attractor
    >>> g = game_from_edges([1, 0, 1], [(0, 1), (1, 0), (1, 2)], [False, False, True])
    >>> counter_strategy(g, attractor(g)).winning.tolist()
    [True, True, False]
    """
    kind = "reach" if outcome is None else outcome.acceptance.kind
    edge_mask = region.edge_mask if outcome is None else outcome.edge_mask
    if kind == "gr1":
        assert outcome is not None
        memory, winning, move = gr1_counter(game, outcome.acceptance, edge_mask, region.dead_ends)
        mask = None if edge_mask is None else readonly(memory.lift_edges(np.asarray(edge_mask, dtype=bool)))
        rank = np.full(memory.game.n_states, -1, dtype=np.int32)
        return CounterStrategy(kind, readonly(winning), readonly(move), readonly(rank), mask, memory)
    enabled = _enabled(game, edge_mask)
    environment = game.turn != AGENT
    no_rank = np.full(game.n_states, -1, dtype=np.int32)
    if kind == "reach":
        winning = ~np.asarray(region.winning, dtype=bool)
        move = first_per_source(game, enabled & environment[game.source] & winning[game.source] & winning[game.targets])
        rank = no_rank
    elif kind in ("safety", "cobuchi"):
        assert outcome is not None
        marks = on_states(game, outcome.acceptance.marks)
        goal = marks if kind == "safety" else ~marks
        if not stuck_environment_won(region.dead_ends):
            goal = goal | (environment & _stuck(game, enabled))
        if game.lost is not None:  # an avoided state entered: the environment has won, stuck or not
            goal = goal | game.lost
        # safety: the environment's own attractor decides its region (the tests check it is the
        # complement of the agent's); persist: the attractor inside the region the solver found
        inside = np.ones(game.n_states, dtype=bool) if kind == "safety" else ~np.asarray(outcome.winning, dtype=bool)
        rank, move = _by_rank(game, enabled, inside, goal)
        winning = rank >= 0
        if kind == "safety":
            move[goal] = -1  # the agent has lost there already
    else:
        assert outcome is not None
        winning = ~np.asarray(outcome.winning, dtype=bool)
        move = np.asarray(outcome.strategy, dtype=np.int64).copy()
        move[~(winning & environment)] = -1
        rank = no_rank
    move[~winning] = -1
    return CounterStrategy(kind, readonly(winning), readonly(move), readonly(np.asarray(rank, dtype=np.int32)),
                           None if edge_mask is None else readonly(np.array(edge_mask, dtype=bool)))
