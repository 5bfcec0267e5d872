"""Specs that used to succeed silently, hang or take the memory before a limit: each is now one
located error, checked before the memory is taken."""

import pytest
import yaml
from conftest import DOOR_SPECS

import gisynth
from gisynth import limits
from gisynth.errors import CompileError, SpecError

OPPOSITE = (DOOR_SPECS / "opposite.yaml").read_text()


def ring(n: int, action: str = "go") -> dict:
    return {"states": [f"s{i}" for i in range(n)], "initial": "all",
            "transitions": [[f"s{i}", action, f"s{(i + 1) % n}"] for i in range(n)]}


def test_silent_action_named_like_a_link_move_is_located():
    text = yaml.safe_dump({
        "agent": {"states": ["a", "b"], "adjacency": {"a": ["b"]}},
        "environment": {"states": ["x", "y"], "links": {"door": ["x", "y"]}, "silent": "y"},
        "task": {"reach": ["b"]}}, sort_keys=False)
    with pytest.raises(SpecError, match=r"t.yaml:\d+:\d+: environment.links.door: the silent action 'y'"):
        gisynth.loads_spec(text, "t.yaml")


def test_silent_action_named_like_an_adjacency_move_is_located():
    text = yaml.safe_dump({
        "agent": {"states": ["a", "b"], "adjacency": {"a": ["b"], "b": ["a"]}},
        "environment": {"states": ["x", "y"], "adjacency": {"x": ["y"]}, "silent": "y"},
        "task": {"reach": ["b"]}}, sort_keys=False)
    with pytest.raises(SpecError, match=r"t.yaml:\d+:\d+: environment.adjacency.x\[0\]: the silent action 'y' is a "
                                        r"self-loop everywhere already, but this names a move x -> y by it \(rename"):
        gisynth.loads_spec(text, "t.yaml")


def test_silent_action_named_like_a_complete_move_is_located():
    text = yaml.safe_dump({
        "agent": {"states": ["a", "b"], "adjacency": {"a": ["b"]}},
        "environment": {"states": ["x", "y"], "moves": "complete", "silent": "x"},
        "task": {"reach": ["b"]}}, sort_keys=False)
    with pytest.raises(SpecError, match=r"t.yaml:\d+:\d+: environment.moves: the silent action 'x'"):
        gisynth.loads_spec(text, "t.yaml")


def test_moves_complete_over_too_many_states_is_refused_before_expansion():
    n = limits.MAX_MOVES_STATES + 1
    text = yaml.safe_dump({"agent": ring(3), "environment": {"states": [f"e{i}" for i in range(n)], "moves": "complete"},
                           "task": {"reach": ["s1"]}}, sort_keys=False)
    with pytest.raises(SpecError, match=r"t.yaml:\d+:\d+: environment.moves: moves: complete over 1,001 states, over the limit of 1,000"):
        gisynth.loads_spec(text, "t.yaml")


def test_a_player_table_over_the_limit_is_refused_before_allocation(monkeypatch):
    monkeypatch.setattr(limits, "MAX_PLAYER_CELLS", 10)
    with pytest.raises(SpecError, match=r"t.yaml:\d+:\d+: agent: 4 states x 4 actions is over the limit of 10"):
        gisynth.build_model(gisynth.loads_spec(OPPOSITE, "t.yaml"))


def test_initial_states_are_counted_before_they_are_built():
    text = yaml.safe_dump({"agent": ring(3000), "environment": ring(3000, "turn"), "task": {"reach": ["s1"]}}, sort_keys=False)
    spec = gisynth.loads_spec(text, "t.yaml")
    with pytest.raises(CompileError, match=r"^t.yaml: Q0 alone has 9,000,000 states, over --max-states 1,000"):
        gisynth.compile_game(spec, max_states=1000)


def test_an_invalid_world_is_refused_wherever_the_spec_is_loaded():
    text = OPPOSITE + "world:\n  rooms:\n    1: [[0, 0], [2, 0], [1, 0.2], [2, 1], [0, 1]]\n"
    with pytest.raises(SpecError, match=r"t.yaml:\d+:\d+: world.rooms.1.polygon: room 1 is not convex"):
        gisynth.loads_spec(text, "t.yaml")


def test_room_vertices_are_limited_by_the_schema():
    n = limits.MAX_ROOM_VERTICES + 1
    square = [[0, 0]] + [[1, i / n] for i in range(n - 3)] + [[1, 1], [0, 1]]
    text = OPPOSITE + "world:\n  rooms:\n    1: " + yaml.safe_dump(square, default_flow_style=True)
    with pytest.raises(SpecError, match=r"world.rooms.1.*at most 100 items"):
        gisynth.loads_spec(text, "t.yaml")


def test_a_many_sided_convex_room_is_checked_without_the_pairwise_test():
    import numpy as np

    from gisynth.geometry import simplicity_defect
    angles = np.linspace(0, 2 * np.pi, 100, endpoint=False)
    circle = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    assert simplicity_defect(circle) is None
    assert simplicity_defect(np.concatenate([circle, circle])) is not None  # winds twice
