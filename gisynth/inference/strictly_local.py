"""Strictly k-local (SL-k) grammars: the k-factors of the boundary-augmented word ``⋊w⋉``.

Stage: inference. Consumes words; produces SL-k grammars and their SL_k-FSAs (via
``gisynth.automata.slk``). Sec. II-A: ``f_k(w)`` is the set of k-factors of ``w`` and
``f_k(w) = {w}`` when ``|w| <= k``; a language is SL_k iff it is ``{w : f_k(⋊w⋉) ⊆ G}`` for a
finite G. We apply ``f_k`` to ``⋊w⋉``, so a word with ``|⋊w⋉| <= k`` (``|w| <= k - 2``) has the
single factor ``⋊w⋉``, shorter than k and holding both boundaries; every longer word has only
k-factors. With k = 3: ``f(λ) = {⋊⋉}``, ``f(a) = {⋊a⋉}``, ``f(ab) = {⋊ab, ab⋉}``.
"""

from __future__ import annotations

from collections.abc import Sequence

from gisynth.automata.dfa import DFA
from gisynth.automata.slk import LEFT, RIGHT, grammar_alphabet, grammar_fsa
from gisynth.inference.learner import (
    Factor,
    StringExtensionLearner,
    check_k,
    check_word,
)


def sl_factors(word: Sequence[str], k: int) -> frozenset[Factor]:
    """``f_k(⋊w⋉)``: the k-factors of ``⋊w⋉``, or ``{⋊w⋉}`` if it is at most k long.

    >>> sorted(sl_factors(("a", "a", "b", "a"), 3))
    [('a', 'a', 'b'), ('a', 'b', 'a'), ('b', 'a', '⋉'), ('⋊', 'a', 'a')]
    >>> sorted(sl_factors((), 3))
    [('⋊', '⋉')]
    """
    k = check_k(k)
    augmented = (LEFT, *check_word(word), RIGHT)
    if len(augmented) <= k:
        return frozenset({augmented})
    return frozenset(augmented[i:i + k] for i in range(len(augmented) - k + 1))


class StrictlyLocalLearner(StringExtensionLearner):
    """``Gim_{f_k}`` for SL-k: the grammar is the set of factors of ``⋊w⋉`` seen so far.

    >>> gim = StrictlyLocalLearner(2)
    >>> gim.observe(("a", "b")), gim.observe(("a", "b")), gim.accepts(("a", "b", "a", "b"))
    (True, False, False)
    """

    family = "sl"

    def factors(self, word: Sequence[str]) -> frozenset[Factor]:
        return sl_factors(word, self.k)

    def automaton(self, alphabet: Sequence[str] | None = None) -> DFA:
        """The SL_k-FSA of the hypothesis: D_k with moves and finality removed."""
        alphabet = grammar_alphabet(self._grammar) if alphabet is None else alphabet
        return grammar_fsa(self._grammar, self.k, alphabet)
