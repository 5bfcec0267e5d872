"""Rendering findings: text lines for people and CI logs, GitHub annotations for pull requests."""

from pathlib import Path

import pytest

from gisynth.check.findings import ERROR, INFO, WARNING, Finding, github_line, text_line
from gisynth.errors import Location, SpecError


def test_text_line_keeps_path_and_hint():
    finding = Finding(WARNING, "state 'z' is unreachable", Location(Path("specs/a.yaml"), 7, 18, "environment.states[2]"),
                      "remove it")
    assert text_line(finding) == "specs/a.yaml:7:18: warning: environment.states[2]: state 'z' is unreachable (remove it)"


def test_unknown_line_is_left_out():
    assert text_line(Finding(ERROR, "no such file", Location(Path("gone.yaml")))) == "gone.yaml: error: no such file"


@pytest.mark.parametrize("level, command", [(ERROR, "error"), (WARNING, "warning"), (INFO, "notice")])
def test_github_levels(level, command):
    line = github_line(Finding(level, "m", Location(Path("a.yaml"), 1, 2)))
    assert line == f"::{command} file=a.yaml,line=1,col=2::m"


def test_github_escapes_data_and_properties():
    finding = Finding(ERROR, "100% bad\nreally", Location(Path("dir,x/a:b.yaml"), 3, None, "agent"))
    assert github_line(finding) == "::error file=dir%2Cx/a%3Ab.yaml,line=3::agent: 100%25 bad%0Areally"


def test_from_error_keeps_location_and_hint():
    error = SpecError("unknown state 'q9'", Location(Path("t.yaml"), 5, 35, "agent.transitions[1].to"), "known: 1, 2")
    finding = Finding.from_error(error)
    assert finding.level == ERROR
    assert text_line(finding) == "t.yaml:5:35: error: agent.transitions[1].to: unknown state 'q9' (known: 1, 2)"
