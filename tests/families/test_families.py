"""The generated families: valid specs, YAML round trips, the sizes they promise, determinism."""

from __future__ import annotations

from math import comb
from pathlib import Path

import numpy as np
import pytest

from gisynth.families import grid_spec, random_game, rooms_spec, to_spec, to_yaml
from gisynth.game.build import game_from_edges
from gisynth.game.true_game import compile_game
from gisynth.solve.attractor import attractor
from gisynth.spec.load import load_spec, loads_spec

SPECS = Path(__file__).parents[2] / "specs"
FIELDS = ("components", "indptr", "targets", "actions", "switch", "initial", "final")


def same_game(one, two) -> bool:
    return all(np.array_equal(getattr(one, f), getattr(two, f)) for f in FIELDS)


@pytest.mark.parametrize("data", [grid_spec(3), grid_spec(4, 2, "visit"), rooms_spec(2, 2, 2), rooms_spec(2, 3, 1, "reach")],
                         ids=["grid", "grid-k2-visit", "rooms", "rooms-reach"])
def test_yaml_text_and_data_compile_to_the_same_game(data: dict) -> None:
    assert same_game(compile_game(loads_spec(to_yaml(data))), compile_game(to_spec(data)))


def test_grid_example_is_the_generated_spec() -> None:
    path = SPECS / "grid" / "grid_5x5.yaml"
    text = "".join(line for line in path.read_text().splitlines(keepends=True) if not line.startswith("#"))
    assert text == to_yaml(grid_spec(5))
    game = compile_game(load_spec(path))
    region = attractor(game)
    assert region.winning[game.initial].all()  # one obstacle cannot guard both far corners


def test_grid_sizes() -> None:
    n, k = 4, 2
    data = grid_spec(n, k)
    assert len(data["agent"]["transitions"]) == 4 * n * (n - 1)
    assert len(data["environment"]["states"]) == comb(n * n - 2, k)  # obstacles keep off the goals
    assert data["environment"]["initial"] == ["r3c2+r3c3"]
    assert "r0c3" not in {t["to"] for t in data["environment"]["transitions"]}


def test_grid_rejects_impossible_sizes() -> None:
    with pytest.raises(ValueError, match="1 <= obstacles < 2 free cells"):
        grid_spec(2, obstacles=2)
    with pytest.raises(ValueError, match="task is 'reach' or 'visit'"):
        grid_spec(3, task="patrol")


def test_rooms_sizes() -> None:
    data = rooms_spec(3, 4, 2)
    doors = 3 * 3 + 4 * 2
    assert len(data["agent"]["links"]) == doors
    assert len(data["environment"]["states"]) == comb(doors, 2)
    assert data["environment"]["blocks"]["d1+d2"] == ["d1", "d2"]
    with pytest.raises(ValueError, match="need 1 <= closed < 1 doors"):
        rooms_spec(1, 2, 1)


def test_rooms_generalises_the_door_game() -> None:
    game = compile_game(to_spec(rooms_spec(2, 2, 1)))
    assert set(game.environment_states) == {"d1", "d2", "d3", "d4"}
    assert game.n_agent_actions == 4 and "epsilon" in game.action_names


def test_random_game_is_deterministic_and_in_range() -> None:
    one, two = random_game(500, seed=3), random_game(500, seed=3)
    assert same_game(one, two)
    assert not same_game(one, random_game(500, seed=4))
    degree = np.diff(one.indptr)
    assert degree.min() >= 0 and degree.max() <= 8
    assert one.targets.min() >= 0 and one.targets.max() < 500 and one.targets.dtype == np.int32
    env = one.switch >= 0
    assert np.array_equal(env, one.turn[one.source] == 0)
    assert one.switch_mask(np.ones(one.switch.max() + 1, dtype=bool)).all()


def test_game_from_edges_keeps_each_sources_order() -> None:
    game = game_from_edges([0, 1, 1], [(1, 2), (0, 2), (0, 1), (1, 0)], [False, False, True])
    assert game.indptr.tolist() == [0, 2, 4, 4]
    assert game.targets.tolist() == [2, 1, 2, 0]
    assert [game.action_names[a] for a in game.actions] == ["b0", "b1", "a0", "a1"]
    assert game.describe(2) == {"agent": "0", "environment": "1", "turn": 1, "task": "0"}  # width 2


@pytest.mark.parametrize("size", [3, 6])
def test_parametric_grid_is_the_listed_grid_game(size: int) -> None:
    from gisynth.families import parametric_grid_spec

    listed, parametric = compile_game(to_spec(grid_spec(size))), compile_game(loads_spec(to_yaml(parametric_grid_spec(size))))
    assert (parametric.n_states, parametric.n_transitions) == (listed.n_states, listed.n_transitions)
    assert np.array_equal(attractor(parametric).winning[parametric.initial], attractor(listed).winning[listed.initial])
    assert attractor(parametric).max_rank == attractor(listed).max_rank
