"""The TSL tier learner on random TSL-k languages: from a characteristic sample it finds the true
tier (the symbols that are not free) and the true grammar; on less data its hypothesis stays
consistent with the data, and it says when the data does not identify it."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.automata.dfa import DFA, equivalent, is_empty, minimize
from gisynth.automata.slk import LEFT, RIGHT
from gisynth.inference import TierStrictlyLocalLearner
from gisynth.inference.characteristic import window_sample
from gisynth.inference.tier_learning import TierLearner, learn_tier
from gisynth.inference.tier_local import tsl_automaton

SIGMA = ("a", "b", "c")


def all_factors(tier: tuple[str, ...], k: int) -> list[tuple[str, ...]]:
    """Every factor an SL-k grammar over ``tier`` may hold: k-windows and short whole words."""
    inner = [(LEFT, *w, RIGHT) for n in range(k - 1) for w in itertools.product(tier, repeat=n)]
    middle = [w for w in itertools.product((LEFT, *tier, RIGHT), repeat=k)
              if LEFT not in w[1:] and RIGHT not in w[:-1] and not (w[0] == LEFT and w[-1] == RIGHT and k > 1)]
    short = [w for w in inner if len(w) <= k]
    return sorted(set(middle) | set(short))


@st.composite
def tsl_languages(draw):
    k = draw(st.integers(1, 3))
    alphabet = SIGMA[:draw(st.integers(2, 3))]
    tier = tuple(sorted(draw(st.sets(st.sampled_from(alphabet), max_size=len(alphabet)))))
    factors = all_factors(tier, k)
    grammar = draw(st.sets(st.sampled_from(factors), min_size=1)) if factors else set()
    return k, alphabet, tier, grammar


def canonical(dfa: DFA) -> tuple[str, ...]:
    """The non-free symbols of ``L(dfa)``: sigma is free iff every state of the minimal DFA loops on it."""
    table = dfa.next
    return tuple(s for j, s in enumerate(dfa.alphabet) if any(table[q, j] != q for q in range(dfa.n_states)))


def characteristic_sample(dfa: DFA, k: int, tiers: list[tuple[str, ...]]) -> set[tuple[str, ...]]:
    """For each tier and m in (k, k+1), a word of L showing each m-factor of ``π_tier(L)``."""
    return window_sample(dfa, (k, k + 1), tiers)


def target(k, alphabet, tier, grammar):
    dfa = minimize(tsl_automaton(grammar, k, tier, alphabet))
    return dfa, canonical(dfa)


def learned_dfa(learned_tier, learned_grammar, k, alphabet):
    return minimize(tsl_automaton(learned_grammar, k, learned_tier, alphabet))


@settings(max_examples=150, deadline=None)
@given(tsl_languages())
def test_a_characteristic_sample_gives_the_true_tier_and_grammar(language):
    k, alphabet, tier, grammar = language
    dfa, true_tier = target(k, alphabet, tier, grammar)
    if is_empty(dfa):
        return
    tiers = [tuple(sorted(set(true_tier) | set(extra))) for n in range(len(alphabet) + 1)
             for extra in itertools.combinations(alphabet, n)]
    sample = characteristic_sample(dfa, k, tiers)
    got_tier, got_grammar, identified = learn_tier(sample, k, alphabet)
    assert got_tier == true_tier
    assert equivalent(learned_dfa(got_tier, got_grammar, k, alphabet), dfa)
    true_grammar = set().union(*(TierStrictlyLocalLearner(k, true_tier, allow_empty=True).factors(w) for w in sample))
    assert got_grammar == true_grammar and identified


@settings(max_examples=150, deadline=None)
@given(tsl_languages(), st.data())
def test_on_less_data_the_hypothesis_is_consistent_and_says_so(language, data):
    k, alphabet, tier, grammar = language
    dfa, true_tier = target(k, alphabet, tier, grammar)
    if is_empty(dfa):
        return
    sample = sorted(characteristic_sample(dfa, k, [tuple(sorted(alphabet))]))
    part = data.draw(st.lists(st.sampled_from(sample), max_size=len(sample)))
    gim = TierLearner(k, alphabet)
    for word in part:
        gim.observe(word)
    assert all(gim.accepts(w) for w in part)  # consistent with the data
    got = learned_dfa(gim.tier, gim.grammar.factors, k, alphabet)
    if gim.identified and not equivalent(got, dfa):
        # the data is a characteristic sample of the hypothesis too: positive data cannot tell the
        # two languages apart, and both hold every word seen
        assert all(dfa.accepts(w) and got.accepts(w) for w in part)


def test_the_paper_style_example_and_what_changes_turn_by_turn():
    gim = TierLearner(2, ("a", "b"))
    assert gim.tier == ("a", "b") and gim.identified  # no data: nothing allowed, nothing to see
    history = []
    for word in ["", "a", "b", "ab", "ba", "bb", "bab", "abb", "bba", "bbb"]:
        history.append((gim.observe(tuple(word)), gim.tier, gim.identified))
    assert history[-1] == (True, ("a",), True)
    assert not history[-2][2]  # before bbb, the tier {a, b} was not identified
    assert gim.grammar.factors == {(LEFT, RIGHT), (LEFT, "a"), ("a", RIGHT)}
    assert not gim.accepts(("b", "a", "b", "a"))


@pytest.mark.parametrize("k", [1, 2, 3])
def test_every_symbol_free_gives_the_empty_tier(k):
    words = [w for n in range(k + 3) for w in itertools.product("ab", repeat=n)]
    assert learn_tier(words, k, "ab")[:1] == ((),)
