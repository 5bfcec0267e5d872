"""Whether the agent's model is the adversary: what "identified" means in ``learn``.

Stage: true environment + A2^(0) -> ``Joint``; + a switching function -> ``OverGeneral`` | None.
``learn`` knows the true adversary, so it can say more than "every move seen". The histories the
adversary can produce, followed in its own states and in A2^(0)'s together, reach *joint pairs*
(true state, hypothesis state). A move (u, b) of A2^(0) is *true* when the adversary can take b
at some joint pair (t, u), and *impossible* when at some joint pair (t, u) it cannot although the
environment could. The model is the adversary exactly when it switches on every true move and
no impossible one: then, pair by pair from the starts, it allows the adversary's moves and no
other. A move both true and impossible is one no model of the assumed class and k can get
right. The learner only switches moves on, so a model that allows an impossible move stays
over-general: consistent with all it saw, never identified.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth.arrays import readonly
from gisynth.automata.semiautomaton import Semiautomaton


@dataclass(frozen=True, eq=False)
class Joint:
    """The joint pairs breadth first from the starts, and the moves of A2^(0) they classify.

    ``truth[u, b]``, ``impossible[u, b]``: as in the module docstring (the silent action is
    always true, never impossible); ``witness[u, b]``: the first joint pair where (u, b) is
    impossible (-1 where it never is); ``parent[i]`` and ``via[i]``: the pair that joint pair i
    was first reached from and the action taken (-1 at a start); ``hypothesis_state[i]``: its u.
    """

    truth: np.ndarray
    impossible: np.ndarray
    witness: np.ndarray
    parent: np.ndarray
    via: np.ndarray
    hypothesis_state: np.ndarray


@dataclass(frozen=True)
class OverGeneral:
    """A model that allows ``count`` moves the adversary cannot make; the example is the
    shortest: from ``start``, after ``history`` (actions), the model allows ``move`` at
    hypothesis state ``state`` and the adversary cannot take it there."""

    count: int
    start: str
    history: tuple[str, ...]
    state: str
    move: str

    def describe(self) -> str:
        after = f"after {' '.join(self.history)} " if self.history else ""
        return f"{self.move} {after}from {self.start}"


def joint_histories(env: Semiautomaton, hyp: Semiautomaton, start: np.ndarray) -> Joint:
    """Walk the joint pairs of the true ``env`` and A2^(0) ``hyp`` from ``start`` (``start[t]``:
    the hypothesis state a game starting in true state t begins in)."""
    truth = np.zeros(hyp.next.shape, dtype=bool)
    impossible = np.zeros(hyp.next.shape, dtype=bool)
    witness = np.full(hyp.next.shape, -1, dtype=np.int64)
    pairs = sorted({(int(t), int(start[t])) for t in env.initial})
    index = {pair: i for i, pair in enumerate(pairs)}
    parent, via = [-1] * len(pairs), [-1] * len(pairs)
    moves = [b for b in range(len(env.actions)) if b != env.silent]
    i = 0
    while i < len(pairs):  # breadth first, so that each witness has a shortest history
        t, u = pairs[i]
        for b in moves:
            if hyp.next[u, b] < 0:
                continue
            t2 = int(env.next[t, b])
            if t2 < 0:
                if not impossible[u, b]:
                    impossible[u, b] = True
                    witness[u, b] = i
                continue
            truth[u, b] = True
            pair = (t2, int(hyp.next[u, b]))
            if pair not in index:
                index[pair] = len(pairs)
                pairs.append(pair)
                parent.append(i)
                via.append(b)
        i += 1
    if hyp.silent is not None:
        truth[:, hyp.silent] = True
    return Joint(readonly(truth), readonly(impossible), readonly(witness), readonly(np.array(parent, dtype=np.int64)),
                 readonly(np.array(via, dtype=np.int64)), readonly(np.array([u for _, u in pairs], dtype=np.int64)))


def over_general(joint: Joint, hyp: Semiautomaton, switching: np.ndarray) -> OverGeneral | None:
    """The impossible moves ``switching`` allows, with the shortest example; None if none."""
    allowed = switching & joint.impossible
    count = int(allowed.sum())
    if not count:
        return None
    u, b = min(zip(*np.nonzero(allowed)), key=lambda move: (joint.witness[move], move))
    i = int(joint.witness[u, b])
    history: list[str] = []
    while joint.parent[i] >= 0:
        history.append(hyp.actions[joint.via[i]])
        i = int(joint.parent[i])
    return OverGeneral(count, hyp.states[joint.hypothesis_state[i]], tuple(reversed(history)), hyp.states[u],
                       hyp.actions[b])
