"""The results table of a sweep: one row per cell (session), as CSV and as Parquet.

Stage: ``Cell`` + ``CellResult`` -> row -> bytes. Rows are kept in cell order, whatever order the
cells finished in, and every value has one spelling, so the same plan gives the same CSV bytes.
Compute seconds differ from run to run: they live in a separate table (``timings.csv``), never in
``results.csv``.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from gisynth.sweep.cells import COUNTS, Cell, CellResult

# (column, type): "int" columns may be empty (None); the cell's axes first, then the counts.
AXIS_COLUMNS = (("cell", "int"), ("spec", "str"), ("objective", "str"), ("class", "str"), ("k", "int"),
                ("initial_hypothesis", "str"), ("adversary", "str"), ("games", "int"),
                ("max_turns_per_game", "int"), ("max_turns", "int"), ("seed", "int"), ("agent", "str"))
COUNT_COLUMNS = tuple(("games_played" if name == "games" else name, "int") for name in COUNTS)
COLUMNS = AXIS_COLUMNS + COUNT_COLUMNS + (("error", "str"),)
COLUMN_NAMES = tuple(name for name, _ in COLUMNS)
TIMING_COLUMNS = ("cell", "compute_seconds")

Row = dict[str, Any]


def row_of(cell: Cell, result: CellResult) -> Row:
    """The table row of a finished cell."""
    row: Row = {"cell": cell.index, "spec": cell.spec.name, "objective": cell.objective,
                "class": cell.effective_class, "k": cell.effective_k,
                "initial_hypothesis": cell.initial_hypothesis, "adversary": cell.adversary,
                "games": cell.games, "max_turns_per_game": cell.max_turns_per_game,
                "max_turns": cell.max_turns, "seed": cell.seed, "agent": cell.agent}
    counts = result.counts or {}
    for name in COUNTS:
        row["games_played" if name == "games" else name] = counts.get(name)
    row["error"] = result.error
    return row


def _text(value: Any) -> str:
    return "" if value is None else str(value)


def results_csv(rows: Iterable[Row]) -> str:
    """The rows as CSV (header first; None as an empty field)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    # With "\n" line ends the writer does not quote a lone "\r"; a row holding one is quoted whole.
    quote_all = csv.writer(out, lineterminator="\n", quoting=csv.QUOTE_ALL)
    writer.writerow(COLUMN_NAMES)
    for row in rows:
        fields = [_text(row[name]) for name in COLUMN_NAMES]
        (quote_all if any("\r" in field for field in fields) else writer).writerow(fields)
    return out.getvalue()


def read_results_csv(text: str) -> list[Row]:
    """The rows of ``results_csv`` back, typed (the inverse, for resuming).

    Raises
    ------
    ValueError
        If the header is not this version's or a value does not parse.
    """
    try:  # csv.Error (a field over csv's size limit) is no ValueError
        table = list(csv.reader(io.StringIO(text, newline="")))
    except csv.Error as error:
        raise ValueError(f"not a CSV table: {error}") from None
    if tuple(table[0] if table else ()) != COLUMN_NAMES:
        raise ValueError("the columns are not those of this gisynth's results.csv")
    rows = []
    for fields in table[1:]:
        if len(fields) != len(COLUMNS):
            raise ValueError(f"a row has {len(fields)} fields, not {len(COLUMNS)}")
        rows.append({name: (None if field == "" else int(field) if kind == "int" else field)
                     for (name, kind), field in zip(COLUMNS, fields)})
    return rows


def results_parquet(rows: Sequence[Row]) -> bytes:
    """The rows as a Parquet file (int64 and string columns, nulls where CSV has empty fields)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    types: dict[str, pa.DataType] = {"int": pa.int64(), "str": pa.string()}
    schema = pa.schema([(name, types[kind]) for name, kind in COLUMNS])
    table = pa.Table.from_pylist(list(rows), schema=schema)
    sink = io.BytesIO()
    pq.write_table(table, sink)
    return sink.getvalue()


def timings_csv(seconds: Mapping[int, float]) -> str:
    """Compute seconds per cell, in cell order (not deterministic: kept apart from results)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(TIMING_COLUMNS)
    for cell in sorted(seconds):
        writer.writerow([cell, f"{seconds[cell]:.6f}"])
    return out.getvalue()


def read_timings_csv(text: str) -> dict[int, float]:
    """The inverse of ``timings_csv``; rows that do not parse are dropped (they are only timings)."""
    seconds: dict[int, float] = {}
    try:
        table = list(csv.reader(io.StringIO(text, newline="")))
    except csv.Error:  # a field over csv's size limit: no timing is worth refusing to resume for
        return seconds
    for fields in table[1:]:
        try:
            seconds[int(fields[0])] = float(fields[1])
        except (ValueError, IndexError):
            continue
    return seconds
