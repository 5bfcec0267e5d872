"""Start-up cost: the CPU seconds a ``gisynth`` process pays before (and for) a small command.

Run: ``.venv/bin/python benchmarks/startup.py [--runs 5]`` from a tree's root (its own code is
imported: the children get ``PYTHONPATH`` set to the root). Each command runs ``--runs`` times in a
fresh process, the commands interleaved round by round so a change of the machine's load hits
them all alike; the CPU time (user + system) of each child comes from ``wait4``. Printed per
command: the median and the fastest run, and the median over a bare ``python -c pass`` measured in
the same rounds (the interpreter's own start-up, which no cut can remove); the load average is
printed beside them, as figures taken on a busy machine are not a quiet one's.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
from pathlib import Path

SMALL_SPEC = "specs/door_robot/opposite.yaml"
BARE = "python -c pass"
COMMANDS: dict[str, list[str]] = {
    BARE: ["-c", "pass"],
    "import gisynth": ["-c", "import gisynth"],
    "import gisynth.cli.app": ["-c", "import gisynth.cli.app"],
    "gisynth --help": ["-m", "gisynth", "--help"],
    "gisynth solve --help": ["-m", "gisynth", "solve", "--help"],
    f"gisynth solve {SMALL_SPEC}": ["-m", "gisynth", "solve", SMALL_SPEC],
    f"gisynth check {SMALL_SPEC}": ["-m", "gisynth", "check", SMALL_SPEC],
    "from gisynth import pipeline": ["-c", "from gisynth import pipeline"],
    "from gisynth.symbolic.solution import solve_symbolic": ["-c", "from gisynth.symbolic.solution import solve_symbolic"],
}


def cpu_seconds(args: list[str], root: Path) -> float:
    """User + system CPU seconds of one ``python ARGS`` child (its output discarded)."""
    env = {**os.environ, "PYTHONPATH": str(root), "COLUMNS": "100"}
    child = subprocess.Popen([sys.executable, *args], cwd=root, env=env, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(child.pid, 0)
    child.returncode = os.waitstatus_to_exitcode(status)
    if child.returncode not in (0, 1):
        raise SystemExit(f"{' '.join(args)}: exit {child.returncode}")
    return usage.ru_utime + usage.ru_stime


def measure(names: list[str], runs: int, root: Path) -> dict[str, list[float]]:
    """``runs`` CPU times per command, one run of each per round."""
    times: dict[str, list[float]] = {name: [] for name in names}
    for _ in range(runs):
        for name in names:
            times[name].append(cpu_seconds(COMMANDS[name], root))
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5, help="runs per command (the median is printed)")
    parser.add_argument("--only", action="append", help="only the commands containing this text (repeatable)")
    args = parser.parse_args()
    names = [name for name in COMMANDS if name == BARE or not args.only or any(o in name for o in args.only)]
    root = Path.cwd()
    measure(names, 1, root)  # a warm-up round: the file cache, numba's kernel cache, .pyc files
    load_before = os.getloadavg()[0]
    times = measure(names, args.runs, root)
    bare = statistics.median(times[BARE])
    print(f"CPU seconds (user + system), median of {args.runs}; load average {load_before:.2f} -> "
          f"{os.getloadavg()[0]:.2f}")
    print(f"{'command':<56} {'median':>7} {'fastest':>7} {'x bare':>7}")
    for name in names:
        median = statistics.median(times[name])
        print(f"{name:<56} {median:7.3f} {min(times[name]):7.3f} {median / bare:7.1f}")


if __name__ == "__main__":
    main()
