"""``gisynth check`` at the edge: lines on stdout, exit codes 0/1/2, GitHub format, levels."""

from pathlib import Path

import pytest
from conftest import DOOR_SPECS
from typer.testing import CliRunner

from gisynth.cli import app

runner = CliRunner()
CHECK = Path(__file__).parent.parent / "data" / "check"


@pytest.fixture(autouse=True)
def in_check_folder(monkeypatch):
    monkeypatch.chdir(CHECK)


def run(*args):
    return runner.invoke(app, ["check", *args])


def test_clean_spec_exits_0_with_info_lines():
    result = run("clean.yaml")
    assert result.exit_code == 0, result.output
    assert result.stdout.splitlines() == [
        "clean.yaml:12:27: info: adversary.k: declared SL_1 fits and is the smallest k",
        "clean.yaml:12:12: info: adversary: gisynth learn can run (A2^(0): 2 states, G^(0): 10 states)",
        "clean.yaml:11:3: info: task: 4 of 4 initial states are winning",
    ]


def test_warnings_do_not_fail():
    result = run("no_winning_start.yaml", "--level", "warning")
    assert result.exit_code == 0, result.output
    assert result.stdout == ("no_winning_start.yaml:4:12: warning: agent.states[0]: 1 reachable game state leaves "
                             "the agent without a move, e.g. (1, x, 1, not reached): the agent loses there "
                             "(give the agent a move from state '1')\n"
                             "no_winning_start.yaml:12:3: warning: task: no initial state is winning: "
                             "the agent cannot force the task from its initial state\n")


def test_an_error_finding_exits_1():
    result = run("clean.yaml", "nondeterministic.yaml", "--level", "error")
    assert result.exit_code == 1, result.output
    assert result.stdout == ("nondeterministic.yaml:5:29: error: agent.transitions[1]: nondeterministic: 1 --go--> "
                             "goes to both '2' and '1' (first defined at nondeterministic.yaml:5:17: agent.transitions[0])\n")


def test_an_unreadable_spec_exits_2_and_the_others_are_still_checked():
    result = run("broken_yaml.yaml", "nondeterministic.yaml", "missing.yaml", "--level", "error")
    assert result.exit_code == 2, result.output
    assert result.stdout.splitlines() == [
        "broken_yaml.yaml:5:12: error: YAML syntax error: expected ',' or ']', but got ':'",
        "nondeterministic.yaml:5:29: error: agent.transitions[1]: nondeterministic: 1 --go--> goes to both '2' and "
        "'1' (first defined at nondeterministic.yaml:5:17: agent.transitions[0])",
        "missing.yaml: error: no such file",
    ]


def test_github_annotations():
    result = run("--format", "github", "unreachable_agent_state.yaml", "outside_alphabet.yaml")
    assert result.exit_code == 1, result.output
    assert result.stdout.splitlines() == [
        "::warning file=unreachable_agent_state.yaml,line=4,col=18::agent.states[2]: state '3' is not reachable "
        "from the initial states (remove it or add a move into it)",
        "::notice file=unreachable_agent_state.yaml,line=11,col=27::adversary.k: declared SL_1 fits and is the smallest k",
        "::notice file=unreachable_agent_state.yaml,line=11,col=12::adversary: gisynth learn can run (A2^(0): 1 states, "
        "G^(0): 5 states)",
        "::notice file=unreachable_agent_state.yaml,line=10,col=3::task: the initial state is winning",
        "::error file=outside_alphabet.yaml,line=11,col=40::adversary.alphabet: the environment takes actions "
        "outside the declared alphabet: b",
        "::error file=outside_alphabet.yaml,line=11,col=40::adversary.alphabet: gisynth learn cannot run: the "
        "environment takes actions outside the declared alphabet: b",
        "::notice file=outside_alphabet.yaml,line=10,col=3::task: 4 of 4 initial states are winning",
    ]


def test_the_shipped_door_specs_pass():
    result = run(*[str(p) for p in sorted(DOOR_SPECS.glob("*.yaml"))])
    assert result.exit_code == 0, result.output
    assert result.stdout.count(": warning: ") == 2  # Adjacent and General cannot be won (Sec. VI)


def test_a_too_small_game_budget_is_an_error():
    result = run("clean.yaml", "--max-states", "5", "--level", "error")
    assert result.exit_code == 1, result.output
    assert result.stdout == ("clean.yaml:12:12: error: adversary: gisynth learn cannot run: the game has more than "
                             "5 reachable states (raise --max-states, or shrink the spec)\n"
                             "clean.yaml: error: the game has more than 5 reachable states "
                             "(raise --max-states, or shrink the spec)\n")


def test_no_spec_is_a_usage_error():
    assert run().exit_code == 2
