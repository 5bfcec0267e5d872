"""``gisynth simulate`` at the edge: outputs, byte-stable files, refusals and exit codes."""

from __future__ import annotations

import json
import re
from pathlib import Path

from typer.testing import CliRunner

from gisynth.cli import app

runner = CliRunner()
OPPOSITE_SPEC = Path(__file__).resolve().parents[2] / "specs" / "door_robot" / "opposite.yaml"
OPPOSITE_MOVES = ["--moves", "4,2,1,3", "--start", "1", "--closed", "ad,ae,ce,ef"]


def _one_line_error(result) -> str:
    lines = [line for line in result.output.splitlines() if line.strip()]
    assert len(lines) == 1, result.output
    assert "Traceback" not in result.output
    return lines[0]


def test_moves_write_png_csv_json_and_show_the_table(tmp_path):
    png, csv, js = tmp_path / "play.png", tmp_path / "play.csv", tmp_path / "play.json"
    result = runner.invoke(app, ["simulate", *OPPOSITE_MOVES, "--plot", str(png), "--csv", str(csv), "--json", str(js)])
    assert result.exit_code == 0, result.output
    assert png.read_bytes().startswith(b"\x89PNG")
    assert csv.read_text().startswith("t,x,y,theta,room,move\n")
    assert json.loads(js.read_text())["realized"] is True
    for move in ("1 -> 4", "4 -> 2", "2 -> 1", "1 -> 3"):
        assert move in result.output
    assert "every move realized: 4 of 4 moves" in result.output


def test_same_seed_gives_byte_identical_files(tmp_path):
    outputs = []
    for run, seed in (("a", "7"), ("b", "7"), ("c", "8")):
        csv, js = tmp_path / f"{run}.csv", tmp_path / f"{run}.json"
        result = runner.invoke(app, ["simulate", *OPPOSITE_MOVES, "--seed", seed, "--csv", str(csv), "--json", str(js)])
        assert result.exit_code == 0, result.output
        outputs.append((csv.read_bytes(), js.read_bytes()))
    assert outputs[0] == outputs[1]
    assert outputs[0][0] != outputs[2][0]


def test_play_from_a_solve_report(tmp_path):
    report = tmp_path / "solve.json"
    solved = runner.invoke(app, ["solve", str(OPPOSITE_SPEC), "--json", str(report)])
    assert solved.exit_code == 0, solved.output
    result = runner.invoke(app, ["simulate", "--play", str(report), "--csv", "-"])
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert lines[0] == "t,x,y,theta,room,move" and lines[1].startswith("0.000000,")
    assert lines[-1].split(",")[4] == json.loads(report.read_text())["play"][-1]["state"]["agent"]


def test_a_play_that_ends_in_a_dead_end_says_so(tmp_path):
    report = tmp_path / "solve.json"
    assert runner.invoke(app, ["solve", str(OPPOSITE_SPEC), "--json", str(report)]).exit_code == 0
    document = json.loads(report.read_text())
    document["play_end"] = "dead-end"  # as solve writes it when the environment gets stuck
    report.write_text(json.dumps(document))
    out = tmp_path / "run.json"
    result = runner.invoke(app, ["simulate", "--play", str(report), "--json", str(out)])
    assert result.exit_code == 0, result.output
    said = " ".join(result.output.split())
    assert "every move realized, then the play ended in a dead end (the environment cannot move): 4 of 4" in said
    assert json.loads(out.read_text())["dead_end"] is True


def test_a_spec_whose_environment_gets_stuck_says_so():
    stuck = Path(__file__).resolve().parents[1] / "data" / "dead_ends" / "stuck_doors.yaml"
    result = runner.invoke(app, ["simulate", str(stuck)])
    assert result.exit_code == 0, result.output
    assert "every move realized, then the play ended in a dead end (the environment cannot move): 1 of 1 moves" \
        in " ".join(result.output.split())


def test_spec_uses_the_pipelines_fastest_play():
    result = runner.invoke(app, ["simulate", str(OPPOSITE_SPEC)])
    assert result.exit_code == 0, result.output
    assert "every move realized: 4 of 4 moves" in result.output


def test_gif(tmp_path):
    gif = tmp_path / "move.gif"
    result = runner.invoke(app, ["simulate", "--moves", "4", "--start", "1", "--gif", str(gif)])
    assert result.exit_code == 0, result.output
    assert gif.read_bytes().startswith(b"GIF89a")


