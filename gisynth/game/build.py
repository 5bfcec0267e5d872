"""Build a ``Game`` straight from a list of edges, for games that do not come from a spec
(random games in tests and benchmarks, games read from other tools)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from gisynth.game.compiled import Game, _readonly


def game_from_edges(turn: Sequence[int], edges: Sequence[tuple[int, int, int]], final: Sequence[bool],
                    initial: Sequence[int] = (0,), n_agent_actions: int | None = None) -> Game:
    """A game whose state q is owned by the agent when ``turn[q] == 1``; ``edges`` are
    ``(source, action, target)`` with action ids below ``n_agent_actions`` for the agent's moves.
    States are named by their index; the switch id of an environment edge is its own index."""
    n = len(turn)
    array = np.array(edges, dtype=np.int64).reshape(-1, 3)
    order = np.lexsort((array[:, 1], array[:, 0]))
    array = array[order]
    indptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(array[:, 0], minlength=n), out=indptr[1:])
    n_actions = int(array[:, 1].max(initial=-1)) + 1
    n_agent = n_actions if n_agent_actions is None else n_agent_actions
    components = np.zeros((n, 4), dtype=np.int32)
    components[:, 0] = np.arange(n)
    components[:, 2] = np.asarray(turn, dtype=np.int32)
    is_env_edge = components[array[:, 0], 2] == 0
    switch = np.where(is_env_edge, np.arange(len(array)), -1).astype(np.int32)
    return Game(
        components=_readonly(components),
        indptr=_readonly(indptr),
        targets=_readonly(array[:, 2].astype(np.int32)),
        actions=_readonly(array[:, 1].astype(np.int32)),
        switch=_readonly(switch),
        initial=_readonly(np.asarray(initial, dtype=np.int32)),
        final=_readonly(np.asarray(final, dtype=bool)),
        agent_states=tuple(str(i) for i in range(n)),
        environment_states=("-",),
        task_states=("-",),
        action_names=tuple(str(a) for a in range(max(n_actions, n_agent))),
        n_agent_actions=n_agent,
    )
