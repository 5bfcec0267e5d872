"""Strictly k-piecewise (SP-k) grammars: the subsequences of length at most k.

Stage: inference. Consumes words; produces SP-k grammars and their natural DFAs.

Definition (Rogers et al. 2010, "On languages piecewise testable in the strict sense"; the
string extension function of Heinz 2010): ``P_{<=k}(w) = {v : v ⊑ w, |v| <= k}``, where
``v ⊑ w`` means v is a (scattered) subsequence of w, and L is SP_k iff
``L = {w : P_{<=k}(w) ⊆ G}`` for a finite G. The empty subsequence λ is included, as in those
papers: it is in ``P_{<=k}(w)`` for every w, so the empty grammar (the learner's first
hypothesis) describes the empty language, and ``{λ}`` describes ``{λ}``. No boundary symbols are
used, since a subsequence says nothing about position. Because ``v ⊑ w`` is transitive, every SP
language is closed under taking subsequences (Rogers et al. 2010 show the converse too).

Some texts use only subsequences of length exactly k; then every word shorter than k is in
every language. We keep ``<= k``, which distinguishes short words and matches the learner of
Heinz (2010).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import numpy as np

from gisynth.automata.dfa import DFA, explore
from gisynth.inference.learner import (
    Factor,
    StringExtensionLearner,
    check_k,
    check_word,
)

MAX_SP_STATES = 100_000


def sp_factors(word: Sequence[str], k: int) -> frozenset[Factor]:
    """``P_{<=k}(w)``: all subsequences of ``word`` of length at most ``k``, λ included.

    >>> sorted(sp_factors(("a", "b", "a"), 2))
    [(), ('a',), ('a', 'a'), ('a', 'b'), ('b',), ('b', 'a')]
    """
    k = check_k(k)
    subsequences: set[Factor] = {()}
    for symbol in check_word(word):
        # every subsequence ending here extends one that ends strictly earlier
        subsequences |= {s + (symbol,) for s in subsequences if len(s) < k}
    return frozenset(subsequences)


def sp_automaton(grammar: Iterable[Factor], k: int, alphabet: Sequence[str] | None = None,
                 max_states: int = MAX_SP_STATES) -> DFA:
    """The natural DFA of an SP-k grammar: a state is ``P_{<=k-1}`` of the prefix read.

    Reading ``a`` from state S creates the subsequences ``s + a`` for ``s`` in S, which are all
    the new subsequences of length ``<= k`` (every subsequence ending with this ``a`` extends one
    of the prefix before it), so the move is kept iff all of them are in G. Every reachable state
    is final iff ``λ ∈ G`` (SP languages are prefix-closed, and λ is the one factor no move
    checks). States are named by their subsequences, e.g. ``{λ, a, b}``.

    Raises ``CompileError`` if more than ``max_states`` states are reachable.
    """
    k = check_k(k)
    g = frozenset(tuple(f) for f in grammar)
    symbols = tuple(sorted({s for f in g for s in f})) if alphabet is None else tuple(alphabet)
    start: frozenset[Factor] = frozenset({()})

    def step(state: frozenset[Factor], a: int) -> frozenset[Factor] | None:
        created = {s + (symbols[a],) for s in state}
        return state | {s for s in created if len(s) <= k - 1} if created <= g else None

    # Ends: the states are subsets of the finite set Sigma^{<=k-1}.
    rows, order = explore(start, len(symbols), step, max_states,
                          f"the SP-{k} automaton has more than {max_states:,} states")
    table = np.array(rows, dtype=np.int32).reshape(len(order), len(symbols))
    final = np.full(len(order), () in g, dtype=bool)
    return DFA(symbols, table, 0, final, tuple(_set_name(s) for s in order))


def _set_name(state: frozenset[Factor]) -> str:
    def name(s: Factor) -> str:
        if not s:
            return "λ"
        return "".join(s) if all(len(x) == 1 for x in s) else " ".join(s)

    return "{" + ", ".join(name(s) for s in sorted(state, key=lambda s: (len(s), s))) + "}"


class StrictlyPiecewiseLearner(StringExtensionLearner):
    """``Gim_f`` for SP-k, with ``f = P_{<=k}``.

    >>> gim = StrictlyPiecewiseLearner(2)
    >>> gim.observe(("a", "b")), gim.accepts(("a",)), gim.accepts(("b", "a"))
    (True, True, False)
    """

    family = "sp"

    def factors(self, word: Sequence[str]) -> frozenset[Factor]:
        return sp_factors(word, self.k)

    def automaton(self, alphabet: Sequence[str] | None = None) -> DFA:
        return sp_automaton(self._grammar, self.k, alphabet)
