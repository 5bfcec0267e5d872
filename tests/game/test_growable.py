"""Growable buffers against plain concatenation: what was appended, in order, nothing else."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.game.growable import Growable


@settings(max_examples=60, deadline=None)
@given(pieces=st.lists(st.lists(st.integers(-2**31, 2**31 - 1), max_size=3000), max_size=12))
def test_appends_equal_their_concatenation(pieces: list[list[int]]) -> None:
    buffer = Growable(np.int32)
    for piece in pieces:
        buffer.append(np.array(piece, dtype=np.int64))  # cast on the way in
    out = buffer.finish()
    expected = np.concatenate([np.array(p, dtype=np.int32) for p in pieces]) if pieces else np.empty(0, np.int32)
    assert out.dtype == np.int32 and out.tolist() == expected.tolist()
    assert not out.flags.writeable and out.flags.owndata


@settings(max_examples=40, deadline=None)
@given(counts=st.lists(st.integers(0, 5000), max_size=8))
def test_rows_written_through_slots_survive_growth(counts: list[int]) -> None:
    buffer, expected, start = Growable(np.int32, (4,)), [], 0
    for count in counts:
        rows = buffer.append_slots(count)
        rows[...] = np.arange(start, start + 4 * count).reshape(count, 4)
        del rows  # a view: valid until the next call that may grow the buffer
        expected.extend(range(start, start + 4 * count))
        start += 4 * count
    out = buffer.finish()
    assert out.shape == (sum(counts), 4) and out.reshape(-1).tolist() == expected