def test_move_through_a_closed_door_is_refused(tmp_path):
    csv = tmp_path / "old.csv"
    csv.write_text("old")
    result = runner.invoke(app, ["simulate", "--moves", "4,2", "--start", "1", "--closed", "ad,af", "--csv", str(csv)])
    assert result.exit_code == 2
    assert _one_line_error(result) == "gisynth: error: moves[1]: move 4 -> 2 goes through closed door f (closed: a, f)"
    assert csv.read_text() == "old"


def test_option_errors():
    cases = [
        (["--moves", "4"], "gisynth: error: --moves needs --start ROOM (the room the robot starts in)"),
        (["--moves", "4", "--start", "1", "--play", "x.json"], "gisynth: error: give either --play or --moves, not both"),
        (["--closed", "ad"], "gisynth: error: --closed goes with --moves (a --play names its closed doors itself)"),
        (["--moves", "4,7", "--start", "1"], "gisynth: error: moves[1]: unknown room '7' (known: 1, 2, 3, 4)"),
        (["--play", "missing.json"], "missing.json: error: no such file"),
    ]
    for args, message in cases:
        result = runner.invoke(app, ["simulate", *args])
        assert result.exit_code == 2, (args, result.output)
        assert _one_line_error(result) == message


def test_a_move_not_realized_exits_1():
    result = runner.invoke(app, ["simulate", "--moves", "4,2", "--start", "1", "--time-limit", "1"])
    assert result.exit_code == 1
    assert "not reached" in result.output and "the play was not realized: 1 of 2 moves" in result.output


def test_cli_defaults_are_the_librarys():
    from gisynth.cli import simulate as command
    from gisynth.hybrid.execution import DEFAULT_DT, DEFAULT_TIME_LIMIT
    assert (command._DEFAULT_DT, command._DEFAULT_TIME_LIMIT) == (DEFAULT_DT, DEFAULT_TIME_LIMIT)


def _spec_with_world(tmp_path: Path, edit=lambda text: text) -> Path:
    """The Opposite spec with the default door world pasted in as its world: section."""
    from importlib import resources
    world = (resources.files("gisynth") / "data" / "door_world.yaml").read_text()
    path = tmp_path / "with_world.yaml"
    path.write_text(OPPOSITE_SPEC.read_text() + "\n" + edit(world[world.index("world:"):]))
    return path


def test_spec_with_a_world_section(tmp_path):
    result = runner.invoke(app, ["simulate", str(_spec_with_world(tmp_path)), "--start", "2"])
    assert result.exit_code == 0, result.output
    assert "start: room 2" in result.output and "every move realized" in result.output


def test_spec_world_errors_point_into_the_spec(tmp_path):
    moved = _spec_with_world(tmp_path, lambda w: w.replace("[[2.685, 0.182]", "[[2.685, 0.19]"))
    result = runner.invoke(app, ["simulate", str(moved)])
    assert result.exit_code == 2
    line = _one_line_error(result)
    assert re.fullmatch(r".*with_world\.yaml:\d+:\d+: error: world\.doors\.a: door a does not lie on the wall "
                        r"shared by rooms 1 and 2", line), line
    no_door_c = _spec_with_world(tmp_path, lambda w: "\n".join(x for x in w.splitlines() if not x.strip().startswith("c:")))
    result = runner.invoke(app, ["simulate", str(no_door_c)])
    assert result.exit_code == 2
    assert re.fullmatch(r".*with_world\.yaml:\d+:\d+: error: agent: move 2 -> 3 has no door in the world "
                        r"\(doors of room 2: a, f\)", _one_line_error(result))


def test_a_terminal_sees_each_move_driven(monkeypatch):
    import importlib
    import io

    from rich.console import Console

    stream = io.StringIO()
    monkeypatch.setattr(importlib.import_module("gisynth.cli.app"), "err_console",
                        Console(file=stream, force_terminal=True, width=100))
    result = runner.invoke(app, ["simulate", *OPPOSITE_MOVES])
    assert result.exit_code == 0, result.output
    assert "driving the robot" in stream.getvalue() or "move 1 of 4" in stream.getvalue()


def test_csv_on_stdout_still_ends_with_the_verdict_on_stderr():
    result = runner.invoke(app, ["simulate", *OPPOSITE_MOVES, "--csv", "-"])
    assert result.exit_code == 0, result.output
    assert result.stdout.startswith("t,x,y,theta,room,move\n")
    assert result.stderr.startswith("every move realized: 4 of 4 moves, ")
