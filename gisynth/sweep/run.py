"""A whole sweep: plan -> cells -> engine -> output folder, resuming what an earlier run left.

Stage: plan file + output folder + engine -> ``SweepOutcome``. Never prints; progress goes
through ``on_progress(done, total)``. Ctrl-C stops the engine, writes what finished and returns
an outcome marked ``interrupted``: the same call again runs only the missing cells.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from gisynth.sweep.cells import Cell, CellResult, expand
from gisynth.check.findings import Finding
from gisynth.sweep.plan import Plan, load_plan, plan_findings
from gisynth.sweep.results import Row
from gisynth.sweep.resume import ResultStore


class Engine(Protocol):
    def run(self, cells: list[Cell], on_result: Callable[[CellResult], None]) -> None: ...


@dataclass(frozen=True)
class SweepOutcome:
    """What a sweep (or its resumed part) did, and every row of the output folder."""

    plan: Plan
    cells: int
    resumed: int
    ran: int
    rows: tuple[Row, ...]
    seconds: dict[int, float]
    interrupted: bool
    warnings: tuple[Finding, ...] = ()

    @property
    def errors(self) -> tuple[str, ...]:
        """The distinct cell errors, in cell order."""
        return tuple(dict.fromkeys(row["error"] for row in self.rows if row["error"]))


def plan_cells(plan_path: Path | str) -> tuple[Plan, list[Cell], list[Finding]]:
    """Load the plan, cross it into cells (located ``SpecError`` for bad plans or specs), and
    warn of values that change nothing."""
    plan, source = load_plan(plan_path)
    return plan, expand(plan, source), plan_findings(plan, source)


def run_sweep(plan_path: Path | str, output: Path | str, engine: Engine,
              on_progress: Callable[[int, int], None] | None = None, flush_every: float = 2.0) -> SweepOutcome:
    """Run the plan's missing cells on ``engine``, writing ``output`` as they finish."""
    plan, cells, warnings = plan_cells(plan_path)
    store = ResultStore.open(Path(output), cells, flush_every)
    missing = store.missing()
    total = len(cells)
    ran = 0
    if on_progress is not None:
        on_progress(len(store.rows), total)

    def record(result: CellResult) -> None:
        nonlocal ran
        ran += store.add(result)
        if on_progress is not None:
            on_progress(len(store.rows), total)

    interrupted = False
    try:
        engine.run(missing, record)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        store.flush()
    return SweepOutcome(plan, total, store.resumed, ran, tuple(store.sorted_rows()), dict(store.seconds),
                        interrupted, tuple(warnings))
