"""World geometry: the default apartment, YAML coercion, and every validation error (pinned)."""

from __future__ import annotations

import itertools
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

from gisynth import geometry as geo
from gisynth.errors import Location, SpecError
from gisynth.spec.world import WorldSpec, check_moves, compile_world, room_of
from gisynth.spec.world_file import default_door_world, load_world, world_spec_from_data

DOOR_TABLE = {"a": {"1", "2"}, "b": {"1", "3"}, "c": {"2", "3"}, "d": {"3", "4"}, "e": {"1", "4"}, "f": {"2", "4"}}


def two_room_corridor() -> dict:
    """Two unit squares side by side, one door in the wall x = 1 they share."""
    return {
        "rooms": {"A": [[0, 0], [1, 0], [1, 1], [0, 1]], "B": [[1, 0], [2, 0], [2, 1], [1, 1]]},
        "doors": {"d": {"between": ["A", "B"], "segment": [[1, 0.35], [1, 0.65]]}},
    }


def row_of_three() -> dict:
    """Rooms 1 | 2 | 3 in a row: doors 1-2 and 2-3, no door 1-3 (they share no wall)."""
    rooms = {i: [[i - 1, 0], [i, 0], [i, 1], [i - 1, 1]] for i in (1, 2, 3)}
    return {"rooms": rooms, "doors": {"p": {"between": [1, 2], "segment": [[1, 0.3], [1, 0.7]]},
                                      "q": {"between": [2, 3], "segment": [[2, 0.3], [2, 0.7]]}}}


def build(data: dict):
    return compile_world(world_spec_from_data(data))


def test_default_world_is_the_door_table():
    world = default_door_world()
    assert world.room_names == ("1", "2", "3", "4")
    assert {d.name: set(d.rooms) for d in world.doors} == DOOR_TABLE
    # K4: every pair of rooms has exactly one door, so all 12 agent moves have one.
    for i, j in itertools.permutations(world.room_names, 2):
        assert len(world.doors_between(i, j)) == 1
    check_moves(world, itertools.permutations(world.room_names, 2))
    # The apartment is a triangle: the rooms tile the outer triangle (areas add up).
    outer = np.array([[0.0, 0.0], [3.0, 0.0], [1.5, 2.6]])
    assert sum(geo.signed_area(r.polygon) for r in world.rooms) == pytest.approx(geo.signed_area(outer))
    assert room_of(world, np.array([1.5, 0.87])) == "4"
    assert room_of(world, np.array([3.0, 3.0])) is None


def test_default_world_yaml_is_the_shipped_file():
    path = Path(str(resources.files("gisynth") / "data" / "door_world.yaml"))
    world = load_world(path)
    assert world.spec == default_door_world().spec
    assert world.spec.rooms["1"].polygon[1] == (3.0, 0.0)


def test_walls_are_the_boundaries_minus_doors():
    world = compile_world(world_spec_from_data(two_room_corridor()))
    # 4 + 4 edges, the shared one once and cut by the door into two pieces: 3 + 3 + 2.
    assert len(world.walls) == 8
    shared = [w for w in world.walls if len(w.rooms) == 2]
    assert sorted(sorted(w.ends[:, 1].tolist()) for w in shared) == [[0.0, 0.35], [0.65, 1.0]]
    door = world.door("d")
    assert door.rooms == ("A", "B") and door.width == pytest.approx(0.3) and door.other("A") == "B"


def test_names_from_yaml_integers_are_strings(tmp_path):
    (tmp_path / "w.yaml").write_text(
        "world:\n  rooms:\n    1: [[0, 0], [1, 0], [1, 1], [0, 1]]\n    2: [[1, 0], [2, 0], [2, 1], [1, 1]]\n"
        "  doors:\n    7: {between: [1, 2], segment: [[1, 0.3], [1, 0.7]]}\n")
    world = load_world(tmp_path / "w.yaml")
    assert world.room_names == ("1", "2") and world.door_names == ("7",)
    assert world.door("7").rooms == ("1", "2")


def test_clockwise_rooms_are_accepted_and_turned():
    data = two_room_corridor()
    data["rooms"]["A"] = data["rooms"]["A"][::-1]
    world = build(data)
    assert geo.signed_area(world.room("A").polygon) > 0


