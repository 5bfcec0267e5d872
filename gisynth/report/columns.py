"""Text rows from numpy columns, without a Python loop per row: how large games are exported.

Stage: arrays -> bytes, for the renderers of PGSolver and JSON files and the solve report. A row
is a sequence of fields: constant bytes (``Const``), non-negative integers in decimal (``Ints``),
or one of a few byte strings picked per row (``Choice``: names, already escaped by the caller).
Any field can be present in some rows only (``where``), which is how ragged lines are written
(a node line followed by its successors). Each chunk of rows is laid out in a fixed-width byte
matrix, every field left-aligned in its slot and padded with NUL, and the padding is then
squeezed out in one pass: a few numpy operations per field over the whole chunk.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

PAD = 0
CHUNK_ROWS = 1 << 19


@dataclass(frozen=True)
class Const:
    """The same bytes in every row (where present)."""

    text: bytes
    where: np.ndarray | None = None


@dataclass(frozen=True)
class Ints:
    """A non-negative integer per row (where present), in decimal."""

    values: np.ndarray
    where: np.ndarray | None = None


@dataclass(frozen=True)
class Choice:
    """``table[codes[i]]`` in row i: a name out of few (state names, actions, flags)."""

    codes: np.ndarray
    table: Sequence[bytes]
    where: np.ndarray | None = None


Field = Const | Ints | Choice


def _slot(field: Field, rows: slice, n: int) -> np.ndarray:
    """The field's bytes for ``rows``: a [n, width] uint8 matrix, NUL-padded on the right."""
    if isinstance(field, Const):
        out = np.empty((n, len(field.text)), dtype=np.uint8)
        out[:] = np.frombuffer(field.text, dtype=np.uint8)
    elif isinstance(field, Choice):
        width = max((len(t) for t in field.table), default=0)
        matrix = np.zeros((len(field.table), width), dtype=np.uint8)
        for i, text in enumerate(field.table):
            if PAD in text:
                raise ValueError(f"a table entry contains NUL: {text!r}")
            matrix[i, :len(text)] = np.frombuffer(text, dtype=np.uint8)
        out = matrix[np.asarray(field.codes[rows])]
    else:
        values = np.asarray(field.values[rows], dtype=np.int64)
        if field.where is not None:  # absent cells may hold anything (a rank of -1 outside Attr(F))
            values = np.where(np.asarray(field.where[rows], dtype=bool), values, 0)
        if values.size and values.min() < 0:
            raise ValueError("Ints writes non-negative integers only")
        top = int(values.max()) if values.size else 0
        width = len(str(top))
        powers = 10 ** np.arange(width, dtype=np.int64)
        digits = np.maximum(np.searchsorted(powers, values, side="right"), 1)  # 0 has one digit
        out = np.zeros((n, width), dtype=np.uint8)
        for k in range(width):  # the k-th digit from the left, where the number has one
            exponent = digits - 1 - k
            has = exponent >= 0
            out[has, k] = (values[has] // powers[exponent[has]]) % 10 + ord("0")
    if field.where is not None:
        out[~np.asarray(field.where[rows], dtype=bool)] = PAD
    return out


def text_rows(fields: Sequence[Field], n_rows: int, chunk_rows: int = CHUNK_ROWS) -> bytes:
    """The rows as one byte string: each row the concatenation of its present fields.

    >>> import numpy as np
    >>> text_rows([Ints(np.array([3, 120])), Const(b" "), Choice(np.array([1, 0]), [b"a", b"bc"]),
    ...            Const(b"!", where=np.array([False, True])), Const(b"\\n")], 2)
    b'3 bc\\n120 a!\\n'
    """
    parts = []
    for start in range(0, n_rows, chunk_rows):
        rows = slice(start, min(start + chunk_rows, n_rows))
        n = rows.stop - rows.start
        matrix = np.concatenate([_slot(f, rows, n) for f in fields], axis=1)
        flat = matrix.ravel()
        parts.append(flat[flat != PAD].tobytes())
    return b"".join(parts)
