"""``gisynth solve --backend``: the choice is said, the symbolic report, one-line errors."""

from __future__ import annotations

import builtins
import json
from pathlib import Path

import pytest
from conftest import HANG_SECONDS, ROOT
from typer.testing import CliRunner

from gisynth.cli import app
from gisynth.errors import CompileError
from gisynth.families import to_spec
from gisynth.families.obstacles import obstacle_spec
from gisynth.spec.load import load_spec
from gisynth.symbolic.choice import AUTO_TRANSITIONS, choose_backend
from gisynth.symbolic.game import compile_symbolic

runner = CliRunner()
GRID = ROOT / "specs" / "grid" / "grid_5x5.yaml"
OPPOSITE = ROOT / "specs" / "door_robot" / "opposite.yaml"


def test_symbolic_report_agrees_with_the_explicit_json() -> None:
    symbolic = json.loads(runner.invoke(app, ["solve", str(GRID), "--backend", "symbolic", "--json", "-"]).stdout)
    explicit = json.loads(runner.invoke(app, ["solve", str(GRID), "--backend", "explicit", "--json", "-"]).stdout)
    assert symbolic["backend"] == "symbolic"
    assert symbolic["game"]["states"] == explicit["game"]["states"]
    assert symbolic["game"]["max_rank"] == explicit["game"]["max_rank"]
    assert [(r["agent"], r["environment"], r["winning"], r["rank"]) for r in symbolic["initial_states"]] == \
        [(r["agent"], r["environment"], r["winning"], r["rank"]) for r in explicit["initial_states"]]


def test_auto_says_which_backend_it_chose() -> None:
    result = runner.invoke(app, ["solve", str(GRID)])
    assert result.exit_code == 0, result.output
    assert "backend: explicit (auto: an estimated" in result.output
    big = to_spec(obstacle_spec(64, 2))
    assert choose_backend(big, "auto").backend == "symbolic"
    assert choose_backend(load_spec(OPPOSITE), "auto").backend == "explicit"


def test_auto_follows_the_family_crossover() -> None:
    """Measured (benchmarks/symbolic.py): explicit is faster up to (8, 1), symbolic from (12, 1) and (5, 2) on."""
    picked = {(n, k): choose_backend(to_spec(obstacle_spec(n, k)), "auto").backend for n, k in [(8, 1), (12, 1), (3, 3), (5, 2)]}
    assert picked == {(8, 1): "explicit", (12, 1): "symbolic", (3, 3): "symbolic", (5, 2): "symbolic"}


def test_auto_follows_the_family_crossover_on_gr1() -> None:
    """Measured quiet (docs/symbolic.md): on the GR(1) task the backends are level at (8, 1), symbolic
    faster from (10, 1) and (4, 2) on; explicit below."""
    sizes = [(6, 1), (10, 1), (16, 1), (4, 2), (6, 2)]
    picked = {(n, k): choose_backend(to_spec(obstacle_spec(n, k, "gr1")), "auto").backend for n, k in sizes}
    assert picked == {(6, 1): "explicit", (10, 1): "symbolic", (16, 1): "symbolic", (4, 2): "symbolic", (6, 2): "symbolic"}


def test_auto_keeps_the_explicit_backend_for_a_task_symbolic_lacks(tmp_path: Path) -> None:
    data = obstacle_spec(64, 2)
    data["task"] = {"ltlf": {"formula": "F true", "reads": "actions"}}
    choice = choose_backend(to_spec(data), "auto")
    assert choice.backend == "explicit" and "task.ltlf" in choice.reason and f"{AUTO_TRANSITIONS:,}" not in choice.reason


def test_an_unsupported_feature_is_one_line_not_a_switch(tmp_path: Path) -> None:
    spec = tmp_path / "opposite.yaml"
    spec.write_text(OPPOSITE.read_text().replace("visit_all: [1, 2, 3, 4]", "ltlf: {formula: F at_4, reads: actions}"))
    result = runner.invoke(app, ["solve", str(spec), "--backend", "symbolic"])
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and "opposite.yaml:25:9: error: task.ltlf: the symbolic backend does not support" in lines[0]
    assert "Traceback" not in result.output


def test_from_plays_on_the_symbolic_backend(tmp_path: Path) -> None:
    for spec, start in ((GRID, "r0c0,r4c4"), (ROOT / "specs" / "objectives" / "patrol.yaml", "1,open")):
        result = runner.invoke(app, ["solve", str(spec), "--backend", "symbolic", "--from", start])
        assert result.exit_code == 0, result.output
        assert "play (symbolic" in result.output and "no play" not in result.output
    parked = tmp_path / "parked.yaml"   # lost, and GR(1) of two assumptions: no symbolic counter-strategy
    parked.write_text((ROOT / "specs" / "gallery" / "patrol_assume.yaml").read_text().replace("assume: [H]", "assume: [A, A]"))
    refused = runner.invoke(app, ["solve", str(parked), "--backend", "symbolic", "--from", "H,r1c4"])
    assert refused.exit_code == 2 and "several assumptions" in refused.output
    assert refused.output.strip().count("\n") == 0


def test_a_missing_library_is_a_located_error(monkeypatch: pytest.MonkeyPatch) -> None:
    real_import = builtins.__import__

    def no_oxidd(name: str, *args, **kwargs):  # type: ignore[no-untyped-def]
        if name.startswith("oxidd"):
            raise ImportError(name)
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_oxidd)
    with pytest.raises(CompileError, match=r"needs oxidd, which is not installed"):
        compile_symbolic(load_spec(GRID))


def test_errors_in_expressions_are_located(tmp_path: Path) -> None:
    data = obstacle_spec(3, 1)
    data["agent"]["moves"]["S"] = {"when": "true", "then": {"r": "r + 1"}}
    with pytest.raises(Exception) as explicit:
        from gisynth import pipeline
        pipeline.solve_spec(to_spec(data))
    with pytest.raises(type(explicit.value), match=r"move 'S' from r=2,c=\d sets r to 3, outside its domain 0..2"):
        compile_symbolic(to_spec(data))
    data["agent"]["moves"]["S"] = {"when": "true", "then": {"r": "r / (c - c)"}}
    with pytest.raises(type(explicit.value), match=r"division by zero"):
        compile_symbolic(to_spec(data))


def test_an_address_space_limit_is_a_one_line_error_not_an_abort() -> None:
    # oxidd reserves its tables up front and aborts the process when it cannot: the backend
    # must refuse first (the fuzz test runs commands under 400 MiB of address space)
    import resource
    import subprocess
    import sys

    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (400 << 20, 400 << 20))

    done = subprocess.run([sys.executable, "-m", "gisynth", "solve", str(GRID), "--backend", "symbolic"],
                          capture_output=True, text=True, preexec_fn=limit, cwd=ROOT, timeout=HANG_SECONDS)
    assert done.returncode == 2, done.stderr
    assert len(done.stderr.strip().splitlines()) == 1 and "MiB of address space" in done.stderr


def test_a_huge_domain_is_refused_before_anything_is_listed() -> None:
    data = obstacle_spec(3, 1)
    data["agent"]["vars"]["r"] = "0..100000000"
    data["agent"]["initial"] = {"r": 0, "c": 0}
    spec = to_spec(data)
    with pytest.raises(CompileError, match=r"agent variable 'r' has 100,000,001 values, more than the symbolic backend's 65,536"):
        compile_symbolic(spec)
    assert choose_backend(spec, "auto").backend == "explicit"
