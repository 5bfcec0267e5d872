"""Re-solve the attractor after the learner switches adversary transitions on (Sec. IV-D, IV-E).

Stage: ``Game`` + the ``Region`` of the previous hypothesis + newly enabled environment edges ->
the ``Region`` of the new hypothesis, equal (winning and rank) to a full ``attractor`` under the
new mask, at a cost proportional to the states whose rank changes, not to the game.

Why it is local. Switching an environment edge on gives the adversary one more option, so by
induction on eq. (attractor) every W_i can only shrink: ranks only go up, and states only leave
(the paper's update eq. (updatesw) only ever switches on). A state's rank depends only on its
successors' ranks, so it can change only if

* it is an environment state in the attractor with a new edge to a state outside it or of rank
  >= its own, or
* it is an environment state with a successor whose rank changed, or
* it is an agent state all of whose *supporting* successors (rank one less, the moves of WS1*)
  changed.

Phase 1 closes the set X of such states (a backward search from the changed edges, counting
each agent state's remaining support); every state outside X keeps its rank exactly. Phase 2
recomputes X alone, as an attractor whose exits (states outside X) have known ranks: states of X
are settled in increasing rank order from a priority queue, an agent state at one more than its
best successor, an environment state once all of its successors in X are settled, at one more
than its worst. What is never settled has left the attractor. When X grows past
``max_affected`` states the local work would not pay, and a full solve runs instead.
"""

from __future__ import annotations

import heapq

import numpy as np

from gisynth.arrays import readonly
from gisynth.errors import SolveError
from gisynth.game.compiled import AGENT, Game
from gisynth.game.kernels import backend as resolve_backend
from gisynth.game.kernels import jit
from gisynth.solve.attractor import PAPERS_RULE, Region, attractor
from gisynth.solve.dead_ends import dead_end_states

_IN_X, _HAS_SUPPORT = 1, 2
_NEVER = 2**31 - 1


def _resolve_kernel(indptr: np.ndarray, targets: np.ndarray, rindptr: np.ndarray, redges: np.ndarray,
                    source: np.ndarray, is_agent: np.ndarray, enabled: np.ndarray, old: np.ndarray,
                    new_edges: np.ndarray, limit: int, rank: np.ndarray, mark: np.ndarray,
                    support: np.ndarray, pending: np.ndarray, best: np.ndarray, xs: np.ndarray) -> int:
    """Update ``rank`` (a copy of ``old``) in place; the size of X, or -1 if it passed ``limit``.

    Plain loops over arrays: compiled by numba, or run as Python where numba is missing. The
    scratch arrays come zeroed (``mark``: X and support flags; ``support``: an agent state's
    supporting edges not yet in X; ``pending``: an environment state's successors in X not yet
    settled; ``best``: the rank a state of X is heading for; ``xs``: X in discovery order).
    """
    nx = 0
    # Phase 1a: environment states whose new edge lets the adversary leave or delay.
    for i in range(len(new_edges)):
        e = new_edges[i]
        u = source[e]
        r = old[u]
        if r <= 0 or mark[u] & _IN_X:
            continue
        rv = old[targets[e]]
        if rv < 0 or rv >= r:
            mark[u] |= _IN_X
            xs[nx] = u
            nx += 1
            if nx > limit:
                return -1
    # Phase 1b: close X backwards over enabled edges.
    head = 0
    while head < nx:
        s = xs[head]
        head += 1
        rs = old[s]
        for k in range(rindptr[s], rindptr[s + 1]):
            e = redges[k]
            if not enabled[e]:
                continue
            p = source[e]
            rp = old[p]
            if rp <= 0 or mark[p] & _IN_X:
                continue
            if is_agent[p]:
                if rp != rs + 1:
                    continue  # not one of p's optimal moves: p does not depend on s
                if not mark[p] & _HAS_SUPPORT:
                    c = 0
                    for f in range(indptr[p], indptr[p + 1]):
                        if enabled[f] and old[targets[f]] == rp - 1:
                            c += 1
                    support[p] = c
                    mark[p] |= _HAS_SUPPORT
                support[p] -= 1
                if support[p] > 0:
                    continue
            mark[p] |= _IN_X
            xs[nx] = p
            nx += 1
            if nx > limit:
                return -1
    # Phase 2: settle X in increasing rank; exits keep their (old = new) ranks.
    heap = [np.int64(0)]
    heap.pop()
    for i in range(nx):
        rank[xs[i]] = -1
    for i in range(nx):
        q = xs[i]
        if is_agent[q]:
            b = _NEVER
            for f in range(indptr[q], indptr[q + 1]):
                t = targets[f]
                if enabled[f] and not mark[t] & _IN_X and old[t] >= 0 and old[t] + 1 < b:
                    b = old[t] + 1
            best[q] = b
            if b < _NEVER:
                heapq.heappush(heap, np.int64(b) << 32 | q)
        else:
            b = 1
            c = 0
            for f in range(indptr[q], indptr[q + 1]):
                if not enabled[f]:
                    continue
                t = targets[f]
                if mark[t] & _IN_X:
                    c += 1
                elif old[t] < 0:
                    c = -1  # a move out of the attractor: the environment escapes
                    break
                elif old[t] + 1 > b:
                    b = old[t] + 1
            best[q] = b
            pending[q] = c
            if c == 0:
                heapq.heappush(heap, np.int64(b) << 32 | q)
    while len(heap):
        key = heapq.heappop(heap)
        r = np.int32(key >> 32)
        q = np.int32(key & 0xFFFFFFFF)
        if rank[q] >= 0:
            continue  # an agent state settled earlier by a better successor
        rank[q] = r
        for k in range(rindptr[q], rindptr[q + 1]):
            e = redges[k]
            if not enabled[e]:
                continue
            p = source[e]
            if not mark[p] & _IN_X or rank[p] >= 0:
                continue
            if is_agent[p]:
                if r + 1 < best[p]:
                    best[p] = r + 1
                    heapq.heappush(heap, np.int64(r + 1) << 32 | p)
            elif pending[p] > 0:
                pending[p] -= 1
                if r + 1 > best[p]:
                    best[p] = r + 1
                if pending[p] == 0:
                    heapq.heappush(heap, np.int64(best[p]) << 32 | p)
    return nx


