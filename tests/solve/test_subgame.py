"""The subgame attractor (both layouts: predecessor lists unmasked, edge ids under a mask; counters
tracked or counted on the way) against a plain fixed point, through removals and restorations;
an all-True mask gives exactly what no mask gives."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.game.build import game_from_edges
from gisynth.game.compiled import Game
from gisynth.game.kernels import numba_available
from gisynth.solve.subgame import Subgame, _mark_type

BACKENDS = ["numpy", pytest.param("numba", marks=pytest.mark.skipif(not numba_available(), reason="no numba"))]


def attract_reference(game: Game, enabled: np.ndarray, alive: np.ndarray, player: int, seeds: np.ndarray) -> set[int]:
    """Attr_player(seeds) among the alive states by the plain fixed point (no dead ends join)."""
    moves = [[int(game.targets[e]) for e in game.edges(q) if enabled[e] and alive[game.targets[e]]]
             for q in range(game.n_states)]
    region = {int(q) for q in seeds if alive[q]}
    grown = True
    while grown:
        grown = False
        for q in range(game.n_states):
            if q in region or not alive[q] or not moves[q]:
                continue
            into = [t in region for t in moves[q]]
            if any(into) if game.turn[q] == player else all(into):
                region.add(q)
                grown = True
    return region


@st.composite
def subgame_cases(draw: st.DrawFn, max_states: int = 10):
    n = draw(st.integers(1, max_states))
    turn = draw(st.lists(st.integers(0, 1), min_size=n, max_size=n))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), min_size=n, max_size=3 * n))
    game = game_from_edges(turn, edges, [False] * n)
    mask = draw(st.one_of(st.none(), st.lists(st.booleans(), min_size=game.n_transitions,
                                              max_size=game.n_transitions).map(lambda b: np.array(b, bool))))
    steps = draw(st.lists(st.tuples(st.integers(0, 1), st.lists(st.integers(0, n - 1), max_size=3), st.booleans()),
                          min_size=1, max_size=5))
    return game, mask, steps


def run_steps(sub: Subgame, steps) -> list[np.ndarray]:
    """Attract for each step, then remove what was attracted when the step says so; restore all
    (the reference test does the same, checking each step on the way)."""
    results, removed = [], []
    for player, seeds, remove in steps:
        attracted = sub.attract(player, np.array(seeds, dtype=np.int32))
        results.append(attracted)
        if remove:
            sub.remove(attracted)
            removed.append(attracted)
    for states in removed:
        sub.restore(states)
    return results


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("tracked", [True, False])
@settings(max_examples=60, deadline=None)
@given(case=subgame_cases())
def test_attract_matches_reference_through_removals(backend, tracked, case):
    game, mask, steps = case
    sub = Subgame(game, mask, backend, track_degrees=tracked)
    alive = np.ones(game.n_states, dtype=bool)
    removed = []
    for player, seeds, remove in steps:
        attracted = sub.attract(player, np.array(seeds, dtype=np.int32))
        expected = attract_reference(game, sub.enabled, alive, player, np.array(seeds, dtype=np.int64))
        assert sorted(attracted.tolist()) == sorted(expected)
        for q in attracted:  # each attracted state of the player records an enabled move inside
            if game.turn[q] == player and q not in seeds:
                e = int(sub.strategy[q])
                assert game.source[e] == q and sub.enabled[e] and int(game.targets[e]) in expected
        if remove:
            sub.remove(attracted)
            removed.append(attracted)
            alive[attracted] = False
    for states in removed:
        sub.restore(states)
    assert sub.alive.all()


@pytest.mark.parametrize("tracked", [True, False])
@settings(max_examples=60, deadline=None)
@given(case=subgame_cases())
@pytest.mark.skipif(not numba_available(), reason="no numba")
def test_all_true_mask_walks_the_same_as_no_mask(tracked, case):
    game, _, steps = case
    plain = Subgame(game, None, "numba", track_degrees=tracked)
    masked = Subgame(game, np.ones(game.n_transitions, dtype=bool), "numba", track_degrees=tracked)
    for a, b in zip(run_steps(plain, steps), run_steps(masked, steps)):
        assert a.tolist() == b.tolist()
    assert plain.strategy.tolist() == masked.strategy.tolist()
    assert plain.live_degree.tolist() == masked.live_degree.tolist()


def test_mark_type_holds_the_largest_counter():
    assert [_mark_type(d) for d in (0, 127, 128, 32767, 32768, 2**31)] == [np.int8, np.int8, np.int16, np.int16,
                                                                           np.int32, np.int64]


@pytest.mark.skipif(not numba_available(), reason="no numba")
def test_wide_counters_attract_as_the_reference():
    # An environment state with 300 moves needs int16 marks; all but one lead into the seed.
    edges = [(0, 1)] * 299 + [(0, 2), (1, 1), (2, 2)]
    game = game_from_edges([0, 1, 1], edges, [False] * 3)
    for tracked in (True, False):
        sub = Subgame(game, None, "numba", track_degrees=tracked)
        assert sub.attract(1, np.array([1])).tolist() == [1]
        sub.remove(np.array([2], dtype=np.int32))
        assert sorted(sub.attract(1, np.array([1])).tolist()) == [0, 1]
