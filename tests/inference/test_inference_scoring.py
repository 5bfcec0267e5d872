"""Bulk scoring agrees with ``Grammar.accepts`` word by word, for every class and k."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.inference import (
    StrictlyLocalLearner,
    StrictlyPiecewiseLearner,
    TierStrictlyLocalLearner,
    learn,
)
from gisynth.inference.scoring import rejecting_factor, score

words = st.lists(st.sampled_from("abc"), max_size=7).map(tuple)
tests = st.lists(st.lists(st.sampled_from("abcd"), max_size=9).map(tuple), max_size=30)


@settings(max_examples=120, deadline=None)
@given(st.sampled_from(["sl", "sp", "tsl"]), st.integers(1, 4), st.lists(words, max_size=8),
       st.sets(st.sampled_from("abcd"), min_size=1), tests)
def test_bulk_scores_equal_word_by_word_membership(family, k, train, tier, test_words):
    factories = {"sl": lambda: StrictlyLocalLearner(k), "sp": lambda: StrictlyPiecewiseLearner(k),
                 "tsl": lambda: TierStrictlyLocalLearner(k, tier)}
    grammar = learn(factories[family], train)
    alphabet = sorted({s for w in train for s in w})
    accepted = score(grammar, alphabet, test_words)
    assert accepted.tolist() == [grammar.accepts(w) for w in test_words]
    assert not accepted.flags.writeable
    for word, verdict in zip(test_words, accepted):
        if not verdict:
            assert rejecting_factor(grammar, word) not in grammar


def test_windows_too_wide_for_63_bits_are_decided_word_by_word():
    grammar = learn(StrictlyLocalLearner, [("a",) * 40], k=40)
    assert score(grammar, ["a"], [("a",) * 40, ("a",) * 41, ("a",) * 5]).tolist() == [True, True, False]
