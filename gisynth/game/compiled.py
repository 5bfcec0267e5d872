"""The compiled game automaton G = P x A_s as read-only integer arrays (CSR), names in tables.

Stage: produced by ``game.product``, consumed by ``solve`` and ``learn``. A state id indexes
``components[q] = (agent state, environment state, turn, task state)``, held packed (a key and
the turn byte, ``game.packed``) and decoded for the rows asked for; ``turn`` is the paper's c:
1 = the agent (player 1) moves, 0 = the environment (player 2). Edge e goes from
``source[e]`` to ``targets[e]`` labelled ``actions[e]`` (agent actions first, then the
environment's); ``switch[e]`` is the environment pair ``q2 * |Sigma2| + b`` of an environment
edge (-1 for the agent's), so a switching function over A2 is one boolean array (eq. extendsw).
It follows from the source's environment component and the action, so it is derived when asked
for rather than stored.

Memory is the arrays alone: 2 to 9 bytes per state (the components' key, in the narrowest
integer type holding ``|Q1| |Q2| |Qs|``: 4 below 2^31, and the turn byte) + 4
(indptr, int32 below 2^31 edges, else 8) + 1 (final; 1 more for ``lost`` once a solver asks, only
when the task has ``avoid``), 5 bytes per edge (targets, and actions in
the narrowest integer type the action count allows: int8 up to 128 actions), 4 more per edge
once ``switch`` is asked for, and, once a solver asks, 4 per edge (+ 4 per state) for the
predecessor lists the attractor walks, or 8 per edge for ``source`` and the reverse CSR of edge
ids that masked solves and the re-solve read (int32 while the sizes fit in 2^31).

The hot loops over these arrays can run as numba kernels (``game.kernels``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from gisynth.arrays import readonly
from gisynth.game.kernels import group_by, predecessor_lists
from gisynth.game.packed import PackedStates

AGENT, ENVIRONMENT = 1, 0



@dataclass(frozen=True, eq=False)
class Game:
    """A turn-based reachability game; see the module docstring for the layout."""

    components: PackedStates  # [n, 4] agent, environment, turn, task, decoded as indexed
    indptr: np.ndarray       # [n + 1] int32 (int64 from 2^31 edges on)
    targets: np.ndarray      # [m] int32
    actions: np.ndarray      # [m] int8, int16 or int32 (arrays.narrowest_int of the action count)
    initial: np.ndarray      # Q0, int32 state ids
    final: np.ndarray        # F, [n] bool
    agent_states: tuple[str, ...]
    environment_states: tuple[str, ...]
    task_states: tuple[str, ...]
    action_names: tuple[str, ...]
    n_agent_actions: int
    task_lost: np.ndarray | None = None  # [n_task] bool: entered, the play is lost (avoid's "violated")

    @property
    def n_states(self) -> int:
        return len(self.components)

    @property
    def n_transitions(self) -> int:
        return len(self.targets)

    @property
    def n_environment_actions(self) -> int:
        return len(self.action_names) - self.n_agent_actions

    @property
    def turn(self) -> np.ndarray:
        """[n] int8: 1 where the agent moves, 0 where the environment does."""
        return self.components.turn

    @cached_property
    def lost(self) -> np.ndarray | None:
        """[n] bool: the states whose task state is lost whatever follows (``task_lost``), so that
        no dead-end rule wins them; None when there are none (no array is made)."""
        if self.task_lost is None or not self.task_lost.any():
            return None
        return readonly(self.components.lookup(self.task_lost, 3))

    @cached_property
    def max_degree(self) -> int:
        """The largest number of edges leaving one state."""
        return int(np.diff(self.indptr).max(initial=0))

    @cached_property
    def switch(self) -> np.ndarray:
        """[m] int32: the pair ``q2 * |Sigma2| + b`` of each environment edge, -1 for the agent's."""
        m1, m2 = self.n_agent_actions, self.n_environment_actions
        wide = np.int32 if (len(self.environment_states) + 1) * max(m2, 1) < 2**31 else np.int64
        pair = np.repeat(self.components.column(1).astype(wide), np.diff(self.indptr))
        pair *= m2
        pair += self.actions
        pair -= m1
        pair[self.actions < m1] = -1
        return readonly(pair.astype(np.int32, copy=False))

    @cached_property
    def source(self) -> np.ndarray:
        """The source state of every edge."""
        return readonly(np.repeat(np.arange(self.n_states, dtype=np.int32), np.diff(self.indptr)))

    @cached_property
    def reverse(self) -> tuple[np.ndarray, np.ndarray]:
        """Reverse CSR: (rindptr, edge ids stably sorted by target) for backward propagation."""
        rindptr, order = group_by(self.targets, self.n_states)
        return readonly(rindptr), readonly(order)

    @cached_property
    def predecessors(self) -> tuple[np.ndarray, np.ndarray]:
        """Reverse CSR of states: (rindptr, the source of every edge into each state, in edge
        order; a state appears once per parallel edge), what an unmasked attractor walks."""
        rindptr, preds = predecessor_lists(self.indptr, self.targets)
        return readonly(rindptr), readonly(preds)

    def drop_reverse(self) -> None:
        """Free the cached reverse structures (``predecessors``, ``reverse``, ``source``): a
        solver that needs them again rebuilds them. The attractor drops them before it writes
        the ranks when asked (``keep_reverse=False``, as ``solve_spec`` does), so that neither the
        ranks nor the report are held on top of them."""
        for name in ("predecessors", "reverse", "source"):
            self.__dict__.pop(name, None)

    def edges(self, q: int) -> range:
        """The edge ids leaving state ``q``."""
        return range(int(self.indptr[q]), int(self.indptr[q + 1]))

    def edge_labelled(self, q: int, action: int) -> int:
        """The edge leaving ``q`` labelled ``action`` (-1 if none)."""
        lo, hi = int(self.indptr[q]), int(self.indptr[q + 1])
        hits = np.flatnonzero(self.actions[lo:hi] == action)
        return lo + int(hits[0]) if len(hits) else -1

    def describe(self, q: int) -> dict[str, str | int]:
        """A state's components by name, for reports."""
        a, e, c, s = (int(x) for x in self.components[q])
        return {"agent": self.agent_states[a], "environment": self.environment_states[e],
                "turn": c, "task": self.task_states[s]}

    def label(self, q: int) -> str:
        """A one-line name such as ``(1, ad, 1, 14)``."""
        d = self.describe(q)
        return f"({d['agent']}, {d['environment']}, {d['turn']}, {d['task']})"

    def switch_mask(self, switched_on: np.ndarray) -> np.ndarray:
        """Edge mask of eq. (extendsw): agent edges always, environment edges where sw(q2, b) = 1."""
        mask = np.ones(self.n_transitions, dtype=bool)
        env = self.switch >= 0
        mask[env] = switched_on.reshape(-1)[self.switch[env]]
        return mask
