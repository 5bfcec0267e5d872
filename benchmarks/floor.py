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
many predecessor edges the attractor's states have, which is what both passes read): the warm attractor (``attractor`` on a
game whose predecessor lists are cached), the cold one (predecessor lists built too, as a first
solve does), the floor build of the predecessor CSR (a counting sort), both floor kernels, and the ratios the
issue's acceptance reads (warm / floor random; cold / (CSR build + floor random)). Timings are
medians of ``--repeat`` runs, interleaved (attractor, floor, floor, ...) so that a load change
hits them alike; the machine and its load average are printed beside them.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time

import numpy as np

from benchmarks.run import CASES, _build, _forget_solver_structures

DEFAULT_SIZES = ("1e7",)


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


def _floor_csr_kernel(indptr: np.ndarray, targets: np.ndarray, rindptr: np.ndarray, preds: np.ndarray) -> None:
    # A counting sort of the edges by target, the least a reverse CSR costs: count, prefix, scatter.
    n = len(indptr) - 1
    for e in range(len(targets)):
        rindptr[targets[e] + 1] += 1
    for q in range(n):
        rindptr[q + 1] += rindptr[q]
    fill = rindptr[:n].copy()
    for q in range(n):
        for e in range(indptr[q], indptr[q + 1]):
            t = targets[e]
            preds[fill[t]] = q
            fill[t] += 1


def _machine() -> dict:
    model = ""
    try:
        with open("/proc/cpuinfo", encoding="ascii", errors="replace") as cpuinfo:
            model = next((line.split(":", 1)[1].strip() for line in cpuinfo if line.startswith("model name")), "")
    except OSError:
        pass
    return {"cpu": model or platform.processor(), "cores": os.cpu_count(), "load": os.getloadavg()[0]}


def _time(function) -> float:
    t0 = time.perf_counter()
    function()
    return time.perf_counter() - t0


def run_case(family: str, tier: str, repeat: int) -> dict:
    """One (family, size) in this process; a JSON-able dict of seconds and sizes."""
    from benchmarks.phases import rss_mib, warm_up_kernels
    from gisynth.game.kernels import jit, numba_available
    from gisynth.solve.attractor import attractor

    if not numba_available():
        raise SystemExit("error: the floor benchmark needs numba (pip install '.[fast]')")
    warm_up_kernels()
    kernel, csr_kernel = jit(_floor_kernel), jit(_floor_csr_kernel)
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
        csr_kernel(game.indptr, game.targets, np.zeros(n + 1, dtype=np.int32), np.empty(m, dtype=np.int32))

    # One untimed round first: numba compiles a kernel once per argument layout (a read-only
    # array is its own), and no compilation may be timed.
    for function in (lambda: floor(preds), lambda: floor(local), floor_csr):
        function()
    timings: dict[str, list[float]] = {"warm": [], "cold": [], "csr": [], "floor_random": [], "floor_local": []}
    for _ in range(repeat):
        timings["warm"].append(_time(lambda: attractor(game, backend="numba")))
        timings["floor_random"].append(_time(lambda: floor(preds)))
        timings["floor_local"].append(_time(lambda: floor(local)))
        timings["csr"].append(_time(floor_csr))
        _forget_solver_structures(game)
        timings["cold"].append(_time(lambda: attractor(game, backend="numba")))
    arrays = {"forward ids": game.targets.nbytes, "predecessor ids": preds.nbytes, "state byte": n, "ranks": 4 * n}
    return {"family": family, "tier": tier, "states": n, "transitions": m, "walked": walked, "repeat": repeat,
            **{key: statistics.median(values) for key, values in timings.items()},
            "arrays_mib": sum(arrays.values()) / 2**20, "rss_mib": rss_mib(),
            "load": [load_before, os.getloadavg()[0]]}


def _child(family: str, tier: str, repeat: int) -> dict:
    command = [sys.executable, "-m", "benchmarks.floor", "--case", f"{family}:{tier}", "--repeat", str(repeat)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise RuntimeError(f"{family} {tier} failed:\n{done.stderr}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def print_table(rows: list[dict]) -> None:
    """Nanoseconds per transition, and the acceptance's ratios."""
    print(f"{'family':7} {'size':>5} {'transitions':>12} {'walked':>12} {'warm':>6} {'cold':>6} {'CSR':>6} "
          f"{'floor':>6} {'local':>6} {'warm/floor':>10} {'cold/(CSR+floor)':>16} {'load':>9}")
    for row in rows:
        per = {key: 1e9 * row[key] / max(row["transitions"], 1) for key in ("warm", "cold", "csr", "floor_random", "floor_local")}
        print(f"{row['family']:7} {row['tier']:>5} {row['transitions']:>12,} {row['walked']:>12,} {per['warm']:>6.1f} "
              f"{per['cold']:>6.1f} {per['csr']:>6.1f} {per['floor_random']:>6.1f} {per['floor_local']:>6.1f} "
              f"{row['warm'] / row['floor_random']:>9.2f}x {row['cold'] / (row['csr'] + row['floor_random']):>15.2f}x "
              f"{row['load'][0]:>4.1f}-{row['load'][1]:<4.1f}")
    print("(ns per transition; medians of", rows[0]["repeat"] if rows else 0, "interleaved runs)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default=",".join(DEFAULT_SIZES), help="comma-separated tiers from 1e4 ... 1e8")
    parser.add_argument("--families", default="grid,random", help="comma-separated, from grid, random")
    parser.add_argument("--repeat", type=int, default=3, help="runs per timing (medians)")
    parser.add_argument("--case", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.case:
        family, tier = args.case.split(":")
        print(json.dumps(run_case(family, tier, args.repeat)))
        return
    machine = _machine()
    print(f"machine: {machine['cpu']}, {machine['cores']} cores, load average {machine['load']:.2f}")
    rows = [_child(family, tier, args.repeat) for tier in args.sizes.split(",") for family in args.families.split(",")]
    print_table(rows)


if __name__ == "__main__":
    main()
