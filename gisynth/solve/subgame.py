"""Attractors inside a subgame, for either player, with the edges that realise them.

Stage: ``Game`` + edge mask -> ``Subgame``, the workspace of the solvers of infinite objectives
(``solve.safety``, ``solve.buchi``, ``solve.parity``). Those solvers remove attractors from the
game again and again (Zielonka's recursion, the Büchi loop), so the subgame is a mask of alive
states and an attractor costs the edges of the states it looks at, not the whole game: each
state's number of enabled moves to alive states (``live_degree``) is kept up to date as states
are removed and restored, at the cost of the reverse edges of what moves, and an opponent
state's counter starts from it when the propagation first reaches the state. Zielonka removes
and restores most of the game at every level, so there (``track_degrees=False``) the counter
is counted over the state's moves instead, when the propagation first reaches it. Each attracted
state of the attracting player records the edge that let it in, which is its attractor
strategy; ``strategy`` is shared by the solvers, one edge per state.

Backends as for the attractor (``game.kernels.backend``): a numba FIFO kernel, or the
layer-by-layer numpy attractor of ``solve.attractor`` on the subgame's edge mask. The kernel
walks the predecessor lists the plain attractor walks (``Game.predecessors``) and reads a
reverse edge's id (``Game.reverse``) only to record a move or, under an edge mask, to look the
mask up; each predecessor costs one random read, of its mark (below), a byte per state while
no state has more than 127 moves.
"""

from __future__ import annotations

import numpy as np

from gisynth.arrays import csr_positions
from gisynth.game.compiled import Game
from gisynth.game.kernels import backend as resolve_backend
from gisynth.game.kernels import jit
from gisynth.solve.attractor import layered_ranks


def _shift_kernel(rindptr: np.ndarray, preds: np.ndarray, redges: np.ndarray, masked: bool, enabled: np.ndarray,
                  states: np.ndarray, delta: int, live_degree: np.ndarray) -> None:
    # The states' predecessors gain (delta = 1) or lose (-1) one live successor per enabled edge.
    for i in range(len(states)):
        v = states[i]
        for k in range(rindptr[v], rindptr[v + 1]):
            if not masked or enabled[redges[k]]:
                live_degree[preds[k]] += delta


# One small integer per state tells the attractor kernel all it asks of a predecessor in one
# read (as oink's zlk ``region`` array, and the owner too, as the plain attractor's counter):
# out of the subgame, attracted in this call (and by whom it is owned), not yet reached (and
# owned by whom), or an opponent state's count of alive moves not yet into the attractor (> 0).
# ``FREE - owner`` and ``MEMBER - owner`` name a state of owner 0 or 1; a member's mark minus
# ``MEMBER - FREE`` is its free mark again.
FREE, DEAD, MEMBER = -1, -3, -4


def free_marks(turn: np.ndarray) -> np.ndarray:
    """The marks of alive states not yet reached, owner by owner (``FREE - turn``)."""
    return FREE - turn.astype(np.int8)


def _attract_kernel(tracked: bool, live_degree: np.ndarray, indptr: np.ndarray, targets: np.ndarray,
                    rindptr: np.ndarray, preds: np.ndarray, redges: np.ndarray, masked: bool,
                    enabled: np.ndarray, mark: np.ndarray, player: int, seeds: np.ndarray,
                    touched: np.ndarray, out: np.ndarray, strategy: np.ndarray) -> int:
    # mark is free or DEAD everywhere on entry and on return. preds[k] (the source of the k-th
    # reverse edge) is read in order, redges[k] only for the mask and a recorded move, and an
    # unmasked game skips ``enabled``: the propagation is bound by random reads, so each one
    # saved counts; here it is one per reverse edge, of the predecessor's mark.
    free_player = FREE - player
    lift = MEMBER - FREE
    tail = 0
    for i in range(len(seeds)):
        q = seeds[i]
        c = mark[q]
        if c == FREE or c == FREE - 1:
            mark[q] = c + lift
            out[tail] = q
            tail += 1
    n_touched = 0
    head = 0
    while head < tail:
        v = out[head]
        head += 1
        for k in range(rindptr[v], rindptr[v + 1]):
            if masked and not enabled[redges[k]]:
                continue
            u = preds[k]
            c = mark[u]
            if c <= DEAD:  # out of the subgame or already in
                continue
            if c == free_player:
                strategy[u] = redges[k]
            else:
                if c < 0:  # first visit of an opponent state: its enabled moves to alive states
                    if tracked:
                        c = live_degree[u]
                    else:
                        c = 0
                        for f in range(indptr[u], indptr[u + 1]):
                            if mark[targets[f]] != DEAD and (not masked or enabled[f]):
                                c += 1
                    touched[n_touched] = u
                    n_touched += 1
                c -= 1
                if c > 0:
                    mark[u] = c
                    continue
            mark[u] = free_player + lift if c == free_player else FREE - (1 - player) + lift
            out[tail] = u
            tail += 1
    for i in range(n_touched):
        if mark[touched[i]] > 0:
            mark[touched[i]] = FREE - (1 - player)
    for i in range(tail):
        mark[out[i]] -= lift
    return tail


def _keep_inside_kernel(indptr: np.ndarray, targets: np.ndarray, masked: bool, enabled: np.ndarray,
                        inside: np.ndarray, states: np.ndarray, strategy: np.ndarray) -> None:
    for i in range(len(states)):
        q = states[i]
        for f in range(indptr[q], indptr[q + 1]):
            if (not masked or enabled[f]) and inside[targets[f]]:
                strategy[q] = f
                break


def _mark_type(max_degree: int) -> type:
    """The narrowest signed type that holds every mark (a counter is at most a state's degree)."""
    for kind in (np.int8, np.int16, np.int32):
        if max_degree <= np.iinfo(kind).max:
            return kind
    return np.int64


