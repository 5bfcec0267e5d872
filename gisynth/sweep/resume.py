"""The output folder of a sweep, and how a sweep resumes from it.

Stage: cells + finished ``CellResult``s -> ``results.csv``, ``results.parquet``, ``timings.csv``
and ``sweep.json`` (the fingerprint of the cells). Files are rewritten atomically as cells finish
(at most every ``flush_every`` seconds, and at the end), so a killed sweep leaves complete files
that hold every cell finished until shortly before. Started again on the same folder, a sweep
whose cells have the same fingerprint (same plan, same spec contents) runs only the cells missing
from ``results.csv``. A plan extended since (more seeds, another agent: every earlier cell still
in it, at whatever index) reuses the finished cells too: ``sweep.json`` keeps a key per cell, and
their rows are renumbered to the new plan's cells. A cell is recorded once: a second result for
it (a lost worker's cell that was run again) is ignored.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

from gisynth.errors import GisynthError, Location, install_hint
from gisynth.files import write_atomic
from gisynth.sweep.cells import Cell, CellResult, canonical
from gisynth.sweep.results import (
    AXIS_COLUMNS,
    Row,
    read_results_csv,
    read_timings_csv,
    results_csv,
    results_parquet,
    row_of,
    timings_csv,
)

MANIFEST_VERSION = 1
RESULTS, PARQUET, TIMINGS, MANIFEST = "results.csv", "results.parquet", "timings.csv", "sweep.json"


def _described(cell: Cell) -> str:
    """What a cell computes: its axes, its spec's content and its state limit (not its index)."""
    return canonical([cell.spec.name, cell.spec.sha256, cell.objective, cell.language_class, cell.k,
                      cell.initial_hypothesis, cell.adversary, cell.games, cell.max_turns_per_game,
                      cell.max_turns, cell.seed, cell.agent, cell.max_states])


def fingerprint(cells: list[Cell]) -> str:
    """A hash of what every cell will compute, in order."""
    digest = hashlib.sha256()
    for cell in cells:
        digest.update(_described(cell).encode())
        digest.update(b"\n")
    return digest.hexdigest()


def cell_key(cell: Cell) -> str:
    """A short hash of what one cell computes: the same cell of an extended plan has the same key."""
    return hashlib.sha256(_described(cell).encode()).hexdigest()[:16]


def manifest_json(cells: list[Cell]) -> str:
    specs = {cell.spec.name: cell.spec.sha256 for cell in cells}
    document = {"version": MANIFEST_VERSION, "fingerprint": fingerprint(cells), "cells": len(cells),
                "specs": dict(sorted(specs.items())), "cell_keys": [cell_key(cell) for cell in cells]}
    return json.dumps(document, indent=2) + "\n"


def _renumbering(found: object, cells: list[Cell]) -> dict[int, int] | None:
    """Earlier cell index -> index in ``cells``, when every cell of the earlier run (the
    manifest ``found``) is one of ``cells``; None otherwise (another plan, or changed specs)."""
    if not isinstance(found, dict):
        return None
    if found.get("fingerprint") == fingerprint(cells):
        return {cell.index: cell.index for cell in cells}
    keys = found.get("cell_keys")
    now = {cell_key(cell): cell.index for cell in cells}
    if not isinstance(keys, list) or not all(isinstance(key, str) and key in now for key in keys):
        return None
    return {old: now[key] for old, key in enumerate(keys)}


@dataclass
class ResultStore:
    """The rows of the cells finished so far, in memory and in the output folder."""

    folder: Path
    cells: list[Cell]
    flush_every: float = 2.0
    rows: dict[int, Row] = field(default_factory=dict)
    seconds: dict[int, float] = field(default_factory=dict)
    resumed: int = 0
    _flushed: float = 0.0

    @classmethod
    def open(cls, folder: Path, cells: list[Cell], flush_every: float = 2.0) -> ResultStore:
        """The store of ``folder``: empty for a new folder, the finished cells of an earlier run
        of the same cells otherwise.

        Raises
        ------
        GisynthError
            If the folder holds another sweep's results, or files this gisynth cannot read.
        """
        try:
            import pyarrow  # noqa: F401  (results.parquet is written with every flush)
        except ImportError:
            raise GisynthError("gisynth sweep writes Parquet with pyarrow", hint=install_hint("sweep")) from None
        store = cls(Path(folder), cells, flush_every)
        # os.path, not Path: a name too long for the file system is "not there" (mkdir says why), not a crash
        if os.path.exists(store.folder) and not os.path.isdir(store.folder):
            raise GisynthError("is not a folder (the sweep's output is a folder)", Location(store.folder))
        manifest = store.folder / MANIFEST
        expected = manifest_json(cells)
        if os.path.isfile(manifest):
            try:
                found = json.loads(manifest.read_text(encoding="utf-8"))
            except (OSError, ValueError):
                found = None
            renumbering = _renumbering(found, cells)
            if renumbering is None:
                raise GisynthError("holds the results of another plan, or its specs changed since",
                                   Location(store.folder), "give another --output, or remove the folder to start over")
            store._load(renumbering)
        try:
            store.folder.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            raise GisynthError(f"cannot create: {error.strerror or error}", Location(store.folder)) from None
        write_atomic(manifest, expected)
        return store

    def _load(self, renumbering: dict[int, int]) -> None:
        results = self.folder / RESULTS
        if not results.is_file():
            return
        try:
            rows = read_results_csv(results.read_text(encoding="utf-8"))
        except (OSError, ValueError) as error:
            raise GisynthError(f"cannot resume from it: {error}", Location(results),
                               "remove the folder to start over") from None
        axes = [name for name, _ in AXIS_COLUMNS]
        for row in rows:
            index = renumbering.get(row["cell"], -1)
            renumbered = row | {"cell": index}
            if index < 0 or _axes(row_of(self.cells[index], _EMPTY), axes) != _axes(renumbered, axes):
                raise GisynthError(f"row of cell {row['cell']} does not match the plan", Location(results),
                                   "remove the folder to start over")
            self.rows[index] = renumbered
        timings = self.folder / TIMINGS
        if timings.is_file():
            known = read_timings_csv(timings.read_text(encoding="utf-8", errors="replace"))
            self.seconds = {renumbering[cell]: s for cell, s in known.items() if renumbering.get(cell, -1) in self.rows}
        self.resumed = len(self.rows)

    def missing(self) -> list[Cell]:
        """The cells with no row yet, in cell order."""
        return [cell for cell in self.cells if cell.index not in self.rows]

    def add(self, result: CellResult) -> bool:
        """Record a finished cell (False if it was already recorded); flush if it is time."""
        if result.index in self.rows:
            return False
        self.rows[result.index] = row_of(self.cells[result.index], result)
        self.seconds[result.index] = result.seconds
        if time.monotonic() - self._flushed >= self.flush_every:
            self.flush()
        return True

    def flush(self) -> None:
        """Write the tables now (timings first: results.csv is what a resume trusts)."""
        rows = self.sorted_rows()
        write_atomic(self.folder / TIMINGS, timings_csv(self.seconds))
        write_atomic(self.folder / RESULTS, results_csv(rows))
        write_atomic(self.folder / PARQUET, results_parquet(rows))
        self._flushed = time.monotonic()

    def sorted_rows(self) -> list[Row]:
        return [self.rows[index] for index in sorted(self.rows)]


_EMPTY = CellResult(-1, None, None, 0.0)


def _axes(row: Row, names: list[str]) -> list[object]:
    return [row[name] for name in names]
