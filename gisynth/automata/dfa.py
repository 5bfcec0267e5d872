"""Deterministic finite automata as integer tables: run, determinize, trim, minimize, compare.

Stage: automata. Consumes transition tables built elsewhere (grammar FSAs of ``gisynth.inference``,
semiautomata) and produces canonical minimal DFAs, so that two automata are compared as languages
by comparing arrays, never by sampling words.

A ``DFA`` has integer states ``0 .. n-1``, an ``alphabet`` tuple (column ``a`` of ``next`` reads
``alphabet[a]``), a read-only int32 table ``next[q, a]`` with ``-1`` for an undefined transition
(an implicit rejecting sink), an ``initial`` state and a read-only boolean ``final`` array.
"""

from __future__ import annotations

import sys
from collections import deque
from collections.abc import Callable, Hashable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import TypeVar

import numpy as np

from gisynth.arrays import readonly
from gisynth.errors import CompileError

S = TypeVar("S", bound=Hashable)


@dataclass(frozen=True, eq=False)
class DFA:
    """A deterministic, possibly partial, finite automaton ``<Q, Sigma, T, q0, F>``.

    ``state_names`` is empty or gives one display name per state (kept by ``trim``, dropped by
    ``minimize``, whose states are classes of states). Construction copies and freezes the arrays
    and raises ``CompileError`` if the tables do not fit together.
    """

    alphabet: tuple[str, ...]
    next: np.ndarray
    initial: int
    final: np.ndarray
    state_names: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        alphabet = tuple(self.alphabet)
        final = np.array(self.final, dtype=bool, copy=True).reshape(-1)
        table = np.array(self.next, dtype=np.int32, copy=True)
        # An empty alphabet gives a table with no columns, whose row count only ``final`` knows.
        table = table.reshape(final.shape[0] if table.size == 0 else -1, len(alphabet))
        n = final.shape[0]
        if len(set(alphabet)) != len(alphabet):
            raise CompileError(f"DFA alphabet has repeated symbols: {alphabet}")
        if table.shape[0] != n:
            raise CompileError(f"DFA table has {table.shape[0]} rows but {n} final flags")
        if n == 0:
            raise CompileError("a DFA needs at least one state (its initial state)")
        if table.size and (table.min() < -1 or table.max() >= n):
            raise CompileError(f"DFA table refers to a state outside 0..{n - 1}")
        if not 0 <= int(self.initial) < n:
            raise CompileError(f"DFA initial state {self.initial} is outside 0..{n - 1}")
        if self.state_names and len(self.state_names) != n:
            raise CompileError(f"DFA has {n} states but {len(self.state_names)} state names")
        object.__setattr__(self, "alphabet", alphabet)
        object.__setattr__(self, "next", readonly(table))
        object.__setattr__(self, "final", readonly(final))
        object.__setattr__(self, "initial", int(self.initial))
        object.__setattr__(self, "state_names", tuple(str(s) for s in self.state_names))

    @property
    def n_states(self) -> int:
        return int(self.final.shape[0])

    def name(self, q: int) -> str:
        """Display name of state ``q``: its given name, else its number."""
        return self.state_names[q] if self.state_names else str(q)

    def run(self, word: Sequence[str]) -> int:
        """State reached from the initial state by ``word``, or -1 if some step is undefined."""
        index = {a: i for i, a in enumerate(self.alphabet)}
        q = self.initial
        for symbol in word:
            a = index.get(symbol)
            if a is None:
                return -1
            q = int(self.next[q, a])
            if q < 0:
                return -1
        return q

    def accepts(self, word: Sequence[str]) -> bool:
        """Whether ``word`` (a sequence of symbols) is in the language; unknown symbols reject."""
        q = self.run(word)
        return q >= 0 and bool(self.final[q])


def explore(start: S, n_symbols: int, step: Callable[[S, int], S | None], max_states: int,
            too_many: str) -> tuple[list[list[int]], list[S]]:
    """The rows of a transition table over the states reachable from ``start``, numbered breadth
    first in symbol order (``step`` gives a state's successor on a symbol, None for no move: -1),
    and the states in that order. Past ``max_states`` states, a ``CompileError`` saying ``too_many``.

    >>> explore(0, 1, lambda q, a: (q + 1) % 3, 10, "")
    ([[1], [2], [0]], [0, 1, 2])
    """
    index = {start: 0}
    order = [start]
    rows: list[list[int]] = []
    for state in order:  # grows while it is read; ends when no new state is found
        row = []
        for a in range(n_symbols):
            target = step(state, a)
            if target is None:
                row.append(-1)
                continue
            if target not in index:
                if len(order) >= max_states:
                    raise CompileError(too_many)
                index[target] = len(order)
                order.append(target)
            row.append(index[target])
        rows.append(row)
    return rows, order


