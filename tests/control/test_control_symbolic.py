"""``control --backend symbolic``: the controller planning on BDDs (``learn.symbolic_planner``)
answers every request as the explicit controller does."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import ROOT
from test_control_controller import in_process, setup_of
from typer.testing import CliRunner

import gisynth
from gisynth.cli.app import app
from gisynth.control.controller import Controller
from gisynth.control.session_client import play_session

# Slow: a whole-pipeline cross-check of many specs; `.ci/run` runs it with -m slow (the default suite's budget).
pytestmark = pytest.mark.slow

pytest.importorskip("oxidd")
runner = CliRunner()


@pytest.mark.parametrize("name", ["sp_doors", "tier_learned", "keeper_avoid", pytest.param("grid_obstacle", marks=pytest.mark.slow)])
def test_the_symbolic_controller_plays_the_explicit_games(name: str) -> None:
    path = ROOT / "specs" / "learning" / f"{name}.yaml"
    setup = setup_of(path)
    games = []
    for backend in ("explicit", "symbolic"):
        controller = Controller(setup.spec, 4, backend=backend)
        games.append(play_session(in_process(controller), setup, 4, 10, "random", 60))
    assert games[0] == games[1]


def test_the_cli_answers_the_same_lines(tmp_path: Path) -> None:
    spec = str(ROOT / "specs" / "learning" / "sp_doors.yaml")
    requests = "\n".join(json.dumps(r) for r in [{"type": "start", "agent": "1", "environment": "a"}, {"type": "move"},
                                                 {"type": "environment", "action": "close_c"}, {"type": "move"}]) + "\n"
    out = [runner.invoke(app, ["control", spec, "--backend", b], input=requests).output for b in ("explicit", "symbolic")]
    assert out[0] == out[1] and '"move"' in out[0]


def test_another_objective_is_refused_in_one_line() -> None:
    result = runner.invoke(app, ["control", str(ROOT / "specs" / "learning" / "keeper_parity.yaml"), "--backend", "symbolic"],
                           input="")
    assert result.exit_code == 2 and len(result.output.strip().splitlines()) == 1


def test_auto_stays_explicit_for_the_shipped_specs() -> None:
    controller = Controller(gisynth.load_spec(ROOT / "specs" / "learning" / "sp_doors.yaml"), 0)
    assert type(controller.planner).__name__ == "Planner"
