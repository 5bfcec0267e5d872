"""Build a ``Game`` straight from arrays or edge lists, for games that do not come from a spec
(random games in tests and benchmarks, games read from other tools)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from gisynth.arrays import narrow_offsets, narrowest_int, readonly
from gisynth.game.compiled import AGENT, Game
from gisynth.game.heap import release_free_heap
from gisynth.game.packed import PackedStates


def game_from_csr(turn: np.ndarray, indptr: np.ndarray, targets: np.ndarray, final: np.ndarray,
              initial: np.ndarray) -> Game:
    """A game from CSR arrays: state q owns edges ``indptr[q]:indptr[q+1]``; edge j of q carries
    action j (agent) or ``n_agent_actions + j`` (environment). A state is named by two
    components, ``q % width`` and ``q // width`` with ``width = ceil(sqrt(n))``, so the name
    tables stay small; the switch pair of environment edge j of q is ``(q // width) * |Sigma2| + j``.
    """
    n = len(turn)
    m = len(targets)
    width = max(1, math.isqrt(max(n - 1, 0)) + 1)
    degree = np.diff(indptr)
    m1 = int(degree[turn == AGENT].max(initial=0))
    m2 = int(degree[turn != AGENT].max(initial=0))
    # Edge j of q is action j, or m1 + j at the environment's: built in one array of the edges'
    # index type, a few bytes per edge at a time (the build's peak, at 10^8 random edges).
    index: type = np.int32 if m < 2**31 else np.int64
    local: np.ndarray = np.arange(m, dtype=index)
    local -= np.repeat(np.asarray(indptr[:-1], dtype=index), degree)
    local += np.repeat(np.where(turn == AGENT, 0, m1).astype(index), degree)
    actions: np.ndarray = local.astype(narrowest_int(m1 + m2))
    del local
    # Packed, agent major: (q % width) * n_environment + q // width, one key per state.
    n_environment = n // width + 1
    wide = narrowest_int(max(width * n_environment, 1))
    key: np.ndarray = np.arange(n, dtype=wide)
    agent = key % width
    key //= width
    agent *= n_environment
    key += agent
    del agent
    components = PackedStates(key, np.array(turn, dtype=np.int8), n_environment, 1, narrowest_int(max(width, 2)))
    game = Game(
        components=components,
        indptr=narrow_offsets(indptr.astype(np.int64)),
        targets=readonly(targets.astype(np.int32)),
        actions=readonly(actions),
        initial=readonly(np.asarray(initial, dtype=np.int32)),
        final=readonly(np.asarray(final, dtype=bool).copy()),
        agent_states=tuple(str(i) for i in range(width)),
        environment_states=tuple(str(i) for i in range(n_environment)),
        task_states=("0",),
        action_names=tuple(f"a{j}" for j in range(m1)) + tuple(f"b{j}" for j in range(m2)),
        n_agent_actions=m1,
    )
    release_free_heap(m)
    return game


def game_from_edges(turn: list[int] | np.ndarray, edges: list[tuple[int, int]] | np.ndarray,
                    final: list[bool] | np.ndarray, initial: Sequence[int] | np.ndarray = (0,)) -> Game:
    """A game on states ``0 .. len(turn) - 1`` with the given (source, target) edges.

    ``turn[q]`` is 1 where the agent moves and 0 where the environment does. Edges keep their
    order within each source (their action numbers follow it).

    >>> g = game_from_edges([1, 0], [(0, 1), (1, 0), (1, 1)], [False, True])
    >>> g.n_states, g.n_transitions, g.targets.tolist(), g.switch.tolist()
    (2, 3, [1, 0, 1], [-1, 0, 1])
    """
    turn = np.asarray(turn, dtype=np.int64).reshape(-1)
    pairs = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    order = np.argsort(pairs[:, 0], kind="stable")
    pairs = pairs[order]
    indptr = np.zeros(len(turn) + 1, dtype=np.int64)
    np.cumsum(np.bincount(pairs[:, 0], minlength=len(turn)), out=indptr[1:])
    return game_from_csr(turn, indptr, pairs[:, 1], np.asarray(final, dtype=bool), np.asarray(initial))
