"""Reading HOA v1 task automata: the format's syntax, gisynth's conventions, errors with lines.

Languages are compared as canonical minimal DFAs (gisynth.automata.dfa), so "the same task"
means the same language from every agent initial state, not the same drawing.
"""

import os
from pathlib import Path

import numpy as np
import pytest
from conftest import DOOR_SPECS
from typer.testing import CliRunner

import gisynth
from gisynth.automata.dfa import DFA, determinize, equivalent
from gisynth.automata.hoa_parser import parse_hoa
from gisynth.automata.hoa_task import evaluate, task_from_hoa
from gisynth.automata.hoa_tokens import tokenize
from gisynth.cli import app
from gisynth.errors import SpecError

EXPORT = Path(__file__).parent.parent / "data" / "export"

# What `ltl2tgba -B -D 'F at_1 & F at_4'` writes (deterministic, state-based Büchi, terminal).
F1_F4 = """HOA: v1
name: "F at_1 & F at_4"
States: 4
Start: 0
AP: 2 "at_1" "at_4"
acc-name: Buchi
Acceptance: 1 Inf(0)
properties: trans-labels explicit-labels state-acc complete
properties: deterministic stutter-invariant terminal
--BODY--
State: 0
[0&1] 1
[!0&!1] 0
[!0&1] 2
[0&!1] 3
State: 1 {0}
[t] 1
State: 2
[0] 1
[!0] 2
State: 3
[1] 1
[!1] 3
--END--
"""


@pytest.fixture(scope="module")
def door():
    return gisynth.build_model(gisynth.load_spec(DOOR_SPECS / "opposite.yaml"))


def language(task, agent_row=0):
    """The DFA of the task's language from the start states of one agent initial state."""
    return determinize(task.symbols, task.next, np.flatnonzero(task.initial[agent_row]), task.final)


def test_ltl_tool_output_reads_agent_states(door):
    task = task_from_hoa(parse_hoa(F1_F4), door.agent, door.environment)
    assert task.reads == "states" and task.symbols == ("1", "2", "3", "4")
    assert task.states == ("0", "1", "2", "3") and task.final.tolist() == [False, True, False, False]
    dfa = language(task)
    assert dfa.accepts(("2", "1", "3", "4")) and dfa.accepts(("4", "1"))
    assert not dfa.accepts(("1", "2", "3")) and not dfa.accepts(())
    # Reference: "contains 1 and contains 4" over rooms, written as a 4-state DFA by hand.
    index = {"1": 0, "2": 1, "3": 2, "4": 3}
    table = np.zeros((4, 4), dtype=np.int32)
    for mask in range(4):  # bit 0: seen 1, bit 1: seen 4
        for room, j in index.items():
            table[mask, j] = mask | (1 if room == "1" else 2 if room == "4" else 0)
    reference = DFA(("1", "2", "3", "4"), table, 0, [False, False, False, True])
    assert equivalent(dfa, reference)


def test_propositions_name_actions_and_missing_symbols_read_as_the_empty_letter(door):
    text = """HOA: v1 States: 2 Start: 0 AP: 1 "ad" Acceptance: 1 Inf(0)
    --BODY-- State: 0 [0] 1 [!0] 0 State: 1 {0} [t] 1 --END--"""
    task = task_from_hoa(parse_hoa(text), door.agent, door.environment)
    assert task.reads == "actions"
    assert task.symbols == door.agent.actions + door.environment.actions
    column = task.symbols.index("ad")
    assert task.next[0, column] == 1
    assert all(task.next[0, a] == 0 for a in range(len(task.symbols)) if a != column)  # [!0]: every other


def test_syntax_aliases_comments_escapes_state_labels_and_implicit_labels(door):
    text = r"""HOA: v1 /* a /* nested */ comment */
    name: "quote \" and backslash \\"
    Start: 0
    AP: 2 "at_1" "at_2"
    Alias: @one 0
    Alias: @two @one | 1
    Acceptance: 1 Inf(0)
    --BODY--
    State: [!@two] 0 "start"
    0
    State: 1 "implicit" {0}
    1 1 2 1
    State: 2 "labelled"
    [(@one & !1) | f] 1
    --END--"""
    automaton = parse_hoa(text)
    assert automaton.name == 'quote " and backslash \\'
    assert automaton.n_states == 3  # no States: header: one more than the highest state used
    task = task_from_hoa(automaton, door.agent, door.environment)
    assert task.states == ("start", "implicit", "labelled")
    assert task.next[0].tolist() == [-1, -1, 0, 0]    # [!(at_1 | at_2)]: rooms 3 and 4 stay
    assert task.next[1].tolist() == [1, 2, 1, 1]      # edge i is the letter with bitset i
    assert task.next[2].tolist() == [1, -1, -1, -1]


