"""Writing a command's several outputs: each is attempted, each failure reported on its own line.

A finished session's report is worth keeping even when one of its outputs cannot be written
(``--save-model`` into a missing folder must not lose ``--json`` and ``--csv``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from pathlib import Path

import typer

from gisynth.cli.app import user_errors


def write_each(outputs: Sequence[tuple[Path | None, Callable[[Path], object]]]) -> None:
    """Run the writer of every output whose path is given (called with that path), in order;
    after all of them, exit with the code of the last failure if any failed (each failure is
    printed as it happens)."""
    failed: typer.Exit | None = None
    for path, write in outputs:
        if path is None:
            continue
        try:
            with user_errors():
                write(path)
        except typer.Exit as error:
            failed = error
    if failed is not None:
        raise failed


def finite(value: float) -> float:
    """Option callback: refuse ``inf`` and ``nan``, which typer's float options accept."""
    if value is not None and not math.isfinite(value):
        raise typer.BadParameter(f"{value} is not a finite number")
    return value
