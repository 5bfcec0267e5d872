"""The TSL tier learner on random TSL-k languages: from a characteristic sample it finds the true
tier (the symbols that are not free) and the true grammar; on less data its hypothesis stays
consistent with the data, and it says when the data does not identify it."""

from __future__ import annotations

import itertools
import tempfile
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.automata.dfa import DFA, equivalent, is_empty, minimize
from gisynth.automata.slk import LEFT, RIGHT
from gisynth.inference import TierStrictlyLocalLearner
from gisynth.inference.characteristic import window_sample
from gisynth.inference.infer import infer_file
from gisynth.inference.tier_learning import TierLearner, learn_tier, window_sets
from gisynth.inference.tier_local import tsl_automaton
from gisynth.report.grammar import title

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


def part_of_a_characteristic_sample(dfa: DFA, k: int, alphabet, data: st.DataObject) -> list:
    """Some words (any number, repeats allowed) of a characteristic sample of ``L(dfa)``."""
    sample = sorted(characteristic_sample(dfa, k, [tuple(sorted(alphabet))]))
    return data.draw(st.lists(st.sampled_from(sample), max_size=len(sample)))


@settings(max_examples=150, deadline=None)
@given(tsl_languages(), st.data())
def test_on_less_data_the_hypothesis_is_consistent_and_says_so(language, data):
    k, alphabet, tier, grammar = language
    dfa, _ = target(k, alphabet, tier, grammar)
    if is_empty(dfa):
        return
    part = part_of_a_characteristic_sample(dfa, k, alphabet, data)
    gim = TierLearner(k, alphabet)
    for word in part:
        gim.observe(word)
    assert all(gim.accepts(w) for w in part)  # consistent with the data
    got = learned_dfa(gim.tier, gim.grammar.factors, k, alphabet)
    if gim.identified and not equivalent(got, dfa):
        # the data is a characteristic sample of the hypothesis too: positive data cannot tell the
        # two languages apart, and both hold every word seen
        assert all(dfa.accepts(w) and got.accepts(w) for w in part)


def windows_seen_in(dfa: DFA, tier: tuple[str, ...], k: int, longest: int = 5) -> set[tuple[str, ...]]:
    """The (k+1)-factors of the words over ``tier`` of ``L(dfa)`` up to ``longest`` symbols: a
    brute-force part of what a characteristic sample of ``L(dfa)`` on ``tier`` must show."""
    words = (w for n in range(longest + 1) for w in itertools.product(tier, repeat=n))
    return set().union(*(window_sets([w], k, tier)[1] for w in words if dfa.accepts(w)))


@settings(max_examples=100, deadline=None)
@given(tsl_languages(), st.data())
def test_data_that_misses_a_factor_of_the_hypothesis_is_reported_as_not_identifying_it(language, data):
    """The learner's word on the data, checked from outside: if some word of the hypothesis shows
    a (k+1)-factor the data never showed, the data is no characteristic sample of it, and
    ``infer``'s report says the tier is not yet identified."""
    k, alphabet, tier, grammar = language
    dfa, _ = target(k, alphabet, tier, grammar)
    if is_empty(dfa):
        return
    part = part_of_a_characteristic_sample(dfa, k, alphabet, data)
    if not any(part):
        return  # no symbol to learn a tier from: infer refuses it (test_inference_cli)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "part.txt"
        path.write_text("".join((" ".join(w) or "λ") + "\n" for w in part), encoding="utf-8")
        result = infer_file(path, "tsl", k)
    gim = TierLearner(k)
    gim.extend(part)
    assert (result.grammar.tier, result.grammar.factors, result.tier_identified) == (gim.tier, gim.grammar.factors,
                                                                                      gim.identified)
    assert all(gim.accepts(w) for w in part)
    hypothesis = learned_dfa(gim.tier, gim.grammar.factors, k, tuple(sorted({s for w in part for s in w})))
    if windows_seen_in(hypothesis, gim.tier, k) - window_sets(part, k, gim.tier)[1]:
        assert not gim.identified
    assert ("(not yet identified by the data)" in title(result)) == (not gim.identified)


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
