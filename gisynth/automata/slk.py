"""The SL_k-FSA D_k for Sigma* and the SL_k-FSA of a strictly k-local grammar (Sec. IV-C).

Stage: automata. Consumes an alphabet, ``k`` and (for a grammar FSA) a set of factors; produces
``SLkSemiautomaton`` (D_k as integer tables) and ``DFA`` objects. The learning session masks the
D_k tables with a learned grammar; ``gisynth.inference`` uses the same tables to draw a grammar.

D_k (the paper, after Heinz's thesis): states ``Q = Pr^{<=k-1}(Sigma*)``, all strings of length at
most ``k-1``; ``T(u, a) = Sf^{=k-1}(ua)`` if ``|ua| >= k-1`` and ``ua`` otherwise; initial state
``lambda``; every state final. After reading ``w`` the state is ``w`` itself while ``|w| < k-1``
and the last ``k-1`` symbols of ``w`` after that.

Factors follow the paper's ``f_k`` on the boundary-augmented string ``⋊w⋉``: the k-factors of
``⋊w⋉`` when ``|⋊w⋉| > k``, and the whole string ``⋊w⋉`` when ``|⋊w⋉| <= k`` (``|w| <= k-2``).
Each move and each ending of D_k therefore *completes* at most one factor:

* from ``u`` with ``|u| = k-1``, reading ``a`` completes ``ua``; ending completes ``u⋉``;
* from ``u`` with ``|u| = k-2``, reading ``a`` completes ``⋊ua``; ending completes ``⋊u⋉``;
* from ``u`` with ``|u| < k-2``, reading ``a`` completes nothing yet; ending completes the short
  whole string ``⋊u⋉``;
* for ``k = 1`` the factor ``⋊`` is completed before the first symbol (``opening``).

The SL_k-FSA of a grammar G removes from D_k each move whose completed factor is not in G and the
finality of each state whose ending factor is not in G; a move that completes nothing is kept iff
``⋊ua`` begins some factor of G (otherwise no word of L(G) starts with ``ua``, as in Fig. SL3).
For ``k = 1``, if ``⋊`` is not in G nothing is kept: L(G) is empty.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from gisynth.arrays import readonly
from gisynth.automata.dfa import DFA
from gisynth.errors import CompileError

LEFT = "⋊"
RIGHT = "⋉"
BOUNDARIES = frozenset({LEFT, RIGHT})
MAX_DK_STATES = 100_000

State = tuple[str, ...]
Factor = tuple[str, ...]



def state_name(state: Sequence[str]) -> str:
    """Display name of a D_k state: ``λ``, the symbols run together if all are one character
    (``ad``, as in the paper's figures), else separated by spaces (``door1 door2``).

    >>> state_name(("a", "d")), state_name(("a1", "d")), state_name(())
    ('ad', 'a1 d', 'λ')
    """
    if not state:
        return "λ"
    return "".join(state) if all(len(s) == 1 for s in state) else " ".join(state)


@dataclass(frozen=True, eq=False)
class SLkSemiautomaton:
    """D_k as dense tables; every array is read-only.

    ``states[q]`` is the tuple of symbols of state ``q`` (ordered by length, then by alphabet
    order; state 0 is ``λ``). ``next[q, a]`` is total. ``completes[q, a]`` indexes ``factors``
    with the factor that move completes, or is -1 when it completes none (a short prefix);
    ``ends[q]`` indexes the factor completed by ending the word at ``q``. ``opening`` is ``⋊``
    for ``k = 1`` (completed before any symbol) and ``None`` otherwise.
    """

    k: int
    alphabet: tuple[str, ...]
    states: tuple[State, ...]
    next: np.ndarray
    factors: tuple[Factor, ...]
    completes: np.ndarray
    ends: np.ndarray
    opening: Factor | None

    @property
    def n_states(self) -> int:
        return len(self.states)

    @property
    def state_names(self) -> tuple[str, ...]:
        return tuple(state_name(s) for s in self.states)

    def state_index(self, state: Sequence[str]) -> int:
        """Index of the state named by its tuple of symbols."""
        return _index_of(tuple(state), self.alphabet, self.k)

    def transition_mask(self, grammar: Iterable[Factor]) -> np.ndarray:
        """``mask[q, a]``: whether the move ``q -a->`` survives in the SL_k-FSA of ``grammar``."""
        g = frozenset(tuple(f) for f in grammar)
        if self.opening is not None and self.opening not in g:
            return np.zeros(self.next.shape, dtype=bool)
        member = np.array([f in g for f in self.factors] + [False], dtype=bool)
        mask: np.ndarray = member[self.completes]  # index -1 picks the trailing False, fixed just below
        openings = {f[: i + 1] for f in g if f and f[0] == LEFT for i in range(len(f))}
        for q in range(self.n_states):
            if len(self.states[q]) < self.k - 2:
                for a, symbol in enumerate(self.alphabet):
                    mask[q, a] = (LEFT, *self.states[q], symbol) in openings
        return mask

    def final_mask(self, grammar: Iterable[Factor]) -> np.ndarray:
        """``final[q]``: whether ``q`` stays final in the SL_k-FSA of ``grammar``."""
        g = frozenset(tuple(f) for f in grammar)
        if self.opening is not None and self.opening not in g:
            return np.zeros(self.n_states, dtype=bool)
        member = np.array([f in g for f in self.factors], dtype=bool)
        accepting: np.ndarray = member[self.ends]
        return accepting

    def as_dfa(self) -> DFA:
        """D_k itself as an FSA: initial ``λ``, all states final; it accepts Sigma*."""
        return DFA(self.alphabet, self.next, 0, np.ones(self.n_states, dtype=bool), self.state_names)


def _index_of(state: State, alphabet: tuple[str, ...], k: int) -> int:
    m = len(alphabet)
    position = {a: i for i, a in enumerate(alphabet)}
    if len(state) > k - 1 or any(s not in position for s in state):
        raise CompileError(f"{state_name(state)!r} is not a state of D_{k} over {alphabet}")
    offset = sum(m**i for i in range(len(state)))
    value = 0
    for s in state:
        value = value * m + position[s]
    return offset + value


def sl_semiautomaton(alphabet: Sequence[str], k: int, max_states: int = MAX_DK_STATES) -> SLkSemiautomaton:
    """Build D_k over ``alphabet`` (the SL_k-FSA for Sigma*).

    Raises ``CompileError`` if ``k < 1``, the alphabet repeats or contains a boundary symbol, or
    D_k would have more than ``max_states`` states (it has ``sum_{i<k} |Sigma|^i``).

    >>> d3 = sl_semiautomaton(("a", "b"), 3)
    >>> d3.state_names
    ('λ', 'a', 'b', 'aa', 'ab', 'ba', 'bb')
    >>> d3.state_names[d3.next[d3.state_index(("a", "b")), 0]]
    'ba'
    """
    alphabet = tuple(alphabet)
    if k < 1:
        raise CompileError(f"k must be at least 1, got {k}")
    if len(set(alphabet)) != len(alphabet):
        raise CompileError(f"alphabet has repeated symbols: {alphabet}")
    if BOUNDARIES & set(alphabet):
        raise CompileError(f"the boundary symbols {LEFT} and {RIGHT} cannot be in the alphabet")
    m = len(alphabet)
    size = sum(m**i for i in range(k))
    if size > max_states:
        raise CompileError(f"D_{k} over {m} symbols would have {size:,} states (limit {max_states:,})")
    states = tuple(s for length in range(k) for s in itertools.product(alphabet, repeat=length))
    factor_index: dict[Factor, int] = {}

    def factor_id(factor: Factor) -> int:
        return factor_index.setdefault(factor, len(factor_index))

    table = np.empty((size, m), dtype=np.int32)
    completes = np.full((size, m), -1, dtype=np.int32)
    ends = np.empty(size, dtype=np.int32)
    for q, u in enumerate(states):
        for a, symbol in enumerate(alphabet):
            ua = (*u, symbol)
            table[q, a] = _index_of(ua[len(ua) - (k - 1):] if len(ua) >= k - 1 else ua, alphabet, k)
            if len(u) == k - 1:
                completes[q, a] = factor_id(ua)
            elif len(u) == k - 2:
                completes[q, a] = factor_id((LEFT, *ua))
        ends[q] = factor_id((*u, RIGHT) if len(u) == k - 1 else (LEFT, *u, RIGHT))
    factors = tuple(factor_index)
    return SLkSemiautomaton(k, alphabet, states, readonly(table), factors, readonly(completes),
                            readonly(ends), (LEFT,) if k == 1 else None)


def grammar_alphabet(grammar: Iterable[Factor]) -> tuple[str, ...]:
    """The symbols a grammar mentions, boundaries excluded, sorted."""
    return tuple(sorted({s for f in grammar for s in f} - BOUNDARIES))


def grammar_fsa(grammar: Iterable[Factor], k: int, alphabet: Sequence[str] | None = None) -> DFA:
    """The SL_k-FSA of ``L(grammar)``: D_k with moves and finality removed (Sec. IV-C).

    The result keeps all of D_k's states and their names (``trim`` it for drawing). ``alphabet``
    defaults to the grammar's own symbols; it must contain them.

    >>> g = {("⋊", "a", "a"), ("⋊", "a", "b"), ("a", "a", "b"), ("a", "a", "a"),
    ...      ("a", "b", "a"), ("b", "a", "⋉")}
    >>> fsa = grammar_fsa(g, 3)
    >>> fsa.accepts(("a", "a", "b", "a")), fsa.accepts(("a", "a", "b", "a", "b", "a"))
    (True, False)
    """
    grammar = frozenset(tuple(f) for f in grammar)
    alphabet = grammar_alphabet(grammar) if alphabet is None else tuple(alphabet)
    missing = set(grammar_alphabet(grammar)) - set(alphabet)
    if missing:
        raise CompileError(f"grammar symbols {sorted(missing)} are not in the alphabet {alphabet}")
    bad = sorted(f for f in grammar if not _is_sl_factor(f, k))
    if bad:
        raise CompileError(f"{[state_name(f) for f in bad[:3]]} are not SL_{k} factors")
    dk = sl_semiautomaton(alphabet, k)
    table = np.where(dk.transition_mask(grammar), dk.next, -1)
    return DFA(dk.alphabet, table, 0, dk.final_mask(grammar), dk.state_names)


def _is_sl_factor(factor: Factor, k: int) -> bool:
    """A k-factor of some ``⋊w⋉``, or a whole ``⋊w⋉`` shorter than k (``⋊`` only first, ``⋉`` only last)."""
    if not 1 <= len(factor) <= k:
        return False
    if len(factor) == 1:
        return k == 1
    if factor[0] == RIGHT or factor[-1] == LEFT or BOUNDARIES & set(factor[1:-1]):
        return False
    return len(factor) == k or (factor[0] == LEFT and factor[-1] == RIGHT)
