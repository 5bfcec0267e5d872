"""The gallery (docs/gallery.md) end to end: every spec solves with the documented figures,
passes check, exports JSON, and, where it has a world, is simulated with every move realized."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from gisynth.check.checks import check_spec
from gisynth.check.findings import ERROR
from gisynth.cli import app
from gisynth.game.true_game import compile_game
from gisynth.pipeline import load_spec, simulate_spec, solve, solve_spec

ROOT = Path(__file__).parents[1]
GALLERY = ROOT / "specs" / "gallery"
# spec -> (winning initial states, initial states, game states, simulated?)
FIGURES = {
    ROOT / "specs" / "door_robot" / "opposite.yaml": (6, 24, 327, True),
    GALLERY / "tulip_gridworld_10.yaml": (2223, 4032, 15813, False),
    GALLERY / "tulip_gridworld_map_10.yaml": (2223, 4032, 15813, True),
    GALLERY / "warehouse.yaml": (8, 8, 2319, True),
    GALLERY / "patrol.yaml": (1, 24, 188, True),
    GALLERY / "robot_and_obstacle.yaml": (14, 28, 3182, True),
    GALLERY / "patrol_assume.yaml": (1, 1, 1056, False),
}


def test_every_gallery_spec_is_listed():
    assert set(GALLERY.glob("*.yaml")) - set(FIGURES) == {GALLERY / "tulip_gridworld_40.yaml"}


@pytest.mark.parametrize("path", list(FIGURES), ids=lambda p: p.stem)
def test_gallery_spec_end_to_end(path, tmp_path):
    winning, initial, states, simulated = FIGURES[path]
    solution = solve_spec(path)
    assert (sum(s.winning for s in solution.initial_states), len(solution.initial_states)) == (winning, initial)
    assert solution.game.n_states == states
    assert not [f for f in check_spec(path).findings if f.level == ERROR]
    out = tmp_path / "game.json"
    result = CliRunner().invoke(app, ["export", "json", str(path), "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert json.loads(out.read_text())["graph"]
    if simulated:
        assert simulate_spec(path).realized


def test_the_patrol_adversary_is_learned_by_gisynth_learn():
    result = CliRunner().invoke(app, ["learn", str(GALLERY / "patrol.yaml"), "--games", "3", "--seed", "1"])
    assert result.exit_code == 0, result.output
    assert "learning" in result.output


def test_tulip_gridworld_at_40_is_tulips_answer():
    game = compile_game(load_spec(GALLERY / "tulip_gridworld_40.yaml"))
    assert int(solve(game).winning[game.initial].sum()) == 484_622
    assert len(game.initial) == 951_600


@pytest.mark.parametrize("path", [GALLERY / "tulip_gridworld_10.yaml", GALLERY / "tulip_gridworld_40.yaml"], ids=lambda p: p.stem)
def test_tulip_specs_are_at_most_30_lines(path):
    assert len(path.read_text().splitlines()) <= 30