def resolve_after_switch_on(game: Game, region: Region, newly_enabled_edges: np.ndarray, *,
                            max_affected: int | None = None, backend: str | None = None) -> Region:
    """The attractor after switching ``newly_enabled_edges`` on, updated from ``region``.

    Parameters
    ----------
    region:
        ``attractor(game, target, mask)`` of the previous hypothesis; its target is recovered as
        the states of rank 0 and its mask from ``region.edge_mask`` (None: all edges enabled).
    newly_enabled_edges:
        Edge ids, or a boolean mask over edges, of environment transitions to switch on (eq.
        updatesw, extended by eq. extendsw). Edges already enabled are ignored.
    max_affected:
        Fall back to a full solve when more states than this may change rank; default a quarter
        of the states with numba, a sixty-fourth with the plain-Python kernel.
    backend:
        As for ``attractor``.

    Returns
    -------
    Region
        Exactly ``attractor(game, region.rank == 0, old_mask | new)``, winning set and ranks.

    Raises
    ------
    SolveError
        If an edge id is out of range or names an agent edge (switching functions act on the
        adversary only; enabling an agent move can grow the attractor, which this does not do).

    >>> from gisynth.game.build import game_from_edges
    >>> g = game_from_edges([0, 1, 1], [(0, 1), (0, 2), (1, 1), (2, 0)], [False, True, False])
    >>> before = attractor(g, edge_mask=[True, False, True, True])
    >>> before.rank.tolist(), resolve_after_switch_on(g, before, [1]).rank.tolist()
    ([1, 0, 2], [-1, 0, -1])
    """
    m = game.n_transitions
    edges = np.asarray(newly_enabled_edges)
    if edges.dtype == bool:
        if edges.shape != (m,):
            raise SolveError(f"a boolean edge mask needs {m} entries, got shape {edges.shape}")
        edges = np.flatnonzero(edges)
    edges = edges.astype(np.int64).reshape(-1)
    if len(edges) and (edges.min() < 0 or edges.max() >= m):
        raise SolveError(f"edge ids must lie in 0..{m - 1}")
    if len(edges) and (game.switch[edges] < 0).any():
        bad = int(edges[game.switch[edges] < 0][0])
        raise SolveError(f"edge {bad} is an agent move; only adversary transitions are switched on",
                         hint="recompute with attractor() to enable agent moves")
    if region.edge_mask is None:
        return region  # everything was enabled already
    old_mask = region.edge_mask
    edges = edges[~old_mask[edges]]
    if len(edges) == 0:
        return region
    mask = old_mask.copy()
    mask[edges] = True
    chosen = resolve_backend(backend, m)
    if region.dead_ends != PAPERS_RULE and dead_end_states(game, old_mask)[game.source[edges]].any():
        # A stuck environment lost under agent-loses may win once it can move: ranks are not
        # monotone there, so the local update does not apply.
        return attractor(game, target=region.rank == 0, edge_mask=mask, backend=chosen, dead_ends=region.dead_ends)
    if max_affected is None:
        max_affected = max(64, game.n_states // (4 if chosen == "numba" else 64))
    kernel = jit(_resolve_kernel) if chosen == "numba" else _resolve_kernel
    rank = region.rank.copy()
    rindptr, redges = game.reverse
    n = game.n_states
    limit = min(int(max_affected), n)
    # Zeroed by calloc: untouched pages cost nothing, so the work stays proportional to X.
    scratch = (np.zeros(n, dtype=np.int8), np.zeros(n, dtype=np.int32), np.zeros(n, dtype=np.int32),
               np.zeros(n, dtype=np.int32), np.zeros(limit + 1, dtype=np.int32))
    affected = kernel(game.indptr, game.targets, rindptr, redges, game.source, game.turn == AGENT, mask,
                      region.rank, np.unique(edges), limit, rank, *scratch)
    if affected < 0:
        return attractor(game, target=region.rank == 0, edge_mask=mask, backend=chosen, dead_ends=region.dead_ends)
    return Region(readonly(rank >= 0), readonly(rank), readonly(mask), region.dead_ends)
