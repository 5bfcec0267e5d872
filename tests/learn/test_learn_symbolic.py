"""``learn --backend symbolic`` against the explicit backend: the agent's model on BDDs
(``learn.symbolic_planner``) must play the same games, tie-breaks included, on every shipped
learning spec with a reach or safety task and on the built-in door game; anything else is refused
in one line."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT
from typer.testing import CliRunner

import gisynth
from gisynth.cli.app import app
from gisynth.errors import LearnError
from gisynth.learn.experiment import Experiment, LearningSetup, prepare
from gisynth.learn.symbolic_planner import learn_choice
from gisynth.pipeline import builtin_spec_path

# Slow: a whole-pipeline cross-check of many specs; `.ci/run` runs it with -m slow (the default suite's budget).
pytestmark = pytest.mark.slow

pytest.importorskip("oxidd")
SLOW = ("grid_obstacle",)  # the largest G^(0) shipped: seconds of CPU per case
LEARNED = ["grid_obstacle", "keeper_avoid", "keeper_reach_avoid", "ring_guard", "sp_doors", "tier_learned", "tsl_doors"]
runner = CliRunner()


@cache
def setups(path: Path) -> tuple[LearningSetup, LearningSetup]:
    spec = gisynth.load_spec(path)
    return prepare(spec), prepare(spec, backend="symbolic")


@pytest.mark.parametrize("path", [builtin_spec_path(), *(pytest.param(ROOT / "specs" / "learning" / f"{n}.yaml", id=n,
                                                                      marks=[pytest.mark.slow] if n in SLOW else [])
                                                         for n in LEARNED)], ids=lambda p: p.stem)
@pytest.mark.parametrize("adversary", ["optimal", "random"])
def test_the_symbolic_planner_plays_the_explicit_games(path: Path, adversary: str) -> None:
    explicit, symbolic = (Experiment(setup, seed=5, adversary=adversary) for setup in setups(path))
    assert explicit.run(8, max_turns=400) == symbolic.run(8, max_turns=400)
    assert np.array_equal(explicit.learned, symbolic.learned)


def test_a_full_first_hypothesis_plays_the_same_games() -> None:
    explicit, symbolic = setups(ROOT / "specs" / "learning" / "sp_doors.yaml")
    full = explicit.hypothesis.full_switching()
    runs = [Experiment(s, ("learning",), 2, initial_switching=full).run(6) for s in (explicit, symbolic)]
    assert runs[0] == runs[1]


def test_the_cli_reports_differ_in_the_backend_line_only() -> None:
    spec = str(ROOT / "specs" / "learning" / "tsl_doors.yaml")
    out = [runner.invoke(app, ["learn", spec, "--games", "12", "--backend", b]).output.splitlines() for b in ("explicit", "symbolic")]
    assert out[0][-1] == "backend: explicit (as asked)" and out[1][-1] == "backend: symbolic (as asked)"
    assert out[0][:-1] == out[1][:-1]


def test_another_objective_is_refused_in_one_line() -> None:
    result = runner.invoke(app, ["learn", str(ROOT / "specs" / "learning" / "keeper_persist.yaml"), "--backend", "symbolic"])
    assert result.exit_code == 2 and len(result.output.strip().splitlines()) == 1
    assert "the symbolic backend learns on reach and safety tasks only yet" in result.output
    with pytest.raises(LearnError, match="objective is buchi"):
        prepare(gisynth.load_spec(ROOT / "specs" / "learning" / "keeper_patrol.yaml"), backend="symbolic")


def test_auto_picks_as_solve_does_below_the_crossover() -> None:
    spec = gisynth.load_spec(ROOT / "specs" / "learning" / "sp_doors.yaml")
    assert learn_choice(spec, "auto").backend == "explicit"
    assert learn_choice(spec, "symbolic").backend == "symbolic"

