"""Start-up cost: the CPU seconds a ``gisynth`` process pays before (and for) a small command.

Run: ``.venv/bin/python benchmarks/startup.py [--runs 5] [--against OTHER_TREE]`` from a tree's
root (its own code is imported: the children run in the tree with ``PYTHONPATH`` set to it). Each
command runs ``--runs`` times in a fresh process, the commands (and the trees) interleaved round by
round so that a change of the machine's load hits them all alike; the CPU time (user + system) of
each child comes from ``wait4``. Printed per command: the median and the fastest run, and the
median over a bare ``python -c pass`` measured in the same rounds (the interpreter's own start-up,
which no cut can remove); with ``--against``, the other tree's median and this tree's over it.
The load average is printed beside them: figures taken on a busy machine are not a quiet one's.

The children may write bytecode (``PYTHONDONTWRITEBYTECODE`` is dropped from their environment)
and a warm-up round runs first, so that the figures are an installed gisynth's, which does not
compile its modules at every start.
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
    """User + system CPU seconds of one ``python ARGS`` child in ``root`` (its output discarded)."""
    env = {**os.environ, "PYTHONPATH": str(root), "COLUMNS": "100"}
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    child = subprocess.Popen([sys.executable, *args], cwd=root, env=env, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(child.pid, 0)
    child.returncode = os.waitstatus_to_exitcode(status)
    if child.returncode not in (0, 1):
        raise SystemExit(f"{' '.join(args)}: exit {child.returncode}")
    return usage.ru_utime + usage.ru_stime


def measure(names: list[str], runs: int, roots: list[Path]) -> dict[tuple[str, Path], list[float]]:
    """``runs`` CPU times per command and tree, one run of each per round."""
    times: dict[tuple[str, Path], list[float]] = {(name, root): [] for name in names for root in roots}
    for _ in range(runs):
        for name in names:
            for root in roots:
                times[name, root].append(cpu_seconds(COMMANDS[name], root))
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5, help="runs per command (the median is printed)")
    parser.add_argument("--only", action="append", help="only the commands containing this text (repeatable)")
    parser.add_argument("--against", type=Path, help="another tree (a checkout of another commit) to measure beside this one")
    args = parser.parse_args()
    names = [name for name in COMMANDS if name == BARE or not args.only or any(o in name for o in args.only)]
    root = Path.cwd()
    roots = [root] if args.against is None else [root, args.against.resolve()]
    measure(names, 1, roots)  # a warm-up round: the file cache, numba's kernel cache, .pyc files
    load_before = os.getloadavg()[0]
    times = measure(names, args.runs, roots)
    bare = statistics.median(times[BARE, root])
    print(f"CPU seconds (user + system), median of {args.runs}; load average {load_before:.2f} -> "
          f"{os.getloadavg()[0]:.2f}" + (f"; against {args.against}" if args.against else ""))
    print(f"{'command':<56} {'median':>7} {'fastest':>7} {'x bare':>7}" + (f" {'against':>7} {'ratio':>6}" if args.against else ""))
    for name in names:
        median = statistics.median(times[name, root])
        line = f"{name:<56} {median:7.3f} {min(times[name, root]):7.3f} {median / bare:7.1f}"
        if args.against is not None:
            other = statistics.median(times[name, roots[1]])
            line += f" {other:7.3f} {median / other:6.2f}"
        print(line)


if __name__ == "__main__":
    main()
