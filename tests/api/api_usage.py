"""What a notebook writes with the public API; ``test_api.py`` type-checks it with mypy.

A function, so that importing this file (pytest --doctest-modules does) runs nothing.
"""

from typing import assert_type

import numpy as np

import gisynth
import gisynth.solve.attractor
from gisynth import Game, Play, Region, Solution, Spec


def notebook() -> None:
    """Load, compile, solve, and read the results."""
    spec = gisynth.load_spec("specs/door_robot/opposite.yaml")
    assert_type(spec, Spec)
    game = gisynth.compile_game(spec, max_states=10_000)
    assert_type(game, Game)
    region = gisynth.solve_game(game)
    assert_type(region, Region)
    assert_type(gisynth.solve.attractor.attractor(game), Region)
    solution = gisynth.solve_spec(spec, start="1,ad")
    assert_type(solution, Solution)
    assert_type(solution.play, Play | None)
    assert_type(solution.winning_fraction, float)
    assert_type(region.winning, np.ndarray)
    try:
        gisynth.loads_spec("agent: [")
    except gisynth.SpecError as error:
        assert_type(error.location, gisynth.Location)
        assert_type(error.diagnostic(), str)
