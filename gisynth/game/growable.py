"""Arrays that grow at the end without copying, for a compiler that does not know its sizes.

Stage: used by ``game.product`` to write the game's arrays as the layers are found. Growing is
``ndarray.resize``, which is ``realloc``: for large blocks glibc remaps the pages (mremap)
instead of copying them, and pages never written are never faulted in, so each byte of the
final arrays is written once, with no per-layer pieces to concatenate at the end. numpy zeroes
the new part of a resized array only when the array is writeable, so the buffer is resized
while marked read-only: the spare capacity stays untouched, costing address space, not memory.
"""

from __future__ import annotations

import numpy as np

from gisynth.arrays import readonly

_FIRST_CAPACITY = 1 << 12


class Growable:
    """The rows ``0 .. size - 1`` of an array that doubles its capacity when it is full.

    Views into it (``append_slots``) are valid until the next call that may grow it.

    >>> g = Growable(np.int32)
    >>> g.append(np.arange(3)); g.append([7])
    >>> g.finish().tolist()
    [0, 1, 2, 7]
    """

    def __init__(self, dtype: type | np.dtype, row_shape: tuple[int, ...] = ()):
        self._data = np.empty((_FIRST_CAPACITY, *row_shape), dtype=dtype)
        self.size = 0

    def append_slots(self, count: int) -> np.ndarray:
        """A writable view of ``count`` new rows at the end (uninitialised), now counted in."""
        needed = self.size + count
        if needed > len(self._data):
            capacity = len(self._data)
            while capacity < needed:
                capacity *= 2
            self._data.setflags(write=False)  # resize then skips zeroing the new rows
            self._data.resize((capacity, *self._data.shape[1:]), refcheck=False)
            self._data.setflags(write=True)
        view = self._data[self.size:needed]
        self.size = needed
        return view

    def append(self, values: np.ndarray | list[int]) -> None:
        """Copy ``values`` (cast to this dtype) to the end."""
        values = np.asarray(values)
        self.append_slots(len(values))[...] = values

    def finish(self) -> np.ndarray:
        """The ``size`` rows as one read-only array that owns its memory (the spare capacity is
        given back in place); the builder must not be used afterwards."""
        data = self._data
        del self._data
        data.resize((self.size, *data.shape[1:]), refcheck=False)
        return readonly(data)
