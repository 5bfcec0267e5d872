"""Random turn-based games built directly as a ``Game`` (no spec).

Stage: parameters or edges -> ``Game``. Used where a spec would only get in the way: random
graphs for property tests and for the solver benchmark (uniform targets are the worst case for
memory locality). A state q is named by two components, ``q % width`` and ``q // width`` with
``width = ceil(sqrt(n))``, so the name tables stay small; edge e of state q is its j-th edge and
carries action j (agent) or ``n_agent_actions + j`` (environment), whose switch pair is
``(q // width) * |Sigma2| + j``.
"""

from __future__ import annotations

import numpy as np

from gisynth.game.build import game_from_csr
from gisynth.game.compiled import Game


def random_game(n_states: int, mean_degree: float = 4.0, final_fraction: float = 0.01,
                seed: int = 0, min_degree: int = 0) -> Game:
    """A random game: each state's owner is a fair coin, its out-degree uniform in
    ``min_degree .. 2 * mean_degree - min_degree`` (with the default 0 some states are dead
    ends; 1 gives a total game, as parity game benchmarks use), its targets uniform over all
    states, and each state is final with probability ``final_fraction``.

    >>> g = random_game(1000, seed=1)
    >>> g.n_states, 3000 < g.n_transitions < 5000
    (1000, True)
    """
    rng = np.random.default_rng(seed)
    turn = rng.integers(0, 2, n_states)
    degree = rng.integers(min_degree, int(round(2 * mean_degree)) - min_degree + 1, n_states)
    indptr = np.zeros(n_states + 1, dtype=np.int64)
    np.cumsum(degree, out=indptr[1:])
    targets = rng.integers(0, n_states, int(indptr[-1]), dtype=np.int32)
    final = rng.random(n_states) < final_fraction
    return game_from_csr(turn, indptr, targets, final, np.arange(min(n_states, 1)))
