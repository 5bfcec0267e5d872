"""TSL-k: SL-k on the tier projection, identification in the limit, and the tier DFA."""

from __future__ import annotations

import itertools

from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.automata.dfa import accepted_words, equivalent, trim
from gisynth.automata.slk import grammar_fsa
from gisynth.inference import (
    PAUSE,
    Grammar,
    TierStrictlyLocalLearner,
    learner_for,
    project,
    sl_factors,
    tsl_automaton,
    tsl_factors,
)

FAST = settings(max_examples=40, deadline=None)
TIER = ("a", "b")
ALPHABET = ("a", "b", "c")  # c is off the tier


def all_words(alphabet, max_length):
    for length in range(max_length + 1):
        yield from itertools.product(alphabet, repeat=length)


@st.composite
def tsl_grammars(draw, max_k: int = 3):
    k = draw(st.integers(1, max_k))
    candidates = sorted(set().union(*(sl_factors(w, k) for w in all_words(TIER, k))))
    chosen = draw(st.lists(st.booleans(), min_size=len(candidates), max_size=len(candidates)))
    return k, frozenset(f for f, keep in zip(candidates, chosen, strict=True) if keep)


def test_projection_and_factors():
    assert project(("a", "c", "c", "b"), TIER) == ("a", "b")
    assert tsl_factors(("c", "c"), 3, TIER) == {("⋊", "⋉")}
    assert tsl_factors(("a", "c", "b"), 2, TIER) == sl_factors(("a", "b"), 2)


def test_off_tier_symbols_are_free_even_unseen_ones():
    gim = TierStrictlyLocalLearner(2, TIER)
    gim.observe(("a", "b"))
    assert gim.accepts(("c", "a", "zzz", "b", "c"))
    assert not gim.accepts(("b", "c", "a"))


@FAST
@given(tsl_grammars(max_k=4))
def test_grammar_and_automaton_membership_agree(target):
    k, grammar = target
    gim = learner_for(Grammar("tsl", k, grammar, TIER))
    fsa = gim.automaton(ALPHABET)
    for word in all_words(ALPHABET, 6):
        assert gim.accepts(word) == fsa.accepts(word), word


@FAST
@given(tsl_grammars(), st.randoms(use_true_random=False))
def test_identification_in_the_limit(target, rng):
    k, g0 = target
    tier_fsa = grammar_fsa(g0, k, TIER)
    tier_words = list(accepted_words(tier_fsa, 2 * trim(tier_fsa).n_states - 1))
    useful = frozenset().union(*(sl_factors(w, k) for w in tier_words))
    sample = [next(w for w in tier_words if f in sl_factors(w, k)) for f in sorted(useful)]
    # the same tier strings with off-tier material spliced in at random places
    def pad(word):
        padded = list(word)
        for _ in range(rng.randint(0, 3)):
            padded.insert(rng.randint(0, len(padded)), "c")
        return tuple(padded)

    presentation = [pad(w) for w in sample] + [PAUSE]
    rng.shuffle(presentation)
    gim = TierStrictlyLocalLearner(k, TIER)
    for word in presentation:
        gim.observe(word)
    assert gim.grammar.factors == useful
    assert equivalent(gim.automaton(ALPHABET), tsl_automaton(g0, k, TIER, ALPHABET))
    assert not any(gim.observe(pad(w)) for w in tier_words)
