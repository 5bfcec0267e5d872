"""Plays of two memoryless strategies, in bulk: each state's next edge, walked to a lasso.

With both players' strategies fixed, a play is a path in a functional graph (``step[q]``: the
edge played at q, -1 where the play ends), so every play is its start's walk to the first state
it repeats (a lasso) or to an end. ``lassos`` walks all starts in one kernel (numba for large
games, as ``game.kernels`` decides), in time the plays' total length and memory four int32 per
state (the state each plays to, its environment action, a stamp never reset and a position;
arrays of states, not of edges, for the cache), and keeps per start only what a cause line
needs: the length, where the cycle starts, the last state, the environment's actions in order of first use, the highest value (priority)
on the cycle. ``walk`` gives one play's states and edges, again in time its length,
``best_steps`` both players' first moves (the agent's best by a score) in one pass, and
``distances`` the agent's best try where the environment has no ranks: every state's distance
to a goal in the game where every move is the agent's (a backward breadth-first search).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from gisynth.game.compiled import AGENT, Game
from gisynth.game.kernels import backend, jit

CHUNK_CELLS = 1 << 22  # starts x environment actions of first use, per kernel call


@dataclass(frozen=True, eq=False)
class Lassos:
    """Per start: ``length`` turns, ``cycle_start`` (-1: the play ends at ``last``), ``last``
    state, ``top`` value on the cycle, ``used[i, :n_used[i]]`` the environment action ids
    (counted from its first) in order of first use."""

    length: np.ndarray
    cycle_start: np.ndarray
    last: np.ndarray
    top: np.ndarray
    used: np.ndarray
    n_used: np.ndarray


def _lassos_kernel(following: np.ndarray, acted: np.ndarray, value: np.ndarray, starts: np.ndarray, first: int,
                   seen: np.ndarray, position: np.ndarray, mark: np.ndarray, length: np.ndarray,
                   cycle_start: np.ndarray, last: np.ndarray, top: np.ndarray, used: np.ndarray,
                   n_used: np.ndarray) -> None:
    # seen[q] == first + i + 1: q is on play i so far, at position[q] (stamps: nothing to reset)
    for i in range(len(starts)):
        stamp = first + i + 1
        q = starts[i]
        n = 0
        k = 0
        while seen[q] != stamp:
            seen[q] = stamp
            position[q] = n
            p = following[q]
            if p < 0:
                break
            a = acted[q]
            if a >= 0 and mark[a] != stamp:
                mark[a] = stamp
                used[i, k] = a
                k += 1
            n += 1
            q = p
        length[i] = n
        last[i] = q
        cycle_start[i] = position[q] if following[q] >= 0 else -1
        best = -1
        if following[q] >= 0:  # once round the cycle
            p = q
            for _ in range(n - position[q]):
                best = max(best, value[p])
                p = following[p]
        top[i] = best
        n_used[i] = k


def _walk_kernel(step: np.ndarray, targets: np.ndarray, start: int, length: int,
                 states: np.ndarray, edges: np.ndarray) -> None:
    q = start
    states[0] = q
    for i in range(length):
        e = step[q]
        edges[i] = e
        q = targets[e]
        states[i + 1] = q


def _distance_kernel(rindptr: np.ndarray, redges: np.ndarray, source: np.ndarray, enabled: np.ndarray,
                     goal: np.ndarray, distance: np.ndarray, queue: np.ndarray) -> None:
    tail = 0
    for q in range(len(goal)):
        if goal[q]:
            distance[q] = 0
            queue[tail] = q
            tail += 1
    head = 0
    while head < tail:
        q = queue[head]
        head += 1
        for k in range(rindptr[q], rindptr[q + 1]):
            e = redges[k]
            p = source[e]
            if enabled[e] and distance[p] < 0:
                distance[p] = distance[q] + 1
                queue[tail] = p
                tail += 1


def _step_kernel(indptr: np.ndarray, targets: np.ndarray, enabled: np.ndarray, turn: np.ndarray,
                 score: np.ndarray, step: np.ndarray) -> None:
    for q in range(len(step)):
        best = -1
        for e in range(indptr[q], indptr[q + 1]):
            if enabled[e]:
                if turn[q] != AGENT:
                    best = e
                    break
                if best < 0 or score[targets[e]] > score[targets[best]]:
                    best = e
        step[q] = best


def best_steps(game: Game, enabled: np.ndarray, score: np.ndarray) -> np.ndarray:
    """Per state its first ``enabled`` edge, and at the agent's the one to the target of highest
    ``score`` (the first among equals); -1 where none is enabled. One pass over the edges."""
    step = np.empty(game.n_states, dtype=np.int64)
    _kernel(game, _step_kernel)(game.indptr, game.targets, np.ascontiguousarray(enabled, dtype=bool),
                                np.ascontiguousarray(game.turn), np.ascontiguousarray(score, dtype=np.int64), step)
    return step


def distances(game: Game, goal: np.ndarray, enabled: np.ndarray) -> np.ndarray:
    """Turns from each state to ``goal`` over ``enabled`` edges, whoever moves (-1: never)."""
    distance = np.full(game.n_states, -1, dtype=np.int64)
    rindptr, redges = game.reverse
    _kernel(game, _distance_kernel)(rindptr, redges, game.source, np.ascontiguousarray(enabled, dtype=bool),
                                    np.ascontiguousarray(goal, dtype=bool), distance,
                                    np.empty(game.n_states, dtype=np.int64))
    return distance


def _kernel(game: Game, function: Callable[..., None]) -> Callable[..., None]:
    return jit(function) if backend(None, game.n_transitions) == "numba" else function


def lassos(game: Game, step: np.ndarray, starts: np.ndarray, value: np.ndarray | None = None) -> Lassos:
    """The lasso (or ended play) of every start under ``step`` (module docstring)."""
    starts = np.ascontiguousarray(starts, dtype=np.int64)
    n = len(starts)
    width = max(game.n_environment_actions, 1)
    value = np.zeros(game.n_states, dtype=np.int64) if value is None else np.asarray(value, dtype=np.int64)
    out = Lassos(np.zeros(n, np.int64), np.zeros(n, np.int64), np.zeros(n, np.int64), np.zeros(n, np.int64),
                 np.zeros((n, width), np.int32), np.zeros(n, np.int64))
    # per state, not per edge: the state played to and the environment's action there (-1: none),
    # so that the walk touches a few arrays of |Q| int32 (int64 past 2^31 states), not those of the edges
    wide = np.int32 if game.n_states < 2**31 and n < 2**31 - 1 else np.int64
    moves = step >= 0
    played = step[moves]   # indexed only where a move is (a game may have no edge at all)
    following = np.full(game.n_states, -1, dtype=wide)
    following[moves] = game.targets[played]
    acted = np.full(game.n_states, -1, dtype=np.int32)
    acting = moves & (game.turn != AGENT)
    acted[acting] = game.actions[step[acting]].astype(np.int64) - game.n_agent_actions
    seen = np.zeros(game.n_states, dtype=wide)
    position = np.zeros(game.n_states, dtype=wide)
    mark = np.zeros(width, dtype=wide)
    kernel = _kernel(game, _lassos_kernel)
    chunk = max(CHUNK_CELLS // width, 1)
    for lo in range(0, n, chunk):
        hi = min(lo + chunk, n)
        kernel(following, acted, value, starts[lo:hi], lo, seen, position, mark, out.length[lo:hi],
               out.cycle_start[lo:hi], out.last[lo:hi], out.top[lo:hi], out.used[lo:hi], out.n_used[lo:hi])
    return out


def walk(game: Game, step: np.ndarray, start: int, length: int) -> tuple[np.ndarray, np.ndarray]:
    """The states (``length`` + 1) and edges (``length``) of the play from ``start``."""
    states = np.empty(length + 1, dtype=np.int64)
    edges = np.empty(length, dtype=np.int64)
    _kernel(game, _walk_kernel)(np.ascontiguousarray(step, dtype=np.int64), game.targets, int(start), int(length),
                                states, edges)
    return states, edges
