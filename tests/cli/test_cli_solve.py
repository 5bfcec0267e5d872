"""``gisynth solve`` at the edge: output, JSON report, exit codes, nothing half-written."""

import json

from conftest import DATA, DOOR_SPECS
from typer.testing import CliRunner

from gisynth.cli import app

runner = CliRunner()


def test_solve_shows_the_table_and_the_play():
    result = runner.invoke(app, ["solve", str(DOOR_SPECS / "opposite.yaml")])
    assert result.exit_code == 0, result.output
    assert "winning initial states: 6 of 24 (25%)" in result.output
    assert "fastest winning play (7 turns): (1, ad, 1, 1) -4-> (4, ad, 0, 14)" in result.output


def test_solve_without_spec_runs_the_builtin_example():
    result = runner.invoke(app, ["solve"])
    assert result.exit_code == 0, result.output
    assert "6 of 24" in result.output


def test_json_to_stdout_keeps_the_documented_names():
    result = runner.invoke(app, ["solve", str(DOOR_SPECS / "opposite.yaml"), "--json", "-"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["game"]["states"] > 0 and report["game"]["transitions"] > 0
    first = report["initial_states"][0]
    assert first == {"agent": "1", "environment": "ad", "task": "1", "winning": True, "rank": 7, "by_dead_end": False}
    assert report["winning_fraction"] == 0.25
    assert [s["player"] for s in report["play"]] == [1, 2, 1, 2, 1, 2, 1]
    assert report["play"][0] == {"player": 1, "action": "4",
                                 "state": {"agent": "4", "environment": "ad", "turn": 0, "task": "14"}}
    assert report["initial_states"][1]["rank"] is None
    assert report["play_end"] == "task"
    assert report["game"]["dead_ends"] == "agent-wins"
    assert report["game"]["dead_end_states"] == {"agent": 0, "environment": 0}


def test_json_file_is_byte_identical_across_runs(tmp_path):
    outputs = []
    for name in ("a.json", "b.json"):
        path = tmp_path / name
        assert runner.invoke(app, ["solve", str(DOOR_SPECS / "opposite.yaml"), "--json", str(path)]).exit_code == 0
        outputs.append(path.read_bytes())
    assert outputs[0] == outputs[1]


def test_bad_spec_is_one_line_exit_2_and_keeps_old_report(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text((DOOR_SPECS / "opposite.yaml").read_text().replace("visit_all: [1, 2, 3, 4]", "visit_all: [1, 9]"))
    report = tmp_path / "report.json"
    report.write_text("old")
    result = runner.invoke(app, ["solve", str(bad), "--json", str(report)])
    assert result.exit_code == 2
    assert "Traceback" not in result.output
    lines = [line for line in result.output.splitlines() if line.strip()]
    assert len(lines) == 1
    assert "bad.yaml:25:18:" in lines[0] and "task.visit_all[1]: unknown agent state '9'" in lines[0]
    assert report.read_text() == "old"


def test_max_states_and_missing_file_exit_2(tmp_path):
    result = runner.invoke(app, ["solve", str(DOOR_SPECS / "opposite.yaml"), "--max-states", "50"])
    assert result.exit_code == 2 and "more than 50 reachable states" in result.output
    result = runner.invoke(app, ["solve", str(tmp_path / "none.yaml")])
    assert result.exit_code == 2 and "no such file" in result.output
    result = runner.invoke(app, ["solve", str(tmp_path)])
    assert result.exit_code == 2 and "is a folder" in result.output


def test_unwritable_report_path_is_one_line_exit_2(tmp_path):
    result = runner.invoke(app, ["solve", "--json", str(tmp_path / "no" / "such" / "r.json")])
    assert result.exit_code == 2
    assert "r.json: error: cannot write: No such file or directory" in result.output
    assert "Traceback" not in result.output


STUCK = DATA / "dead_ends"


def test_a_win_by_a_stuck_environment_is_said_out_loud():
    result = runner.invoke(app, ["solve", str(STUCK / "stuck_environment.yaml")])
    assert result.exit_code == 0, result.output
    said = " ".join(result.output.split())
    assert "won by a dead end" in said
    assert "winning initial states: 2 of 3 (67%), 2 of them only because the environment can get stuck" in said
    assert ("dead ends: 2 environment states and 1 agent state have no move; task.dead_ends: agent-wins: "
            "a stuck environment is won by the agent (the paper's rule), a stuck agent loses") in said
    assert ("fastest winning play (4 turns): (1, a, 1, not reached) -2-> (2, a, 0, not reached) -go-> "
            "(2, b, 1, not reached) -1-> (1, b, 0, not reached) (the environment cannot move: the play ends "
            "in a dead end, the task not done)") in said


def test_dead_ends_in_the_json_report():
    report = json.loads(runner.invoke(app, ["solve", str(STUCK / "stuck_environment.yaml"), "--json", "-"]).stdout)
    assert report["play_end"] == "dead-end" and len(report["play"]) == 3
    assert report["initial_states"][0] == {"agent": "1", "environment": "a", "task": "not reached",
                                           "winning": True, "rank": 4, "by_dead_end": True}
    assert report["game"]["dead_ends"] == "agent-wins"
    assert report["game"]["dead_end_states"] == {"agent": 1, "environment": 2}


def test_dead_ends_agent_loses_counts_a_stuck_environment_as_a_loss():
    result = runner.invoke(app, ["solve", str(STUCK / "stuck_environment_loses.yaml"), "--json", "-"])
    report = json.loads(result.stdout)
    assert report["winning_fraction"] == 0.0 and report["play"] == [] and report["play_end"] is None
    assert report["game"]["dead_ends"] == "agent-loses"
    assert not any(s["by_dead_end"] for s in report["initial_states"])
