"""Product key -> state id maps for the compiler: a dense array over the whole product space, or
a hash table of the reachable keys only.

Stage: inside ``game.product``. Both number keys the same way (``add`` gives consecutive ids in
the order given), so the compiler's arrays do not depend on which one it used.
"""

from __future__ import annotations

import numpy as np


class DenseIds:
    """Key -> id over the whole product space: ``slot[key] = id + 1`` (0 = not seen)."""

    def __init__(self, space: int):
        self.slot = np.zeros(space, dtype=np.int32)  # calloc: pages are mapped when first written

    def find(self, keys: np.ndarray) -> np.ndarray:
        ids: np.ndarray = self.slot[keys].astype(np.int64) - 1
        return ids

    def distinct(self, keys: np.ndarray) -> np.ndarray:
        """The distinct ``keys`` (all unseen) in order of first occurrence, without sorting."""
        # Every occurrence writes its -(position + 1); exactly one occurrence of each key finds
        # its own position afterwards, whichever write won. Writing in reverse makes it the first
        # occurrence when the last write wins, as numpy does.
        positions = np.arange(1, len(keys) + 1, dtype=np.int32)
        self.slot[keys[::-1]] = -positions[::-1]
        first: np.ndarray = keys[self.slot[keys] == -positions]
        return first

    def add(self, keys: np.ndarray, first_id: int) -> None:
        self.slot[keys] = np.arange(first_id + 1, first_id + 1 + len(keys), dtype=np.int32)


class HashIds:
    """Key -> id for the reachable keys only: open addressing with linear probing, load <= 1/2.

    Probing is vectorised: each round moves every unresolved key one slot on, so the number of
    rounds is the longest probe sequence, short at this load.
    """

    _EMPTY = -1

    def __init__(self, bits: int = 16):
        self._allocate(bits)
        self.count = 0

    def _allocate(self, bits: int) -> None:
        self.bits = bits
        self.mask = (1 << bits) - 1
        self.keys = np.full(1 << bits, self._EMPTY, dtype=np.int64)
        self.ids = np.zeros(1 << bits, dtype=np.int32)

    def _home(self, keys: np.ndarray) -> np.ndarray:
        # Fibonacci hashing: the top bits of key * 2^64 / phi.
        mixed = keys.astype(np.uint64) * np.uint64(0x9E3779B97F4A7C15)
        return (mixed >> np.uint64(64 - self.bits)).astype(np.int64)

    def find(self, keys: np.ndarray) -> np.ndarray:
        out = np.full(len(keys), -1, dtype=np.int64)
        slot = self._home(keys)
        pending = np.arange(len(keys))
        while len(pending):
            stored = self.keys[slot[pending]]
            hit = stored == keys[pending]
            out[pending[hit]] = self.ids[slot[pending[hit]]]
            pending = pending[~hit & (stored != self._EMPTY)]
            slot[pending] = (slot[pending] + 1) & self.mask
        return out

    def distinct(self, keys: np.ndarray) -> np.ndarray:
        first = np.unique(keys, return_index=True)[1]
        return keys[np.sort(first)]

    def _insert(self, keys: np.ndarray, ids: np.ndarray) -> None:
        slot = self._home(keys)
        pending = np.arange(len(keys))
        while len(pending):  # keys are distinct and absent: each round settles every free slot
            s = slot[pending]
            free = self.keys[s] == self._EMPTY
            claim = pending[free]
            self.keys[s[free]] = keys[claim]
            won = self.keys[slot[claim]] == keys[claim]
            self.ids[slot[claim[won]]] = ids[claim[won]]
            pending = np.concatenate([claim[~won], pending[~free]])
            slot[pending] = (slot[pending] + 1) & self.mask

    def add(self, keys: np.ndarray, first_id: int) -> None:
        if 2 * (self.count + len(keys)) > len(self.keys):
            old_keys, old_ids = self.keys, self.ids
            used = old_keys != self._EMPTY
            bits = self.bits
            while 2 * (self.count + len(keys)) > (1 << bits):
                bits += 1
            self._allocate(bits)
            self._insert(old_keys[used], old_ids[used])
        self._insert(keys, np.arange(first_id, first_id + len(keys), dtype=np.int32))
        self.count += len(keys)
