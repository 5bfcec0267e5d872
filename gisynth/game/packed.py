"""A game's states packed: one mixed-radix key per state and the turn in its own byte array, read
as the [n, 4] ``components`` array (agent, environment, turn, task) for the rows asked for.

Stage: written by ``game.product`` and ``game.build``, held by ``Game.components``. Unpacked, the
components were the largest array of a solve not among those it must hold (190 MiB of int16 at
10^8 transitions on the grid); packed they are the key, in the narrowest integer holding
``|Q1| |Q2| |Qs|`` (int32 on the grid), and the turn byte the attractor reads anyway. Indexing
decodes only what it selects: a report's few rows cost nothing, a whole column costs that column
(decoded by blocks, so no temporary of the key's width is made at its length), and only an
export asks for the whole array.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from gisynth.arrays import narrowest_int, readonly

_BLOCK = 1 << 20  # rows decoded at once: temporaries of a few MiB


class PackedStates:
    """Rows ``(agent, environment, turn, task)`` stored as ``key = (agent * n_environment +
    environment) * n_task + task`` and ``turn``; ``self[rows]``, ``self[rows, column]`` and
    ``np.asarray(self)`` decode, in ``dtype``, like the [n, 4] array they stand for.

    >>> p = PackedStates.of(np.array([[1, 2, 0, 3], [0, 1, 1, 0]]))
    >>> p[0].tolist(), p[:, 3].tolist(), p.shape, p.key.tolist()
    ([1, 2, 0, 3], [3, 0], (2, 4), [23, 4])
    """

    def __init__(self, key: np.ndarray, turn: np.ndarray, n_environment: int, n_task: int,
                 dtype: type | np.dtype) -> None:
        """``key`` and ``turn`` as they will be held (read-only); ``dtype``: the decoded rows'."""
        self.key, self.turn = readonly(key), readonly(turn)
        self.n_environment, self.n_task = n_environment, n_task
        self.dtype = np.dtype(dtype)

    @classmethod
    def of(cls, components: np.ndarray, sizes: tuple[int, int, int] | None = None) -> PackedStates:
        """Pack an [n, 4] array; ``sizes`` (agent, environment and task state counts) bound the
        columns, by default their largest values + 1. The decoded dtype is the array's."""
        components = np.asarray(components)
        if len(components) and components.min() < 0:
            raise ValueError("a component below 0 has no packed key (narrowed past its type?)")
        if sizes is None:
            top = components.max(axis=0, initial=0)
            sizes = (int(top[0]) + 1, int(top[1]) + 1, int(top[3]) + 1)
        n1, n2, ns = sizes
        key: np.ndarray = np.empty(len(components), dtype=narrowest_int(max(n1 * n2 * ns, 1)))
        for lo in range(0, len(components), _BLOCK):
            rows = components[lo:lo + _BLOCK].astype(key.dtype)
            key[lo:lo + _BLOCK] = (rows[:, 0] * n2 + rows[:, 1]) * ns + rows[:, 3]
        return cls(key, components[:, 2].astype(np.int8), n2, ns, components.dtype)

    def __len__(self) -> int:
        return len(self.key)

    @property
    def shape(self) -> tuple[int, int]:
        return len(self.key), 4

    @property
    def nbytes(self) -> int:
        return int(self.key.nbytes + self.turn.nbytes)

    def _decode(self, key: Any, column: int) -> Any:
        if column == 3:
            return key % self.n_task
        if column == 1:
            return key // self.n_task % self.n_environment
        return key // (self.n_task * self.n_environment)

    def column(self, column: int, rows: Any = slice(None)) -> np.ndarray:
        """Column ``column`` (0 agent, 1 environment, 2 turn, 3 task) of ``rows``."""
        if column == 2:
            return np.asarray(self.turn[rows]).astype(self.dtype)
        key = self.key[rows]
        if np.ndim(key) == 0:
            return np.asarray(self._decode(key, column)).astype(self.dtype)
        out = np.empty(len(key), dtype=self.dtype)
        for lo in range(0, len(key), _BLOCK):
            out[lo:lo + _BLOCK] = self._decode(key[lo:lo + _BLOCK], column)
        return out

    def lookup(self, table: np.ndarray, column: int) -> np.ndarray:
        """``table[self[:, column]]``, decoded by blocks: a per-task-state (or per-environment-
        state) array lifted to the states without the column in between."""
        table = np.asarray(table)
        out = np.empty((len(self.key), *table.shape[1:]), dtype=table.dtype)
        for lo in range(0, len(self.key), _BLOCK):
            out[lo:lo + _BLOCK] = table[self._decode(self.key[lo:lo + _BLOCK], column)]
        return out

    def __getitem__(self, index: Any) -> np.ndarray:
        rows, columns = index if isinstance(index, tuple) else (index, slice(None))
        if isinstance(columns, (int, np.integer)):
            return self.column(int(columns), rows)
        picked: Any = range(4)[columns]  # a slice of the columns
        return np.stack([self.column(j, rows) for j in picked], axis=-1)

    def __array__(self, dtype: Any = None, copy: Any = None) -> np.ndarray:
        whole = self[:]
        return whole if dtype is None else whole.astype(dtype)

    def copy(self) -> np.ndarray:
        """The whole [n, 4] array, a fresh writable one."""
        return self[:]

    def astype(self, dtype: Any) -> np.ndarray:
        return self[:].astype(dtype)

    def tolist(self) -> list[list[int]]:
        rows: list[list[int]] = self[:].tolist()
        return rows
