"""Benchmark: issue 28's obstacle family on gisynth's symbolic and explicit backends.

The family is ``gisynth.families.obstacles`` (an agent on an N x N grid among k obstacles that
each move or stay, reach the far corner, nobody enters another's cell, the agent first). Each
instance runs in a fresh process for its CPU seconds and peak memory, under a CPU-time limit and an
address-space limit (so an explicit run past the machine's memory is "out of memory", not a
swapping machine); both backends must report the same reachable states and verdict. TuLiP 1.4
(omega over dd) solves the same game as a GR(1) spec (``benchmarks/tulip_obstacles.py``, in its
own venv, ``--tulip-python``); it reports the verdict only. The family's task is reach-avoid only:
GR(1) patrol under an environment assumption (the ``assume:`` task form, docs/symbolic.md) is not
a column yet.

    python -m benchmarks.symbolic --sizes 8:1 16:1 32:1 16:2 8:3 --backends symbolic explicit tulip
"""

from __future__ import annotations

import argparse
import json
import resource
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

TULIP_PYTHON = "/work/tulipvenv/bin/python"   # the default of --tulip-python (benchmarks/README.md installs it)


def run_one(backend: str, n: int, k: int) -> dict[str, Any]:
    """Compile and solve one instance in this process; its figures."""
    from gisynth import pipeline
    from gisynth.families import to_spec
    from gisynth.families.obstacles import obstacle_spec
    from gisynth.symbolic.solution import solve_symbolic

    spec = to_spec(obstacle_spec(n, k))
    start = time.perf_counter()
    if backend == "symbolic":
        solution = solve_symbolic(spec)
        states, won, total = solution.states, solution.n_winning_initial, solution.n_initial
    else:
        explicit = pipeline.solve_spec(spec, max_states=2_000_000_000)
        states, won, total = explicit.game.n_states, sum(s.winning for s in explicit.initial_states), len(explicit.initial_states)
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return {"backend": backend, "n": n, "k": k, "states": states, "won": f"{won}/{total}",
            "wall": round(time.perf_counter() - start, 2), "cpu": round(usage.ru_utime + usage.ru_stime, 2),
            "peak_mib": round(usage.ru_maxrss / 1024)}


def measure(backend: str, size: str, timeout: float, memory_gib: float, tulip_python: str = TULIP_PYTHON) -> dict[str, Any]:
    """One instance in a child process, limited; its figures or what stopped it."""
    n, k = (int(x) for x in size.split(":"))

    def limit() -> None:
        cap = int(memory_gib * (1 << 30))
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
        resource.setrlimit(resource.RLIMIT_CPU, (int(timeout), int(timeout) + 5))

    if backend == "tulip":
        from gisynth.families.obstacles import starts

        if not Path(tulip_python).exists():
            return {"backend": backend, "n": n, "k": k, "stopped": f"no TuLiP venv at {tulip_python} (benchmarks/README.md)"}

        command = [tulip_python, str(Path(__file__).with_name("tulip_obstacles.py")), str(n), str(k), json.dumps(starts(n, k))]
    else:
        command = [sys.executable, "-m", "benchmarks.symbolic", "--one", f"{backend}:{size}"]
    try:  # the CPU limit is the real one; the wall limit only guards against a hang on a loaded machine
        done = subprocess.run(command, capture_output=True, text=True, timeout=8 * timeout, preexec_fn=limit)
    except subprocess.TimeoutExpired:
        return {"backend": backend, "n": n, "k": k, "stopped": f"no answer in {8 * timeout:g} s of wall time"}
    if done.returncode == -signal.SIGXCPU:
        return {"backend": backend, "n": n, "k": k, "stopped": f"no answer in {timeout:g} CPU s"}
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["?"])[-1]
        memory = "MemoryError" in done.stderr or "memory" in last.lower()
        why = f"out of memory (limit {memory_gib:g} GiB)" if memory else last[:120]
        return {"backend": backend, "n": n, "k": k, "stopped": why}
    figures: dict[str, Any] = json.loads(done.stdout.strip().splitlines()[-1])
    return figures


def family_arguments(doc: str, axis: str, choices: list[str]) -> argparse.ArgumentParser:
    """The options both family benchmarks take: the N:k instances, what runs them, ``--one``."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--sizes", nargs="+", default=["8:1", "16:1", "32:1", "16:2", "8:3"], help="N:k instances")
    parser.add_argument(f"--{axis}", nargs="+", default=choices, choices=choices)
    parser.add_argument("--one", help=argparse.SUPPRESS)  # what:N:k, run in this process
    return parser


def run_here(one: str, run: Callable[[str, int, int], dict[str, Any]]) -> None:
    """The child's side: run ``what:N:k`` and print its figures as JSON."""
    what, n, k = one.split(":")
    print(json.dumps(run(what, int(n), int(k))))


def table(header: list[str], rows: Iterable[list[object]]) -> None:
    """A markdown table, each row printed as soon as it is measured."""
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for cells in rows:
        print("| " + " | ".join(str(c) for c in cells) + " |", flush=True)


def main(argv: list[str] | None = None) -> None:
    parser = family_arguments(__doc__, "backends", ["symbolic", "explicit", "tulip"])
    parser.add_argument("--timeout", type=float, default=900.0, help="CPU seconds per instance")
    parser.add_argument("--memory-gib", type=float, default=8.0, help="address-space limit per instance")
    parser.add_argument("--tulip-python", default=TULIP_PYTHON, help="the python of a venv with TuLiP and omega")
    args = parser.parse_args(argv)
    if args.one:
        return run_here(args.one, run_one)

    def row(r: dict[str, Any]) -> list[object]:
        if "stopped" in r:
            return [f"{r['n']}, {r['k']}", r["backend"], "", "", r["stopped"], "", ""]
        states = f"{r['states']:,}" if "states" in r else ""
        return [f"{r['n']}, {r['k']}", r["backend"], states, r["won"], r["cpu"], r["wall"], r["peak_mib"]]

    table(["N, k", "backend", "reachable states (TuLiP: none)", "won", "CPU s", "wall s", "peak MiB"],
          (row(measure(backend, size, args.timeout, args.memory_gib, args.tulip_python)) for size in args.sizes for backend in args.backends))


if __name__ == "__main__":
    main()
