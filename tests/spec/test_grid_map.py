"""Grid maps: an ASCII map expands into a listed player; two players on one map collide."""

from pathlib import Path

import pytest

from gisynth import build_model, loads_spec, solve_spec
from gisynth.families import to_spec, tulip_map_spec
from gisynth.errors import SpecError
from gisynth.spec.grid_map import parse_map

GALLERY = Path(__file__).parents[2] / "specs" / "gallery"


def test_map_cells_names_and_moves():
    spec = loads_spec("agent:\n  grid: |\n    A.#\n    .#B\nenvironment:\n  grid: {map: \"A.#\\n.#B\", stay: true}\ntask: {reach: [B]}\n")
    assert spec.agent.states == ("A", "r0c1", "r1c0", "B")
    moves = {(t.source, t.action, t.target) for t in spec.agent.transitions}
    assert moves == {("A", "E", "r0c1"), ("r0c1", "W", "A"), ("A", "S", "r1c0"), ("r1c0", "N", "A")}
    assert ("B", "ostay", "B") in {(t.source, t.action, t.target) for t in spec.environment.transitions}
    assert spec.agent.blocks["r0c1"] == ("r0c1",)


def test_stay_takes_the_prefix_as_every_move_does():
    spec = loads_spec("agent:\n  grid: {map: \"A.B\", stay: true, prefix: r_}\nenvironment:\n"
                      "  grid: {map: \"A.B\", stay: true}\ntask: {reach: [B]}\n")
    assert {t.action for t in spec.agent.transitions} == {"r_E", "r_W", "r_stay"}
    assert {t.action for t in spec.environment.transitions} == {"oE", "oW", "ostay"}
    plain = loads_spec("agent:\n  grid: {map: \"A.B\", stay: true}\nenvironment: {states: [x]}\ntask: {reach: [B]}\n")
    assert {t.action for t in plain.agent.transitions} == {"E", "W", "stay"}


@pytest.mark.parametrize("grid, pattern", [
    ('"A.\\n."', "grid map row 1 has 1 cells, row 0 has 2"),
    ('"A?"', "grid map row 0 column 1: '\\?' is not"),
    ('"AA"', "grid map names cell 'A' twice"),
    ('"##"', "the grid map has no free cell"),
    ('{map: "A.", avoid: [Z]}', "grid avoid names 'Z'"),
])
def test_bad_maps_are_errors(grid, pattern):
    with pytest.raises(SpecError, match=pattern):
        loads_spec(f"agent:\n  grid: {grid}\nenvironment: {{states: [x]}}\ntask: {{reach: [A]}}\n")


def test_a_grid_player_lists_no_states_itself():
    with pytest.raises(SpecError, match="a grid player has no 'states'"):
        loads_spec("agent: {grid: 'A.', states: [A]}\nenvironment: {states: [x]}\ntask: {reach: [A]}\n")


def test_parse_map_ignores_blank_edges():
    assert parse_map("\n..\n#A\n\n").names == ("r0c0", "r0c1", "A")


def test_tulip_gridworld_as_a_map_equals_the_parametric_spec():
    grid = solve_spec(to_spec(tulip_map_spec(10)))
    parametric = solve_spec(GALLERY / "tulip_gridworld_10.yaml")

    def cell(name: str) -> str:  # the map's names as the parametric player's values
        if name == "G":
            return "r=0,c=9"
        row, col = name[1:].split("c")
        return f"r={row},c={col}"

    want = {(s.agent, s.environment.replace("obs_", "")): s.winning for s in parametric.initial_states}
    got = {(cell(s.agent), cell(s.environment)): s.winning for s in grid.initial_states}
    assert got == want
    assert sum(got.values()) == 2223 and len(got) == 4032


def test_robot_and_obstacle_never_share_a_cell():
    model = build_model(to_spec(tulip_map_spec(6)))
    game = solve_spec(model).game
    agent, env = game.components[:, 0], game.components[:, 1]
    same = [model.agent.states[a] == model.environment.states[e] for a, e in zip(agent, env)]
    # only initial states (every pair is one) may put both on one cell
    assert not any(same[i] for i in range(len(same)) if i >= len(game.initial))


@pytest.mark.parametrize("stay, message", [
    ('"true"', "input should be true or false"), ("1", "input should be true or false"),
    ("yes", "yes is a boolean only in YAML 1.1: write true or false (a flag) or 'yes' (the word)"),
    ("no", "no is a boolean only in YAML 1.1"), ("on", "on is a boolean only in YAML 1.1")])
def test_stay_is_a_flag_named_by_its_field(stay, message):
    # docs/spec.md: flags are true or false; the message names the spec field, never a model class,
    # and no other branch of the grid's union (a map given as a string)
    with pytest.raises(SpecError) as raised:
        loads_spec(f"agent: {{grid: 'A.'}}\nenvironment: {{grid: {{map: 'A.', stay: {stay}}}}}\ntask: {{reach: [A]}}\n")
    assert str(raised.value).startswith(f"<string>:2:39: environment.grid.stay: {message}"), str(raised.value)
    assert "Spec" not in str(raised.value) and "valid string" not in str(raised.value)


@pytest.mark.parametrize("value", ["yes", "no", "off"])
def test_interaction_resources_is_true_or_false(value):
    with pytest.raises(SpecError, match=rf"^<string>:3:\d+: interaction\.resources: {value} is a boolean only in YAML 1\.1"):
        loads_spec(f"agent: {{grid: 'A.'}}\nenvironment: {{states: [x]}}\ninteraction: {{resources: {value}}}\n"
                   "task: {reach: [A]}\n")


@pytest.mark.parametrize("value", ["!!bool [1]", "!!bool {a: 1}"])
def test_a_collection_tagged_bool_is_one_error(value):
    with pytest.raises(SpecError, match=r"^<string>:1:\d+: agent"):
        loads_spec(f"agent: {value}\n")


def test_a_section_of_the_wrong_kind_names_no_class():
    with pytest.raises(SpecError) as raised:
        loads_spec("agent: {grid: 'A.'}\nenvironment: {states: [x]}\ntask: 3\n")
    assert str(raised.value) == "<string>:3:7: task: input should be a mapping"


@pytest.mark.parametrize("grid, where", [
    ("|\n    A.\n    .A", "<string>:4:6: agent.grid: grid map names cell 'A' twice"),        # the second A, at its row
    ("\n    map: |\n      ##\n      A?", "<string>:5:8: agent.grid: grid map row 1 column 1: '?'"),
    ("&map |\n    A.\n    .A", "<string>:4:6: agent.grid: grid map names cell 'A' twice"),   # docs/spec.md's anchor
    ("!!str |\n    A.\n    .A", "<string>:4:6: agent.grid: grid map names cell 'A' twice"),
    ('"A.\\n.A"', "<string>:2:9: agent.grid: grid map names cell 'A' twice"),              # a quoted map: its scalar
    ("\n    map: 'A?'", "<string>:3:10: agent.grid: grid map row 0 column 1: '?'"),
])
def test_a_bad_map_cell_is_reported_at_its_row(grid, where):
    with pytest.raises(SpecError) as raised:
        loads_spec(f"agent:\n  grid: {grid}\nenvironment: {{states: [x]}}\ntask: {{reach: [A]}}\n")
    assert str(raised.value).startswith(where), str(raised.value)
