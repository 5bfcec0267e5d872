"""``gisynth export dot|json|pgsolver|hoa`` at the edge: outputs, defaults, errors, exit codes."""

import json
import shutil

import pydot
import pytest
from conftest import DATA, DOOR_SPECS
from typer.testing import CliRunner

from gisynth.cli import app
from gisynth.report import graphviz

runner = CliRunner()
EXPORT = DATA / "export"
needs_graphviz = pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz's dot is not installed")


def run(*args):
    return runner.invoke(app, ["export", *args])


def one_line(result):
    return " ".join(result.output.split())


def test_dot_to_stdout_is_the_golden():
    result = run("dot", str(EXPORT / "corridor.yaml"), "--what", "strategy")
    assert result.exit_code == 0, result.output
    assert result.stdout == (EXPORT / "corridor.strategy.dot").read_text(encoding="utf-8")


def test_dot_without_spec_draws_the_builtin_door_game(tmp_path):
    target = tmp_path / "game.dot"
    result = run("dot", "-o", str(target))
    assert result.exit_code == 0, result.output
    assert pydot.graph_from_dot_data(target.read_text(encoding="utf-8"))
    assert "strategy (WS1* inside Attr(F)): 99 states" in target.read_text(encoding="utf-8")  # the default view


def test_dot_refuses_large_drawings():
    result = run("dot", str(DOOR_SPECS / "opposite.yaml"), "--what", "game", "--max-states", "50")
    assert result.exit_code == 2, result.output
    assert "the game has 327 states, more than --max-states 50 to draw" in one_line(result)


def test_unknown_what_is_a_usage_error():
    result = run("dot", "--what", "everything")
    assert result.exit_code == 2


def test_svg_without_graphviz_is_one_line_and_exit_2(monkeypatch, tmp_path):
    monkeypatch.setattr(graphviz.shutil, "which", lambda name: None)
    target = tmp_path / "g.svg"
    result = run("dot", str(EXPORT / "corridor.yaml"), "--format", "svg", "-o", str(target))
    assert result.exit_code == 2, result.output
    assert "needs Graphviz's 'dot' program, which is not installed" in one_line(result)
    assert result.stderr.startswith("gisynth: error: --format svg needs Graphviz"), result.stderr  # not the spec's error
    assert not target.exists()


@needs_graphviz
def test_svg_with_graphviz(tmp_path):
    target = tmp_path / "g.svg"
    result = run("dot", str(EXPORT / "evil.yaml"), "--format", "svg", "-o", str(target))
    assert result.exit_code == 0, result.output
    assert "<svg" in target.read_text(encoding="utf-8")


def test_json_is_the_golden():
    result = run("json", str(EXPORT / "evil.yaml"))
    assert result.exit_code == 0, result.output
    assert result.stdout == (EXPORT / "evil.game.json").read_text(encoding="utf-8")
    assert json.loads(result.stdout)["format"] == "gisynth-game"


def test_pgsolver_of_the_builtin_game():
    result = run("pgsolver")
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert lines[0] == "parity 328;" and lines[1] == '0 1 0 24,25 "(1, ad, 1, 1)";'
    assert lines[-2:] == ['327 1 1 327 "lose";', '328 2 0 328 "win";']


def test_hoa_is_the_golden(tmp_path):
    target = tmp_path / "task.hoa"
    result = run("hoa", str(EXPORT / "corridor.yaml"), "--what", "task", "-o", str(target))
    assert result.exit_code == 0, result.output
    assert target.read_text(encoding="utf-8") == (EXPORT / "corridor.task.hoa").read_text(encoding="utf-8")


def test_bad_spec_is_one_line_exit_2(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("agent: {states: [1]}\n")
    for command in ("dot", "json", "pgsolver", "hoa"):
        result = run(command, str(bad))
        assert result.exit_code == 2, (command, result.output)
        assert "missing required field" in one_line(result)


def test_unwritable_output_is_a_user_error(tmp_path):
    result = run("json", str(EXPORT / "corridor.yaml"), "-o", str(tmp_path / "missing" / "g.json"))
    assert result.exit_code == 2, result.output
    assert "cannot write" in one_line(result)


def test_too_large_game_for_json_is_refused():
    result = run("json", str(DOOR_SPECS / "opposite.yaml"), "--max-states", "10")
    assert result.exit_code == 2, result.output
    assert "Q0 alone has 24 states, over --max-states 10" in one_line(result)
