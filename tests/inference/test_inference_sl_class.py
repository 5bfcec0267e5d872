"""The SL test against brute force, the smallest k, the paper's examples and its k_max bound.

Brute force, independent of the pair graph: L is SL_k iff L = L(f_k(L)) (L is always inside
L(f_k(L)), and f_k(L) is the smallest grammar that could generate L). f_k(L) is computed from the
words of L of length at most 2(n-1) + k, n the states of the trim minimal DFA: in any word of L,
the part before a factor can be swapped for a shortest word reaching the same state, and the
part after it for a shortest word to a final state, so every factor shows up in such a word.
The smallest k, if any, is at most 1 + n(n-1)/2 (one more than the number of off-diagonal pairs;
see the module docstring), so brute force checks k = 1 .. 1 + n(n-1)/2.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from gisynth.automata.dfa import DFA, accepted_words, determinize, equivalent, minimize
from gisynth.automata.slk import grammar_fsa
from gisynth.errors import CompileError
from gisynth.inference import sl_factors
from gisynth.inference.sl_class import (
    SLVerdict,
    is_sl_k,
    level_bound,
    off_diagonal_depth,
    sl_class,
    sl_class_of_semiautomaton,
)

FAST = settings(max_examples=50, deadline=None)
ALPHABET = ("a", "b")


def brute_is_sl_k(dfa: DFA, k: int) -> bool:
    n = minimize(dfa).n_states
    words = accepted_words(dfa, 2 * (n - 1) + k)
    grammar = set().union(*(sl_factors(w, k) for w in words))
    return equivalent(grammar_fsa(grammar, k, dfa.alphabet), dfa)


def brute_verdict(dfa: DFA) -> int | None:
    n = minimize(dfa).n_states
    assert n <= 4, "brute force enumerates words up to length 2(n-1) + 1 + n(n-1)/2"
    return next((k for k in range(1, 2 + n * (n - 1) // 2) if brute_is_sl_k(dfa, k)), None)


@st.composite
def tables(draw, max_states: int = 4):
    n = draw(st.integers(2, max_states))
    # a defined move twice as often as an undefined one, so few languages are trivial
    entry = st.one_of(st.integers(0, n - 1), st.integers(0, n - 1), st.just(-1))
    rows = draw(st.lists(st.lists(entry, min_size=2, max_size=2), min_size=n, max_size=n))
    return np.array(rows, dtype=np.int32).reshape(n, 2)


@st.composite
def dfas(draw):
    table = draw(tables())
    final = draw(st.lists(st.booleans(), min_size=table.shape[0], max_size=table.shape[0]))
    dfa = DFA(ALPHABET, table, 0, final)
    assume(minimize(dfa).n_states >= 2)  # one-state languages (∅, A*) are pinned separately
    return dfa


@FAST
@given(dfas())
def test_agrees_with_brute_force_and_k_is_smallest(dfa):
    verdict = sl_class(dfa)
    assert verdict.k == brute_verdict(dfa)
    if verdict.is_sl:
        assert brute_is_sl_k(dfa, verdict.k)
        assert verdict.k == 1 or not brute_is_sl_k(dfa, verdict.k - 1)
        assert is_sl_k(dfa, verdict.k) and not is_sl_k(dfa, verdict.k - 1)


@FAST
@given(tables(max_states=3), st.data())
def test_semiautomaton_verdict_agrees_with_brute_force(table, data):
    n = table.shape[0]
    initial = sorted(data.draw(st.sets(st.integers(0, n - 1), min_size=1)))
    dfa = determinize(ALPHABET, table, initial)
    assume(2 <= minimize(dfa).n_states <= 4)  # the subset construction may grow it; keep brute force small
    verdict = sl_class_of_semiautomaton(n, ALPHABET, table, initial)
    assert verdict.k == brute_verdict(dfa)


def test_paper_language_is_sl3_not_sl2():
    g = {tuple(f) for f in ("⋊aa", "⋊ab", "aab", "aaa", "aba", "ba⋉")}  # L = a+ba
    verdict = sl_class(grammar_fsa(g, 3))
    assert verdict == SLVerdict(is_sl=True, k=3, k_max=4)
    assert not brute_is_sl_k(grammar_fsa(g, 3), 2)


def test_boundary_cases():
    empty = DFA(ALPHABET, [[-1, -1]], 0, [False])
    assert sl_class(empty) == SLVerdict(True, 1, 1)
    a_star = DFA(ALPHABET, [[0, -1]], 0, [True])
    assert sl_class(a_star) == SLVerdict(True, 1, 1)
    only_empty_word = DFA(ALPHABET, [[-1, -1]], 0, [True])
    assert sl_class(only_empty_word) == SLVerdict(True, 1, 1)  # {λ} = A* with A empty: G = {⋊, ⋉}
    assert brute_is_sl_k(only_empty_word, 1)
    only_a = DFA(ALPHABET, [[1, -1], [-1, -1]], 0, [False, True])
    assert sl_class(only_a) == SLVerdict(True, 2, 2)  # {a}: G = {⋊a, a⋉}
    assert not brute_is_sl_k(only_a, 1)
    only_aa = DFA(ALPHABET, [[1, -1], [2, -1], [-1, -1]], 0, [False, False, True])
    assert sl_class(only_aa) == SLVerdict(True, 3, 3)  # {aa}: G = {⋊aa, aa⋉}; SL_2 gives a+
    assert not brute_is_sl_k(only_aa, 2)
    assert off_diagonal_depth(a_star) == -1


def test_a_language_that_is_not_sl():
    # a b* c | d b* e: after a b^n and d b^n the futures differ for every n
    table = [[1, -1, -1, 2, -1], [-1, 1, 3, -1, -1], [-1, 2, -1, -1, 3], [-1, -1, -1, -1, -1]]
    dfa = DFA(("a", "b", "c", "d", "e"), table, 0, [False, False, False, True])
    assert sl_class(dfa) == SLVerdict(False, None, 3)
    assert off_diagonal_depth(dfa) is None
    assert not any(brute_is_sl_k(dfa, k) for k in range(1, 8))


def test_paper_bound_fails_for_ab_star():
    ab_star = DFA(ALPHABET, [[1, -1], [-1, 0]], 0, [True, False])
    assert level_bound(ab_star) == 1
    assert brute_is_sl_k(ab_star, 2) and not brute_is_sl_k(ab_star, 1)
    assert sl_class(ab_star) == SLVerdict(True, 2, 1)


def test_paper_bound_fails_for_a_semiautomaton():
    # 0 -a-> 1 -a-> 2, 1 -b-> 0, 2 -b-> 2, all final: ab and aab are read, abb is not, aabb is
    table = np.array([[1, -1], [2, 0], [-1, 2]])
    verdict = sl_class_of_semiautomaton(3, ALPHABET, table, [0])
    assert verdict == SLVerdict(is_sl=True, k=4, k_max=3)
    dfa = determinize(ALPHABET, table, [0])
    assert dfa.accepts(tuple("ab")) and dfa.accepts(tuple("aabb")) and not dfa.accepts(tuple("abb"))
    assert brute_is_sl_k(dfa, 4) and not brute_is_sl_k(dfa, 3)


@pytest.mark.parametrize(("args", "message"), [
    ((2, ALPHABET, np.zeros((3, 2), dtype=int), [0]), r"shape \(3, 2\), expected \(2, 2\)"),
    ((1, ALPHABET, np.array([[0, 5]]), [0]), r"outside 0\.\.0"),
    ((1, ALPHABET, np.array([[0, 0]]), []), "at least one initial state"),
    ((1, ALPHABET, np.array([[0, 0]]), [2]), r"initial states \[2\]"),
])
def test_semiautomaton_errors(args, message):
    with pytest.raises(CompileError, match=message):
        sl_class_of_semiautomaton(*args)
