"""Dead ends of a compiled game: states where the player to move has no move, and the wins that
rest on them (docs/spec.md, "Dead ends").

Stage: ``Game`` + ``Region`` -> masks, for the reports of ``solve`` and the findings of
``check``. Under the paper's rule (``agent-wins``) a stuck environment is won by the agent, so a
win may rest on the environment getting stuck rather than on the task being done: those are the
states that ``agent-loses`` would not win.
"""

from __future__ import annotations

import numpy as np

from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import PAPERS_RULE, Region, attractor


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
    return stuck & ~game.final


def stuck_environment(game: Game, edge_mask: np.ndarray | None = None) -> np.ndarray:
    """Mask of the environment's dead ends where the paper's rule lets the agent win (not where
    the play is lost already: ``Game.lost``)."""
    stuck = dead_end_states(game, edge_mask) & (game.turn != AGENT)
    return stuck if game.lost is None else stuck & ~game.lost


def won_by_dead_ends(game: Game, region: Region) -> np.ndarray:
    """Mask of the states ``region`` wins only because the environment can get stuck: won under
    its rule, lost under ``agent-loses`` (none when that is the rule already)."""
    if region.dead_ends != PAPERS_RULE or not stuck_environment(game, region.edge_mask).any():
        return np.zeros(game.n_states, dtype=bool)
    strict = attractor(game, edge_mask=region.edge_mask, dead_ends="agent-loses")
    return region.winning & ~strict.winning
