"""Tier-based strictly k-local (TSL-k) grammars: SL-k factors of the word's tier projection.

Stage: inference. Consumes words and a tier alphabet T; produces TSL-k grammars and their
natural DFAs. Heinz, Rawal and Tanner (2011), "Tier-based strictly local constraints for
phonology": erase every symbol not in T (the projection ``π_T``), then take the SL-k factors of
``⋊π_T(w)⋉`` with the same short-word rule as SL-k (``gisynth.inference.strictly_local``).
Symbols off the tier are unconstrained: they may occur anywhere, any number of times, including
symbols never observed.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import numpy as np

from gisynth.automata.dfa import DFA
from gisynth.automata.slk import BOUNDARIES, grammar_alphabet, grammar_fsa
from gisynth.errors import SpecError
from gisynth.inference.learner import (
    Factor,
    Grammar,
    StringExtensionLearner,
    check_word,
)
from gisynth.inference.strictly_local import sl_factors


def check_tier(tier: Iterable[str], allow_empty: bool = False) -> tuple[str, ...]:
    """The tier as a sorted tuple; it must hold no boundary symbol, and be non-empty unless
    ``allow_empty`` (a learned tier is empty when every symbol is free)."""
    if isinstance(tier, str):
        raise TypeError(f"a tier is a collection of symbols, not the string {tier!r}")
    symbols = tuple(sorted(set(tier)))
    if not symbols and not allow_empty:
        raise SpecError("the tier of a TSL grammar needs at least one symbol")
    if BOUNDARIES & set(symbols) or not all(isinstance(s, str) and s for s in symbols):
        raise SpecError(f"tier symbols must be non-empty and not boundaries, got {symbols}")
    return symbols


def project(word: Sequence[str], tier: Iterable[str]) -> tuple[str, ...]:
    """``π_T(w)``: the symbols of ``word`` that are on the tier, in order.

    >>> project(("a", "x", "b", "x"), {"a", "b"})
    ('a', 'b')
    """
    on_tier = frozenset(tier)
    return tuple(s for s in check_word(word) if s in on_tier)


def tsl_factors(word: Sequence[str], k: int, tier: Iterable[str]) -> frozenset[Factor]:
    """``f_k(⋊π_T(w)⋉)``.

    >>> sorted(tsl_factors(("s", "o", "s"), 2, {"s"}))
    [('s', 's'), ('s', '⋉'), ('⋊', 's')]
    """
    return sl_factors(project(word, tier), k)


def tsl_automaton(grammar: Iterable[Factor], k: int, tier: Iterable[str],
                  alphabet: Sequence[str] | None = None) -> DFA:
    """The SL_k-FSA of the tier grammar, with a self-loop on every off-tier symbol.

    ``alphabet`` (default: the tier and the grammar's symbols) fixes which off-tier symbols the
    DFA knows; the grammar itself accepts off-tier symbols it has never seen, the DFA cannot.
    """
    tier = check_tier(tier, allow_empty=True)
    g = frozenset(tuple(f) for f in grammar)
    if alphabet is None:
        alphabet = tuple(sorted(set(tier) | set(grammar_alphabet(g))))
    alphabet = tuple(alphabet)
    on_tier = tuple(s for s in alphabet if s in tier)
    off_tier = [j for j, s in enumerate(alphabet) if s not in set(tier)]
    tier_fsa = grammar_fsa(g, k, on_tier)
    column = {s: j for j, s in enumerate(tier_fsa.alphabet)}
    table = np.full((tier_fsa.n_states, len(alphabet)), -1, dtype=np.int32)
    for j, s in enumerate(alphabet):
        if s in column:
            table[:, j] = tier_fsa.next[:, column[s]]
    table[:, off_tier] = np.arange(tier_fsa.n_states, dtype=np.int32)[:, None]
    return DFA(alphabet, table, 0, tier_fsa.final, tier_fsa.state_names)


class TierStrictlyLocalLearner(StringExtensionLearner):
    """``Gim_f`` for TSL-k on a fixed tier, ``f(w) = f_k(⋊π_T(w)⋉)``.

    >>> gim = TierStrictlyLocalLearner(2, {"s", "S"})
    >>> gim.observe(("s", "o", "s")), gim.accepts(("s", "a", "a", "s")), gim.accepts(("s", "S"))
    (True, True, False)
    """

    family = "tsl"

    def __init__(self, k: int, tier: Iterable[str], allow_empty: bool = False) -> None:
        super().__init__(k)
        self._tier = check_tier(tier, allow_empty)

    @property
    def tier(self) -> tuple[str, ...]:
        return self._tier

    @classmethod
    def from_grammar(cls, grammar: Grammar) -> TierStrictlyLocalLearner:
        if grammar.tier is None:
            raise SpecError("a TSL grammar needs a tier")
        learner = cls(grammar.k, grammar.tier, allow_empty=True)
        learner._grammar = set(grammar.factors)
        return learner

    def factors(self, word: Sequence[str]) -> frozenset[Factor]:
        return tsl_factors(word, self.k, self._tier)

    def automaton(self, alphabet: Sequence[str] | None = None) -> DFA:
        return tsl_automaton(self._grammar, self.k, self._tier, alphabet)
