"""SL-k: the factor function, identification in the limit, and grammar vs SL_k-FSA membership."""

from __future__ import annotations

import itertools

from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.automata.dfa import DFA, accepted_words, equivalent, trim
from gisynth.automata.slk import grammar_fsa
from gisynth.inference import (
    PAUSE,
    Grammar,
    StrictlyLocalLearner,
    learn,
    learner_for,
    sl_factors,
)

FAST = settings(max_examples=40, deadline=None)
ALPHABET = ("a", "b")


def all_words(alphabet, max_length):
    for length in range(max_length + 1):
        yield from itertools.product(alphabet, repeat=length)


def sl_candidates(k: int, alphabet=ALPHABET) -> list[tuple[str, ...]]:
    """Every factor some ⋊w⋉ can have: those of the words of length <= k cover all shapes."""
    return sorted(set().union(*(sl_factors(w, k) for w in all_words(alphabet, k))))


@st.composite
def sl_grammars(draw, max_k: int = 3):
    k = draw(st.integers(1, max_k))
    candidates = sl_candidates(k)
    chosen = draw(st.lists(st.booleans(), min_size=len(candidates), max_size=len(candidates)))
    return k, frozenset(f for f, keep in zip(candidates, chosen, strict=True) if keep)


def useful_words(fsa: DFA) -> list[tuple[str, ...]]:
    """Words of L up to a length that covers every factor some word of L uses.

    A factor is a move or an ending of the trim SL_k-FSA (n states); a shortest accepting word
    through a given move has at most (n - 1) + 1 + (n - 1) symbols.
    """
    n = trim(fsa).n_states
    return list(accepted_words(fsa, 2 * n - 1))


def test_paper_factor_sets():
    assert sl_factors(tuple("aaba"), 3) == {tuple(f) for f in ("⋊aa", "aab", "aba", "ba⋉")}
    assert sl_factors(tuple("aababa"), 3) == {tuple(f) for f in ("⋊aa", "aab", "aba", "bab", "ba⋉")}


def test_short_words_are_their_own_factor():
    assert sl_factors((), 3) == {("⋊", "⋉")}
    assert sl_factors(("a",), 3) == {("⋊", "a", "⋉")}  # |⋊a⋉| = k: both a 3-factor and the whole
    assert sl_factors(("a",), 4) == {("⋊", "a", "⋉")}
    assert sl_factors(("a", "b"), 4) == {("⋊", "a", "b", "⋉")}
    assert sl_factors(("a", "b"), 1) == {("⋊",), ("a",), ("b",), ("⋉",)}


def test_paper_membership():
    gim = learner_for(Grammar("sl", 3, frozenset(tuple(f) for f in ("⋊aa", "⋊ab", "aab", "aaa", "aba", "ba⋉"))))
    assert gim.accepts(tuple("aaba")) and not gim.accepts(tuple("aababa"))


@FAST
@given(sl_grammars(max_k=4), st.sampled_from([ALPHABET, ("a", "b", "c")]))
def test_grammar_and_fsa_membership_agree(target, alphabet):
    k, grammar = target
    gim = learner_for(Grammar("sl", k, grammar))
    fsa = gim.automaton(alphabet)
    for word in all_words(alphabet, 6):
        assert gim.accepts(word) == fsa.accepts(word), word


@FAST
@given(sl_grammars(), st.randoms(use_true_random=False))
def test_identification_in_the_limit(target, rng):
    k, g0 = target
    fsa = grammar_fsa(g0, k, ALPHABET)
    words = useful_words(fsa)
    useful = frozenset().union(*(sl_factors(w, k) for w in words))  # f_k(L), the canonical grammar
    assert useful <= g0
    # a characteristic sample: one shortest word for each factor of f_k(L)
    sample = [next(w for w in words if f in sl_factors(w, k)) for f in sorted(useful)]
    presentation = sample + [PAUSE] * 3 + sample[: len(sample) // 2]
    rng.shuffle(presentation)
    gim = StrictlyLocalLearner(k)
    for word in presentation:
        gim.observe(word)
    assert gim.grammar.factors == useful
    assert equivalent(gim.automaton(ALPHABET), fsa)  # L(f_k(L)) = L
    # more words of L change nothing
    rest = [w for w in words if w not in sample]
    rng.shuffle(rest)
    assert not any(gim.observe(w) for w in rest)
    assert gim.grammar.factors == useful


def test_learning_the_paper_language_from_a_small_sample():
    grammar = learn(StrictlyLocalLearner, [tuple("aba"), tuple("aaba"), tuple("aaaba")], k=3)
    target = grammar_fsa({tuple(f) for f in ("⋊aa", "⋊ab", "aab", "aaa", "aba", "ba⋉")}, 3)
    assert grammar.factors == {tuple(f) for f in ("⋊ab", "⋊aa", "aab", "aaa", "aba", "ba⋉")}
    assert equivalent(StrictlyLocalLearner.from_grammar(grammar).automaton(), target)