def test_multiple_starts_and_the_gisynth_initial_header(door):
    text = """HOA: v1 States: 2 Start: 0 Start: 1 AP: 1 "at_1" Acceptance: 1 Inf(0)
    --BODY-- State: 0 State: 1 {0} --END--"""
    assert task_from_hoa(parse_hoa(text), door.agent, door.environment).initial.all()
    mapped = text.replace("Acceptance:", 'gisynth-initial: "1" 1 "2" 0 "3" 0 "4" 0 Acceptance:')
    initial = task_from_hoa(parse_hoa(mapped), door.agent, door.environment).initial
    assert initial.tolist() == [[False, True], [True, False], [True, False], [True, False]]


def test_acceptance_t_and_f_and_disjunctions(door):
    def finals(acceptance, sets="{0}"):
        text = f"""HOA: v1 States: 2 Start: 0 AP: 1 "at_1" Acceptance: {acceptance}
        --BODY-- State: 0 State: 1 {sets} --END--"""
        return task_from_hoa(parse_hoa(text), door.agent, door.environment).final.tolist()

    assert finals("1 Inf(0)") == [False, True]
    assert finals("0 t", "") == [True, True]
    assert finals("0 f", "") == [False, False]
    assert finals("2 Inf(1) | (Inf(0))", "{0}") == [False, True]


def test_tokens_keep_lines_and_columns():
    tokens = tokenize('HOA: v1\n  States: 3 /* x\n y */ "s"')
    assert [(t.kind, t.value, t.line, t.column) for t in tokens] == [
        ("HEADER", "HOA", 1, 1), ("IDENT", "v1", 1, 6), ("HEADER", "States", 2, 3), ("INT", "3", 2, 11),
        ("STRING", "s", 3, 7), ("EOF", "", 3, 10)]


def test_label_evaluation():
    assert evaluate(("or", ("ap", 1), ("f",)), 0b10)
    assert not evaluate(("not", ("t",)), 0)
    assert evaluate(("val", 3), 3) and not evaluate(("val", 3), 1)


GOOD = 'HOA: v1\nStates: 2\nStart: 0\nAP: 1 "at_1"\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0\n[0] 1\nState: 1 {0}\n--END--\n'


@pytest.mark.parametrize("old, new, message", [
    ("HOA: v1", "HOA: v2", r"t.hoa:1:6: HOA: format version 'v2' is not supported"),
    ("Acceptance: 1 Inf(0)\n", "", r"t.hoa:5:1: HOA: missing header 'Acceptance:'"),
    ("Acceptance: 1 Inf(0)", "Acceptance: 2 Fin(0) | Fin(1)", r"t.hoa:5:1: HOA: this acceptance condition is not supported \(supported: t, f, .*co-Büchi\), parity min/max even/odd"),
    ("[0] 1", "[0] 1 {0}", r"t.hoa:8:1: HOA: transition-based acceptance is not supported"),
    ("[0] 1", "[0] 1\n[t] 0", r"t.hoa:9:1: HOA: nondeterministic: state 0 reads agent state '1' into both 1 \(line 8\) and 0"),
    ("[0] 1", "[0] 1&0", r"t.hoa:8:1: HOA: universal branching"),
    ("[0] 1", "[1] 1", r"t.hoa:8:2: HOA: atomic proposition 1 is not declared"),
    ("[0] 1", "[0] 5", r"t.hoa:8:1: HOA: edge target 5 is not below States: 2"),
    ('"at_1"', '"at_9"', r"t.hoa:4:1: HOA: proposition 'at_9' names no agent state of the game"),
    ('"at_1"', '"opne"', r"t.hoa:4:1: HOA: proposition 'opne' names no action of the game"),
    ('AP: 1 "at_1"', 'AP: 2 "at_1"', r"t.hoa:4:1: HOA: AP: declares 2 propositions but names 1"),
    ("States: 2", "States: 2\nFoo: 1", r"t.hoa:3:1: HOA: header Foo: is not known to gisynth"),
    ("State: 0\n", "State: 0 %\n", r"t.hoa:7:10: HOA: unexpected character '%'"),
    ("--BODY--", "/* open --BODY--", r"t.hoa:6:1: HOA: unterminated comment"),
    ("--END--\n", "", r"t.hoa:10:1: HOA: expected 'State:' or '--END--', found end of file"),
    ("--END--\n", "--END--\nHOA: v1", r"t.hoa:11:1: HOA: text after '--END--'"),
    ("State: 1 {0}", "State: 0 {0}", r"t.hoa:9:8: HOA: state 0 is defined twice \(first at line 7\)"),
    ("[0] 1", "[@x] 1", r"t.hoa:8:2: HOA: unknown alias @x"),
])
def test_errors_name_the_file_line_and_column(door, old, new, message):
    assert old in GOOD
    with pytest.raises(SpecError, match=message):
        task_from_hoa(parse_hoa(GOOD.replace(old, new, 1), Path("t.hoa")), door.agent, door.environment)


