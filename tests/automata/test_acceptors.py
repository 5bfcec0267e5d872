"""The acceptors of SL-k, SP-k and TSL-k against the inference module's factor functions and
the SL_k-FSA of a grammar (the plain references)."""

import itertools

from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.automata.acceptors import Acceptor, allowed, forbids
from gisynth.automata.slk import LEFT, grammar_fsa
from gisynth.inference.strictly_piecewise import sp_factors
from gisynth.inference.tier_local import project

SYMBOLS = ("a", "b", "c")
words = st.lists(st.sampled_from(SYMBOLS), max_size=8).map(tuple)
ks = st.integers(min_value=1, max_value=4)


def completed(acceptor: Acceptor, word: tuple[str, ...]) -> set[tuple[str, ...]]:
    state, seen = acceptor.initial, set()
    for symbol in word:
        state, factors = acceptor.step(state, symbol)
        seen.update(factors)
    return seen


def windows(word: tuple[str, ...], k: int) -> set[tuple[str, ...]]:
    """The factor ending at each symbol of ⋊w: at most k long, starting at ⋊ while it fits."""
    x = (LEFT, *word)
    return {x[max(0, i + 1 - k):i + 1] for i in range(1, len(x))}


@settings(max_examples=150, deadline=None)
@given(words, ks)
def test_sl_moves_complete_the_k_factors_of_the_word(word, k):
    assert completed(Acceptor("sl", k, SYMBOLS), word) == windows(word, k)


@settings(max_examples=150, deadline=None)
@given(words, ks)
def test_sp_moves_complete_the_subsequences_of_the_word(word, k):
    assert completed(Acceptor("sp", k, SYMBOLS), word) == sp_factors(word, k) - {()}


@settings(max_examples=150, deadline=None)
@given(words, ks, st.sets(st.sampled_from(SYMBOLS), min_size=1))
def test_tsl_is_sl_on_the_tier(word, k, tier):
    assert completed(Acceptor("tsl", k, SYMBOLS, frozenset(tier)), word) == windows(project(word, tier), k)


@settings(max_examples=150, deadline=None)
@given(words, st.integers(min_value=2, max_value=3), st.data())
def test_allowed_moves_are_the_moves_of_the_grammars_sl_fsa(word, k, data):
    candidates = [f for f in itertools.product((LEFT, *SYMBOLS), repeat=k) if LEFT not in f[1:]]
    grammar = frozenset(data.draw(st.sets(st.sampled_from(candidates))))
    fsa = grammar_fsa(grammar, k, SYMBOLS)
    acceptor, state, q = Acceptor("sl", k, SYMBOLS), (), 0
    for symbol in word:
        state, factors = acceptor.step(state, symbol)
        q = int(fsa.next[q, SYMBOLS.index(symbol)])
        assert allowed(factors, grammar, k) == (q >= 0)
        if q < 0:
            break


def test_a_short_forbidden_factor_forbids_every_factor_containing_it():
    assert forbids((("a", "b", "a"),), frozenset({("b", "a")}))
    assert not forbids((("a", "b", "c"),), frozenset({("b", "a")}))


def test_state_names_follow_the_papers_figures():
    assert Acceptor("sl", 3, SYMBOLS).name(("a", "d")) == "ad"
    assert Acceptor("sp", 3, SYMBOLS).name((("a",), ("a", "b"))) == "{a, ab}"