def determinize(alphabet: Sequence[str], next_table: np.ndarray, initial_states: Iterable[int],
                final: np.ndarray | None = None, max_states: int | None = None) -> DFA:
    """Subset construction for a deterministic table started from a *set* of initial states.

    A semiautomaton with several initial states reads the union of the languages of its initial
    states; the reachable subsets ``T(I, w)`` are the states of an equivalent DFA. ``final``
    defaults to all states (a semiautomaton's language is the set of words it can read).
    ``max_states`` bounds the subsets built (there can be 2**n): past it, a ``CompileError``.

    >>> determinize(("a",), np.array([[1], [-1]]), [0, 1]).accepts(("a", "a"))
    False
    """
    table = np.asarray(next_table, dtype=np.int64)
    n = table.shape[0]
    finals = np.ones(n, dtype=bool) if final is None else np.asarray(final, dtype=bool)
    start = frozenset(int(q) for q in initial_states)
    if any(not 0 <= q < n for q in start):
        raise CompileError(f"initial states {sorted(start)} are not all within 0..{n - 1}")

    def image(subset: frozenset[int], a: int) -> frozenset[int] | None:
        return frozenset(int(r) for r in table[sorted(subset), a] if r >= 0) or None

    limit = sys.maxsize if max_states is None else max_states  # ends anyway: there are at most 2**n subsets
    rows, order = explore(start, table.shape[1], image, limit, f"the subset construction passed {limit:,} states")
    is_final = [bool(s) and bool(finals[sorted(s)].any()) for s in order]
    return DFA(tuple(alphabet), np.array(rows, dtype=np.int32).reshape(len(order), table.shape[1]), 0,
               np.array(is_final, dtype=bool))


def reachable_states(table: np.ndarray, initial: Sequence[int] | np.ndarray) -> np.ndarray:
    """States reachable from ``initial`` in a transition table (``-1`` = undefined), for any
    table of this layout (DFAs, semiautomata, task automata).

    >>> reachable_states(np.array([[1], [1], [0]]), [0]).tolist()
    [True, True, False]
    """
    seen = np.zeros(table.shape[0], dtype=bool)
    frontier = np.unique(np.asarray(initial, dtype=np.int64))
    seen[frontier] = True
    while frontier.size:  # every round marks at least one new state, so at most n rounds
        successors = table[frontier].reshape(-1)
        successors = np.unique(successors[successors >= 0])
        frontier = successors[~seen[successors]]
        seen[frontier] = True
    return seen


def reachable(dfa: DFA) -> np.ndarray:
    """Boolean mask of the states reachable from the initial state."""
    return reachable_states(dfa.next, [dfa.initial])


def coreachable(dfa: DFA) -> np.ndarray:
    """Boolean mask of the states from which some final state is reachable."""
    alive = dfa.final.copy()
    defined = dfa.next >= 0
    while True:  # grows monotonically, so at most n rounds
        succ_alive = np.zeros_like(defined)
        succ_alive[defined] = alive[dfa.next[defined]]
        grown = alive | succ_alive.any(axis=1)
        if np.array_equal(grown, alive):
            return alive
        alive = grown


def levels(dfa: DFA) -> np.ndarray:
    """Level ``gamma(q)`` of each state: the length of a shortest word reaching it, -1 if none."""
    level = np.full(dfa.n_states, -1, dtype=np.int64)
    level[dfa.initial] = 0
    queue = deque([dfa.initial])
    while queue:
        q = queue.popleft()
        for r in dfa.next[q]:
            if r >= 0 and level[r] < 0:
                level[r] = level[q] + 1
                queue.append(int(r))
    return level


def _restrict(dfa: DFA, keep: np.ndarray, names: bool) -> DFA:
    old = np.flatnonzero(keep)
    new_of_old = np.full(dfa.n_states, -1, dtype=np.int32)
    new_of_old[old] = np.arange(old.size, dtype=np.int32)
    table = dfa.next[old]
    table = np.where(table >= 0, new_of_old[np.maximum(table, 0)], -1)
    state_names = tuple(dfa.state_names[q] for q in old) if names and dfa.state_names else ()
    return DFA(dfa.alphabet, table, int(new_of_old[dfa.initial]), dfa.final[old], state_names)


def trim(dfa: DFA) -> DFA:
    """Keep the useful states (reachable and co-reachable), in their original order.

    An empty language has no useful state; its trim form is one non-final state without
    transitions, so every DFA keeps an initial state. State names are kept.
    """
    keep = reachable(dfa) & coreachable(dfa)
    if not keep[dfa.initial]:
        name = (dfa.name(dfa.initial),) if dfa.state_names else ()
        return DFA(dfa.alphabet, np.full((1, len(dfa.alphabet)), -1), 0, np.zeros(1, dtype=bool), name)
    return _restrict(dfa, keep, names=True)


