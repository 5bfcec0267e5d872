"""Strategies on a solved game: WS1, the optimal WS1* (eq. shortestws), the environment's best
replies, and a fastest winning play (Prop. optimal-moves).

Stage: ``Game`` + ``Region`` -> edge masks and ``Play``. By Lemma (Vprop), inside the attractor
every optimal move of either player lowers the rank by exactly one: the agent's WS1* moves to
V_{i-1}, and the environment's most delaying replies (the highest rank it can reach) also land in
V_{i-1}. Outside the attractor the environment's best replies keep the play outside.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from gisynth.errors import SolveError
from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import Region


def _enabled(game: Game, region: Region) -> np.ndarray:
    return np.ones(game.n_transitions, dtype=bool) if region.edge_mask is None else region.edge_mask


def winning_strategy(game: Game, region: Region) -> np.ndarray:
    """WS1 as an edge mask: agent moves from the attractor that stay in it (Thm. win)."""
    src = game.source
    mask: np.ndarray = (_enabled(game, region) & (game.turn[src] == AGENT) & region.winning[src]
                        & region.winning[game.targets])
    return mask


def _rank_step(game: Game, region: Region) -> np.ndarray:
    src = game.source
    rank = region.rank
    mask: np.ndarray = (_enabled(game, region) & region.winning[src] & (rank[src] >= 1)
                        & (rank[game.targets] == rank[src] - 1))
    return mask


def optimal_strategy(game: Game, region: Region) -> np.ndarray:
    """WS1* of eq. (shortestws) as an edge mask: from q in V_i, the moves into V_{i-1}."""
    mask: np.ndarray = _rank_step(game, region) & (game.turn[game.source] == AGENT)
    return mask


def environment_replies(game: Game, region: Region) -> np.ndarray:
    """The environment's best replies as an edge mask: delay inside the attractor (the highest
    rank, which is rank - 1), and stay outside it when outside."""
    src = game.source
    env = _enabled(game, region) & (game.turn[src] != AGENT)
    inside = _rank_step(game, region)
    outside = ~region.winning[src] & ~region.winning[game.targets]
    mask: np.ndarray = env & (inside | outside)
    return mask


def best_moves(game: Game, region: Region, q: int) -> np.ndarray:
    """The best edges from one state, in O(its degree): inside the attractor (above rank 0) the
    moves that lower the rank by one (WS1*(q) for the agent, the most delaying replies for the
    environment); outside it, the environment's moves that stay outside (none for the agent).

    Agrees with ``optimal_strategy | environment_replies`` restricted to q's edges.
    """
    lo, hi = int(game.indptr[q]), int(game.indptr[q + 1])
    targets = game.targets[lo:hi]
    if region.winning[q]:  # rank 0 (the target) has no best move: the play is over
        ok = (region.rank[targets] == region.rank[q] - 1) & (region.rank[q] >= 1)
    elif game.turn[q] != AGENT:
        ok = ~region.winning[targets]
    else:
        ok = np.zeros(hi - lo, dtype=bool)
    if region.edge_mask is not None:
        ok &= region.edge_mask[lo:hi]
    return np.flatnonzero(ok) + lo


@dataclass(frozen=True)
class Play:
    """A finite play: ``states[0]`` is the start, edge ``edges[i]`` leads to ``states[i + 1]``.

    ``dead_end`` is True when the play ended because the player to move had no move (under the
    paper's rule, a stuck environment, which the agent wins), False when it ended in F.
    """

    states: tuple[int, ...]
    edges: tuple[int, ...]
    dead_end: bool = False

    @property
    def moves(self) -> int:
        """The moves made."""
        return len(self.edges)

    @property
    def turns(self) -> int:
        """The turns played: the moves, and the last turn when a player could not move. A fastest
        play takes as many turns as its start's rank (a stuck environment is rank 1)."""
        return len(self.edges) + int(self.dead_end)


Chooser = Callable[[np.ndarray], int]


def first_choice(options: np.ndarray) -> int:
    """Tie-break by the lowest edge id (the spec's action order): deterministic."""
    return int(options[0])


def fastest_play(game: Game, region: Region, start: int, choose: Chooser = first_choice) -> Play:
    """Both players play their best from ``start`` (agent WS1*, environment delaying) until F,
    or until the environment cannot move (``Play.dead_end``, only under the paper's rule).

    Raises
    ------
    SolveError
        If ``start`` is outside the attractor (no winning play exists).
    """
    if not region.winning[start]:
        raise SolveError(f"state {game.label(start)} is not winning for the agent: no winning play")
    states: list[int] = [start]
    edges: list[int] = []
    q = start
    while region.rank[q] > 0:
        options = best_moves(game, region, q)
        if len(options) == 0:  # an environment state with no move: the environment is stuck
            return Play(tuple(states), tuple(edges), dead_end=True)
        e = choose(options)
        edges.append(e)
        q = int(game.targets[e])
        states.append(q)
    return Play(tuple(states), tuple(edges))