@pytest.mark.parametrize(("change", "message"), [
    (lambda w: w["rooms"].__setitem__("A", [[0, 0], [1, 1], [1, 0], [0, 1]]),
     r"^world\.rooms\.A\.polygon: room A is not a simple polygon: edges 1 and 3 cross$"),
    (lambda w: w["rooms"].__setitem__("A", [[0, 0], [1, 0], [0.5, 0.5], [1, 1], [0, 1]]),
     r"^world\.rooms\.A\.polygon: room A is not convex at vertex 3 \(0\.5, 0\.5\) \(the flow-through controllers need convex rooms"),
    (lambda w: w["rooms"].__setitem__("B", [[0.9, 0], [2, 0], [2, 1], [0.9, 1]]),
     r"^world\.rooms\.B: rooms A and B overlap$"),
    (lambda w: w["rooms"]["A"].__class__ and w["rooms"].__setitem__("A", {"polygon": w["rooms"]["A"], "centre": [5, 5]}),
     r"^world\.rooms\.A\.centre: the centre \(5\.0, 5\.0\) of room A is not inside it$"),
    (lambda w: w["doors"]["d"].__setitem__("segment", [[1, 0.35], [1.2, 0.65]]),
     r"^world\.doors\.d: door d does not lie on the wall shared by rooms A and B$"),
    (lambda w: w["doors"]["d"].__setitem__("segment", [[0, 0.35], [0, 0.65]]),       # on A's outer wall only
     r"^world\.doors\.d: door d does not lie on the wall shared by rooms A and B$"),
    (lambda w: w["doors"]["d"].__setitem__("between", ["A", "C"]),
     r"^world\.doors\.d\.between\[1\]: door d: unknown room 'C' \(did you mean 'A'|known: A, B"),
    (lambda w: w["doors"]["d"].__setitem__("between", ["A", "A"]),
     r"^world\.doors\.d\.between: door d joins room A to itself$"),
    (lambda w: w["doors"]["d"].__setitem__("segment", [[1, 0.5], [1, 0.5]]),
     r"^world\.doors\.d\.segment: door d has zero width$"),
    (lambda w: w["doors"].__setitem__("g", {"between": ["B", "A"], "segment": [[1, 0.6], [1, 0.9]]}),
     r"^world\.doors\.g: doors d and g overlap$"),
    (lambda w: w["doors"]["d"].__setitem__("segment", [[1, 0.45], [1, 0.55]]),
     r"^world\.doors\.d: door d is 0\.1 wide; the robot needs a door wider than 2 x \(offset \+ margin\) = 0\.14$"),
    (lambda w: w["rooms"].__setitem__("A", {"polygon": w["rooms"]["A"], "centre": [0.05, 0.5]}),
     r"^world\.rooms\.A\.centre: the centre of room A is 0\.05 from a wall; the robot needs 0\.1 \(offset \+ margin \+ epsilon\)$"),
])
def test_world_validation_errors(change, message):
    data = two_room_corridor()
    change(data)
    with pytest.raises(SpecError, match=message):
        build(data)


@pytest.mark.parametrize(("data", "message"), [
    ({"rooms": {}}, r"^world\.rooms: Dictionary should have at least 1 item"),
    ({"rooms": {"A": [[0, 0], [1, 0]]}}, r"^world\.rooms\.A\.polygon: Tuple should have at least 3 items"),
    ({"rooms": {"A": {"polygon": [[0, 0], [1, 0], [0, 1]], "colour": "red"}}},
     r"^world\.rooms\.A\.colour: Extra inputs are not permitted$"),
    ({"rooms": {True: [[0, 0], [1, 0], [0, 1]]}}, r"^world\.rooms\.True: a name must be a string or an integer \(quote words"),
    ({"rooms": {"A": [[0, 0], [1, 0], [0, "x"]]}}, r"^world\.rooms\.A\.polygon\[2\]\[1\]: Input should be a valid number"),
    ({"rooms": {"A": [[0, 0], [1, 0], [0, 1]]}, "robot": {"gain": -1}},
     r"^world\.robot\.gain: Input should be greater than 0$"),
])
def test_world_shape_errors(data, message):
    with pytest.raises(SpecError, match=message):
        world_spec_from_data(data)


def test_door_beside_an_acute_corner_leaves_no_room_for_the_robot():
    # A rectangle cut along its diagonal: the corner at (0, 0) of room A is 26.6 degrees.
    data = {"rooms": {"A": [[0, 0], [1, 0], [1, 0.5]], "B": [[0, 0], [1, 0.5], [0, 0.5]]},
            "doors": {"d": {"between": ["A", "B"], "segment": [[0.45, 0.225], [0.75, 0.375]]}}}
    build(data)
    data["doors"]["d"]["segment"] = [[0.05, 0.025], [0.35, 0.175]]
    with pytest.raises(SpecError, match=r"^world\.doors\.d: door d is too close to a corner of room A for the robot "
                                        r"\(it needs 0\.07 of clearance beside the door\)$"):
        build(data)


def test_errors_use_the_loaders_locations():
    data = two_room_corridor()
    data["doors"]["d"]["segment"] = [[1, 0.35], [1.2, 0.65]]
    seen = []

    def locate(path: str) -> Location:
        seen.append(path)
        return Location(Path("spec.yaml"), 12, 5, path)

    with pytest.raises(SpecError, match=r"^spec\.yaml:12:5: world\.doors\.d: door d does not lie"):
        compile_world(WorldSpec.model_validate(data), locate=locate)
    assert seen == ["world.doors.d"]


def test_every_agent_move_needs_a_door():
    world = build(row_of_three())
    check_moves(world, [("1", "2"), ("2", "1"), ("2", "3"), ("3", "2")])
    with pytest.raises(SpecError, match=r"^agent: move 1 -> 3 has no door in the world \(doors of room 1: p\)$"):
        check_moves(world, [("1", "2"), ("1", "3")])
    with pytest.raises(SpecError, match=r"^agent: move 1 -> 5: unknown room '5'"):
        check_moves(world, [("1", "5")])


def test_load_world_errors(tmp_path):
    """World files are read by the spec's safe loader: same messages, with lines."""
    with pytest.raises(SpecError, match=r"missing\.yaml: no such file"):
        load_world(tmp_path / "missing.yaml")
    (tmp_path / "none.yaml").write_text("name: x\n")
    with pytest.raises(SpecError, match=r"none\.yaml: no 'world:' section$"):
        load_world(tmp_path / "none.yaml")
    (tmp_path / "bad.yaml").write_text("world:\n  rooms: [\n")
    with pytest.raises(SpecError, match=r"bad\.yaml:3:1: YAML syntax error"):
        load_world(tmp_path / "bad.yaml")
