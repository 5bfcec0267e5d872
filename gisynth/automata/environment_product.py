"""The physical environment crossed with a class's acceptor: the adversary's possible histories.

Stage: automata. Consumes the environment's ``Semiautomaton`` (the physical model: states, what
they block, where each action leads) and an ``Acceptor``; produces an ``EnvironmentProduct``, a
``Semiautomaton`` over the same actions whose states are the reachable pairs (physical state,
acceptor state), with the projection onto the physical states and the factors each move
completes. With every move kept it is the learner's A2^(0) (the switching function turns moves
on); with only the moves a grammar allows it is the true adversary. One construction serves
both, so the agent's model and the truth can only differ in which moves are on.

What the adversary's words are over (``reads``): its actions, or the states its moves enter
(a rule about positions). A game starts after the paper's blind first round phi(1) = sigma with
T2(lambda, sigma) = q2, so the acceptor starts in the state after sigma: the state q2 itself
when reading states, the first action entering q2 when reading actions (lambda if none does).
The silent action reads nothing: it is a self-loop of every pair.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from gisynth.arrays import readonly
from gisynth.automata.acceptors import Acceptor, Factor, State
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.errors import CompileError

READS = ("actions", "states")
MAX_PRODUCT_STATES = 2_000_000


@dataclass(frozen=True, eq=False)
class EnvironmentProduct:
    """``environment`` has the pairs as states; ``projection[u]`` is the physical state of pair u,
    ``histories[u]`` its acceptor state. The factors of move (u, b) are
    ``factor_ids[factor_indptr[u * m + b]:factor_indptr[u * m + b + 1]]`` into ``factors``."""

    environment: Semiautomaton
    projection: np.ndarray
    histories: tuple[State, ...]
    factors: tuple[Factor, ...]
    factor_indptr: np.ndarray
    factor_ids: np.ndarray


def move_symbols(env: Semiautomaton, reads: str, symbols: Sequence[str]) -> np.ndarray:
    """``symbol[q, b]``: the index in ``symbols`` that move (q, b) reads, -1 for the silent
    action, an undefined move, or an action outside ``symbols``."""
    index = {s: i for i, s in enumerate(symbols)}
    out = np.full(env.next.shape, -1, dtype=np.int64)
    for q, b in zip(*np.nonzero(env.next >= 0)):
        if b == env.silent:
            continue
        name = env.states[env.next[q, b]] if reads == "states" else env.actions[b]
        out[q, b] = index.get(name, -1)
    return out


def announced(env: Semiautomaton, reads: str, symbols: Sequence[str], q2: int) -> str | None:
    """The symbol of the blind first round that brings the environment into ``q2``."""
    if reads == "states":
        return env.states[q2] if env.states[q2] in symbols else None
    entering = [env.actions[b] for b in range(len(env.actions))
                if b != env.silent and (env.next[:, b] == q2).any() and env.actions[b] in symbols]
    return next((s for s in symbols if s in entering), None)


def environment_product(env: Semiautomaton, acceptor: Acceptor, reads: str,
                        keep: Callable[[tuple[Factor, ...]], bool] | None = None,
                        max_states: int = MAX_PRODUCT_STATES) -> EnvironmentProduct:
    """The reachable pairs (physical state, acceptor state) from the announced starts, with the
    moves ``keep`` allows (all if None), listed as D_k lists its states (then by physical state).

    Raises ``CompileError`` past ``max_states`` pairs.
    """
    symbols = acceptor.symbols
    symbol = move_symbols(env, reads, symbols)
    m = len(env.actions)
    ids: dict[tuple[int, State], int] = {}
    pairs: list[tuple[int, State]] = []
    moves: list[tuple[int, int, int, tuple[Factor, ...]]] = []

    def visit(pair: tuple[int, State]) -> int:
        if pair not in ids:
            if len(pairs) >= max_states:
                raise CompileError(f"the adversary's histories have more than {max_states:,} states "
                                   f"(class {acceptor.language_class}, k = {acceptor.k})", hint="lower k")
            ids[pair] = len(pairs)
            pairs.append(pair)
        return ids[pair]

    starts = []
    for q2 in env.initial:
        sigma = announced(env, reads, symbols, int(q2))
        history = acceptor.initial if sigma is None else acceptor.step(acceptor.initial, sigma)[0]
        starts.append(visit((int(q2), history)))
    cursor = 0
    while cursor < len(pairs):  # breadth first; each pair is expanded once
        q, history = pairs[cursor]
        for b in np.flatnonzero(symbol[q] >= 0).tolist():
            after, factors = acceptor.step(history, symbols[symbol[q, b]])
            if keep is None or keep(factors):
                moves.append((cursor, b, visit((int(env.next[q, b]), after)), factors))
        cursor += 1
    order = sorted(range(len(pairs)), key=lambda i: (acceptor.order(pairs[i][1]), pairs[i][0]))
    rank = np.empty(len(pairs), dtype=np.int64)
    rank[order] = np.arange(len(pairs))
    n = len(pairs)
    table = np.full((n, m), -1, dtype=np.int32)
    if env.silent is not None:
        table[:, env.silent] = np.arange(n, dtype=np.int32)
    factor_index: dict[Factor, int] = {}
    per_move: dict[int, list[int]] = {}
    for u, b, t, factors in moves:
        table[rank[u], b] = rank[t]
        per_move[int(rank[u]) * m + b] = [factor_index.setdefault(f, len(factor_index)) for f in factors]
    counts = np.zeros(n * m, dtype=np.int64)
    for key, fids in per_move.items():
        counts[key] = len(fids)
    indptr = np.zeros(n * m + 1, dtype=np.int64)
    np.cumsum(counts, out=indptr[1:])
    flat = np.zeros(int(indptr[-1]), dtype=np.int64)
    for key, fids in per_move.items():
        flat[indptr[key]:indptr[key + 1]] = fids
    projection = np.array([pairs[i][0] for i in order], dtype=np.int32)
    histories = tuple(pairs[i][1] for i in order)
    names = _pair_names(env, acceptor, projection, histories)
    uses = {(u, b): env.uses[(int(projection[u]), b)] for u in range(n) for b in range(m)
            if (int(projection[u]), b) in env.uses}
    blocks = tuple(env.blocks[q] for q in projection)
    initial = np.unique(rank[starts]).astype(np.int32)
    product = Semiautomaton(names, env.actions, readonly(table), readonly(initial), env.silent, uses, blocks)
    return EnvironmentProduct(product, readonly(projection), histories, tuple(factor_index),
                              readonly(indptr), readonly(flat))


def _pair_names(env: Semiautomaton, acceptor: Acceptor, projection: np.ndarray, histories: tuple[State, ...]) -> tuple[str, ...]:
    """The acceptor state's name when it stands for one physical state (``ad`` in the door game),
    else ``physical/acceptor``."""
    physical: dict[object, set[int]] = {}
    for q, h in zip(projection, histories):
        physical.setdefault(h, set()).add(int(q))
    names = [acceptor.name(h) if len(physical[h]) == 1 else f"{env.states[q]}/{acceptor.name(h)}"
             for q, h in zip(projection, histories)]
    if len(set(names)) != len(names):  # an acceptor name that reads like a pair name: spell out all
        names = [f"{env.states[q]}/{acceptor.name(h)}" for q, h in zip(projection, histories)]
    return tuple(names)
