"""``learn`` with the tier of a TSL adversary learned (``class: tsl`` without ``tier``): the agent
starts on every symbol, rebuilds its game when the tier shrinks, and its report says the tier and
the turn at which the data identified it, or that it is not yet identified."""

from __future__ import annotations

from functools import cache

import pytest

from conftest import ROOT
from typer.testing import CliRunner

import gisynth
from gisynth.cli import app
from gisynth.errors import LearnError
from gisynth.learn.experiment import Experiment, prepare
from gisynth.learn.session import Session
from gisynth.report.learning import tier_line

SPEC = ROOT / "specs" / "learning" / "tier_learned.yaml"


@cache
def setup():
    return prepare(gisynth.load_spec(SPEC))


def session(games: int, agent: str = "learning"):
    s = setup()
    run = Session(s.true_game, s.true_region, s.hypothesis, agent, "random", 0, tier_games=s.tier_games)
    return run, run.run(games)


def test_the_agent_learns_the_tier_and_the_grammar_and_says_when():
    run, report = session(40)
    assert report.tier == ("close_a", "close_b")  # close_c is free: the keeper's rule never looks at it
    assert report.tier_identified_at_turn is not None and report.identified_at_turn is not None
    assert 0 < report.tier_identified_at_turn <= report.identified_at_turn <= report.turns
    assert report.over_general == 0
    assert run.hypothesis.acceptor.tier == {"close_a", "close_b"}  # the game it plans on is the tier's
    assert "identified by the data at turn" in tier_line("learning", report)


def test_before_the_data_identifies_the_tier_the_report_says_so():
    run, report = session(1)
    assert report.tier == ("close_a", "close_b", "close_c")  # still every door
    assert report.tier_identified_at_turn is None
    assert tier_line("learning", report) == ("learning: learned tier {close_a, close_b, close_c}: "
                                             "tier and grammar not yet identified by the data")


def test_only_the_learning_agent_learns_the_tier():
    assert session(3, "no-learning")[1].tier is None and session(3, "full-knowledge")[1].tier is None


def test_the_cli_prints_the_tier_line_and_refuses_a_model_file(tmp_path):
    runner = CliRunner()
    done = runner.invoke(app, ["learn", str(SPEC), "--games", "40", "--adversary", "random", "--agent", "learning",
                               "--json", str(tmp_path / "r.json")])
    assert done.exit_code == 0, done.output
    assert "learning: learned tier {close_a, close_b}: tier and grammar identified by the data at turn" in done.output
    assert '"tier_identified_at_turn"' in (tmp_path / "r.json").read_text()
    refused = runner.invoke(app, ["learn", str(SPEC), "--games", "1", "--save-model", str(tmp_path / "m.json")])
    assert refused.exit_code == 2 and len(refused.output.strip().splitlines()) == 1, refused.output
    assert "--save-model needs the tier" in refused.output


SMALL = """agent:
  states: [1, 2]
  transitions: [[1, go, 2]]
environment:
  states: [x, y]
  transitions: {moves}
  silent: eps
task:
  reach: [2]
adversary:
  class: tsl
  k: 2
"""
MOVES = "[[x, a, y], [y, b, x]]"


@pytest.mark.parametrize(("extra", "message"), [
    ("  tier: [a, eps]\n",  # the silent action is no symbol of the adversary
     "small.yaml:13:13: error: adversary.tier[1]: unknown environment action 'eps' (known: a, b)"),
    ("  tier: [a, z]\n", "small.yaml:13:13: error: adversary.tier[1]: unknown environment action 'z'"),
    ("--tier a,z", "small.yaml:11:3: error: adversary.tier: tier symbols z are not symbols of the adversary"),
    ("  alphabet: []\n", "small.yaml:13:13: error: adversary.alphabet: tuple should have at least 1 item"),
    ("  tier: []\n", "small.yaml:13:9: error: adversary.tier: class tsl with an empty tier"),
    ("", None),  # the tier is learned
])
def test_bad_tiers_and_alphabets_get_one_line(tmp_path, extra, message):
    path = tmp_path / "small.yaml"
    flag = extra.startswith("--")
    path.write_text(SMALL.format(moves=MOVES) + ("" if flag else extra))
    result = CliRunner().invoke(app, ["learn", str(path), "--games", "1", *(extra.split() if flag else ())])
    if message is None:
        assert result.exit_code == 0, result.output
        return
    assert result.exit_code == 2 and len(result.output.strip().splitlines()) == 1, result.output
    assert result.output.startswith(str(tmp_path / message)), result.output


def test_class_tsl_over_an_empty_alphabet_gets_one_line(tmp_path):
    path = tmp_path / "only_silent.yaml"
    path.write_text(SMALL.format(moves="[]"))
    result = CliRunner().invoke(app, ["learn", str(path), "--games", "1"])
    assert result.exit_code == 2 and len(result.output.strip().splitlines()) == 1, result.output
    assert "only_silent.yaml:11:3: error: adversary.alphabet: class tsl over an empty alphabet" in result.output


def test_a_sweep_or_any_caller_with_an_initial_model_is_refused_too():
    s = setup()
    with pytest.raises(LearnError, match="an initial switching function .* needs the tier"):
        Experiment(s, initial_switching=s.hypothesis.full_switching()).run(1)
