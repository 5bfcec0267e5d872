"""Games built from arrays: the action and name layout game_from_csr documents, in narrow types."""

import numpy as np

from gisynth.game import heap
from gisynth.game.build import game_from_csr


def test_game_from_csr_numbers_actions_and_names_as_documented():
    rng = np.random.default_rng(3)
    n = 500
    turn = rng.integers(0, 2, n)
    degree = rng.integers(0, 6, n)
    indptr = np.concatenate([[0], np.cumsum(degree)])
    targets = rng.integers(0, n, int(indptr[-1]))
    game = game_from_csr(turn, indptr, targets, rng.random(n) < 0.1, np.arange(1))
    m1 = int(degree[turn == 1].max())
    expected = [j if turn[q] == 1 else m1 + j for q in range(n) for j in range(degree[q])]
    assert game.actions.tolist() == expected
    width = len(game.agent_states)
    assert game.components.dtype == np.int8  # both names are below width (23): the narrowest type, not int32
    assert game.components.tolist() == [[q % width, q // width, int(turn[q]), 0] for q in range(n)]
    assert game.targets.tolist() == targets.tolist()


def test_release_free_heap_is_called_only_for_large_games(monkeypatch):
    calls = []
    monkeypatch.setattr(heap, "_malloc_trim", lambda: calls.append)
    heap.release_free_heap(heap.TRIM_MIN_TRANSITIONS - 1)
    heap.release_free_heap(heap.TRIM_MIN_TRANSITIONS)
    assert calls == [0]
