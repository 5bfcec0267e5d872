"""GR(1) (patrol beside ``task.assume``) through the commands: both backends solve the gallery
spec the same way, the assumption is what wins it, the strategy exports with its guarantee, and
the environment's counter-strategy (with its assumption counter) exports and explains a lost one,
and what gisynth cannot write for GR(1) (HOA, PGSolver) is one line, exit 2."""

import json

import pytest
from conftest import ROOT
from typer.testing import CliRunner

from gisynth.cli import app

runner = CliRunner()
PATROL = ROOT / "specs" / "gallery" / "patrol_assume.yaml"


@pytest.mark.parametrize("backend", ["explicit", "symbolic"])
def test_the_assumption_wins_the_patrol(backend, tmp_path):
    won = runner.invoke(app, ["solve", str(PATROL), "--backend", backend])
    assert won.exit_code == 0, won.output
    assert "winning initial states: 1 of 1" in won.output
    bare = tmp_path / "bare.yaml"
    bare.write_text(PATROL.read_text().replace("  assume: [H]\n", ""))
    lost = runner.invoke(app, ["solve", str(bare), "--backend", backend])
    assert "winning initial states: 0 of 1" in lost.output, lost.output


def test_the_strategy_exports_with_the_gr1_guarantee():
    table = json.loads(runner.invoke(app, ["export", "strategy", str(PATROL)]).output)
    assert table["objective"]["kind"] == "gr1" and "assumptions" in table["objective"]["guarantee"]
    assert table["starts"] and table["covers"]["game_states"] == 1056
    check = runner.invoke(app, ["check", str(PATROL)])
    assert check.exit_code == 0 and "the initial state is winning" in check.output


def parked(folder):
    """A GR(1) spec the agent loses: the obstacle may park between A and B, which it is assumed to visit."""
    spec = folder / "parked.yaml"
    spec.write_text("agent:\n  grid: {map: &map \"#####\\n#A.B#\\n#####\\n\", stay: true}\n  initial: [A]\n"
                    "environment:\n  grid: {map: *map}\n  silent: wait\n  initial: [r1c2]\n"
                    "task:\n  patrol: [A, B]\n  assume: [r1c2]\n")
    return spec


def test_view_shows_a_lost_gr1_spec_with_its_spoiling_play(tmp_path):
    page = tmp_path / "page.html"
    result = runner.invoke(app, ["view", str(parked(tmp_path)), "-o", str(page)])
    assert result.exit_code == 0, result.output
    assert "spoiled-cycle" in page.read_text()


@pytest.mark.parametrize("output_format", ["json", "python", "mealy", "dot"])
def test_the_counter_strategy_exports_against_gr1(output_format, tmp_path):
    spec = parked(tmp_path)
    spec.write_text(spec.read_text().replace("assume: [r1c2]", "assume: [r1c2, r1c2]"))  # two: a counter
    result = runner.invoke(app, ["export", "counterstrategy", str(spec), "--format", output_format])
    assert result.exit_code == 0, result.output
    if output_format == "json":
        table = json.loads(result.output)
        assert table["objective"]["kind"] == "gr1" and table["starts"]
        assert all(row["task"].endswith(("[assume 0]", "[assume 1]")) for row in table["moves"] + table["replies"])


def test_solve_explains_a_lost_gr1_spec(tmp_path):
    result = runner.invoke(app, ["solve", str(parked(tmp_path)), "--explain", "--repairs", "1"])
    assert result.exit_code == 0, result.output
    assert "the patrol's round" in result.output and "task.assume" in result.output
    assert "then forever, a cycle" in result.output and "repair:" in result.output


@pytest.mark.parametrize("command", [["export", "hoa"], ["export", "pgsolver"]])
def test_what_gr1_cannot_write_is_one_line(command, tmp_path):
    spec = parked(tmp_path)
    result = runner.invoke(app, [command[0], *command[1:], str(spec)])
    assert result.exit_code == 2, result.output
    assert result.output.strip().count("\n") == 0 and "GR(1)" in result.output


@pytest.mark.parametrize("change, message", [
    (("assume: [H]", "assume: [Hx]"), "24:12: error: task.assume[0]: unknown environment state 'Hx' (did you mean 'H'?)"),
    (("patrol: [A, B]", "reach: [A]"), "23:3: error: task: assume (the environment's liveness, GR(1)) goes beside patrol only"),
])
def test_check_and_both_backends_refuse_a_bad_assumption_alike(change, message, tmp_path):
    spec = tmp_path / "bad.yaml"
    spec.write_text(PATROL.read_text().replace(*change))
    check = runner.invoke(app, ["check", str(spec)])
    assert check.exit_code == 1 and f"bad.yaml:{message}" in check.output, check.output
    for backend in ("explicit", "symbolic"):
        solve = runner.invoke(app, ["solve", str(spec), "--backend", backend])
        assert solve.exit_code == 2 and solve.output.strip() == f"{spec}:{message}", solve.output


def test_learn_refuses_a_gr1_task_in_one_line(tmp_path):
    spec = tmp_path / "learn.yaml"
    spec.write_text(PATROL.read_text() + "adversary: {class: sl, k: 2}\n")
    result = runner.invoke(app, ["learn", str(spec), "--games", "1"])
    assert result.exit_code == 2, result.output
    assert result.output.strip().count("\n") == 0
    assert "learn.yaml:24:11: error: task.assume: learning on a GR(1) task" in result.output
