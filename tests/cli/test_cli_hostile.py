"""Hostile option values and outputs at the command line: usage errors from the options' own
validation, every output attempted, nothing written twice to stdout."""

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from gisynth.cli import app

runner = CliRunner()
ROOT = Path(__file__).resolve().parents[2]
WORDS = ROOT / "tests" / "inference" / "data" / "paper_sl3.txt"


@pytest.mark.parametrize("args, option", [
    (["learn", "--seed", "-1", "--games", "1"], "--seed"),
    (["simulate", "--seed", "-1"], "--seed"),
    (["simulate", "--time-limit", "inf"], "--time-limit"),
    (["simulate", "--time-limit", "nan"], "--time-limit"),
    (["simulate", "--dt", "inf"], "--dt"),
])
def test_bad_option_values_are_usage_errors(args, option):
    result = runner.invoke(app, args)
    assert result.exit_code == 2, result.output
    assert option in result.output and "Traceback" not in result.output


def test_a_time_limit_with_too_many_steps_is_refused_before_simulating():
    result = runner.invoke(app, ["simulate", "--time-limit", "1e9", "--dt", "0.001"])
    assert result.exit_code == 2
    assert result.output.strip().endswith("over the limit of 1,000,000")


def test_infer_refuses_two_reports_on_stdout():
    result = runner.invoke(app, ["infer", str(WORDS), "--class", "sl", "--k", "3", "--json", "-", "--dot", "-"])
    assert result.exit_code == 2
    assert "--json - and --dot - would both write to stdout" in result.output


def test_a_failed_first_write_does_not_lose_the_others(tmp_path):
    report, table = tmp_path / "report.json", tmp_path / "games.csv"
    result = runner.invoke(app, ["learn", "--games", "3", "--agent", "learning", "--save-model",
                                 str(tmp_path / "missing" / "model.json"), "--csv", str(table), "--json", str(report)])
    assert result.exit_code == 2
    assert "missing/model.json: error: cannot write" in result.output
    assert json.loads(report.read_text())  # the finished session's report is kept
    assert table.read_text().count("\n") >= 3


def test_each_failed_write_is_reported(tmp_path):
    result = runner.invoke(app, ["learn", "--games", "2", "--agent", "learning",
                                 "--csv", str(tmp_path / "no" / "a.csv"), "--json", str(tmp_path / "no" / "b.json")])
    assert result.exit_code == 2
    errors = [line for line in result.output.splitlines() if "cannot write" in line]
    assert len(errors) == 2 and "a.csv" in errors[0] and "b.json" in errors[1]
