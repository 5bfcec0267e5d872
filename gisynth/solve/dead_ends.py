"""Dead ends of a compiled game: states where the player to move has no move, and the wins that
rest on them (docs/spec.md, "Dead ends").

Stage: ``Game`` + ``Region`` (+ its objective) -> masks, and the solution under ``agent-loses``,
for the reports of ``solve`` and the findings of ``check``. Under the paper's rule
(``agent-wins``) a stuck environment is won by the agent, so a win may rest on the environment
getting stuck rather than on the task being done: those are the states that ``agent-loses``
would not win, for every objective (a safe, patrolling or persisting play the agent can keep up
forever does not rest on a dead end).
"""

from __future__ import annotations

import numpy as np

from gisynth.automata.acceptance import Acceptance
from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import PAPERS_RULE, Region, attractor
from gisynth.solve.objective import Outcome, solve_objective


def dead_end_states(game: Game, edge_mask: np.ndarray | None = None) -> np.ndarray:
    """Mask of the states outside F whose player has no enabled move.

    >>> from gisynth.game.build import game_from_edges
    >>> dead_end_states(game_from_edges([1, 0, 0], [(0, 1)], [False, False, True])).tolist()
    [False, True, False]
    """
    if edge_mask is None:
        stuck = np.diff(game.indptr) == 0
    else:
        stuck = np.bincount(game.source[np.asarray(edge_mask, dtype=bool)], minlength=game.n_states) == 0
    dead: np.ndarray = stuck & ~game.final
    return dead


def stuck_environment(game: Game, edge_mask: np.ndarray | None = None) -> np.ndarray:
    """Mask of the environment's dead ends where the paper's rule lets the agent win (not where
    the play is lost already: ``Game.lost``)."""
    stuck: np.ndarray = dead_end_states(game, edge_mask) & (game.turn != AGENT)
    return stuck if game.lost is None else stuck & ~game.lost


def without_dead_ends(game: Game, region: Region, acceptance: Acceptance | None = None) -> Region | Outcome | None:
    """The solution of ``acceptance`` (default: reach F) under ``agent-loses``, a ``Region`` for
    reach and an ``Outcome`` otherwise, when it may win less than ``region``: its rule is the
    paper's and some environment can get stuck; None when it cannot."""
    if region.dead_ends != PAPERS_RULE or not stuck_environment(game, region.edge_mask).any():
        return None
    if acceptance is None or acceptance.kind == "reach":
        return attractor(game, edge_mask=region.edge_mask, dead_ends="agent-loses")
    return solve_objective(game, acceptance, region.edge_mask, dead_ends="agent-loses")


def won_by_dead_ends(game: Game, region: Region, acceptance: Acceptance | None = None,
                     strict: Region | Outcome | None = None) -> np.ndarray:
    """Mask of the states ``region`` (of ``acceptance``, default reach F) wins only because the
    environment can get stuck: won under its rule, lost under ``agent-loses``, whose solution
    ``strict`` is (``without_dead_ends``, computed when not given; none when that is the rule
    already)."""
    strict = strict or without_dead_ends(game, region, acceptance)
    if strict is None:
        return np.zeros(game.n_states, dtype=bool)
    won: np.ndarray = region.winning & ~strict.winning
    return won
