"""The one array convention: results are numpy arrays marked read-only, so a mask or a table
handed out cannot be changed behind the back of the object that owns it."""

from __future__ import annotations

import numpy as np


def readonly(array: np.ndarray) -> np.ndarray:
    """Mark ``array`` read-only and return it.

    >>> readonly(np.zeros(2)).flags.writeable
    False
    """
    array.setflags(write=False)
    return array


def csr_positions(indptr: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """The positions ``indptr[r] .. indptr[r + 1] - 1`` of every row r of ``rows``, concatenated
    in row order, without a Python loop (a CSR gather).

    >>> csr_positions(np.array([0, 2, 2, 5]), np.array([2, 0])).tolist()
    [2, 3, 4, 0, 1]
    """
    starts = indptr[rows]
    lengths = indptr[rows + 1] - starts
    total = int(lengths.sum())
    positions: np.ndarray = (np.repeat(starts - (np.cumsum(lengths) - lengths), lengths)
                             + np.arange(total, dtype=np.int64))
    return positions


def narrowest_int(bound: int) -> type:
    """The narrowest signed integer type holding every value in 0 .. ``bound`` - 1: the compiled
    game stores its action ids in it, since each byte per edge is ~10 MiB at 10^7 transitions.

    >>> narrowest_int(5).__name__, narrowest_int(200).__name__, narrowest_int(2**31 + 1).__name__
    ('int8', 'int16', 'int64')
    """
    for dtype in (np.int8, np.int16, np.int32):
        if bound <= np.iinfo(dtype).max + 1:
            return dtype
    return np.int64


def narrow_offsets(indptr: np.ndarray) -> np.ndarray:
    """CSR offsets as int32 when the edge count fits (4 bytes per state saved), else unchanged;
    read-only either way.

    >>> narrow_offsets(np.array([0, 2, 5])).dtype.name, narrow_offsets(np.array([0, 2**31])).dtype.name
    ('int32', 'int64')
    """
    if indptr.dtype != np.int32 and int(indptr[-1]) < 2**31:
        indptr = indptr.astype(np.int32)
    return readonly(indptr)
