"""The attractor against the machine's floor: what one pass over the predecessor edges costs.

Run: ``.venv/bin/python -m benchmarks.floor [--sizes 1e7,1e8] [--families grid,random] [--repeat 3]``.

A counter attractor touches each predecessor edge once: a sequential read of a 4-byte
predecessor id, a random read-modify-write of that predecessor's counter, and a frontier push
when the counter reaches zero. The floor kernels do only that, on the same game's arrays and in
the order the attractor reads them (its queue: the states it won, rank by rank):

* ``floor random``: the game's own predecessor ids (``Game.predecessors``), 1-byte counters;
* ``floor local``: the same pass with the ids replaced by local ones (edge k of m decrements
  counter k * n / m), what a grid-like numbering would cost at best.

Each case runs in a fresh subprocess (its peak memory is its own), kernels warmed first. The
table gives, per transition of the game (the unit of the issue's figures; ``walked`` says how
many predecessor edges the attractor's states have, which is what both passes read): the warm
attractor (``attractor`` on a game whose predecessor lists are cached) on one numba thread and
on two (``warm 2T``, the parallel kernel of ``solve.parallel_attractor``; ``1T/2T`` is the
speedup), the cold one (predecessor lists built too, as a first solve does, on all threads), the
build of the predecessor CSR (``game.kernels.predecessor_lists``: already the floor's counting
sort, count, prefix and scatter, with no other work), both floor kernels, and the ratios the
issue's acceptance reads (warm / floor random; cold / (CSR build + floor random)). Timings are
medians of ``--repeat`` runs, interleaved (attractor, floor, floor, ...) so that a load change
hits them alike; the machine and its load average are printed beside them.

A second table gives the solvers of infinite objectives (``solve.objective``: safety, Büchi,
co-Büchi, parity) on the same game, its states spread over random task states
(``benchmarks.objectives.spread``) with 2% of them marked (parity: priorities 0..7): each runs
``attractors`` attractors (``Subgame.attract`` calls) that walk ``walked`` predecessor edges in
all, and its time per walked edge is set against the floor's (floor random / its walked edges);
``ns/(i*m)`` is its time per attractor and per transition of the game (what a solve that walks
the whole game i times would cost per edge).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time
from collections.abc import Callable
from typing import Any
from unittest import mock

import numpy as np

from benchmarks.run import CASES, _build, _forget_solver_structures, child_row

DEFAULT_SIZES = ("1e7",)
OBJECTIVES = ("safety", "buchi", "cobuchi", "parity")


def _floor_kernel(rindptr: np.ndarray, ids: np.ndarray, queue: np.ndarray, length: int, counter: np.ndarray,
                  pushed: np.ndarray) -> int:
    # The floor's work per reverse edge: read the id, decrement a byte, push on zero.
    tail = 0
    for head in range(length):
        v = queue[head]
        for k in range(rindptr[v], rindptr[v + 1]):
            u = ids[k]
            c = counter[u]
            if c != 0:
                counter[u] = c - 1
                if c == 1:
                    pushed[tail] = u
                    tail += 1
    return tail


def _machine() -> dict[str, Any]:
    model = ""
    try:
        with open("/proc/cpuinfo", encoding="ascii", errors="replace") as cpuinfo:
            model = next((line.split(":", 1)[1].strip() for line in cpuinfo if line.startswith("model name")), "")
    except OSError:
        pass
    return {"cpu": model or platform.processor(), "cores": os.cpu_count(), "load": os.getloadavg()[0]}


CLOCKS: dict[str, Callable[[], float]] = {"wall": time.perf_counter, "cpu": time.process_time}
_clock = CLOCKS["wall"]


def _time(function: Callable[[], object]) -> float:
    t0 = _clock()
    function()
    return _clock() - t0


def _threads(count: int) -> None:
    import numba

    config: Any = numba.config
    numba.set_num_threads(min(count, config.NUMBA_NUM_THREADS))
    os.environ["GISYNTH_THREADS"] = str(count)  # whatever the load: the table compares one and two


def _objective_rows(game: Any, repeat: int) -> list[dict[str, Any]]:
    """Each objective's median seconds, its attractors and the predecessor edges they walk."""
    from benchmarks.objectives import TASK_STATES, spread
    from gisynth.automata.acceptance import Acceptance
    from gisynth.solve.objective import solve_objective
    from gisynth.solve.subgame import Subgame

    rng = np.random.default_rng(7)
    marks = rng.random(TASK_STATES) < 0.02
    priority = rng.integers(0, 8, TASK_STATES).astype(np.int32)
    spread_game = spread(game, seed=8)
    rindptr = spread_game.predecessors[0]
    attract = Subgame.attract
    counted = {"calls": 0, "walked": 0}

    def counting(sub: Subgame, player: int, seeds: np.ndarray) -> np.ndarray:
        states = attract(sub, player, seeds)
        counted["calls"] += 1
        counted["walked"] += int((rindptr[states + 1] - rindptr[states]).sum())
        return states

    rows = []
    for kind in OBJECTIVES:
        acceptance = Acceptance(kind, marks, priority if kind == "parity" else None)
        counted.update(calls=0, walked=0)
        with mock.patch.object(Subgame, "attract", counting):
            solve_objective(spread_game, acceptance, backend="numba")
        seconds = [_time(lambda: solve_objective(spread_game, acceptance, backend="numba")) for _ in range(repeat)]
        rows.append({"kind": kind, "seconds": statistics.median(seconds), **counted})
    return rows


