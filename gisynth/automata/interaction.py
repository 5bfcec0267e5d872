"""The interaction functions U1, U2 (Sec. III-A) as vectorised "is this move blocked?" tests.

Stage: spec + both ``Semiautomaton``s -> ``Interaction``. U2(q2, q1) is the set of agent actions
blocked at q1 while the environment is in q2; U1(q1, q2) the environment actions blocked at q2.
Attribute form: a move is blocked when the other player's state blocks a resource it uses.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from gisynth.automata.guards import blocked_when
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.spec.models import Spec


@dataclass(frozen=True, eq=False)
class _Blocking:
    """Blocking of one player's moves by the other's states.

    ``uses[q, a]`` and ``blocks[p]`` are bitsets of resources (rows of uint64 words); a move
    (q, a) is blocked at the other player's state p when they share a bit, or when the explicit
    table lists ``(q, p, a)``.
    """

    uses: np.ndarray        # [n_states, n_actions, words] uint64
    blocks: np.ndarray      # [n_other_states, words] uint64
    table: np.ndarray       # sorted int64 codes (q * n_other + p) * n_actions + a
    n_other: int
    n_actions: int
    guard: Callable[[np.ndarray, np.ndarray, int | np.ndarray], np.ndarray] | None = None  # blocked_when

    @property
    def blocks_anything(self) -> bool:
        """Can any move be blocked at all (else the compiler skips the test)?"""
        return bool(self.uses.shape[-1] or len(self.table) or self.guard is not None)

    def blocked(self, q: np.ndarray, p: np.ndarray, a: int | np.ndarray) -> np.ndarray:
        """For arrays of own states ``q`` and other states ``p``: is action ``a`` (one action, or
        one per element) blocked?"""
        return self.blocked_moves(q, p, a, self.uses[q, a])

    def blocked_moves(self, q: np.ndarray, p: np.ndarray, a: int | np.ndarray, uses: np.ndarray) -> np.ndarray:
        """``blocked`` for moves whose resource rows ``uses`` (``[k, words]``) the caller has."""
        words = uses.shape[1]
        hit: np.ndarray
        if words == 1:  # the common case, one machine word of resources: no reduction over words
            hit = (uses[:, 0] & self.blocks[p, 0]) != 0
        elif words:
            hit = (uses & self.blocks[p]).any(axis=1)
        else:
            hit = np.zeros(len(q), dtype=bool)
        if len(self.table):
            codes = (q.astype(np.int64) * self.n_other + p) * self.n_actions + a
            pos = np.searchsorted(self.table, codes)
            pos[pos == len(self.table)] = 0
            hit |= self.table[pos] == codes
        if self.guard is not None:
            hit |= self.guard(q, p, a)
        return hit


@dataclass(frozen=True, eq=False)
class Interaction:
    agent: _Blocking        # U2: agent moves blocked by environment states
    environment: _Blocking  # U1: environment moves blocked by agent states

    def agent_blocked(self, q1: np.ndarray, q2: np.ndarray, a: int) -> np.ndarray:
        return self.agent.blocked(q1, q2, a)

    def environment_blocked(self, q1: np.ndarray, q2: np.ndarray, b: int) -> np.ndarray:
        return self.environment.blocked(q2, q1, b)


def _bitsets(sets: list[frozenset[str]], resources: dict[str, int], words: int) -> np.ndarray:
    out = np.zeros((len(sets), words), dtype=np.uint64)
    for row, names in enumerate(sets):
        for name in names:
            bit = resources.get(name)
            if bit is not None:
                out[row, bit // 64] |= np.uint64(1) << np.uint64(bit % 64)
    return out


def _blocking(mover: Semiautomaton, other: Semiautomaton, use_resources: bool,
              rows: list[tuple[int, int, int]]) -> _Blocking:
    names = sorted({r for s in mover.uses.values() for r in s} & {r for s in other.blocks for r in s})
    resources = {name: i for i, name in enumerate(names)} if use_resources else {}
    words = (len(resources) + 63) // 64
    uses = np.zeros((mover.n_states, len(mover.actions), words), dtype=np.uint64)
    if words:
        for (q, a), used in mover.uses.items():
            uses[q, a] = _bitsets([used], resources, words)[0]
    blocks = _bitsets(list(other.blocks), resources, words)
    n_actions = len(mover.actions)
    table = np.unique(np.array([(q * other.n_states + p) * n_actions + a for q, p, a in rows], dtype=np.int64))
    return _Blocking(uses, blocks, table, other.n_states, n_actions)


def build_interaction(spec: Spec, agent: Semiautomaton, environment: Semiautomaton) -> Interaction:
    """U1 and U2 from the spec's resources and explicit tables, over the spec's own players (a
    learner's hypothesis is evaluated on them through ``compile_game``'s projection)."""
    a_state = {q: i for i, q in enumerate(agent.states)}
    e_states: dict[str, list[int]] = {}
    for i, name in enumerate(environment.states):
        e_states.setdefault(name, []).append(i)
    a_action = {a: i for i, a in enumerate(agent.actions)}
    e_action = {a: i for i, a in enumerate(environment.actions)}
    inter = spec.interaction
    agent_rows = [(a_state[r.agent], q2, a_action[x])
                  for r in inter.agent_blocked for q2 in e_states.get(r.environment, ()) for x in r.actions]
    env_rows = [(q2, a_state[r.agent], e_action[x])
                for r in inter.environment_blocked for q2 in e_states.get(r.environment, ()) for x in r.actions]
    return Interaction(
        agent=replace(_blocking(agent, environment, inter.resources, agent_rows),
                      guard=blocked_when(spec, "agent", agent, environment)),
        environment=replace(_blocking(environment, agent, inter.resources, env_rows),
                            guard=blocked_when(spec, "environment", environment, agent)),
    )
