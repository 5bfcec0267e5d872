"""``gisynth schema``: stdout by default, a file with -o, the same bytes as docs/spec.schema.json."""

import json
from pathlib import Path

from typer.testing import CliRunner

from gisynth.cli import app

runner = CliRunner()
ROOT = Path(__file__).resolve().parent.parent.parent


def test_schema_to_stdout_is_the_committed_file():
    result = runner.invoke(app, ["schema"])
    assert result.exit_code == 0, result.output
    assert result.stdout == (ROOT / "docs" / "spec.schema.json").read_text(encoding="utf-8")
    assert json.loads(result.stdout)["$schema"] == "https://json-schema.org/draft/2020-12/schema"


def test_schema_to_a_file(tmp_path):
    target = tmp_path / "spec.schema.json"
    result = runner.invoke(app, ["schema", "-o", str(target)])
    assert result.exit_code == 0, result.output
    assert json.loads(target.read_text(encoding="utf-8"))["title"] == "gisynth spec"


def test_unwritable_target_is_not_a_traceback(tmp_path):
    target = tmp_path / "no" / "such" / "s.json"
    result = runner.invoke(app, ["schema", "-o", str(target)])
    assert result.exit_code == 2, result.output
    assert result.output == f"{target}: error: cannot write: No such file or directory\n"
