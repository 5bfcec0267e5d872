"""The attractor Attr(F) of eq. (attractor) and its rank function, in O(|Q| + |T|).

Stage: ``Game`` (+ optional edge mask) -> ``Region``. Backward propagation, one BFS layer at a
time: an agent state joins layer i+1 as soon as one enabled edge reaches layer i; an environment
state joins when its counter of enabled edges not yet in the attractor reaches zero. Layer i is
exactly V_i = W_i \\ W_{i-1}, so the layer index is the rank rho.

States without enabled moves follow the equation literally: an environment state with no move is
in W_1 (the "for all" over an empty set holds: the environment is stuck and the agent wins), an
agent state with no move is never added (there is no move to exist).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth.game.compiled import AGENT, Game, _readonly


@dataclass(frozen=True, eq=False)
class Region:
    """Attr(F) as a mask, with ranks (-1 outside) and the edge mask it was computed under."""

    winning: np.ndarray
    rank: np.ndarray
    edge_mask: np.ndarray | None

    @property
    def max_rank(self) -> int:
        """m, the last layer: Attr(F) = W_m."""
        return int(self.rank.max(initial=-1))

    def layers(self) -> list[np.ndarray]:
        """V_0 = F, V_1, ..., V_m: the states of each rank."""
        order = np.argsort(self.rank, kind="stable")
        ranks = self.rank[order]
        cuts = np.searchsorted(ranks, np.arange(self.max_rank + 2))
        return [order[cuts[i]:cuts[i + 1]] for i in range(self.max_rank + 1)]


def _gather(indptr: np.ndarray, items: np.ndarray, nodes: np.ndarray) -> np.ndarray:
    """Concatenate ``items[indptr[v]:indptr[v+1]]`` for every v in ``nodes``."""
    starts = indptr[nodes]
    lengths = indptr[nodes + 1] - starts
    total = int(lengths.sum())
    if total == 0:
        return np.empty(0, dtype=items.dtype)
    offsets = np.repeat(starts - np.cumsum(lengths) + lengths, lengths)
    return items[offsets + np.arange(total)]


def attractor(game: Game, target: np.ndarray | None = None, edge_mask: np.ndarray | None = None) -> Region:
    """Attr(target) for the agent (player 1) on ``game`` with the edges of ``edge_mask`` enabled.

    Parameters
    ----------
    target:
        Boolean mask of the states to reach; default F.
    edge_mask:
        Boolean mask over edges (e.g. a switching function, eq. extendsw); default all enabled.
    """
    n = game.n_states
    target = game.final if target is None else np.asarray(target, dtype=bool)
    enabled = np.ones(game.n_transitions, dtype=bool) if edge_mask is None else np.asarray(edge_mask, dtype=bool)
    rank = np.full(n, -1, dtype=np.int32)
    counter = np.bincount(game.source[enabled], minlength=n).astype(np.int64)
    is_agent = game.turn == AGENT
    rindptr, redges = game.reverse
    layer = np.flatnonzero(target).astype(np.int64)
    rank[layer] = 0
    stuck = np.flatnonzero(~is_agent & (counter == 0) & ~target)
    r = 0
    while len(layer) or (r == 0 and len(stuck)):
        edges = _gather(rindptr, redges, layer)
        edges = edges[enabled[edges]]
        preds = game.source[edges].astype(np.int64)
        preds = preds[rank[preds] < 0]
        agent_preds = np.unique(preds[is_agent[preds]])
        env_preds, hits = np.unique(preds[~is_agent[preds]], return_counts=True)
        counter[env_preds] -= hits
        ready = env_preds[counter[env_preds] == 0]
        if r == 0:
            ready = np.union1d(ready, stuck)
        layer = np.union1d(agent_preds, ready)
        r += 1
        rank[layer] = r
    return Region(_readonly(rank >= 0), _readonly(rank), None if edge_mask is None else _readonly(enabled.copy()))
