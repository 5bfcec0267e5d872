"""SP-k: subsequences of length <= k, identification in the limit, and the natural DFA."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.automata.dfa import equivalent
from gisynth.errors import CompileError
from gisynth.inference import (
    PAUSE,
    Grammar,
    StrictlyPiecewiseLearner,
    learner_for,
    sp_automaton,
    sp_factors,
)

FAST = settings(max_examples=40, deadline=None)
ALPHABET = ("a", "b", "c")


def all_words(alphabet, max_length):
    for length in range(max_length + 1):
        yield from itertools.product(alphabet, repeat=length)


def subsequences_by_positions(word, k):
    """The definition: pick at most k positions of ``word`` in increasing order."""
    return {tuple(word[i] for i in chosen) for r in range(k + 1) for chosen in itertools.combinations(range(len(word)), r)}


@st.composite
def sp_grammars(draw, max_k: int = 3):
    k = draw(st.integers(1, max_k))
    candidates = list(all_words(ALPHABET[:2], k))
    chosen = draw(st.lists(st.booleans(), min_size=len(candidates), max_size=len(candidates)))
    return k, frozenset(f for f, keep in zip(candidates, chosen, strict=True) if keep)


@given(st.lists(st.sampled_from(ALPHABET), max_size=7), st.integers(1, 4))
@FAST
def test_factors_are_the_subsequences_of_length_at_most_k(word, k):
    assert sp_factors(word, k) == subsequences_by_positions(word, k)


def test_the_empty_subsequence_is_a_factor():
    assert sp_factors((), 2) == {()}
    gim = StrictlyPiecewiseLearner(2)
    assert not gim.accepts(())  # the empty grammar has the empty language
    gim.observe(())
    assert gim.accepts(()) and not gim.accepts(("a",))


def test_long_distance_constraint():
    gim = StrictlyPiecewiseLearner(2)
    for word in [("s", "o", "s"), ("S", "o", "S"), ("o", "s")]:
        gim.observe(word)
    assert gim.accepts(("s", "o", "s", "s"))
    assert not gim.accepts(("s", "o", "o"))  # oo was never seen
    assert not gim.accepts(("s", "o", "S"))  # nor sS, however far apart


@FAST
@given(sp_grammars())
def test_grammar_and_automaton_membership_agree(target):
    k, grammar = target
    gim = learner_for(Grammar("sp", k, grammar))
    fsa = gim.automaton(ALPHABET)
    for word in all_words(ALPHABET, 5):
        assert gim.accepts(word) == fsa.accepts(word), word


@FAST
@given(sp_grammars(), st.randoms(use_true_random=False))
def test_identification_in_the_limit(target, rng):
    k, g0 = target
    accepts = learner_for(Grammar("sp", k, g0))
    # SP languages are subsequence-closed, so f(L) = L ∩ Sigma^{<=k}: a characteristic sample
    sample = [w for w in all_words(ALPHABET[:2], k) if accepts.accepts(w)]
    longer = [w for w in all_words(ALPHABET[:2], k + 3) if len(w) > k and accepts.accepts(w)]
    presentation = sample + [PAUSE, PAUSE] + sample[::2]
    rng.shuffle(presentation)
    gim = StrictlyPiecewiseLearner(k)
    for word in presentation:
        gim.observe(word)
    assert gim.grammar.factors == frozenset(sample)
    assert equivalent(gim.automaton(ALPHABET[:2]), sp_automaton(g0, k, ALPHABET[:2]))
    rng.shuffle(longer)
    assert not any(gim.observe(w) for w in longer)


def test_automaton_states_are_named_by_their_subsequences():
    fsa = sp_automaton({(), ("a",), ("b",), ("a", "a"), ("a", "b"), ("b", "b")}, 2)
    assert fsa.state_names == ("{λ}", "{λ, a}", "{λ, b}", "{λ, a, b}")
    assert fsa.accepts(("a", "a", "b", "b")) and not fsa.accepts(("b", "a"))
    assert not fsa.accepts(("a", "b", "a"))


def test_automaton_size_limit():
    grammar = sp_factors(tuple("abcdefgh"), 3)
    with pytest.raises(CompileError, match="more than 10 states"):
        sp_automaton(grammar, 3, max_states=10)
