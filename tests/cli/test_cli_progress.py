"""Progress on stderr (cli/app.progress): drawn on a terminal, never in pipes or with --quiet."""

import importlib
import io

import pytest
from rich.console import Console
from typer.testing import CliRunner

import gisynth
from gisynth.cli import app as cli_app

conventions = importlib.import_module("gisynth.cli.app")  # the module (gisynth.cli.app the attribute is the typer app)

runner = CliRunner()


@pytest.fixture
def terminal(monkeypatch):
    """stderr as a terminal: what the progress display writes there."""
    stream = io.StringIO()
    monkeypatch.setattr(conventions, "err_console", Console(file=stream, force_terminal=True, width=100))
    return stream


@pytest.mark.parametrize("args, shown", [(["learn", "--games", "3"], "playing"),
                                         (["solve"], "reading the spec"),
                                         (["export", "dot"], "building the drawing")])
def test_a_terminal_sees_the_stages(terminal, args, shown):
    result = runner.invoke(cli_app, args)
    assert result.exit_code == 0, result.output
    assert shown in terminal.getvalue()  # the first stage; later ones show when they last long enough


def test_quiet_turns_progress_off(terminal):
    assert runner.invoke(cli_app, ["--quiet", "learn", "--games", "3"]).exit_code == 0
    assert terminal.getvalue() == ""


def test_a_pipe_gets_no_progress():
    result = runner.invoke(cli_app, ["learn", "--games", "3"])
    assert "playing" not in result.stderr and "\x1b" not in result.stderr


def test_the_pipeline_reports_its_stages_without_printing(capsys):
    heard = []
    gisynth.solve_spec(gisynth.builtin_spec_path(), on_stage=heard.append)
    assert heard == ["compiling the game", "solving", "finding a fastest play"]
    assert capsys.readouterr() == ("", "")
