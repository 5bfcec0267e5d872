"""A spec read from stdin is held to the size limit of a spec file, in every command."""

import pytest
from typer.testing import CliRunner

from gisynth import limits
from gisynth.cli import app


@pytest.mark.parametrize("command", [["solve", "-"], ["check", "-"]])
def test_stdin_over_the_size_limit_is_one_located_error(monkeypatch, command):
    monkeypatch.setattr(limits, "MAX_INPUT_BYTES", 100)
    result = CliRunner().invoke(app, command, input="# " + "x" * 200 + "\n")
    assert result.exit_code == 2, result.output
    assert result.output.strip().splitlines() == ["<stdin>: error: spec file is over the limit of 100 bytes"]
