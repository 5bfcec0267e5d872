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
