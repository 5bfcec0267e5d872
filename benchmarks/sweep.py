"""Benchmark: throughput of ``gisynth sweep`` against a shell loop of ``gisynth learn`` (issue 15).

Run: ``.venv/bin/python benchmarks/sweep.py [--seeds 10] [--games 300]``.

The plan is the paper's comparison on the door game (the three agents, ``--seeds`` seeds, 300
games per session). Measured in the same run, each as wall time of whole processes:

* the baseline: one ``gisynth learn SPEC --seed S --json FILE`` process per seed (all three
  agents in it), one after the other, as a shell loop runs them;
* ``gisynth sweep PLAN --workers 1`` and ``--workers 2``;
* ``gisynth sweep PLAN --scheduler ADDRESS`` on a two-worker ``dask.distributed`` LocalCluster on
  127.0.0.1 (started before the clock starts, as a cluster would be running already).

Prints sessions per second and the ratio to the baseline, and stops if any sweep's numbers differ
from the baseline's.
"""

from __future__ import annotations

import argparse
import csv
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SPEC = ROOT / "specs" / "door_robot" / "opposite.yaml"
GISYNTH = [sys.executable, "-m", "gisynth"]
COUNTS = ("wins", "resigned", "timeouts", "turns", "identified_at_turn", "identified_at_game", "solves")


def timed(command: list[str]) -> float:
    started = time.perf_counter()
    run(command)
    return time.perf_counter() - started


def run(command: list[str]) -> None:
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(command)} exited {done.returncode}:\n{done.stderr}")


def shell_loop(seeds: int, games: int, folder: Path) -> tuple[float, dict]:
    """Wall time of the loop, and its counts by (seed, agent)."""
    started = time.perf_counter()
    for seed in range(seeds):
        run([*GISYNTH, "learn", str(SPEC), "--games", str(games), "--seed", str(seed),
             "--json", str(folder / f"learn-{seed}.json")])
    elapsed = time.perf_counter() - started
    counts = {}
    for seed in range(seeds):
        report = json.loads((folder / f"learn-{seed}.json").read_text())
        for agent, numbers in report["agents"].items():
            counts[(seed, agent)] = tuple("" if numbers[c] is None else str(numbers[c]) for c in COUNTS)
    return elapsed, counts


def sweep_counts(folder: Path) -> dict:
    with open(folder / "results.csv", newline="") as handle:
        return {(int(row["seed"]), row["agent"]): tuple(row[c] for c in COUNTS) for row in csv.DictReader(handle)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--games", type=int, default=300)
    args = parser.parse_args()
    sessions = 3 * args.seeds
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(scratch)
        plan = folder / "plan.yaml"
        plan.write_text(f"specs: {json.dumps(str(SPEC))}\nseeds: {{first: 0, count: {args.seeds}}}\n"
                        f"games: {args.games}\n")
        baseline, expected = shell_loop(args.seeds, args.games, folder)
        rows = [("shell loop of gisynth learn (baseline)", baseline)]
        for workers in (1, 2):
            out = folder / f"local-{workers}"
            rows.append((f"gisynth sweep --workers {workers}",
                         timed([*GISYNTH, "sweep", str(plan), "-o", str(out), "--workers", str(workers)])))
            check(sweep_counts(out), expected, rows[-1][0])
        from distributed import LocalCluster

        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                          dashboard_address=":0", silence_logs=40) as cluster:
            out = folder / "dask"
            rows.append(("gisynth sweep --scheduler (LocalCluster, 2 workers)",
                         timed([*GISYNTH, "sweep", str(plan), "-o", str(out), "--scheduler", cluster.scheduler_address])))
            check(sweep_counts(out), expected, rows[-1][0])
    print(f"door game, {args.seeds} seeds x 3 agents = {sessions} sessions of {args.games} games")
    print(f"{'engine':<54}{'wall s':>9}{'sessions/s':>12}{'vs baseline':>13}")
    for name, seconds in rows:
        print(f"{name:<54}{seconds:>9.2f}{sessions / seconds:>12.2f}{baseline / seconds:>13.2f}")


def check(found: dict, expected: dict, name: str) -> None:
    if found != expected:
        raise SystemExit(f"{name}: the sweep's numbers differ from gisynth learn's")


if __name__ == "__main__":
    main()