def test_a_spec_reads_its_task_from_a_hoa_file_beside_it(tmp_path):
    original = gisynth.load_spec(DOOR_SPECS / "opposite.yaml")
    (tmp_path / "f1_f4.hoa").write_text(F1_F4)
    text = (DOOR_SPECS / "opposite.yaml").read_text().replace("visit_all: [1, 2, 3, 4]", "hoa: f1_f4.hoa")
    (tmp_path / "spec.yaml").write_text(text)
    solution = gisynth.solve_spec(tmp_path / "spec.yaml")
    assert solution.game.task_states == ("0", "1", "2", "3")
    # The same task written out in the spec language gives the same verdicts.
    fsa = """fsa:
    states: [s0, s1, s4, s14]
    initial: [s0]
    final: [s14]
    reads: states
    missing: stay
    transitions: [[s0, 1, s1], [s0, 4, s4], [s1, 4, s14], [s4, 1, s14]]"""
    written = gisynth.loads_spec((DOOR_SPECS / "opposite.yaml").read_text().replace("visit_all: [1, 2, 3, 4]", fsa))
    expected = gisynth.solve_spec(written)
    assert [s.winning for s in solution.initial_states] == [s.winning for s in expected.initial_states]
    assert [s.rank for s in solution.initial_states] == [s.rank for s in expected.initial_states]
    assert 0 < solution.winning_fraction < gisynth.solve_spec(original).winning_fraction  # 1 must be re-entered


def test_missing_hoa_file_names_the_spec_line(tmp_path):
    text = (DOOR_SPECS / "opposite.yaml").read_text().replace("visit_all: [1, 2, 3, 4]", "hoa: nowhere.hoa")
    (tmp_path / "spec.yaml").write_text(text)
    with pytest.raises(SpecError, match=r"spec.yaml:25:8: task.hoa: no such HOA file .*nowhere.hoa"):
        gisynth.build_model(gisynth.load_spec(tmp_path / "spec.yaml"))


def test_no_propositions_and_no_reads_header_read_states(door):
    # docs/export.md: a file without gisynth-reads reads states when every proposition is at_q,
    # which holds of AP: 0 too (docs/spec.md, "Edge cases").
    text = """HOA: v1 States: 2 Start: 0 AP: 0 Acceptance: 1 Inf(0)
    --BODY-- State: 0 [t] 1 State: 1 {0} [t] 1 --END--"""
    task = task_from_hoa(parse_hoa(text), door.agent, door.environment)
    assert task.reads == "states" and task.symbols == door.agent.states
    assert task.next.tolist() == [[1, 1, 1, 1], [1, 1, 1, 1]]
    header = text.replace("AP: 0", 'AP: 0 gisynth-reads: actions')
    assert task_from_hoa(parse_hoa(header), door.agent, door.environment).reads == "actions"


@pytest.mark.parametrize("given", ["''", "sub", "/dev/null", "unreadable.hoa"])
def test_an_unusable_hoa_path_names_the_spec_line(tmp_path, monkeypatch, given):
    # Like a missing file: an empty path, a folder, a device or an unreadable file is an error in
    # the spec, at its task.hoa line and column, on one line (issue 29, item 8).
    (tmp_path / "sub").mkdir()
    (tmp_path / "unreadable.hoa").write_text(F1_F4)
    real_open = os.open

    def denied(path, *args, **kwargs):  # the tests may run as root, whom no mode stops
        if str(path).endswith("unreadable.hoa"):
            raise PermissionError(13, "Permission denied")
        return real_open(path, *args, **kwargs)

    monkeypatch.setattr(os, "open", denied)
    text = (DOOR_SPECS / "opposite.yaml").read_text().replace("visit_all: [1, 2, 3, 4]", f"hoa: {given}")
    (tmp_path / "spec.yaml").write_text(text)
    for command, code in (("solve", 2), ("check", 1)):  # to check, a HOA task it cannot read is a finding
        result = CliRunner().invoke(app, [command, str(tmp_path / "spec.yaml")])
        lines = (result.stdout + result.stderr).strip().splitlines()
        assert result.exit_code == code, result.output
        assert len(lines) == 1 and lines[0].startswith(f"{tmp_path / 'spec.yaml'}:25:8: error: task.hoa: "), lines
