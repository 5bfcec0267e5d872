"""Benchmark: the solvers of infinite objectives, against the attractor and against oink.

Run: ``.venv/bin/python benchmarks/objectives.py [--sizes 1e6,1e7] [--priorities 8,64]
[--oink-check 1000] [--repeat 3]``. oink is found through the ``OINK`` environment variable
(``OINK=$(bash ../shared/tools/oink/build.sh | tail -1)``); without it the oink columns say so.
Figures are printed, never asserted; see benchmarks/README.md.

Games: random total games (``families.random_game`` with ``min_degree=1``: out-degree uniform
in 1..7, uniform targets), states spread over 1,024 task states, so an acceptance over task
states is random per state.

* **Büchi**: 2% of the states marked. One attractor pass (the numba kernel, warm, towards the
  marked states) is the unit; the Büchi solver runs two attractors per iteration on shrinking
  subgames, so the printed ratio is Büchi time / (attractor time x iterations); target <= 3.
* **Parity**: random priorities 0..p-1. gisynth's Zielonka (``solve.parity``, warm) against
  oink's Zielonka (``--zlk``) and the fastest of oink's ``--pp --npp --tl --fpj`` on the same
  game, written by ``export pgsolver``'s writer; oink's "solving took" time excludes reading the
  file, ours excludes building the arrays. Target: within 2x of oink's Zielonka. Every oink run's
  winning region is compared with ours.
* ``--oink-check N``: N small random games per objective (safety, Büchi, co-Büchi, parity), each
  exported and solved by oink --zlk, compared with gisynth's region.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from gisynth.automata.acceptance import Acceptance
from gisynth.families import random_game
from gisynth.game.build import game_from_edges
from gisynth.game.compiled import Game
from gisynth.report.pgsolver import pgsolver_text
from gisynth.solve.attractor import attractor
from gisynth.solve.objective import on_states, solve_objective
from gisynth.game.packed import PackedStates

TASK_STATES = 1024
OINK_FASTEST = ("--pp", "--npp", "--tl", "--fpj")
SOLVING = re.compile(r"total solving time: ([0-9.eE+-]+) sec")


def spread(game: Game, seed: int) -> Game:
    """``game`` with each state in a random one of ``TASK_STATES`` task states."""
    components = game.components.astype(np.int64)  # room for a column of state ids
    components[:, 3] = np.random.default_rng(seed).integers(0, TASK_STATES, game.n_states)
    return replace(game, components=PackedStates.of(components), task_states=tuple(map(str, range(TASK_STATES))))


def total_game(transitions: float, seed: int) -> Game:
    return spread(random_game(int(transitions / 4), mean_degree=4.0, seed=seed, min_degree=1), seed + 1)


def best(function, repeat: int) -> tuple[float, object]:
    result, times = None, []
    for _ in range(repeat):
        t0 = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - t0)
    return min(times), result


def oink_binary() -> Path | None:
    path = os.environ.get("OINK")
    return Path(path) if path and os.access(path, os.X_OK) else None


def run_oink(binary: Path, game_file: Path, solver: str, n: int) -> tuple[float, np.ndarray]:
    """(oink's solving seconds, Even's region over the first n nodes)."""
    solution = game_file.with_suffix(".sol")
    done = subprocess.run([str(binary), solver, str(game_file), "-o", str(solution)],
                          check=True, capture_output=True, text=True)
    match = SOLVING.search(done.stdout + done.stderr)
    seconds = float(match.group(1)) if match else float("nan")
    even = np.zeros(n, dtype=bool)
    for line in solution.read_text().splitlines()[1:]:
        parts = line.split()
        if len(parts) >= 2 and parts[1].rstrip(";") == "0":
            v = int(parts[0])
            if v < n:
                even[v] = True
    return seconds, even


def buchi_rows(sizes: list[float], repeat: int) -> None:
    print("\nBüchi (2% marked) against one attractor pass, numba kernels, best of", repeat)
    print(f"{'transitions':>12} {'attractor s':>12} {'iterations':>10} {'Büchi s':>9} {'ratio':>7}")
    for size in sizes:
        game = total_game(size, seed=3)
        marks = np.random.default_rng(4).random(TASK_STATES) < 0.02
        acceptance = Acceptance("buchi", marks)
        target = on_states(game, marks)
        attractor(game, target, backend="numba")  # compile and build the reverse CSR once
        solve_objective(game, acceptance, backend="numba")
        unit, _ = best(lambda: attractor(game, target, backend="numba"), repeat)
        seconds, outcome = best(lambda: solve_objective(game, acceptance, backend="numba"), repeat)
        ratio = seconds / (unit * outcome.iterations)
        print(f"{game.n_transitions:>12,} {unit:>12.3f} {outcome.iterations:>10} {seconds:>9.3f} {ratio:>7.2f}")


def parity_rows(sizes: list[float], priorities: list[int], repeat: int, binary: Path | None) -> None:
    print("\nParity: gisynth Zielonka against oink (solving time only), best of", repeat, "for gisynth")
    if binary is None:
        print("oink not found: set OINK to its binary (bash ../shared/tools/oink/build.sh | tail -1); "
              "oink columns are empty")
    print(f"{'transitions':>12} {'prio':>5} {'gisynth s':>10} {'oink zlk s':>11} {'ratio':>7} "
          f"{'oink best':>10} {'s':>8} {'ratio':>7}  regions")
    with tempfile.TemporaryDirectory() as folder:
        for size in sizes:
            game = total_game(size, seed=5)
            for p in priorities:
                priority = np.random.default_rng(p).integers(0, p, TASK_STATES).astype(np.int32)
                acceptance = Acceptance("parity", np.zeros(TASK_STATES, dtype=bool), priority)
                solve_objective(game, acceptance, backend="numba")
                ours_s, outcome = best(lambda: solve_objective(game, acceptance, backend="numba"), repeat)
                row = f"{game.n_transitions:>12,} {p:>5} {ours_s:>10.3f}"
                if binary is None:
                    print(row)
                    continue
                path = Path(folder) / "game.pg"
                path.write_text(pgsolver_text(game, acceptance, names=False))
                zlk_s, even = run_oink(binary, path, "--zlk", game.n_states)
                agree = bool((even == outcome.winning).all())
                timed = {}
                for solver in OINK_FASTEST:
                    timed[solver], other = run_oink(binary, path, solver, game.n_states)
                    agree &= bool((other == outcome.winning).all())
                fastest = min(timed, key=timed.get)
                print(f"{row} {zlk_s:>11.3f} {ours_s / zlk_s:>7.2f} {fastest:>10} {timed[fastest]:>8.3f} "
                      f"{ours_s / timed[fastest]:>7.2f}  {'agree' if agree else 'DISAGREE'}")


def oink_check(count: int, binary: Path | None) -> None:
    print(f"\nRandom small games against oink --zlk, {count} per objective")
    if binary is None:
        print("oink not found: set OINK to its binary; skipped")
        return
    rng = np.random.default_rng(11)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "g.pg"
        for kind in ("safety", "buchi", "cobuchi", "parity"):
            disagree = 0
            for _ in range(count):
                n = int(rng.integers(2, 30))
                edges = [(int(rng.integers(n)), int(rng.integers(n))) for _ in range(int(rng.integers(n, 3 * n)))]
                game = game_from_edges(rng.integers(0, 2, n), edges, [False] * n)
                components = game.components.astype(np.int64)  # room for a column of state ids
                components[:, 3] = np.arange(n)
                game = replace(game, components=PackedStates.of(components), task_states=tuple(map(str, range(n))))
                values = rng.integers(0, 6, n)
                acceptance = (Acceptance("parity", np.zeros(n, dtype=bool), values.astype(np.int32))
                              if kind == "parity" else Acceptance(kind, values % 2 == 1))
                path.write_text(pgsolver_text(game, acceptance, names=False))
                _, even = run_oink(binary, path, "--zlk", n)
                disagree += not (even == solve_objective(game, acceptance).winning).all()
            print(f"{kind:>8}: {count - disagree} of {count} agree")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="1e6,1e7", help="transitions per game, comma-separated")
    parser.add_argument("--priorities", default="8,64")
    parser.add_argument("--oink-check", type=int, default=0, metavar="N", help="random games per objective vs oink")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--skip-timing", action="store_true", help="only the --oink-check comparison")
    args = parser.parse_args(argv)
    binary = oink_binary()
    print(f"oink: {binary if binary else 'not found (OINK unset or not executable)'}; load average "
          f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    sizes = [float(s) for s in args.sizes.split(",")]
    if not args.skip_timing:
        buchi_rows(sizes, args.repeat)
        parity_rows(sizes, [int(p) for p in args.priorities.split(",")], args.repeat, binary)
    if args.oink_check:
        oink_check(args.oink_check, binary)


if __name__ == "__main__":
    sys.exit(main())
