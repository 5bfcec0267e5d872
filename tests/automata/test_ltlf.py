"""LTLf: the parser's syntax and error columns, the progression DFA against the semantics of
LTLf evaluated directly on random traces, and minimal DFA sizes known by hand."""

from __future__ import annotations

import itertools

import pytest
from conftest import ROOT
from hypothesis import given, settings
from hypothesis import strategies as st

import gisynth
from gisynth.automata.dfa import minimize
from gisynth.automata.ltlf import ltlf_dfa
from gisynth.automata.ltlf_parser import LtlfSyntaxError, parse_ltlf
from gisynth.errors import SpecError

LETTERS = ("a", "b", "c")


def holds(f, trace, i=0) -> bool:
    """The LTLf semantics (De Giacomo and Vardi 2013) on a finite trace of one-letter positions."""
    n = len(trace)
    kind = f[0]
    if kind == "true":
        return True
    if kind == "false":
        return False
    if kind == "ap":
        return i < n and trace[i] == f[1]
    if kind == "not":
        return not holds(f[1], trace, i)
    if kind == "and":
        return holds(f[1], trace, i) and holds(f[2], trace, i)
    if kind == "or":
        return holds(f[1], trace, i) or holds(f[2], trace, i)
    if kind == "X":
        return i + 1 < n and holds(f[1], trace, i + 1)
    if kind == "WX":
        return i + 1 >= n or holds(f[1], trace, i + 1)
    if kind == "F":
        return any(holds(f[1], trace, j) for j in range(i, n))
    if kind == "G":
        return all(holds(f[1], trace, j) for j in range(i, n))
    if kind == "U":
        return any(holds(f[2], trace, j) and all(holds(f[1], trace, k) for k in range(i, j)) for j in range(i, n))
    assert kind == "R"  # f R g = !(!f U !g)
    return not any(not holds(f[2], trace, j) and all(not holds(f[1], trace, k) for k in range(i, j))
                   for j in range(i, n))


formulas = st.recursive(
    st.sampled_from([("true",), ("false",)] + [("ap", x) for x in LETTERS]),
    lambda sub: st.one_of(
        st.tuples(st.sampled_from(["not", "X", "WX", "F", "G"]), sub),
        st.tuples(st.sampled_from(["and", "or", "U", "R"]), sub, sub)),
    max_leaves=6)


def show(f) -> str:
    """Formula text for the parser, fully parenthesised."""
    kind = f[0]
    if kind in ("true", "false"):
        return kind
    if kind == "ap":
        return f[1]
    if kind == "not":
        return f"!({show(f[1])})"
    if kind in ("X", "WX", "F", "G"):
        return f"{kind}({show(f[1])})"
    op = {"and": "&", "or": "|"}.get(kind, kind)
    return f"({show(f[1])}) {op} ({show(f[2])})"


@settings(max_examples=120, deadline=None)
@given(formulas)
def test_minimal_dfa_accepts_exactly_the_traces_that_satisfy_the_formula(f):
    assert parse_ltlf(show(f)) == f
    dfa, names = ltlf_dfa(f, LETTERS)
    assert len(names) == dfa.n_states and (dfa.next >= 0).all()  # complete
    for n in range(1, 5):  # non-empty traces (a trace has a first position)
        for trace in itertools.product(LETTERS, repeat=n):
            assert dfa.accepts(trace) == holds(f, trace), (show(f), trace)
    assert minimize(dfa).n_states == dfa.n_states - (1 if not dfa.final[-1] and names[-1] == "false"
                                                     and len(names) > 1 else 0)


@pytest.mark.parametrize("formula, size", [
    ("F a & F b", 4),      # need both, need b, need a, done
    ("a U b", 3),          # waiting, done, dead
    ("G a", 2),            # still fine, dead
    ("X a", 4),            # start, need a next, done, dead
    ("F a -> F b", 3),     # nothing yet or b seen (accepting), a without b
    ("a & !a", 1),         # unsatisfiable: one rejecting state
])
def test_known_minimal_sizes(formula, size):
    assert ltlf_dfa(parse_ltlf(formula), LETTERS)[0].n_states == size


def test_precedence_and_grouping():
    assert parse_ltlf("a | b & c") == ("or", ("ap", "a"), ("and", ("ap", "b"), ("ap", "c")))
    assert parse_ltlf("a U b R c") == ("U", ("ap", "a"), ("R", ("ap", "b"), ("ap", "c")))
    assert parse_ltlf("!a U b") == ("U", ("not", ("ap", "a")), ("ap", "b"))
    assert parse_ltlf('"F" & "room 1"') == ("and", ("ap", "F"), ("ap", "room 1"))


@pytest.mark.parametrize("text, column", [("a &", 4), ("a & & b", 5), ("(a", 3), ("a $ b", 3), ("G", 2),
                                          ("F U a", 3), ("G X", 4)])  # keywords are never names
def test_syntax_errors_name_the_column(text, column):
    with pytest.raises(LtlfSyntaxError) as error:
        parse_ltlf(text)
    assert error.value.column == column


def test_spec_task_has_the_known_minimal_dfa_and_errors_have_a_caret_column(tmp_path):
    path = ROOT / "specs" / "objectives" / "ltlf.yaml"
    model = gisynth.build_model(gisynth.load_spec(path))
    assert model.task.n_states == 5  # F 4 & F 1 & G !2: need both, need 1, need 4, done, dead
    solution = gisynth.solve_spec(path)
    assert solution.winning_fraction > 0
    text = path.read_text().replace('G !at_2"', 'G !at_2 )"')
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    line = next(i for i, row in enumerate(text.splitlines(), 1) if "ltlf:" in row)
    column = text.splitlines()[line - 1].index(")") + 1
    with pytest.raises(SpecError, match=rf"bad.yaml:{line}:{column}: task.ltlf: LTLf: unexpected '\)'"):
        gisynth.build_model(gisynth.load_spec(bad))
    with pytest.raises(SpecError, match=r"LTLf: proposition 'at_9' names no agent state"):
        gisynth.build_model(gisynth.loads_spec(path.read_text().replace("at_1", "at_9")))


def test_ltlf_reading_actions():
    text = (ROOT / "tests" / "data" / "two_rooms.yaml").read_text().replace(
        "reach: [2]", "ltlf: {formula: 'F (go & X !go)', reads: actions}")
    model = gisynth.build_model(gisynth.loads_spec(text))
    assert model.task.reads == "actions"
    assert gisynth.solve_spec(model).winning_fraction == 1.0


def test_the_silent_action_is_a_letter_of_ltlf_over_actions():
    # Every move is a position, the environment's silent one too: after go comes the
    # environment's move (flip or eps), never back at once, so F (go & X back) cannot be forced.
    text = (ROOT / "tests" / "data" / "two_rooms.yaml").read_text().replace(
        "    - [y, flip, x]\n", "    - [y, flip, x]\n  silent: eps\n").replace(
        "reach: [2]", "ltlf: {formula: 'F (go & X back)', reads: actions}")
    model = gisynth.build_model(gisynth.loads_spec(text))
    assert "eps" in model.task.symbols
    assert gisynth.solve_spec(model).winning_fraction == 0.0
    named = text.replace("F (go & X back)", "F (go & X (eps | flip) & X X back)")
    assert gisynth.solve_spec(gisynth.loads_spec(named)).winning_fraction == 1.0
