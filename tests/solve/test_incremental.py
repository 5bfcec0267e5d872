"""resolve_after_switch_on against a full solve after random switch-ons (eq. updatesw)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.errors import SolveError
from gisynth.families import random_game
from gisynth.game.build import game_from_edges
from gisynth.game.compiled import Game
from gisynth.game.kernels import numba_available
from gisynth.solve.attractor import DEAD_END_RULES, attractor
from gisynth.solve.incremental import resolve_after_switch_on
from gisynth.solve.reference import fixed_point_attractor

BACKENDS = ["numpy", pytest.param("numba", marks=pytest.mark.skipif(not numba_available(), reason="no numba"))]


@st.composite
def learning_runs(draw: st.DrawFn) -> tuple[Game, np.ndarray, list[list[int]]]:
    """A game, an initial switching (agent edges always on) and batches of edges to switch on."""
    n = draw(st.integers(1, 12))
    turn = draw(st.lists(st.integers(0, 1), min_size=n, max_size=n))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), max_size=4 * n))
    final = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    game = game_from_edges(turn, edges, final)
    env = np.flatnonzero(game.switch >= 0)
    on = draw(st.lists(st.booleans(), min_size=len(env), max_size=len(env)))
    mask = np.ones(game.n_transitions, dtype=bool)
    mask[env] = on
    batches = draw(st.lists(st.lists(st.sampled_from(env.tolist()), min_size=1, max_size=3), max_size=5)
                   if len(env) else st.just([]))
    return game, mask, batches


@pytest.mark.parametrize("backend", BACKENDS)
@settings(max_examples=80, deadline=None)
@given(run=learning_runs(), budget=st.sampled_from([None, 1, 3]), dead_ends=st.sampled_from(DEAD_END_RULES))
def test_equals_full_solve(backend: str, run: tuple[Game, np.ndarray, list[list[int]]], budget: int | None,
                           dead_ends: str) -> None:
    game, mask, batches = run
    region = attractor(game, edge_mask=mask, backend=backend, dead_ends=dead_ends)
    for batch in batches:
        mask = mask.copy()
        mask[batch] = True
        region = resolve_after_switch_on(game, region, np.array(batch), max_affected=budget, backend=backend)
        expected = fixed_point_attractor(game, edge_mask=mask, dead_ends=dead_ends)
        assert region.dead_ends == dead_ends
        assert region.rank.tolist() == expected.rank.tolist()
        assert region.winning.tolist() == expected.winning.tolist()
        assert region.edge_mask.tolist() == mask.tolist()


def test_ranks_can_rise_and_states_leave() -> None:
    # 0 (env) -> 1 (final) at first; 2 (agent) -> 3 (env) -> 1. Switching 0 -> 2 on raises 0.
    game = game_from_edges([0, 0, 1, 0], [(0, 1), (0, 2), (2, 3), (3, 1), (3, 2)], [False, True, False, False])
    mask = np.array([True, False, True, True, False])
    before = attractor(game, edge_mask=mask)
    assert before.rank.tolist() == [1, 0, 2, 1]
    after = resolve_after_switch_on(game, before, [1])
    assert after.rank.tolist() == [3, 0, 2, 1]  # the adversary now delays through 2
    gone = resolve_after_switch_on(game, after, [4])
    assert gone.rank.tolist() == [-1, 0, -1, -1]  # 3 -> 2 -> 3 ... forever
    assert gone.rank.tolist() == attractor(game).rank.tolist()


@pytest.mark.parametrize("backend", BACKENDS)
def test_larger_learning_session(backend: str) -> None:
    game = random_game(3000, mean_degree=3, final_fraction=0.05, seed=7)
    rng = np.random.default_rng(7)
    env = np.flatnonzero(game.switch >= 0)
    mask = np.ones(game.n_transitions, dtype=bool)
    mask[env] = rng.random(len(env)) < 0.3
    region = attractor(game, edge_mask=mask)
    for _ in range(20):
        off = np.flatnonzero(~mask)
        batch = rng.choice(off, size=min(len(off), 5), replace=False)
        mask[batch] = True
        as_mask = np.zeros(game.n_transitions, dtype=bool)
        as_mask[batch] = True
        region = resolve_after_switch_on(game, region, as_mask, backend=backend)
        assert np.array_equal(region.rank, attractor(game, edge_mask=mask, backend="numpy").rank)


def test_nothing_new_returns_the_same_region() -> None:
    game = game_from_edges([0, 1], [(0, 1), (1, 0)], [False, True])
    region = attractor(game, edge_mask=[True, True])
    assert resolve_after_switch_on(game, region, [0]) is region
    unmasked = attractor(game)
    assert resolve_after_switch_on(game, unmasked, []) is unmasked


def test_rejects_agent_edges_and_bad_ids() -> None:
    game = game_from_edges([0, 1], [(0, 1), (1, 0)], [False, True])
    region = attractor(game, edge_mask=[False, False])
    with pytest.raises(SolveError, match="edge 1 is an agent move"):
        resolve_after_switch_on(game, region, [1])
    with pytest.raises(SolveError, match=r"edge ids must lie in 0\.\.1"):
        resolve_after_switch_on(game, region, [2])
    with pytest.raises(SolveError, match="needs 2 entries"):
        resolve_after_switch_on(game, region, np.array([True]))
