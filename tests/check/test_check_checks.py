"""Each spec in tests/data/check/ holds one idea; its findings are pinned line for line.

The lines are what ``gisynth check`` prints from that folder (``file:line:col: level: message``),
and the exit code what it returns for that spec alone (docs/check.md).
"""

from pathlib import Path

import pytest
from conftest import DOOR_SPECS

from gisynth.check import (
    ERROR,
    INFO,
    WARNING,
    check_spec,
    check_specs,
    exit_code,
    text_line,
)

CHECK = Path(__file__).parent.parent / "data" / "check"

EXPECTED = [
    ('bad_hoa', 1, [
        "bad_hoa.hoa:10:1: error: HOA: nondeterministic: state 0 reads agent state '2' into both 1 (line 9) and 0 (give a deterministic automaton, e.g. from ltl2tgba -D or autfilt -D)",
    ]),
    ('broken_yaml', 2, [
        "broken_yaml.yaml:5:12: error: YAML syntax error: expected ',' or ']', but got ':'",
    ]),
    ('clean', 0, [
        'clean.yaml:12:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'clean.yaml:11:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('k_larger_than_needed', 0, [
        'k_larger_than_needed.yaml:11:27: info: adversary.k: declared SL_3 fits; the smallest k is 2 (a smaller k needs fewer observations)',
        'k_larger_than_needed.yaml:10:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('k_too_small', 1, [
        "k_too_small.yaml:11:27: error: adversary.k: declared SL_1 does not fit: the environment's language is SL_2 and not SL_1 (use k: 2)",
        'k_too_small.yaml:10:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('no_adversary', 0, [
        "no_adversary.yaml:3:1: info: no adversary class declared; the environment's language is SL_2 (adversary: {class: sl, k: 2} would fit)",
        'no_adversary.yaml:10:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('no_winning_start', 0, [
        'no_winning_start.yaml:13:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'no_winning_start.yaml:12:3: warning: task: no initial state is winning: the agent cannot force the task from its initial state',
    ]),
    ('nondeterministic', 1, [
        "nondeterministic.yaml:5:29: error: agent.transitions[1]: nondeterministic: 1 --go--> goes to both '2' and '1' (first defined at nondeterministic.yaml:5:17: agent.transitions[0])",
    ]),
    ('not_strictly_local', 1, [
        "not_strictly_local.yaml:12:27: error: adversary.k: declared SL_2, but the environment's language is not Strictly Local for any k (a string extension learner for SL cannot identify it)",
        'not_strictly_local.yaml:11:3: info: task: 2 of 2 initial states are winning',
    ]),
    ('outside_alphabet', 1, [
        'outside_alphabet.yaml:11:40: error: adversary.alphabet: the environment takes actions outside the declared alphabet: b',
        'outside_alphabet.yaml:10:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('sp_class', 0, [
        'sp_class.yaml:11:20: info: adversary.class: class sp is not checked (only sl is decided)',
        'sp_class.yaml:10:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('task_never_done', 0, [
        "task_never_done.yaml:10:21: warning: task.fsa.states[1]: task state 'done' is not reachable from the task's initial states",
        'task_never_done.yaml:12:12: warning: task.fsa.final: no final task state is reachable: the task can never be done',
        'task_never_done.yaml:16:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'task_never_done.yaml:9:3: warning: task: no initial state is winning: the agent cannot force the task from any of its 2 initial states',
    ]),
    ('unknown_field', 1, [
        "unknown_field.yaml:5:11: error: agent.intial: unknown field 'intial' (did you mean 'initial', 'silent'?)",
    ]),
    ('unknown_state', 1, [
        "unknown_state.yaml:5:17: error: agent.transitions[0].to: unknown state '3' (known: 1, 2)",
    ]),
    ('unreachable_agent_state', 0, [
        "unreachable_agent_state.yaml:4:18: warning: agent.states[2]: state '3' is not reachable from the initial states (remove it or add a move into it)",
        'unreachable_agent_state.yaml:11:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'unreachable_agent_state.yaml:10:3: info: task: the initial state is winning',
    ]),
    ('unreachable_environment_state', 0, [
        "unreachable_environment_state.yaml:7:18: warning: environment.states[2]: state 'z' is not reachable from the initial states (remove it or add a move into it)",
        'unreachable_environment_state.yaml:12:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'unreachable_environment_state.yaml:11:3: info: task: 2 of 2 initial states are winning',
    ]),
    ('unreachable_task_state', 0, [
        "unreachable_task_state.yaml:10:27: warning: task.fsa.states[2]: task state 'lost' is not reachable from the task's initial states",
        'unreachable_task_state.yaml:16:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'unreachable_task_state.yaml:9:3: info: task: 2 of 2 initial states are winning',
    ]),
]


def test_every_spec_in_the_folder_is_pinned():
    assert sorted(p.stem for p in CHECK.glob("*.yaml")) == sorted(name for name, _, _ in EXPECTED)


@pytest.mark.parametrize("name, code, lines", EXPECTED, ids=[case[0] for case in EXPECTED])
def test_findings_line_for_line(monkeypatch, name, code, lines):
    monkeypatch.chdir(CHECK)
    result = check_spec(f"{name}.yaml")
    assert [text_line(f) for f in result.findings] == lines
    assert exit_code(result.findings, not result.readable) == code


def test_door_specs_are_clean_and_opposite_is_winnable():
    results = check_specs(sorted(DOOR_SPECS.glob("*.yaml")))
    findings = [f for r in results for f in r.findings]
    assert exit_code(findings, False) == 0
    assert {f.level for f in findings} <= {INFO, WARNING}
    winnable = {r.file.stem: not any(f.level == WARNING for f in r.findings) for r in results}
    assert winnable == {"adjacent": False, "general": False, "opposite": True}  # as in the paper


def test_levels_order_and_exit_codes():
    result = check_spec(CHECK / "k_too_small.yaml")
    error, info = result.findings
    assert error.level == ERROR and error.at_least(WARNING) and not info.at_least(WARNING)
    assert exit_code([info], unreadable=False) == 0 and exit_code([error], unreadable=False) == 1
    assert exit_code([], unreadable=True) == 2
