"""Text rows from numpy columns, without a Python loop per row: how large games are exported.

Stage: arrays -> bytes, for the renderers of PGSolver and JSON files and the solve report. A row
is a sequence of fields: constant bytes (``Const``), non-negative integers in decimal (``Ints``),
or one of a few byte strings picked per row (``Choice``: names, already escaped by the caller).
Any field can be present in some rows only (``where``), which is how ragged lines are written
(a node line followed by its successors). Each chunk of rows is laid out in a fixed-width byte
matrix, every field left-aligned in its slot and padded with NUL, and the padding is then
squeezed out in one pass: a few numpy operations per field over the whole chunk, so the cost is
the bytes written, not a Python call per row.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

PAD = 0
CHUNK_BYTES = 1 << 22  # the layout of one chunk of rows: small enough to stay in cache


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


def _table(field: Choice) -> np.ndarray:
    """The choices as a [choices, width] uint8 matrix, NUL-padded (numpy's fixed-width bytes
    pad with NUL in one C pass: a game can have a name per state)."""
    if b"".join(field.table).find(bytes([PAD])) >= 0:
        raise ValueError("a table entry contains NUL")
    width = max(map(len, field.table), default=0)
    if width == 0:
        return np.zeros((len(field.table), 0), dtype=np.uint8)
    return np.array(field.table, dtype=f"S{width}").view(np.uint8).reshape(len(field.table), width)


_JSON_SAFE = re.compile(r'[^"\\\x00-\x1f\x7f-\x9f\u2028\u2029]*')


def json_strings(names: Sequence[str], quoted: bool = True) -> list[bytes]:
    """Each name as a JSON string (``"a\\"b"``), or its inside when not ``quoted``; names that need
    no escaping (the usual case, checked once for all) are not passed to ``json.dumps`` one by one.

    >>> json_strings(["a", 'b"c'], quoted=False)
    [b'a', b'b\\\\"c']
    """
    if _JSON_SAFE.fullmatch("".join(names)):
        inside = [name.encode() for name in names]
    else:
        inside = [json.dumps(name, ensure_ascii=False)[1:-1].encode() for name in names]
    return [b'"' + text + b'"' for text in inside] if quoted else inside


def _values(field: Ints, rows: slice) -> np.ndarray:
    values = np.asarray(field.values[rows], dtype=np.int64)
    if field.where is not None:  # absent cells may hold anything (a rank of -1 outside Attr(F))
        values = np.where(np.asarray(field.where[rows], dtype=bool), values, 0)
    if values.size and values.min() < 0:
        raise ValueError("Ints writes non-negative integers only")
    return values


def _fill(out: np.ndarray, field: Field, rows: slice, table: np.ndarray | None) -> None:
    """Write the field's bytes for ``rows`` into ``out`` ([rows, width] view), NUL where none.

    Numbers are right-aligned with NUL for leading zeros: the padding is squeezed out anyway, so
    where it stands does not matter, and no per-digit mask is needed.
    """
    if isinstance(field, Const):
        out[:] = np.frombuffer(field.text, dtype=np.uint8)
    elif isinstance(field, Choice):
        assert table is not None
        if not len(table):  # nothing to choose from: fine only where no row is present
            if field.where is None or np.asarray(field.where[rows], dtype=bool).any():
                raise ValueError("a Choice without entries in a row where it is present")
            return
        out[:] = table[np.asarray(field.codes[rows])]
    else:
        rest = _values(field, rows)
        if rest.size and rest.max() < 1 << 32:
            rest = rest.astype(np.uint32)  # a 32-bit division is several times faster than a 64-bit one
        ten = rest.dtype.type(10)
        width = out.shape[1]
        for k in range(width - 1, -1, -1):  # from the units digit leftwards, one divmod per digit
            left, digit = np.divmod(rest, ten)
            column = digit.astype(np.uint8)
            column += ord("0")
            if k < width - 1:
                column *= rest != 0  # a leading zero (nothing left to write) becomes PAD
            out[:, k] = column
            rest = left
    if field.where is not None:
        out[~np.asarray(field.where[rows], dtype=bool)] = PAD


def _width(field: Field, table: np.ndarray | None) -> int:
    if isinstance(field, Const):
        return len(field.text)
    if isinstance(field, Choice):
        assert table is not None
        return int(table.shape[1])
    values = _values(field, slice(None))
    return len(str(int(values.max()))) if values.size else 1


def text_chunks(fields: Sequence[Field], n_rows: int, chunk_bytes: int = CHUNK_BYTES) -> Iterator[bytes | bytearray]:
    """The rows, about ``chunk_bytes`` of layout at a time: a writer can stream them to a file
    instead of holding the whole text (gigabytes for 10^7 edges) at once. One layout buffer is
    reused for every chunk, so memory stays at a chunk whatever the row count."""
    tables = [_table(f) if isinstance(f, Choice) else None for f in fields]
    widths = [_width(f, t) for f, t in zip(fields, tables)]
    edges = np.concatenate([[0], np.cumsum(widths)]).astype(int)
    width = max(int(edges[-1]), 1)
    chunk_rows = max(1, chunk_bytes // width)
    layout = bytearray(min(chunk_rows, n_rows) * width)
    for start in range(0, n_rows, chunk_rows):
        rows = slice(start, min(start + chunk_rows, n_rows))
        size = (rows.stop - rows.start) * width
        buffer = layout if size == len(layout) else bytearray(size)
        matrix = np.frombuffer(buffer, dtype=np.uint8).reshape(-1, width)[:, :int(edges[-1])]
        for field, table, a, b in zip(fields, tables, edges[:-1], edges[1:]):
            _fill(matrix[:, a:b], field, rows, table)
        # Deleting the padding byte is one C loop over the bytes (a numpy mask is several passes).
        yield buffer.translate(None, bytes([PAD]))


def text_rows(fields: Sequence[Field], n_rows: int, chunk_bytes: int = CHUNK_BYTES) -> bytes:
    """The rows as one byte string: each row the concatenation of its present fields.

    >>> import numpy as np
    >>> text_rows([Ints(np.array([3, 120])), Const(b" "), Choice(np.array([1, 0]), [b"a", b"bc"]),
    ...            Const(b"!", where=np.array([False, True])), Const(b"\\n")], 2)
    b'3 bc\\n120 a!\\n'
    """
    return b"".join(text_chunks(fields, n_rows, chunk_bytes))
