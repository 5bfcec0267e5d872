"""oink (van Dijk's C++ parity game solver) on the benchmark's own games, for ``run.py
--compare-oink``. Nothing is built here: the binary comes from the ``OINK`` environment
variable (see ../shared/tools/oink/README.md), and without it the comparison says so.

The game is written by ``export pgsolver``'s writer (reach: F absorbing with priority 2, the rest
priority 1), and oink runs with its defaults: its preprocessor removes the self-loops of F and
attracts to them with its counter attractor, which solves a reach game whenever no other
priority is left to play for (the grid and random families; a visit-all task leaves a rest for
its default solver). "preprocessing took" is that attractor on structures already built
(``oink_pre``); "total solving time" adds the solver, if any. The cold figure, to set beside
gisynth's first solve with its reverse structure, is the time from the end of parsing to the
end of solving, read off oink's own log stamps (10 ms resolution): reindexing, building its
solver's arrays, and the solve. Every run's winning region for Even (the agent) is compared
with gisynth's.

oink's peak memory is its own (``phases.run_with_peak``).
"""

from __future__ import annotations

import os
import re
import statistics
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from benchmarks.phases import run_with_peak

_STAMP = r"\[\s*([0-9.]+)\]"
_PARSED = re.compile(_STAMP + r" parsing took ([0-9.eE+-]+) sec")
_PREPROCESSED = re.compile(_STAMP + r" preprocessing took ([0-9.eE+-]+) sec")
_SOLVED = re.compile(_STAMP + r" total solving time: ([0-9.eE+-]+) sec")


@dataclass(frozen=True)
class OinkRun:
    """Medians over the runs, in seconds and MiB."""

    parse_s: float
    cold_s: float      # end of parsing -> end of solving (stamps)
    pre_s: float       # "preprocessing took": the attractor on built structures
    solve_s: float     # "total solving time": preprocessing and the solver, if any
    peak_mib: float    # VmHWM of the oink process (reading the file included)
    runs: int


def binary() -> Path | None:
    """``$OINK`` when it names an executable file."""
    path = os.environ.get("OINK")
    return Path(path) if path and os.access(path, os.X_OK) else None


def _even_region(solution: Path, n: int) -> np.ndarray:
    even = np.zeros(n, dtype=bool)
    for line in solution.read_text().splitlines()[1:]:
        parts = line.split()
        if len(parts) >= 2 and parts[1].rstrip(";") == "0" and int(parts[0]) < n:
            even[int(parts[0])] = True
    return even


def _run_once(oink: Path, game_file: Path, solution: Path) -> tuple[float, float, float, float, float]:
    log, status, peak = run_with_peak([str(oink), str(game_file), "-o", str(solution)])
    parsed, pre, solved = _PARSED.search(log), _PREPROCESSED.search(log), _SOLVED.search(log)
    if status != 0 or parsed is None or pre is None or solved is None:
        raise RuntimeError(f"oink did not solve {game_file} (status {status}):\n{log[-2000:]}")
    return (float(parsed.group(2)), float(solved.group(1)) - float(parsed.group(1)), float(pre.group(2)),
            float(solved.group(2)), peak)


def compare(oink: Path, game, winning: np.ndarray, repeat: int) -> OinkRun:
    """oink on ``game`` (reach F) ``repeat`` times; raises if its region differs from ``winning``."""
    from gisynth.report.pgsolver import pgsolver_text

    with tempfile.TemporaryDirectory(prefix="gisynth-oink-") as folder:
        game_file, solution = Path(folder) / "game.pg", Path(folder) / "game.sol"
        game_file.write_text(pgsolver_text(game, names=False))
        runs = []
        for i in range(repeat):
            runs.append(_run_once(oink, game_file, solution))
            if i == 0 and not np.array_equal(_even_region(solution, game.n_states), winning):
                raise RuntimeError("oink's winning region differs from gisynth's")
    parse_s, cold_s, pre_s, solve_s, peak = (statistics.median(column) for column in zip(*runs, strict=True))
    return OinkRun(parse_s, cold_s, pre_s, solve_s, peak, repeat)
