"""infer_file: option checks, learning from a file, membership of test lines, the automaton."""

from __future__ import annotations

from pathlib import Path

import pytest

from gisynth.automata.dfa import equivalent
from gisynth.automata.slk import grammar_fsa
from gisynth.errors import SpecError
from gisynth.inference import TierStrictlyLocalLearner, infer_file, make_learner

DATA = Path(__file__).parent / "data"
PAPER_G = {tuple(f) for f in ("⋊aa", "⋊ab", "aab", "aaa", "aba", "ba⋉")}


def test_learns_the_paper_grammar_and_tests_each_line():
    result = infer_file(DATA / "paper_sl3.txt", "sl", 3, test=DATA / "paper_sl3_test.txt")
    assert result.grammar.factors == PAPER_G
    assert result.n_words == 3 and result.alphabet == ("a", "b")
    assert [(m.line, m.text, m.accepted) for m in result.membership] == [
        (2, "a a b a", True), (3, "a a b a b a", False), (4, "λ", False), (5, "a b a", True)]
    assert result.test_path == DATA / "paper_sl3_test.txt"
    assert equivalent(result.automaton(), grammar_fsa(PAPER_G, 3))
    assert set(result.automaton().state_names) == {"λ", "a", "aa", "ab", "ba"}


def test_sp_and_tsl_from_characters():
    sp = infer_file(DATA / "sibilants.txt", "sp", 2, chars=True)
    assert ("s", "S") not in sp.grammar and ("S", "s") not in sp.grammar and ("s", "s") in sp.grammar
    tsl = infer_file(DATA / "sibilants.txt", "tsl", 2, tier=("s", "S"), chars=True)
    assert tsl.grammar.tier == ("S", "s")
    assert tsl.grammar.accepts(tuple("soooos")) and not tsl.grammar.accepts(tuple("soS"))
    assert tsl.automaton().accepts(tuple("soooos"))


def test_make_learner():
    assert isinstance(make_learner("tsl", 2, ["a"]), TierStrictlyLocalLearner)
    assert make_learner("sp", 1).k == 1


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"family": "sll", "k": 2}, r"unknown grammar class 'sll' \(did you mean 'sl'"),
    ({"family": "sl", "k": 0}, "k must be a positive integer, got 0"),
    ({"family": "sp", "k": 2, "tier": ["s"]}, "a tier applies only to the tsl class, not to 'sp'"),
    ({"family": "tsl", "k": 2, "tier": ["s", "z"]},
     r"sibilants\.txt: tier symbol 'z' does not occur in the data \(known: S, o, s\)"),
])
def test_bad_options(kwargs, message):
    with pytest.raises(SpecError, match=message):
        infer_file(DATA / "sibilants.txt", chars=True, **kwargs)


def test_bad_test_file_is_named(tmp_path):
    bad = tmp_path / "t.txt"
    bad.write_text("a\na ⋊\n", encoding="utf-8")
    with pytest.raises(SpecError, match=r"t\.txt:2:3: the boundary symbol"):
        infer_file(DATA / "paper_sl3.txt", "sl", 3, test=bad)
