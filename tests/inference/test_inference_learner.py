"""The string extension learner interface: observe, pauses, batch learning, frozen grammars."""

from __future__ import annotations

import pytest

from gisynth.errors import SpecError
from gisynth.inference import (
    PAUSE,
    Grammar,
    StrictlyLocalLearner,
    StrictlyPiecewiseLearner,
    StringExtensionLearner,
    TierStrictlyLocalLearner,
    factor_key,
    learn,
    learner_for,
)


def test_observe_reports_growth_and_ignores_pauses():
    gim = StrictlyLocalLearner(2)
    assert gim.grammar.factors == frozenset()
    assert gim.observe(("a", "b")) is True
    assert gim.observe(PAUSE) is False
    assert gim.observe(None) is False
    assert gim.observe(("a", "b")) is False  # nothing new
    assert gim.observe(("a", "b", "a", "b")) is True  # adds ba
    assert gim.grammar.sorted() == (("⋊", "a"), ("a", "b"), ("b", "a"), ("b", "⋉"))


def test_gim_is_the_union_of_the_factors_of_the_content():
    words = [("a", "a", "b"), PAUSE, ("b",), None, ("a", "a", "b")]
    gim = StrictlyLocalLearner(3)
    expected: set = set()
    for word in words:
        if word is not None and word is not PAUSE:
            expected |= gim.factors(word)
        gim.observe(word)
        assert gim.grammar.factors == expected
    assert learn(StrictlyLocalLearner, words, k=3) == gim.grammar
    assert learn(lambda: StrictlyLocalLearner(3), words) == gim.grammar


def test_grammar_is_a_frozen_value_snapshot():
    gim = StrictlyLocalLearner(2)
    gim.observe(("a",))
    before = gim.grammar
    gim.observe(("b",))
    assert before != gim.grammar and len(before) == 2
    with pytest.raises(AttributeError):
        before.k = 3  # type: ignore[misc]
    assert ("⋊", "a") in before and ("⋊", "b") not in before


def test_a_stored_grammar_answers_membership_like_its_learner():
    gim = TierStrictlyLocalLearner(2, {"s", "S"})
    gim.observe(("s", "o", "s"))
    grammar = gim.grammar
    assert grammar.tier == ("S", "s")
    assert grammar.accepts(("s", "x", "s")) and not grammar.accepts(("s", "S"))
    assert isinstance(learner_for(grammar), TierStrictlyLocalLearner)
    assert learner_for(grammar).grammar == grammar


def test_grammar_freezes_what_it_is_given():
    grammar = Grammar("tsl", 2, [["a", "b"], ("b", "⋉")], ["s", "S", "s"])
    assert grammar.factors == frozenset({("a", "b"), ("b", "⋉")}) and grammar.tier == ("S", "s")
    assert hash(grammar) == hash(Grammar("tsl", 2, frozenset({("b", "⋉"), ("a", "b")}), ("S", "s")))


def test_factor_order_puts_boundaries_at_the_ends():
    factors = [("b", "⋉"), ("a", "b"), ("⋊", "b"), ("⋊", "⋉"), ("⋊", "a")]
    assert sorted(factors, key=factor_key) == [("⋊", "a"), ("⋊", "b"), ("⋊", "⋉"), ("a", "b"), ("b", "⋉")]
    assert Grammar("sp", 2, frozenset({("b",), (), ("a", "b")})).sorted() == ((), ("b",), ("a", "b"))


def test_every_learner_implements_the_interface():
    for gim in (StrictlyLocalLearner(2), StrictlyPiecewiseLearner(2), TierStrictlyLocalLearner(2, ["a"])):
        assert isinstance(gim, StringExtensionLearner)
        assert gim.observe(("a", "b")) and gim.accepts(("a", "b"))
        assert gim.grammar.family == gim.family


@pytest.mark.parametrize(("call", "error", "message"), [
    (lambda: StrictlyLocalLearner(0), SpecError, "k must be a positive integer, got 0"),
    (lambda: StrictlyPiecewiseLearner(True), SpecError, "k must be a positive integer, got True"),
    (lambda: StrictlyLocalLearner(2).observe(("a", "⋉")), SpecError, "boundary symbol '⋉'"),
    (lambda: StrictlyLocalLearner(2).observe(("a", "")), SpecError, "non-empty strings"),
    (lambda: StrictlyLocalLearner(2).observe("ab"), TypeError, "not the string 'ab'"),
    (lambda: learner_for(Grammar("xyz", 2, frozenset())), SpecError, r"unknown grammar class 'xyz' \(known: sl, sp, tsl\)"),
    (lambda: learner_for(Grammar("tsl", 2, frozenset())), SpecError, "a TSL grammar needs a tier"),
    (lambda: TierStrictlyLocalLearner(2, []), SpecError, "needs at least one symbol"),
    (lambda: TierStrictlyLocalLearner(2, "ab"), TypeError, "not the string 'ab'"),
])
def test_errors(call, error, message):
    with pytest.raises(error, match=message):
        call()
