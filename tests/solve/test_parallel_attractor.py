"""The attractor's propagation on two threads (``solve.parallel_attractor``) against one thread.

The parallel path is taken here below its size threshold, with every layer split across the
threads (``SERIAL_LAYER = 1``), so that small games run the atomic decrements and the shared tail.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_attractor import masked_games

from gisynth.families import random_game
from gisynth.game.build import game_from_edges
from gisynth.game.compiled import Game
from gisynth.game.kernels import numba_available
from gisynth.solve import attractor as attractor_module
from gisynth.solve.attractor import DEAD_END_RULES, DeadEnds, attractor


def _max_threads() -> int:
    if not numba_available():
        return 0
    import numba

    config: Any = numba.config
    return int(config.NUMBA_NUM_THREADS)


pytestmark = [pytest.mark.skipif(_max_threads() < 2, reason="needs numba with at least 2 threads"), pytest.mark.slow]


@contextmanager
def threads(count: int, sorted_layer: int = attractor_module.SORTED_LAYER) -> Iterator[None]:
    """Solve on ``count`` numba threads whatever the game's size, every layer split."""
    import numba

    before = numba.get_num_threads()
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(attractor_module, "PARALLEL_MIN_TRANSITIONS", 0)
        patch.setattr(attractor_module, "SERIAL_LAYER", 1)
        patch.setattr(attractor_module, "SORTED_LAYER", sorted_layer)
        patch.setenv("GISYNTH_THREADS", str(count))
        numba.set_num_threads(count)
        try:
            yield
        finally:
            numba.set_num_threads(before)


@pytest.mark.parametrize("dead_ends", DEAD_END_RULES)
@settings(max_examples=30, deadline=None)
@given(case=masked_games(), use_mask=st.booleans(), sorted_layer=st.sampled_from([1, 64, 10**6]))
def test_two_threads_equal_one(dead_ends: DeadEnds, case: tuple[Game, np.ndarray], use_mask: bool,
                               sorted_layer: int) -> None:
    game, mask = case
    edge_mask = mask if use_mask else None
    with threads(1, sorted_layer):
        one = attractor(game, edge_mask=edge_mask, backend="numba", dead_ends=dead_ends)
    with threads(2, sorted_layer):
        two = attractor(game, edge_mask=edge_mask, backend="numba", dead_ends=dead_ends)
    assert two.rank.tolist() == one.rank.tolist()


@pytest.mark.parametrize("sorted_layer", [64, 10**6])
def test_identical_arrays_across_thread_counts(sorted_layer: int) -> None:
    game = random_game(20_000, mean_degree=4.0, final_fraction=0.01, seed=1)
    mask = np.random.default_rng(1).random(game.n_transitions) < 0.9
    for edge_mask in (None, mask):
        with threads(1, sorted_layer):
            one = attractor(game, edge_mask=edge_mask, backend="numba")
        for _ in range(3):  # the schedule differs from run to run; the arrays may not
            with threads(2, sorted_layer):
                two = attractor(game, edge_mask=edge_mask, backend="numba")
            assert two.rank.tobytes() == one.rank.tobytes()
            assert two.winning.tobytes() == one.winning.tobytes()
        assert one.max_rank > 3


def test_a_long_chain() -> None:
    # 300 layers of one state: the queue's starts grow past their second doubling (64, 128, 256).
    n = 300
    game = game_from_edges([1] * n, [(i, i + 1) for i in range(n - 1)] + [(n - 1, n - 1)], [False] * (n - 1) + [True])
    with threads(2):
        region = attractor(game, backend="numba")
    assert region.rank.tolist() == list(range(n - 1, -1, -1))


def test_the_thread_setting() -> None:
    import numba

    available = numba.get_num_threads()
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(attractor_module, "PARALLEL_MIN_TRANSITIONS", 0)
        for asked, threads in (("1", 1), ("2", 2), (" 4096 ", available), ("0", 1)):
            patch.setenv("GISYNTH_THREADS", asked)
            assert attractor_module._threads(1) == threads
        patch.setenv("GISYNTH_THREADS", "auto")
        assert 1 <= attractor_module._threads(1) <= available
        patch.setenv("GISYNTH_THREADS", "many")
        with pytest.raises(ValueError, match="GISYNTH_THREADS must be auto or a number of threads, not 'many'"):
            attractor_module._threads(1)
        patch.setattr(attractor_module, "PARALLEL_MIN_TRANSITIONS", 2)
        patch.setenv("GISYNTH_THREADS", "2")
        assert attractor_module._threads(1) == 1
