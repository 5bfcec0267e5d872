"""The attractor Attr(F) of eq. (attractor) and its rank function, in O(|Q| + |T|).

Stage: ``Game`` (+ optional edge mask) -> ``Region``. Backward propagation from F with counters:
an agent state joins as soon as one enabled edge reaches the attractor; an environment state
joins when its counter of enabled edges not yet in the attractor reaches zero. States join in
order of rank, so the rank of a state is one more than that of the successor that let it in:
for the agent the first (lowest-ranked) one, for the environment the last (highest-ranked) one,
which is exactly rho = min{i | q in W_i}, with V_i = W_i \\ W_{i-1} the layer of rank i.

States without enabled moves (dead ends) follow the equation literally by default
(``dead_ends="agent-wins"``, the paper's rule): an environment state with no move is in W_1 (the
"for all" over an empty set holds: the environment is stuck and the agent wins), an agent state
with no move is never added (there is no move to exist). With ``dead_ends="agent-loses"`` a stuck
environment is not a win either: only F is, so a play must end in F (docs/spec.md, "Dead ends").
Under neither rule is a stuck environment won in a lost state (``Game.lost``: an avoided state
was entered, and the violation decides).

Two implementations give identical results (the tests check it). ``numba``: a queue walked layer
by layer, each reverse edge looked at once, as compiled kernels (~5-25 ns per transition), on
both cores for a large game (``solve.parallel_attractor``). Unmasked, they walk
the predecessor lists (``Game.predecessors``: state ids, one random read per reverse edge, of
the predecessor's counter, which also says who owns it); under a mask, the reverse CSR of edge
ids, to look the mask up. ``numpy``: one BFS
layer per step, vectorised, with no sort (a scatter picks each layer's distinct states).
``backend=None`` lets ``gisynth.game.kernels.backend`` choose (``GISYNTH_BACKEND``).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Literal

import numpy as np

from gisynth.arrays import csr_positions, readonly
from gisynth.game.compiled import AGENT, Game
from gisynth.game.kernels import backend as resolve_backend
from gisynth.game.kernels import jit

DeadEnds = Literal["agent-wins", "agent-loses"]
PAPERS_RULE: DeadEnds = "agent-wins"
DEAD_END_RULES: tuple[DeadEnds, ...] = ("agent-wins", "agent-loses")
SORTED_LAYER = 64  # a layer of more than 1/64 of the states is put in state order (one scan of a byte per state)
PARALLEL_MIN_TRANSITIONS = 2_000_000  # below this, one thread: starting the others costs more than they save
SERIAL_LAYER = 4096  # with several threads, a layer of fewer states is still walked by one (a parallel loop's start costs more)


@dataclass(frozen=True, eq=False)
class Region:
    """Attr(F) as a mask, with ranks (-1 outside), the edge mask and the dead-end rule it was
    computed under."""

    winning: np.ndarray
    rank: np.ndarray
    edge_mask: np.ndarray | None
    dead_ends: DeadEnds = PAPERS_RULE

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
    gathered: np.ndarray = items[csr_positions(indptr, nodes)]
    return gathered


def _distinct(items: np.ndarray, scratch: np.ndarray) -> np.ndarray:
    """The distinct values of ``items`` (state ids) in O(len), using ``scratch`` ([n] int32)."""
    positions = np.arange(len(items), dtype=np.int32)
    scratch[items] = positions
    distinct: np.ndarray = items[scratch[items] == positions]  # exactly one occurrence of each value won
    return distinct


def _numpy_attractor(game: Game, target: np.ndarray, enabled: np.ndarray | None, stuck_wins: bool) -> np.ndarray:
    return layered_ranks(game, target, enabled, game.turn == AGENT, stuck_wins, game.lost)


def layered_ranks(game: Game, target: np.ndarray, enabled: np.ndarray | None, is_agent: np.ndarray,
                  stuck_join: bool = True, lost: np.ndarray | None = None) -> np.ndarray:
    """The numpy attractor's ranks for the player moving where ``is_agent`` holds (the agent, or
    the environment when the solvers of infinite objectives ask); ``stuck_join=False`` leaves
    the opponent's states without enabled moves out of W_1 (``task.dead_ends: agent-loses``), and
    so does ``lost`` for the states it marks."""
    n = game.n_states
    rank = np.full(n, -1, dtype=np.int32)
    src = game.source
    counter = np.diff(game.indptr) if enabled is None else np.bincount(src[enabled], minlength=n)
    rindptr, redges = game.reverse
    scratch = np.empty(n, dtype=np.int32)
    layer = np.flatnonzero(target)
    rank[layer] = 0
    stuck = np.flatnonzero(~is_agent & (counter == 0) & ~target) if stuck_join else layer[:0]
    if lost is not None:
        stuck = stuck[~lost[stuck]]
    r = 0
    while len(layer) or (r == 0 and len(stuck)):
        edges = _gather(rindptr, redges, layer)
        if enabled is not None:
            edges = edges[enabled[edges]]
        preds = src[edges]
        preds = preds[rank[preds] < 0]
        mover = is_agent[preds]
        env_preds = preds[~mover]
        # One of counter's own type: a Python 1 sends ufunc.at down its slow path for int32 (25x).
        np.subtract.at(counter, env_preds, counter.dtype.type(1))
        found = [preds[mover], env_preds[counter[env_preds] == 0]]
        if r == 0:
            found.append(stuck)  # W_1 also holds the stuck environment states
        layer = _distinct(np.concatenate(found), scratch)
        r += 1
        rank[layer] = r
    return rank


def _seed_kernel(indptr: np.ndarray, turn: np.ndarray, target: np.ndarray, enabled: np.ndarray,
                 masked: bool, stuck_wins: bool, lost: np.ndarray, has_lost: bool, counter: np.ndarray,
                 queue: np.ndarray) -> tuple[int, int]:
    """Ranks 0 and 1 into ``queue``: (how many of rank 0, its length), and one counter per state
    that says owner and progress at once: the enabled moves still to be shown to reach the
    attractor, at most 1 for the agent (one move suffices), all of them for the environment, 0
    once in. A stuck environment in a ``lost`` state is not of rank 1."""
    n = len(counter)
    tail = 0
    for q in range(n):
        if masked:
            c = 0
            for e in range(indptr[q], indptr[q + 1]):
                if enabled[e]:
                    c += 1
        else:
            c = indptr[q + 1] - indptr[q]
        if turn[q] == AGENT and c > 1:
            c = 1
        if target[q]:
            c = 0
            queue[tail] = q
            tail += 1
        counter[q] = c
    targets = tail
    for q in range(n):  # rank 1: stuck environment states, queued after all of rank 0
        if stuck_wins and not target[q] and counter[q] == 0 and turn[q] != AGENT \
                and not (has_lost and lost[q]):
            queue[tail] = q
            tail += 1
    return targets, tail


def _propagate_kernel(rindptr: np.ndarray, items: np.ndarray, source: np.ndarray, enabled: np.ndarray,
                      masked: bool, counter: np.ndarray, queue: np.ndarray, targets: int, tail: int,
                      starts: np.ndarray, fresh: np.ndarray, sorted_layer: int) -> tuple[int, np.ndarray, int]:
    # Layer by layer: queue[lo:hi] is rank ``levels - 1`` and its predecessors that run out of
    # moves are appended, so the next layer is queue[hi:tail]. Each reverse edge costs one read
    # of its predecessor's counter and an unconditional write (a 0 stays 0: measured 20% under
    # a branch on it, whose outcome waits on the read). Unmasked, ``items`` are the predecessor
    # lists (state ids); masked, the reverse CSR of edge ids, read through ``enabled`` and
    # ``source`` (a loop-invariant test). A large layer is put in state order by a scan of
    # ``fresh`` (a byte per state, 0 on entry and on return), so that the next pass reads the
    # predecessor lists nearly in order: 1.6x faster on random games (``SORTED_LAYER``, passed
    # as ``sorted_layer``).
    n = len(counter)
    lo, hi, levels = 0, targets, 1
    while lo < tail:
        for head in range(lo, hi):
            v = queue[head]
            for k in range(rindptr[v], rindptr[v + 1]):
                if masked:
                    e = items[k]
                    if not enabled[e]:
                        continue
                    u = source[e]
                else:
                    u = items[k]
                c = counter[u]
                counter[u] = c - (c != 0)
                if c == 1:
                    queue[tail] = u
                    tail += 1
        if (tail - hi) * sorted_layer > n:
            for i in range(hi, tail):
                fresh[queue[i]] = 1
            j = hi
            for q in range(n):
                if fresh[q]:
                    fresh[q] = 0
                    queue[j] = q
                    j += 1
        if levels == len(starts):
            grown = np.empty(2 * levels, dtype=starts.dtype)
            grown[:levels] = starts
            starts = grown
        starts[levels] = hi  # rank ``levels`` begins here
        levels += 1
        lo, hi = hi, tail
    return tail, starts, levels


def _ranks_kernel(queue: np.ndarray, tail: int, starts: np.ndarray, rank: np.ndarray) -> None:
    # rank[q] for every state of the queue, which holds rank k from position starts[k] on.
    level = 0
    for i in range(tail):
        while level + 1 < len(starts) and starts[level + 1] <= i:
            level += 1
        rank[queue[i]] = level


def _counter_type(max_degree: int) -> type:
    """The narrowest signed type that holds every counter (at most a state's out-degree; signed
    for the parallel kernel, where racing decrements may take a won state's counter below 0)."""
    for kind in (np.int8, np.int16, np.int32):
        if max_degree <= np.iinfo(kind).max:
            return kind
    return np.int64


def _threads(n_transitions: int) -> int:
    """The threads the propagation runs on: one below ``PARALLEL_MIN_TRANSITIONS``; else
    ``GISYNTH_THREADS`` when it is a number, and by default (``auto``) as many of numba's
    (``NUMBA_NUM_THREADS``, else the cores) as the load average leaves idle cores, this process
    included: a layer's threads wait for each other, so a thread without a core of its own
    slows them all (on a machine with a load of 20, two threads took 3-7x as long as one).
    The results do not depend on it."""
    if n_transitions < PARALLEL_MIN_TRANSITIONS:
        return 1
    asked = os.environ.get("GISYNTH_THREADS", "auto").strip().lower() or "auto"
    if asked != "auto" and not asked.isdigit():
        raise ValueError(f"GISYNTH_THREADS must be auto or a number of threads, not {asked!r}")
    import numba

    available = int(numba.get_num_threads())
    if asked != "auto":
        return max(1, min(available, int(asked)))
    idle = (os.cpu_count() or 1) - os.getloadavg()[0] + 1 if hasattr(os, "getloadavg") else available
    return max(1, min(available, int(idle + 0.5)))


def _numba_attractor(game: Game, target: np.ndarray, enabled: np.ndarray | None, stuck_wins: bool,
                     keep_reverse: bool) -> np.ndarray:
    n = game.n_states
    counter: np.ndarray = np.empty(n, dtype=_counter_type(game.max_degree))  # mostly a byte per state
    queue = np.empty(n, dtype=np.int32)  # states in order of rank
    starts = np.zeros(64, dtype=np.int64)  # where each rank begins in the queue
    fresh = np.zeros(n, dtype=np.uint8)
    mask = np.ones(1, dtype=bool) if enabled is None else enabled
    lost = np.zeros(1, dtype=bool) if game.lost is None else game.lost
    targets, tail = jit(_seed_kernel)(game.indptr, game.turn, target, mask, enabled is not None, stuck_wins,
                                      lost, game.lost is not None, counter, queue)
    if enabled is None:  # no mask to read: no edge ids, no ``source`` (4 bytes per edge) needed
        rindptr, items = game.predecessors
        source = np.zeros(1, dtype=np.int32)
    else:
        (rindptr, items), source = game.reverse, game.source
    arrays = (rindptr, items, source, mask, enabled is not None, counter, queue, targets, tail, starts, fresh,
              SORTED_LAYER)
    threads = _threads(game.n_transitions)
    if threads > 1:
        from gisynth.solve.parallel_attractor import propagate
        tail, starts, levels = propagate(*arrays, threads, SERIAL_LAYER)
    else:
        tail, starts, levels = jit(_propagate_kernel)(*arrays)
    del arrays
    # The ranks are written once the propagation is over and what it alone needed is freed, so
    # that a solve never holds the rank array beside the reverse structure and the counters.
    del rindptr, items, source, counter, fresh
    if not keep_reverse:
        game.drop_reverse()
    rank = np.full(n, -1, dtype=np.int32)
    jit(_ranks_kernel)(queue, tail, starts[:levels], rank)
    return rank


def attractor(game: Game, target: np.ndarray | None = None, edge_mask: np.ndarray | None = None, *,
              backend: str | None = None, dead_ends: DeadEnds = PAPERS_RULE, keep_reverse: bool = True) -> Region:
    """Attr(target) for the agent (player 1) on ``game`` with the edges of ``edge_mask`` enabled.

    Parameters
    ----------
    target:
        Boolean mask of the states to reach; default F.
    edge_mask:
        Boolean mask over edges (e.g. a switching function, eq. extendsw); default all enabled.
    backend:
        ``numba``, ``numpy`` or ``auto``; default from ``GISYNTH_BACKEND``, else ``auto``.
    dead_ends:
        Who wins where the environment cannot move: ``agent-wins`` (eq. attractor as written,
        the paper's rule) or ``agent-loses``. An agent that cannot move loses under both, and so
        does one whose play is lost already (``Game.lost``).
    keep_reverse:
        Keep the game's reverse structures cached for the next solve; ``False`` frees them
        (``Game.drop_reverse``) before the ranks are written, which lowers the solve's peak.

    >>> from gisynth.game.build import game_from_edges
    >>> g = game_from_edges([1, 0, 1], [(0, 1), (1, 2), (2, 2)], [False, False, True])
    >>> attractor(g).rank.tolist()
    [2, 1, 0]
    """
    stuck_wins = stuck_environment_won(dead_ends)
    target = game.final if target is None else np.asarray(target, dtype=bool)
    enabled = None if edge_mask is None else np.ascontiguousarray(edge_mask, dtype=bool)
    if resolve_backend(backend, game.n_transitions) == "numba":
        rank = _numba_attractor(game, target, enabled, stuck_wins, keep_reverse)
    else:
        rank = _numpy_attractor(game, target, enabled, stuck_wins)
        if not keep_reverse:
            game.drop_reverse()
    return Region(readonly(rank >= 0), readonly(rank), None if enabled is None else readonly(enabled.copy()),
                  dead_ends)


def stuck_environment_won(dead_ends: str) -> bool:
    """Whether a stuck environment state is won by the agent under the rule ``dead_ends``."""
    if dead_ends not in DEAD_END_RULES:
        raise ValueError(f"dead_ends must be one of {', '.join(DEAD_END_RULES)}, not {dead_ends!r}")
    return dead_ends == PAPERS_RULE
