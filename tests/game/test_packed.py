"""game.packed: the packed states read exactly as the [n, 4] array they stand for."""

import numpy as np
import pytest

from gisynth.families import grid_spec, to_spec
from gisynth.game.packed import PackedStates
from gisynth.game.true_game import compile_game


@pytest.fixture
def rows() -> np.ndarray:
    rng = np.random.default_rng(0)
    n = 300
    return np.stack([rng.integers(0, 7, n), rng.integers(0, 300, n), rng.integers(0, 2, n), rng.integers(0, 5, n)],
                    axis=1).astype(np.int16)


def test_every_index_decodes_as_the_array(rows: np.ndarray) -> None:
    packed = PackedStates.of(rows)
    assert packed.key.dtype == np.int16 and packed.turn.dtype == np.int8  # 7 * 300 * 5 keys
    assert packed.shape == rows.shape and len(packed) == len(rows) and packed.dtype == rows.dtype
    picks = np.array([5, 0, 299, 5])
    for index in (3, slice(None), slice(10, 20), picks, rows[:, 2] == 1, (picks, 1), (slice(None), 3),
                  (7, 2), (picks, slice(None, 3)), (slice(None), slice(1, None, 2))):
        got, want = packed[index], rows[index]
        assert got.dtype == want.dtype and np.array_equal(got, want), index
    assert np.array_equal(np.asarray(packed), rows) and packed.tolist() == rows.tolist()
    table = np.arange(10).reshape(5, 2)
    assert np.array_equal(packed.lookup(table, 3), table[rows[:, 3]])
    assert not packed.key.flags.writeable and not packed.turn.flags.writeable


def test_sizes_bound_the_columns(rows: np.ndarray) -> None:
    packed = PackedStates.of(rows, sizes=(7, 300, 5))
    assert np.array_equal(packed[:], rows) and packed.n_environment == 300 and packed.n_task == 5


def test_the_compiler_packs_the_product_key() -> None:
    game = compile_game(to_spec(grid_spec(4, 2, "visit")))
    c = game.components[:].astype(np.int64)
    n2, ns = len(game.environment_states), len(game.task_states)
    assert np.array_equal(game.components.key, (c[:, 0] * n2 + c[:, 1]) * ns + c[:, 3])
    assert np.array_equal(game.turn, c[:, 2]) and game.turn.dtype == np.int8
