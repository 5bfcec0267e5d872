"""Obstacles in the hybrid world: a grid map's world, occupied cells along the play, resources
with no place in the world reported."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from gisynth import build_model, loads_spec
from gisynth.cli import app
from gisynth.hybrid.execution import _check, simulate_play
from gisynth.hybrid.grid_world import CELL, cell_places, grid_world
from gisynth.hybrid.obstacles import blocked_places
from gisynth.hybrid.play import PlayError
from gisynth.pipeline import spec_plan
from gisynth.spec.models import GridSpec

MAP = "A..#\n.#..\n...B"
GRID_SPEC = """\
agent:
  grid: &map |
    A..#
    .#..
    ...B
  initial: [A]
environment:
  grid: {map: *map, avoid: [B]}
  initial: [r2c0]
task: {reach: [B]}
"""


def test_grid_world_has_a_room_per_cell_and_a_door_per_shared_edge():
    world = grid_world(GridSpec(map=MAP))
    assert world.room_names == ("A", "r0c1", "r0c2", "r1c0", "r1c2", "r1c3", "r2c0", "r2c1", "r2c2", "B")
    assert len(world.doors) == 11 and world.has_door("A|r0c1") and not world.doors_between("r0c2", "r0c3")
    assert np.allclose(world.room("A").centre, [CELL / 2, 3 * CELL - CELL / 2])
    assert cell_places(GridSpec(map=MAP))["r2c3"] == "B"


def test_occupied_cells_follow_the_environment_along_the_play():
    world, plan = spec_plan(loads_spec(GRID_SPEC, "g.yaml"))
    model = build_model(loads_spec(GRID_SPEC, "g.yaml"))
    assert plan.start_room == "A" and plan.moves[-1] == "B"
    assert plan.occupied[0] == {"r2c0"} and not plan.unplaced
    for room, held in zip(plan.moves, plan.occupied):
        assert room not in held and len(held) == 1
    # the obstacle's cell at each move is the environment state of the game just before it
    assert set().union(*plan.occupied) <= set(model.environment.states)
    execution = simulate_play(world, plan.start_room, plan.moves, plan.closed, occupied=plan.occupied)
    assert execution.realized and execution.transitions[0].occupied == ("r2c0",)


def test_a_move_into_an_occupied_cell_is_refused_before_simulating():
    world = grid_world(GridSpec(map=MAP))
    with pytest.raises(PlayError, match="move A -> r0c1 enters room r0c1, occupied by the environment"):
        simulate_play(world, "A", ["r0c1"], [()], occupied=[{"r0c1"}])


def test_a_path_through_an_occupied_cell_is_a_violation():
    world = grid_world(GridSpec(map=MAP))
    a, r01 = world.room("A").centre, world.room("r0c1").centre
    x = np.linspace(a[0], r01[0] + 0.2, 50)   # overshoots into r0c1 (occupied), then the move ends
    y = np.full(50, a[1])
    t = np.linspace(0, 5, 50)
    transition = _check(world, "A", "r1c0", "A|r1c0", 0, frozenset(), True, 60.0, t, x, y, np.zeros(50),
                        frozenset({"r0c1"}))
    assert any(v.kind == "occupied" and "entered room r0c1" in v.message for v in transition.violations)


def test_resources_with_no_place_are_reported_not_dropped():
    model = build_model(loads_spec(GRID_SPEC, "g.yaml"))
    world = grid_world(GridSpec(map=MAP))
    assert blocked_places(model.environment, world, cell_places(GridSpec(map=MAP))).unplaced == ()
    # in the door world, a resource that is neither a door nor a room has no place
    door = loads_spec("""\
agent: {states: [1, 2], links: {a: [1, 2]}}
environment: {states: [x, y], blocks: {x: [a, lever]}, moves: complete}
task: {reach: [2]}
""")
    places = blocked_places(build_model(door).environment, grid_world(GridSpec(map="12")), {})
    assert places.unplaced == ("a", "lever") and places.closed_doors("x") == frozenset()


def test_simulate_runs_a_grid_spec_without_geometry(tmp_path):
    path = tmp_path / "g.yaml"
    path.write_text(GRID_SPEC)
    out = tmp_path / "run.json"
    result = CliRunner().invoke(app, ["simulate", str(path), "--json", str(out), "--plot", str(tmp_path / "run.png")])
    assert result.exit_code == 0, result.output
    assert "obstacle" in result.output and "every move realized" in result.output
    document = json.loads(out.read_text())
    assert document["moves"][0]["occupied"] == ["r2c0"] and document["unplaced"] == []
    assert (tmp_path / "run.png").read_bytes().startswith(b"\x89PNG")


def test_overlap_is_found_among_many_rooms():
    from gisynth.errors import SpecError
    from gisynth.spec.world import compile_world
    from gisynth.spec.world_spec import WorldSpec

    rooms = {f"c{k}": [[k, 0], [k + 1, 0], [k + 1, 1], [k, 1]] for k in range(30)}
    rooms["late"] = [[10.5, 0.2], [11.5, 0.2], [11.5, 0.8], [10.5, 0.8]]  # inside c10 and c11
    with pytest.raises(SpecError, match="rooms c10 and late overlap"):
        compile_world(WorldSpec.model_validate({"rooms": rooms}))
    del rooms["late"]
    assert len(compile_world(WorldSpec.model_validate({"rooms": rooms})).rooms) == 30


def test_simulate_reports_a_resource_with_no_place(tmp_path):
    from pathlib import Path

    opposite = (Path(__file__).parents[2] / "specs" / "door_robot" / "opposite.yaml").read_text()
    pairs = ("ad", "ae", "af", "bf", "ce", "ef")
    blocks = "  blocks: {" + ", ".join(f"{p}: [{p[0]}, {p[1]}, lever]" for p in pairs) + "}"
    path = tmp_path / "lever.yaml"
    path.write_text(opposite.replace("  blocks: by-name                # state \"ad\" keeps doors a and d closed", blocks))
    result = CliRunner().invoke(app, ["simulate", str(path), "--json", str(tmp_path / "run.json")])
    assert result.exit_code == 0, result.output
    assert "not simulated" in result.output and "lever" in result.output
    assert json.loads((tmp_path / "run.json").read_text())["unplaced"] == ["lever"]


def test_a_solve_report_replayed_by_simulate_play_keeps_the_obstacle(tmp_path):
    spec, report = tmp_path / "g.yaml", tmp_path / "play.json"
    spec.write_text(GRID_SPEC)
    assert CliRunner().invoke(app, ["solve", str(spec), "--json", str(report)]).exit_code == 0
    out = tmp_path / "run.json"
    result = CliRunner().invoke(app, ["simulate", str(spec), "--play", str(report), "--json", str(out)])
    assert result.exit_code == 0, result.output
    assert json.loads(out.read_text())["moves"][0]["occupied"] == ["r2c0"]
