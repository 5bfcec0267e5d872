"""D_k and SL_k grammar FSAs, checked against the paper's Fig. "SL3" and its SL_4 remark."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from gisynth.automata.dfa import DFA, equivalent, minimize, trim
from gisynth.automata.slk import LEFT, RIGHT, grammar_fsa, sl_semiautomaton, state_name
from gisynth.errors import CompileError


def factors(*names: str) -> set[tuple[str, ...]]:
    """Write factors as in the paper: '⋊aa' is ('⋊', 'a', 'a')."""
    return {tuple(name) for name in names}


def paper_grammar() -> set[tuple[str, ...]]:
    """G of Sec. IV-C / Fig. sl3fsa."""
    return factors("⋊aa", "⋊ab", "aab", "aaa", "aba", "ba⋉")


def paper_sl4_grammar() -> set[tuple[str, ...]]:
    """G' as printed in Sec. IV-C."""
    return factors("⋊aaa", "⋊aba", "⋊aab", "aaba", "aaab", "aba⋉")


def edges(dfa: DFA) -> set[tuple[str, str, str]]:
    return {(dfa.name(q), a, dfa.name(int(r)))
            for q in range(dfa.n_states) for a, r in zip(dfa.alphabet, dfa.next[q], strict=True) if r >= 0}


def test_state_names():
    assert state_name(()) == "λ"
    assert state_name(("a", "d")) == "ad"
    assert state_name(("door", "d")) == "door d"


def test_d3_is_the_paper_figure():
    d3 = sl_semiautomaton(("a", "b"), 3)
    assert d3.state_names == ("λ", "a", "b", "aa", "ab", "ba", "bb")
    drawn = {("λ", "a", "a"), ("λ", "b", "b"), ("a", "a", "aa"), ("a", "b", "ab"), ("b", "b", "bb"),
             ("b", "a", "ba"), ("aa", "a", "aa"), ("bb", "b", "bb"), ("ab", "a", "ba"), ("ba", "b", "ab"),
             ("bb", "a", "ba"), ("aa", "b", "ab")}
    # the figure omits ab -b-> bb and ba -a-> aa, which T(u, a) = Sf^{=2}(ua) also defines
    assert edges(d3.as_dfa()) == drawn | {("ab", "b", "bb"), ("ba", "a", "aa")}
    assert d3.as_dfa().final.all()
    assert (d3.next >= 0).all()


@pytest.mark.parametrize("k", [1, 2, 3, 4])
def test_dk_accepts_sigma_star_and_tracks_the_last_k_minus_1_symbols(k):
    dk = sl_semiautomaton(("a", "b", "c"), k)
    assert dk.n_states == sum(3**i for i in range(k))
    assert equivalent(dk.as_dfa(), DFA(("a", "b", "c"), [[0, 0, 0]], 0, [True]))
    for length in range(6):
        for word in itertools.product("abc", repeat=length):
            expected = word if length < k - 1 else word[length - (k - 1):]
            assert dk.states[dk.as_dfa().run(word)] == expected


def test_completed_factors_of_d3():
    d3 = sl_semiautomaton(("a", "b"), 3)

    def completed(state: str, symbol: str):
        q = d3.state_index(tuple(state) if state != "λ" else ())
        f = d3.completes[q, d3.alphabet.index(symbol)]
        return None if f < 0 else "".join(d3.factors[f])

    assert completed("λ", "a") is None  # ⋊a is not yet a 3-factor
    assert completed("a", "b") == "⋊ab"
    assert completed("ab", "a") == "aba"
    assert [("".join(d3.factors[f])) for f in d3.ends] == ["⋊⋉", "⋊a⋉", "⋊b⋉", "aa⋉", "ab⋉", "ba⋉", "bb⋉"]
    assert d3.opening is None and sl_semiautomaton(("a",), 1).opening == (LEFT,)


def test_paper_grammar_fsa_is_fig_sl3fsa():
    fsa = trim(grammar_fsa(paper_grammar(), 3))
    assert set(fsa.state_names) == {"λ", "a", "aa", "ab", "ba"}
    assert edges(fsa) == {("λ", "a", "a"), ("a", "a", "aa"), ("a", "b", "ab"), ("aa", "a", "aa"),
                          ("aa", "b", "ab"), ("ab", "a", "ba")}
    assert [fsa.name(q) for q in np.flatnonzero(fsa.final)] == ["ba"]


def test_paper_membership_examples():
    fsa = grammar_fsa(paper_grammar(), 3)
    assert fsa.accepts(tuple("aaba"))
    assert not fsa.accepts(tuple("aababa"))  # its 3-factor bab is not in G


def test_printed_sl4_grammar_is_not_the_same_language():
    g3, g4 = grammar_fsa(paper_grammar(), 3), grammar_fsa(paper_sl4_grammar(), 4)
    assert not equivalent(g3, g4)
    assert g3.accepts(tuple("aaaaba")) and not g4.accepts(tuple("aaaaba"))  # needs aaaa


def test_sl4_grammar_with_aaaa_is_the_same_language():
    fixed = grammar_fsa(paper_sl4_grammar() | factors("aaaa"), 4)
    g3 = grammar_fsa(paper_grammar(), 3)
    assert equivalent(g3, fixed)
    assert np.array_equal(minimize(g3).next, minimize(fixed).next)


def test_short_words_use_the_whole_augmented_string():
    g = {(LEFT, RIGHT), (LEFT, "a", RIGHT)}  # exactly {λ, a} for k = 3
    fsa = grammar_fsa(g, 3, ("a", "b"))
    accepted = {w for n in range(5) for w in itertools.product("ab", repeat=n) if fsa.accepts(w)}
    assert accepted == {(), ("a",)}


def test_k1_needs_both_boundaries():
    assert grammar_fsa({("a",), (LEFT,), (RIGHT,)}, 1, ("a", "b")).accepts(("a", "a"))
    assert not grammar_fsa({("a",), (LEFT,), (RIGHT,)}, 1, ("a", "b")).accepts(("a", "b"))
    no_start = grammar_fsa({("a",), (RIGHT,)}, 1, ("a",))
    assert not no_start.final.any() and (no_start.next == -1).all()


def test_mask_matches_the_grammar_fsa():
    d3 = sl_semiautomaton(("a", "b"), 3)
    mask = d3.transition_mask(paper_grammar())
    fsa = grammar_fsa(paper_grammar(), 3)
    assert np.array_equal(mask, fsa.next >= 0)
    assert np.array_equal(d3.final_mask(paper_grammar()), fsa.final)


@pytest.mark.parametrize(("call", "message"), [
    (lambda: sl_semiautomaton(("a",), 0), "k must be at least 1, got 0"),
    (lambda: sl_semiautomaton(("a", "a"), 2), "repeated symbols"),
    (lambda: sl_semiautomaton(("a", RIGHT), 2), "boundary symbols"),
    (lambda: sl_semiautomaton(tuple("abcdefghij"), 7), r"D_7 over 10 symbols would have 1,111,111 states"),
    (lambda: grammar_fsa({("a", "b")}, 2, ("a",)), r"grammar symbols \['b'\] are not in the alphabet"),
    (lambda: grammar_fsa({("a",)}, 2), r"\['a'\] are not SL_2 factors"),
    (lambda: grammar_fsa({("a", LEFT)}, 2), "are not SL_2 factors"),
    (lambda: sl_semiautomaton(("a",), 2).state_index(("b",)), "'b' is not a state of D_2"),
])
def test_errors(call, message):
    with pytest.raises(CompileError, match=message):
        call()
