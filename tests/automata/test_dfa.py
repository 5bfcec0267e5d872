"""DFA tables: running, subset construction, trimming, minimization and equivalence.

The reference is brute force over all words up to a length that suffices: two states of a DFA
with n states that are distinguishable are distinguished by a word of length at most n - 1.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.automata.dfa import (
    DFA,
    accepted_words,
    coreachable,
    determinize,
    equivalent,
    is_empty,
    levels,
    minimize,
    reachable,
    reachable_states,
    trim,
    with_alphabet,
)
from gisynth.errors import CompileError

FAST = settings(max_examples=60, deadline=None)


@st.composite
def dfas(draw, max_states: int = 5, alphabet: tuple[str, ...] = ("a", "b")) -> DFA:
    n = draw(st.integers(1, max_states))
    table = draw(st.lists(st.lists(st.integers(-1, n - 1), min_size=len(alphabet), max_size=len(alphabet)),
                          min_size=n, max_size=n))
    final = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    return DFA(alphabet, table, draw(st.integers(0, n - 1)), final)


def all_words(alphabet, max_length):
    for length in range(max_length + 1):
        yield from itertools.product(alphabet, repeat=length)


def language(dfa: DFA, max_length: int, alphabet=None) -> frozenset:
    return frozenset(w for w in all_words(alphabet or dfa.alphabet, max_length) if dfa.accepts(w))


def nerode_classes(dfa: DFA) -> int:
    """Number of distinct non-empty residuals of reachable states, by brute force."""
    n = dfa.n_states
    seen = set()
    for q in np.flatnonzero(reachable(dfa)):
        moved = DFA(dfa.alphabet, dfa.next, int(q), dfa.final)
        residual = language(moved, n)
        if residual:
            seen.add(residual)
    return max(len(seen), 1)


def ab_star() -> DFA:
    """(ab)*, with an unreachable state 2 and a dead state 3."""
    return DFA(("a", "b"), [[1, 3], [3, 0], [0, 0], [3, 3]], 0, [True, False, True, False])


def test_run_and_accepts_follow_the_table():
    d = ab_star()
    assert d.run(("a",)) == 1 and d.run(("a", "b")) == 0
    assert d.accepts(()) and d.accepts(("a", "b", "a", "b"))
    assert not d.accepts(("a",)) and not d.accepts(("b",))
    assert d.run(("c",)) == -1 and not d.accepts(("c",))


def test_arrays_are_frozen_copies():
    table = np.array([[0]])
    d = DFA(("a",), table, 0, [True])
    table[0, 0] = 5
    assert d.next[0, 0] == 0
    with pytest.raises(ValueError, match="read-only"):
        d.next[0, 0] = 1


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"alphabet": ("a", "a"), "next": [[0, 0]], "initial": 0, "final": [True]}, "repeated symbols"),
    ({"alphabet": ("a",), "next": [[0], [0]], "initial": 0, "final": [True]}, "2 rows but 1 final"),
    ({"alphabet": ("a",), "next": [[3]], "initial": 0, "final": [True]}, r"outside 0\.\.0"),
    ({"alphabet": ("a",), "next": [[0]], "initial": 1, "final": [True]}, "initial state 1"),
    ({"alphabet": ("a",), "next": [[0]], "initial": 0, "final": [True], "state_names": ("x", "y")},
     "1 states but 2 state names"),
])
def test_bad_tables_are_refused(kwargs, message):
    with pytest.raises(CompileError, match=message):
        DFA(**kwargs)


def test_reachable_coreachable_and_trim():
    d = ab_star()
    assert reachable(d).tolist() == [True, True, False, True]
    assert coreachable(d).tolist() == [True, True, True, False]
    t = trim(d)
    assert t.n_states == 2 and t.next.tolist() == [[1, -1], [-1, 0]]
    assert equivalent(t, d)


def test_trim_of_the_empty_language_keeps_one_rejecting_state():
    d = DFA(("a",), [[1], [1]], 0, [False, False], ("p", "q"))
    t = trim(d)
    assert t.n_states == 1 and not t.final.any() and (t.next == -1).all()
    assert t.state_names == ("p",)
    assert is_empty(d) and not is_empty(ab_star())


def test_levels_are_shortest_word_lengths():
    assert levels(ab_star()).tolist() == [0, 1, -1, 1]


def test_accepted_words_in_length_then_alphabet_order():
    d = DFA(("b", "a"), [[0, 0]], 0, [True])
    assert list(accepted_words(d, 2)) == [(), ("b",), ("a",), ("b", "b"), ("b", "a"), ("a", "b"), ("a", "a")]
    assert list(accepted_words(ab_star(), 4)) == [(), ("a", "b"), ("a", "b", "a", "b")]


@FAST
@given(dfas())
def test_minimize_keeps_the_language_and_reaches_the_nerode_count(d):
    m = minimize(d)
    assert language(m, 6) == language(d, 6)
    assert m.n_states == nerode_classes(d)
    assert m.initial == 0


@FAST
@given(dfas(), st.randoms(use_true_random=False))
def test_minimal_dfa_is_canonical_under_renumbering(d, rng):
    perm = list(range(d.n_states))
    rng.shuffle(perm)
    inverse = np.argsort(perm)
    table = np.where(d.next >= 0, np.array(perm)[np.maximum(d.next, 0)], -1)[inverse]
    renamed = DFA(d.alphabet, table, perm[d.initial], d.final[inverse])
    assert language(renamed, 5) == language(d, 5)
    one, two = minimize(d), minimize(renamed)
    assert np.array_equal(one.next, two.next) and np.array_equal(one.final, two.final)


@FAST
@given(dfas(max_states=4), dfas(max_states=4))
def test_equivalence_agrees_with_brute_force(one, two):
    # the disjoint union with one shared sink has at most 9 states, so two inequivalent initial
    # states are told apart by a word of length at most 9 - 2 = 7
    assert equivalent(one, two) == (language(one, 7) == language(two, 7))


def test_equivalence_ignores_unused_symbols_and_column_order():
    a_star = DFA(("a",), [[0]], 0, [True])
    padded = DFA(("b", "a"), [[-1, 0]], 0, [True])
    assert equivalent(a_star, padded)
    assert not equivalent(a_star, DFA(("a", "b"), [[0, 0]], 0, [True]))
    assert with_alphabet(padded, ("a", "c")).next.tolist() == [[0, -1]]
    with pytest.raises(CompileError, match=r"cannot drop symbols \['a'\]"):
        with_alphabet(padded, ("b",))


@FAST
@given(st.integers(1, 4).flatmap(lambda n: st.tuples(
    st.lists(st.lists(st.integers(-1, n - 1), min_size=2, max_size=2), min_size=n, max_size=n),
    st.sets(st.integers(0, n - 1), min_size=1))))
def test_determinize_reads_the_union_of_the_initial_states(data):
    table, initial = data
    n = len(table)
    d = determinize(("a", "b"), np.array(table), sorted(initial))
    for word in all_words(("a", "b"), 5):
        readable = any(DFA(("a", "b"), table, q, [True] * n).run(word) >= 0 for q in initial)
        assert d.accepts(word) == readable


def test_determinize_refuses_unknown_initial_states():
    with pytest.raises(CompileError, match=r"initial states \[0, 4\]"):
        determinize(("a",), np.array([[0]]), [0, 4])


def test_reachable_follows_every_action():
    table = np.array([[1, -1], [-1, 2], [2, 2], [0, 0]])
    assert reachable_states(table, [0]).tolist() == [True, True, True, False]
    assert reachable_states(table, [3]).all()
