"""CI runs what the README tells a newcomer to run, fails when that default suite gets slow, and
type-checks the package."""

from __future__ import annotations

import re
import tomllib

from conftest import ROOT


def _readme_test_command() -> str:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    return next(line for line in readme.splitlines() if "python -m pytest" in line and "pip install" in line)


def test_ci_runs_the_readmes_test_command_then_the_slow_cases():
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8").splitlines()
    command = _readme_test_command()
    assert command in ci
    slow = [line for line in ci if line.startswith(".venv/bin/python -m pytest") and "-m slow" in line]
    assert slow and ci.index(slow[0]) > ci.index(command)


def test_ci_fails_the_default_suite_past_its_budget():
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    budget = int(re.search(r"BUDGET=\$\{GISYNTH_SUITE_BUDGET:-(\d+)\}", ci)[1])
    assert budget <= 300  # 5 minutes on 2 cores (issue 26)
    assert re.search(r"if \(\( took > BUDGET \)\); then\n.*\n\s*exit 1", ci)


def test_ci_runs_the_strict_type_check_of_the_package():
    # issue 22: `mypy` with no arguments is the strict check of the whole package ([tool.mypy])
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8").splitlines()
    assert ".venv/bin/python -m mypy" in ci
    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    config = pyproject["tool"]["mypy"]
    assert config["strict"] is True and "gisynth" in config["files"]
    assert any(dep.startswith("mypy") for dep in pyproject["project"]["optional-dependencies"]["test"])
