"""The conventions every command shares (cli/app.py): error lines, pipes, --quiet, stdin, -V, -h."""

import json
import re
import subprocess
import sys

import pytest
from conftest import DATA, DOOR_SPECS
from typer.testing import CliRunner

import gisynth
from gisynth.cli import app

runner = CliRunner()
OPPOSITE = str(DOOR_SPECS / "opposite.yaml")
ERROR_LINE = re.compile(r"^[^\s:][^:]*(:\d+(:\d+)?)?: error: \S.*\n$")


def _bad_spec(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text((DOOR_SPECS / "opposite.yaml").read_text().replace("visit_all: [1, 2, 3, 4]", "visit_all: [1, 9]"))
    return bad


@pytest.mark.parametrize("command", [["solve"], ["learn", "--games", "1"], ["export", "json"], ["export", "dot"],
                                     ["export", "pgsolver"], ["export", "hoa"], ["simulate"], ["check"]])
def test_every_command_reports_a_bad_spec_in_the_compiler_format(tmp_path, command):
    result = runner.invoke(app, [*command, str(_bad_spec(tmp_path))])
    assert result.exit_code == (1 if command == ["check"] else 2), result.output
    stream = result.stdout if command == ["check"] else result.stderr
    assert ERROR_LINE.match(stream), stream
    assert stream.startswith(f"{tmp_path / 'bad.yaml'}:25:18: error: task.visit_all[1]: unknown agent state '9'")


def test_an_error_without_a_file_names_the_program():
    result = runner.invoke(app, ["simulate", "--moves", "4"])
    assert result.exit_code == 2
    assert result.stderr == "gisynth: error: --moves needs --start ROOM (the room the robot starts in)\n"


def test_piped_output_is_never_wrapped_or_cut():
    # CliRunner's stdout is not a terminal, exactly like `| cat`
    solved = runner.invoke(app, ["solve"]).stdout.splitlines()
    assert solved[0] == ("door-robot-opposite: 327 states, 933 transitions, attractor 183 states, max rank 7")
    assert any(line.startswith("fastest winning play (7 turns): (1, ad, 1, 1) -4-> ") and line.endswith("-3-> (3, ae, 0, 1234)")
               for line in solved)
    learned = runner.invoke(app, ["learn", "--games", "2"]).stdout
    assert "no-learning" in learned and "full-knowledge" in learned and "…" not in learned


def test_require_gives_ltlsynt_exit_codes(tmp_path):
    assert runner.invoke(app, ["solve", OPPOSITE, "--require", "any"]).exit_code == 0
    assert runner.invoke(app, ["solve", OPPOSITE, "--require", "all"]).exit_code == 1
    assert runner.invoke(app, ["solve", OPPOSITE]).exit_code == 0
    lost = runner.invoke(app, ["solve", str(DATA / "check" / "no_winning_start.yaml"), "--require", "any"])
    assert lost.exit_code == 1, lost.output
    assert runner.invoke(app, ["solve", str(_bad_spec(tmp_path)), "--require", "any"]).exit_code == 2


def test_quiet_prints_nothing_but_writes_and_answers(tmp_path):
    report = tmp_path / "r.json"
    result = runner.invoke(app, ["--quiet", "solve", OPPOSITE, "--json", str(report), "--require", "all"])
    assert result.exit_code == 1
    assert result.stdout == "" and result.stderr == ""
    assert json.loads(report.read_text())["winning_fraction"] == 0.25
    assert runner.invoke(app, ["-q", "check", OPPOSITE]).stdout == ""


def test_a_spec_is_read_from_stdin():
    text = (DOOR_SPECS / "opposite.yaml").read_text()
    solved = runner.invoke(app, ["solve", "-", "--json", "-"], input=text)
    assert solved.exit_code == 0, solved.output
    assert json.loads(solved.stdout)["winning_fraction"] == 0.25
    checked = runner.invoke(app, ["check", "-"], input=text)
    assert checked.exit_code == 0 and checked.stdout.startswith("<stdin>:"), checked.output
    broken = runner.invoke(app, ["solve", "-"], input="agent: [")
    assert broken.exit_code == 2 and broken.stderr.startswith("<stdin>:"), broken.output


def test_version_and_short_help():
    for flag in ("--version", "-V"):
        result = runner.invoke(app, [flag])
        assert result.exit_code == 0 and result.stdout == f"gisynth {gisynth.__version__}\n"
    assert "Usage:" in runner.invoke(app, ["solve", "-h"]).stdout
    assert "Usage:" in runner.invoke(app, ["export", "dot", "-h"]).stdout


def test_shell_completion_is_offered():
    result = subprocess.run([sys.executable, "-m", "gisynth", "--show-completion", "bash"],
                            capture_output=True, text=True, env={"_TYPER_COMPLETE_TEST_DISABLE_SHELL_DETECTION": "1",
                                                                 "PATH": "/usr/bin:/bin"})
    assert result.returncode == 0, result.stderr
    assert "complete" in result.stdout and "gisynth" in result.stdout


@pytest.mark.parametrize("command", [["learn", "--games", "1", "--plot"], ["simulate", "--plot"]])
def test_plots_refuse_an_extension_matplotlib_cannot_write(tmp_path, command):
    result = runner.invoke(app, [*command, str(tmp_path / "x.jpg")])
    assert result.exit_code == 2
    assert result.stderr == f"{tmp_path / 'x.jpg'}: error: cannot draw a plot with '.jpg' (name it .png, .svg or .pdf)\n"


def test_plots_are_written_in_the_format_the_extension_names(tmp_path):
    svg, pdf = tmp_path / "curve.svg", tmp_path / "curve.pdf"
    for path in (svg, pdf):
        assert runner.invoke(app, ["learn", "--games", "2", "--agent", "learning", "--plot", str(path)]).exit_code == 0
    assert svg.read_bytes().lstrip().startswith(b"<?xml") and b"<svg" in svg.read_bytes()
    assert pdf.read_bytes().startswith(b"%PDF")


@pytest.mark.parametrize("agent", ["no-learning", "full-knowledge"])
def test_save_model_without_a_learner_is_refused(tmp_path, agent):
    result = runner.invoke(app, ["learn", "--games", "1", "--agent", agent, "--save-model", str(tmp_path / "m.json")])
    assert result.exit_code == 2
    assert result.stderr == (f"gisynth: error: --save-model: --agent {agent} learns nothing to save "
                             "(use --agent learning or all)\n")
    assert not (tmp_path / "m.json").exists()


def test_one_turn_play_is_singular(tmp_path):
    spec = tmp_path / "one.yaml"
    spec.write_text((DATA / "two_rooms.yaml").read_text())
    result = runner.invoke(app, ["solve", str(spec)])
    assert "(1 turn)" in result.stdout, result.stdout


@pytest.mark.parametrize(("args", "line"), [
    (["learn", "--agent", "foo"], "gisynth: error: --agent: 'foo' is not one of 'learning', 'no-learning', "
                                  "'full-knowledge', 'all' (gisynth learn -h lists the options)\n"),
    (["learn", "--games", "0"], "gisynth: error: --games: should be greater than or equal to 1 "
                                "(gisynth learn -h lists the options)\n"),
    (["export", "dot", "--what", "foo"], "gisynth: error: --what: 'foo' is not one of 'agent', 'environment', 'task', "
                                         "'product', 'game', 'strategy' (gisynth export dot -h lists the options)\n"),
    (["learn", "--games", "abc"], "gisynth: error: --games: should be a valid integer (gisynth learn -h lists the options)\n"),
    (["sweep"], "gisynth: error: Missing argument 'plan' (gisynth sweep -h lists the options)\n"),
    (["infer", "words.txt", "--k", "2"], "gisynth: error: Missing option '--class'. Choose from: sl, sp, tsl "
                                         "(gisynth infer -h lists the options)\n"),
    (["solve", "--bogus"], "gisynth: error: No such option: --bogus (gisynth solve -h lists the options)\n"),
])
def test_an_option_error_is_one_line_like_every_error(args, line):
    result = runner.invoke(app, args, prog_name="gisynth")
    assert result.exit_code == 2
    assert result.stderr == line


def test_help_lists_the_commands_in_workflow_order_and_flags_without_a_type():
    shown = runner.invoke(app, ["--help"], env={"COLUMNS": "120"}).stdout
    listed = [line.split()[1] for line in shown.splitlines() if re.match(r"^│ [a-z]+ ", line)]
    assert listed == ["solve", "view", "learn", "sweep", "infer", "simulate", "export", "control", "check", "schema"]
    for command in ([], ["solve"], ["learn"], ["export", "dot"], ["check"]):
        assert "<bool>" not in runner.invoke(app, [*command, "--help"], env={"COLUMNS": "120"}).stdout, command


def test_help_lists_each_command_with_its_whole_first_paragraph_reflowed():
    # typer kept the docstring's line breaks, cutting "...as the task says)," from "show the winning ..."
    shown = runner.invoke(app, ["--help"], env={"COLUMNS": "250"}).stdout
    rows = {line.split()[1]: line for line in shown.splitlines() if re.match(r"^│ [a-z]+ ", line)}
    assert "as the task says), show the winning initial states and a winning play" in rows["solve"]
    assert "shows SPEC's world, which initial states win, the plays" in rows["view"]


@pytest.mark.parametrize(("args", "line"), [
    (["solve", "--from", "9,zz"], "gisynth: error: --from: '9,zz' is not an initial state"),
    (["view", "--from", "9,zz"], "gisynth: error: --from: '9,zz' is not an initial state"),
    (["simulate", "--start", "9"], "gisynth: error: --start: no winning initial state has the agent in '9'\n"),
])
def test_a_bad_option_value_found_by_the_library_is_named_by_its_option(args, line, tmp_path):
    # the library says start (its parameter) or, for simulate, named the built-in spec's file
    result = runner.invoke(app, [*args, "-o", str(tmp_path / "x")] if args[0] == "view" else args)
    assert result.exit_code == 2 and result.stderr.startswith(line), result.stderr


@pytest.mark.parametrize("args", [["solve", "{f}"], ["check", "{f}"], ["export", "dot", "{f}"], ["view", "{f}"],
                                  ["infer", "{f}", "--class", "sl", "--k", "2"], ["sweep", "{f}"],
                                  ["learn", "--load-model", "{f}"], ["simulate", "--play", "{f}"]])
def test_an_unreadable_file_is_one_line_naming_it(args, tmp_path, monkeypatch):
    import os

    unreadable = tmp_path / "unreadable.yaml"
    unreadable.write_text("x")
    real_open = os.open

    def denied(path, *rest, **kwargs):  # the tests may run as root, whom no mode stops
        if str(path) == str(unreadable):
            raise PermissionError(13, "Permission denied")
        return real_open(path, *rest, **kwargs)

    monkeypatch.setattr(os, "open", denied)
    result = runner.invoke(app, [arg.format(f=unreadable) for arg in args])
    assert result.exit_code == 2
    assert (result.stdout + result.stderr) == f"{unreadable}: error: cannot read: Permission denied\n"