class Subgame:
    """A game with an edge mask and a mutable set of alive states (module docstring).

    ``alive`` changes through ``remove`` and ``restore`` only; ``strategy[q]`` is the edge state q's
    owner plays, -1 where none was chosen.
    """

    def __init__(self, game: Game, edge_mask: np.ndarray | None = None, backend: str | None = None,
                 track_degrees: bool = True):
        n = game.n_states
        self.game = game
        self._masked = edge_mask is not None
        self.enabled = (np.ones(game.n_transitions, dtype=bool) if edge_mask is None
                        else np.ascontiguousarray(edge_mask, dtype=bool))
        self.alive = np.ones(n, dtype=bool)
        self._intact = True  # nothing removed yet
        self.strategy = np.full(n, -1, dtype=np.int32)
        self.turn = game.turn
        self.backend = resolve_backend(backend, game.n_transitions)
        self.tracked = track_degrees and self.backend == "numba"
        if self.backend == "numba":
            self.live_degree = (np.diff(game.indptr).astype(np.int32) if edge_mask is None
                                else np.bincount(game.source[self.enabled], minlength=n).astype(np.int32))
            self._rindptr, self._preds = game.predecessors
            self._redges = game.reverse[1]
            self._mark: np.ndarray = free_marks(game.turn).astype(_mark_type(game.max_degree))
            self._touched = np.empty(n, dtype=np.int32)
            self._out = np.empty(n, dtype=np.int32)

    def attract(self, player: int, seeds: np.ndarray) -> np.ndarray:
        """Attr_player(seeds) inside the alive states, as state ids (seeds first); records the
        attracting edge of each attracted state of ``player`` in ``strategy``.

        Opponent states without alive enabled moves join only if they are seeds (the solvers
        hand over total subgames, or name the dead ends they mean).
        """
        seeds = np.asarray(seeds, dtype=np.int32)
        game = self.game
        if self.backend == "numba":
            count = jit(_attract_kernel)(self.tracked, self.live_degree, game.indptr, game.targets,
                                         self._rindptr, self._preds, self._redges, self._masked,
                                         self.enabled, self._mark, player, seeds,
                                         self._touched, self._out, self.strategy)
            return self._out[:count].copy()
        return self._numpy_attract(player, seeds)

    def remove(self, states: np.ndarray) -> None:
        """Take ``states`` out of the subgame."""
        self._shift(states, False)

    def restore(self, states: np.ndarray) -> None:
        """Put removed ``states`` back."""
        self._shift(states, True)

    def _shift(self, states: np.ndarray, alive: bool) -> None:
        self._intact = False
        self.alive[states] = alive
        if self.backend == "numba":
            self._mark[states] = free_marks(self.turn[states]) if alive else DEAD
        if self.tracked and len(states):
            jit(_shift_kernel)(self._rindptr, self._preds, self._redges, self._masked, self.enabled,
                               np.asarray(states, dtype=np.int32), 1 if alive else -1, self.live_degree)

    def _numpy_attract(self, player: int, seeds: np.ndarray) -> np.ndarray:
        game, alive = self.game, self.alive
        edges = self.enabled & alive[game.source] & alive[game.targets]
        target = np.zeros(game.n_states, dtype=bool)
        target[seeds] = True
        target &= alive
        mover = self.turn == player
        # The layered attractor adds stuck opponent states; exclude them as the kernel does.
        rank = layered_ranks(game, target, edges, mover, stuck_join=False)
        joined = (rank > 0) & mover
        candidates = np.flatnonzero(edges & joined[game.source])
        src = game.source[candidates]
        step = rank[game.targets[candidates]] == rank[src] - 1
        candidates, src = candidates[step], src[step]
        first = np.unique(src, return_index=True)[1]
        self.strategy[src[first]] = candidates[first]
        order = np.argsort(rank, kind="stable")
        return order[rank[order] >= 0].astype(np.int32)

    def states(self) -> np.ndarray:
        """The alive states, ascending."""
        return np.flatnonzero(self.alive).astype(np.int32)

    def keep_inside(self, states: np.ndarray, inside: np.ndarray) -> None:
        """Set the strategy of ``states`` to their first enabled edge into ``inside`` (a mask);
        states without one keep what they had."""
        game = self.game
        if self.backend == "numba":
            jit(_keep_inside_kernel)(game.indptr, game.targets, self._masked, self.enabled, inside,
                                     np.asarray(states, dtype=np.int32), self.strategy)
            return
        states = np.asarray(states, dtype=np.int64)
        if len(states) == 0:
            return
        positions = csr_positions(game.indptr, states)
        ok = self.enabled[positions] & inside[game.targets[positions]]
        positions = positions[ok]
        src = game.source[positions]
        # Rows come out whole and in order: a row's first edge is where the source changes.
        first = np.flatnonzero(np.r_[True, src[1:] != src[:-1]])
        self.strategy[src[first]] = positions[first]

    def stuck(self) -> np.ndarray:
        """Alive states without an enabled move to an alive state (their owner cannot move)."""
        if self.tracked or (self.backend == "numba" and self._intact):  # live_degree is exact
            return np.flatnonzero(self.alive & (self.live_degree == 0)).astype(np.int32)
        game = self.game
        live = self.enabled & self.alive[game.targets] & self.alive[game.source]
        degree = np.bincount(game.source[live], minlength=game.n_states)
        return np.flatnonzero(self.alive & (degree == 0)).astype(np.int32)


def opponent(player: int) -> int:
    """The other player (turn values: ``AGENT`` = 1, the environment = 0)."""
    return 1 - player