def _bfs_order(table: np.ndarray, initial: int) -> np.ndarray:
    """Number states in breadth-first order from ``initial``, symbols in alphabet order."""
    order = np.full(table.shape[0], -1, dtype=np.int32)
    order[initial] = 0
    queue = deque([initial])
    count = 1
    while queue:
        q = queue.popleft()
        for r in table[q]:
            if r >= 0 and order[r] < 0:
                order[r] = count
                count += 1
                queue.append(int(r))
    return order


def minimize(dfa: DFA) -> DFA:
    """The canonical DFA of ``L(dfa)``: trim, merge equivalent states, renumber canonically.

    Moore's partition refinement: start from {final, non-final} and split classes by the tuple of
    successor classes (an undefined move is its own class, which is sound because a trim DFA has
    no dead state left to be equivalent to it) until the number of classes stops growing. States
    are then numbered breadth-first from the initial state, so two DFAs with the same language
    and alphabet yield identical arrays.
    """
    t = trim(dfa)
    n = t.n_states
    classes = t.final.astype(np.int64)
    count = len(np.unique(classes))
    while True:  # each round splits at least one class or stops; at most n rounds
        succ = np.where(t.next >= 0, classes[np.maximum(t.next, 0)], -1)
        signature = np.column_stack([classes, succ])
        _, inverse = np.unique(signature, axis=0, return_inverse=True)
        inverse = inverse.reshape(-1)
        new_count = int(inverse.max()) + 1 if n else 0
        classes = inverse
        if new_count == count:
            break
        count = new_count
    _, representative = np.unique(classes, return_index=True)  # first state of each class
    quotient = t.next[representative]
    quotient = np.where(quotient >= 0, classes[np.maximum(quotient, 0)], -1)
    order = _bfs_order(quotient, int(classes[t.initial]))
    table = np.empty_like(quotient)
    table[order] = np.where(quotient >= 0, order[np.maximum(quotient, 0)], -1)
    final = np.empty(count, dtype=bool)
    final[order] = t.final[representative]
    return DFA(t.alphabet, table, 0, final)


def with_alphabet(dfa: DFA, alphabet: Sequence[str]) -> DFA:
    """The same language over ``alphabet``: columns reordered, new symbols undefined everywhere.

    Raises ``CompileError`` if a symbol with some defined transition would be dropped.
    """
    alphabet = tuple(alphabet)
    old = {a: i for i, a in enumerate(dfa.alphabet)}
    dropped = [a for a, i in old.items() if a not in set(alphabet) and (dfa.next[:, i] >= 0).any()]
    if dropped:
        raise CompileError(f"cannot drop symbols {dropped} that label transitions")
    table = np.full((dfa.n_states, len(alphabet)), -1, dtype=np.int32)
    for j, a in enumerate(alphabet):
        if a in old:
            table[:, j] = dfa.next[:, old[a]]
    return DFA(alphabet, table, dfa.initial, dfa.final, dfa.state_names)


def equivalent(first: DFA, second: DFA) -> bool:
    """Whether two DFAs accept the same language, by comparing canonical minimal DFAs.

    Both are first put on the sorted union of their alphabets, so a symbol that one automaton
    lists but never uses does not make the languages differ.

    >>> a = DFA(("a",), [[0]], 0, [True])
    >>> equivalent(a, DFA(("a", "b"), [[1, -1], [0, -1]], 0, [True, True]))
    True
    """
    alphabet = tuple(sorted(set(first.alphabet) | set(second.alphabet)))
    one = minimize(with_alphabet(first, alphabet))
    two = minimize(with_alphabet(second, alphabet))
    return (one.n_states == two.n_states and np.array_equal(one.next, two.next)
            and np.array_equal(one.final, two.final))


def is_empty(dfa: DFA) -> bool:
    """Whether the language is empty (no final state is reachable)."""
    return not bool((reachable(dfa) & dfa.final).any())


def accepted_words(dfa: DFA, max_length: int) -> Iterator[tuple[str, ...]]:
    """Accepted words of length at most ``max_length``, by length, then in alphabet order.

    Only prefixes that can still reach a final state are extended, so the cost is proportional
    to the number of such prefixes, not to ``|Sigma| ** max_length``.
    """
    alive = coreachable(dfa)
    layer: list[tuple[tuple[str, ...], int]] = [((), dfa.initial)] if alive[dfa.initial] else []
    for length in range(max_length + 1):
        for word, q in layer:
            if dfa.final[q]:
                yield word
        if length == max_length:
            return
        layer = [(word + (a,), int(r)) for word, q in layer
                 for a, r in zip(dfa.alphabet, dfa.next[q], strict=True) if r >= 0 and alive[r]]
