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
    return np.repeat(starts - (np.cumsum(lengths) - lengths), lengths) + np.arange(total, dtype=np.int64)
