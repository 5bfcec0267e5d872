"""The learned grammar as a switching function over A2^(0) (eqs. updatesw, extendsw).

Stage: ``Hypothesis`` + observed moves -> switched-on moves. A string extension learner's
grammar is the set of factors seen; a move of A2^(0) is in the learned language, and so
switched on, once every factor it completes is known. Seeing one move can therefore switch on
many: every move, from any physical state, that completes only known factors (SL-k learns the
factor ``u b``, not the pair (state, b)). In the door game each move has its own factor, so
this is the paper's update of one pair.
"""

from __future__ import annotations

import numpy as np

from gisynth.game.kernels import group_by
from gisynth.learn.hypothesis import Hypothesis


class FactorSwitching:
    """Known factors, how many unknown factors each move still needs, and the switching array.

    ``switching`` is shared with the caller (the planner masks G^(0) with it).
    """

    def __init__(self, hypothesis: Hypothesis, switching: np.ndarray):
        product = hypothesis.product
        self.switching = switching
        self._indptr, self._ids = product.factor_indptr, product.factor_ids
        n_factors = len(product.factors)
        moves = np.repeat(np.arange(switching.size), np.diff(self._indptr))
        self._by_factor = group_by(self._ids, n_factors)
        self._moves_of_factor = moves
        # Whatever is on already tells which factors are known (a loaded or a full model).
        on = np.flatnonzero(switching.reshape(-1))
        self.known = np.zeros(n_factors, dtype=bool)
        if len(on):
            self.known[np.concatenate([self._ids[self._indptr[m]:self._indptr[m + 1]] for m in on])] = True
        self.missing = np.bincount(moves[~self.known[self._ids]], minlength=switching.size)
        closure = (self.missing == 0) & (np.diff(self._indptr) > 0)
        switching.reshape(-1)[closure] = True

    def learn(self, move: int) -> list[int]:
        """Learn the factors of ``move`` (u * |Sigma2| + b, just seen); return the moves it
        switched on, ``move`` first."""
        flat = self.switching.reshape(-1)
        if flat[move]:
            return []
        flat[move] = True
        switched = [move]
        indptr, order = self._by_factor
        for f in self._ids[self._indptr[move]:self._indptr[move + 1]]:
            if self.known[f]:
                continue
            self.known[f] = True
            others = self._moves_of_factor[order[indptr[f]:indptr[f + 1]]]
            self.missing[others] -= 1
            for m in others[(self.missing[others] == 0) & ~flat[others]]:
                flat[m] = True
                switched.append(int(m))
        return switched