def run_case(family: str, tier: str, repeat: int, objectives: bool) -> dict[str, Any]:
    """One (family, size) in this process; a JSON-able dict of seconds and sizes."""
    from benchmarks.phases import rss_mib, warm_up_kernels
    from gisynth.game.kernels import jit, numba_available, predecessor_lists
    from gisynth.solve.attractor import attractor

    if not numba_available():
        raise SystemExit("error: the floor benchmark needs numba (pip install '.[fast]')")
    warm_up_kernels()
    kernel = jit(_floor_kernel)
    game, _ = _build(family, CASES[family][tier])
    load_before = os.getloadavg()[0]
    region = attractor(game, backend="numba")
    n, m = game.n_states, game.n_transitions
    rindptr, preds = game.predecessors
    queue = np.argsort(region.rank, kind="stable")[n - int(region.winning.sum()):].astype(np.int32)
    queue = queue[np.argsort(region.rank[queue], kind="stable")]
    walked = int((rindptr[queue + 1] - rindptr[queue]).sum())
    local = (np.arange(m, dtype=np.int64) * n // max(m, 1)).astype(np.int32)
    start = np.minimum(np.diff(game.indptr), 255).astype(np.uint8)
    pushed = np.empty(n, dtype=np.int32)

    def floor(ids: np.ndarray) -> None:
        counter = start.copy()  # a copy per run: a memcpy of n bytes, timed with the pass
        kernel(rindptr, ids, queue, len(queue), counter, pushed)

    def floor_csr() -> None:
        predecessor_lists(game.indptr, game.targets, kernel="numba")

    def warm(threads: int) -> float:
        _threads(threads)
        return _time(lambda: attractor(game, backend="numba"))

    # One untimed round first: numba compiles a kernel once per argument layout (a read-only
    # array is its own), and no compilation may be timed.
    floor(preds)
    floor(local)
    floor_csr()
    warm(2)
    timings: dict[str, list[float]] = {"warm": [], "warm2": [], "cold": [], "csr": [], "floor_random": [],
                                       "floor_local": []}
    for _ in range(repeat):
        timings["warm"].append(warm(1))
        timings["warm2"].append(warm(2))
        timings["floor_random"].append(_time(lambda: floor(preds)))
        timings["floor_local"].append(_time(lambda: floor(local)))
        timings["csr"].append(_time(floor_csr))
        _forget_solver_structures(game)
        _threads(os.cpu_count() or 1)
        timings["cold"].append(_time(lambda: attractor(game, backend="numba")))
    arrays = {"forward ids": game.targets.nbytes, "predecessor ids": preds.nbytes, "state byte": n, "ranks": 4 * n}
    row = {"family": family, "tier": tier, "states": n, "transitions": m, "walked": walked, "repeat": repeat,
           **{key: statistics.median(values) for key, values in timings.items()},
           "arrays_mib": sum(arrays.values()) / 2**20, "rss_mib": rss_mib(),
           "load": [load_before, os.getloadavg()[0]]}
    if objectives:
        del region, rindptr, preds, local, start, pushed
        _forget_solver_structures(game)
        row["objectives"] = _objective_rows(game, repeat)
    return row


def _child(family: str, tier: str, repeat: int, objectives: bool, clock: str) -> dict[str, Any]:
    command = [sys.executable, "-m", "benchmarks.floor", "--case", f"{family}:{tier}", "--repeat", str(repeat)]
    command += ([] if objectives else ["--no-objectives"]) + ["--clock", clock]
    # CPU seconds count a waiting OpenMP thread's spinning too, unless it sleeps instead.
    env = {**os.environ, "OMP_WAIT_POLICY": "PASSIVE"} if clock == "cpu" else None
    return child_row(command, f"{family} {tier}", env)


def print_table(rows: list[dict[str, Any]]) -> None:
    """Nanoseconds per transition, and the acceptance's ratios."""
    print(f"{'family':7} {'size':>5} {'transitions':>12} {'walked':>12} {'warm':>6} {'warm 2T':>7} {'1T/2T':>6} "
          f"{'cold':>6} {'CSR':>6} {'floor':>6} {'local':>6} {'warm/floor':>10} {'cold/(CSR+floor)':>16} {'load':>9}")
    for row in rows:
        keys = ("warm", "warm2", "cold", "csr", "floor_random", "floor_local")
        per = {key: 1e9 * row[key] / max(row["transitions"], 1) for key in keys}
        print(f"{row['family']:7} {row['tier']:>5} {row['transitions']:>12,} {row['walked']:>12,} {per['warm']:>6.1f} "
              f"{per['warm2']:>7.1f} {row['warm'] / row['warm2']:>5.2f}x {per['cold']:>6.1f} {per['csr']:>6.1f} "
              f"{per['floor_random']:>6.1f} {per['floor_local']:>6.1f} {row['warm'] / row['floor_random']:>9.2f}x "
              f"{row['cold'] / (row['csr'] + row['floor_random']):>15.2f}x {row['load'][0]:>4.1f}-{row['load'][1]:<4.1f}")
    print("(ns per transition; medians of", rows[0]["repeat"] if rows else 0, "interleaved runs)")
    solved = [row for row in rows if row.get("objectives")]
    if not solved:
        return
    print(f"\n{'family':7} {'size':>5} {'objective':>9} {'seconds':>8} {'attractors':>10} {'walked':>13} "
          f"{'ns/walked':>9} {'floor':>6} {'ratio':>7} {'ns/(i*m)':>8}")
    for row in solved:
        floor = 1e9 * row["floor_random"] / max(row["walked"], 1)
        for objective in row["objectives"]:
            per = 1e9 * objective["seconds"] / max(objective["walked"], 1)
            per_pass = 1e9 * objective["seconds"] / max(objective["calls"] * row["transitions"], 1)
            print(f"{row['family']:7} {row['tier']:>5} {objective['kind']:>9} {objective['seconds']:>8.3f} "
                  f"{objective['calls']:>10} {objective['walked']:>13,} {per:>9.1f} {floor:>6.1f} {per / floor:>6.2f}x "
                  f"{per_pass:>8.1f}")
    print("(ns per predecessor edge the attractors walk, against the floor's per edge it walks; ns/(i*m): the\n"
          " solver's time per transition of the game and per attractor it runs, the whole solve included)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default=",".join(DEFAULT_SIZES), help="comma-separated tiers from 1e4 ... 1e8")
    parser.add_argument("--families", default="grid,random", help="comma-separated, from grid, random")
    parser.add_argument("--repeat", type=int, default=3, help="runs per timing (medians)")
    parser.add_argument("--no-objectives", dest="objectives", action="store_false",
                        help="leave out the table of the objectives' solvers")
    parser.add_argument("--clock", choices=tuple(CLOCKS), default="wall",
                        help="wall (the default, the acceptance's) or cpu: the process's CPU seconds, what a loaded "
                             "machine measures better (with two threads, both threads' sum: the work, not the speedup)")
    parser.add_argument("--case", help=argparse.SUPPRESS)
    args = parser.parse_args()
    global _clock
    _clock = CLOCKS[args.clock]
    if args.case:
        family, tier = args.case.split(":")
        print(json.dumps(run_case(family, tier, args.repeat, args.objectives)))
        return
    machine = _machine()
    print(f"machine: {machine['cpu']}, {machine['cores']} cores, load average {machine['load']:.2f}, "
          f"{args.clock} clock")
    rows = [_child(family, tier, args.repeat, args.objectives, args.clock) for tier in args.sizes.split(",")
            for family in args.families.split(",")]
    print_table(rows)


if __name__ == "__main__":
    main()
