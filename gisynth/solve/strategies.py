"""The agent's winning strategy for any objective, as the exports and controllers mark it.

Stage: ``Game`` + ``Region`` (+ the ``Outcome`` of an objective other than reach) -> edge ids
per state and edge masks, plain arrays over the game that a second solver backend could
produce as well. For reachability the strategy is WS1* (eq. shortestws, all rank-lowering moves;
a controller takes the lowest-numbered one, as ``first_choice``); for safety, Büchi, co-Büchi
and parity (and the LTLf and HOA tasks built on them) it is the solver's memoryless strategy
on the product, whose task component is the controller's memory (for a generalized Büchi task,
the counter of the set the play heads for). Inside the agent's region every environment move
is a reply the strategy answers; outside it, the environment's own winning moves are its
replies (``solve.counter``).
"""

from __future__ import annotations

import numpy as np

from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import Region
from gisynth.solve.objective import Outcome, first_per_source
from gisynth.solve.strategy import environment_replies, optimal_strategy


def agent_moves(game: Game, region: Region, outcome: Outcome | None = None) -> np.ndarray:
    """The edge the agent plays at each of its winning states (not in F), -1 elsewhere."""
    if outcome is None or outcome.acceptance.kind == "reach":
        return first_per_source(game, optimal_strategy(game, region))
    move = np.asarray(outcome.strategy, dtype=np.int64).copy()
    move[~(outcome.winning & (game.turn == AGENT))] = -1
    return move


def agent_edges(game: Game, region: Region, outcome: Outcome | None = None) -> np.ndarray:
    """The agent's strategy as an edge mask: WS1* for reach, the one chosen edge otherwise."""
    if outcome is None or outcome.acceptance.kind == "reach":
        return optimal_strategy(game, region)
    mask = np.zeros(game.n_transitions, dtype=bool)
    move = agent_moves(game, region, outcome)
    mask[move[move >= 0]] = True
    return mask


def reply_edges(game: Game, region: Region, outcome: Outcome | None = None) -> np.ndarray:
    """The environment's replies worth drawing: for reach its most delaying moves inside
    Attr(F) and those that stay outside; otherwise every move inside the agent's region and
    the environment's winning move outside it."""
    if outcome is None or outcome.acceptance.kind == "reach":
        return environment_replies(game, region)
    src = game.source
    enabled = np.ones(game.n_transitions, dtype=bool) if outcome.edge_mask is None else outcome.edge_mask
    mask: np.ndarray = enabled & (game.turn[src] != AGENT) & outcome.winning[src]
    chosen = np.asarray(outcome.strategy)
    chosen = chosen[(game.turn != AGENT) & ~outcome.winning & (chosen >= 0)]
    mask[chosen] = True
    return mask
