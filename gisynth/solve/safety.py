"""Safety: never enter the unsafe states; the dual of the attractor.

Stage: ``Subgame`` + unsafe mask -> the agent's winning states, strategies in ``Subgame.strategy``.
The agent loses exactly from Attr_env(unsafe ∪ agent dead ends): from there the environment
forces the play into an unsafe state, or to a state where the agent cannot move (the agent
must move, as in the attractor's reading of eq. (attractor)); the lost states (``Game.lost``)
are among the seeds too, stuck or not. Everywhere else the agent keeps
the play out of that attractor, whose complement is a trap for the environment; an environment
dead end outside it is a win for the agent under the paper's rule (the environment is stuck,
nothing unsafe happened), and joins the seeds when a stuck environment wins
(``task.dead_ends: agent-loses``).
"""

from __future__ import annotations

import numpy as np

from gisynth.game.compiled import AGENT, ENVIRONMENT
from gisynth.solve.subgame import Subgame


def safety(sub: Subgame, unsafe: np.ndarray, stuck_environment_loses: bool = True) -> np.ndarray:
    """The alive states from which the agent keeps the play out of ``unsafe`` forever.

    >>> from gisynth.game.build import game_from_edges
    >>> g = game_from_edges([1, 0, 1], [(0, 1), (0, 0), (1, 2), (2, 2)], [False] * 3)
    >>> safety(Subgame(g), np.array([False, False, True])).tolist()
    [True, False, False]
    """
    states = sub.states()
    stuck = sub.stuck()
    stuck = stuck if not stuck_environment_loses else stuck[sub.turn[stuck] == AGENT]
    lost = sub.game.lost
    bad = unsafe[states] if lost is None else unsafe[states] | lost[states]
    seeds = np.concatenate([states[bad], stuck])
    lost = np.zeros(sub.game.n_states, dtype=bool)
    lost[sub.attract(ENVIRONMENT, seeds)] = True
    win = sub.alive & ~lost
    keepers = np.flatnonzero(win & (sub.turn == AGENT))
    sub.keep_inside(keepers, win)
    return win
