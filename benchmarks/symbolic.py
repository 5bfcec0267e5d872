"""Benchmark: issue 28's obstacle family on gisynth's backends, TuLiP and slugs, both task forms.

The family is ``gisynth.families.obstacles`` (an agent on an N x N grid among k obstacles that
each move or stay, nobody enters another's cell, the agent first) with its tasks: ``reach`` the
far corner (reach-avoid), ``gr1`` (patrol the diagonal's corners if each obstacle returns to its
dock infinitely often) and ``patrol`` (the same without the assumption, to show that it decides).
Each instance runs in a fresh process for its CPU seconds and peak memory, under a CPU-time limit
and an address-space limit (so an explicit run past the machine's memory is "out of memory", not a
swapping machine). TuLiP 1.4 (omega over dd, ``benchmarks/tulip_obstacles.py`` in its own venv,
``--tulip-python``) and slugs (``benchmarks/slugs_obstacles.py``, its binary given by ``--slugs``;
skipped without) solve the same game in the standard GR(1) form and report the verdict only.
Per instance and task an ``auto`` row says which backend ``--backend auto`` picks and whether it
is the faster of the two gisynth ones measured. The run ends with a check: the gisynth backends
report the same reachable states and every engine that answers the same verdict (exit 1 if not).

    python -m benchmarks.symbolic --sizes 8:1 16:2 --tasks reach gr1 --backends symbolic explicit tulip slugs --slugs PATH
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import Any

TULIP_PYTHON = "/work/tulipvenv/bin/python"   # the default of --tulip-python (benchmarks/README.md installs it)
BACKENDS = ["symbolic", "explicit", "tulip", "slugs"]


def run_one(what: str, n: int, k: int) -> dict[str, Any]:
    """Compile and solve one instance (``what`` is backend+task) in this process; its figures."""
    from gisynth import pipeline
    from gisynth.families import to_spec
    from gisynth.families.obstacles import obstacle_spec
    from gisynth.symbolic.solution import solve_symbolic

    backend, task = what.split("+")
    spec = to_spec(obstacle_spec(n, k, task))
    start = time.perf_counter()
    if backend == "symbolic":
        solution = solve_symbolic(spec)
        states, won, total = solution.states, solution.n_winning_initial, solution.n_initial
    else:
        explicit = pipeline.solve_spec(spec, max_states=2_000_000_000)
        states, won, total = explicit.game.n_states, sum(s.winning for s in explicit.initial_states), len(explicit.initial_states)
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return {"backend": backend, "n": n, "k": k, "task": task, "states": states, "won": f"{won}/{total}",
            "wall": round(time.perf_counter() - start, 2), "cpu": round(usage.ru_utime + usage.ru_stime, 2),
            "peak_mib": round(usage.ru_maxrss / 1024)}


def command_of(backend: str, n: int, k: int, task: str, tulip_python: str, slugs: str | None) -> list[str] | str:
    """The child process that measures one engine on one instance, or why it cannot run."""
    from gisynth.families.obstacles import first_cells, starts

    if backend == "tulip":
        if not Path(tulip_python).exists():
            return f"no TuLiP venv at {tulip_python} (benchmarks/README.md)"
        return [tulip_python, str(Path(__file__).with_name("tulip_obstacles.py")), str(n), str(k), task,
                json.dumps(starts(n, k)), json.dumps(first_cells(n, k, task))]
    if backend == "slugs":
        if slugs is None or not Path(slugs).exists():
            return f"no slugs binary (--slugs; benchmarks/README.md builds it): {slugs}"
        return [sys.executable, "-m", "benchmarks.slugs_obstacles", slugs, str(n), str(k), task]
    return [sys.executable, "-m", "benchmarks.symbolic", "--one", f"{backend}+{task}:{n}:{k}"]


def measure(backend: str, size: str, task: str, timeout: float, memory_gib: float,
            tulip_python: str = TULIP_PYTHON, slugs: str | None = None) -> dict[str, Any]:
    """One instance in a child process, limited; its figures or what stopped it."""
    n, k = (int(x) for x in size.split(":"))
    base = {"backend": backend, "n": n, "k": k, "task": task}

    def limit() -> None:
        cap = int(memory_gib * (1 << 30))
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
        resource.setrlimit(resource.RLIMIT_CPU, (int(timeout), int(timeout) + 5))

    command = command_of(backend, n, k, task, tulip_python, slugs)
    if isinstance(command, str):
        return base | {"stopped": command}
    child = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=limit, start_new_session=True)
    try:  # the CPU limit is the real one; the wall limit only guards against a hang on a loaded machine
        stdout, stderr = child.communicate(timeout=8 * timeout)
    except subprocess.TimeoutExpired:
        os.killpg(child.pid, signal.SIGKILL)   # its whole group: slugs runs under a wrapper
        child.communicate()
        return base | {"stopped": f"no answer in {8 * timeout:g} s of wall time"}
    done = subprocess.CompletedProcess(command, child.returncode, stdout, stderr)
    if done.returncode == -signal.SIGXCPU:
        return base | {"stopped": f"no answer in {timeout:g} CPU s"}
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["?"])[-1]
        memory = "MemoryError" in done.stderr or "memory" in last.lower()
        return base | {"stopped": f"out of memory (limit {memory_gib:g} GiB)" if memory else last[:120]}
    figures: dict[str, Any] = json.loads(done.stdout.strip().splitlines()[-1])
    if figures.get("stopped") == "cpu":   # slugs, killed by the limit under its wrapper
        figures["stopped"] = f"no answer in {timeout:g} CPU s"
    return figures


def auto_row(size: str, task: str, measured: dict[str, dict[str, Any]]) -> list[object]:
    """What ``--backend auto`` picks on the instance, and whether it was the faster gisynth backend."""
    from gisynth.families import to_spec
    from gisynth.families.obstacles import obstacle_spec
    from gisynth.symbolic.choice import choose_backend

    n, k = (int(x) for x in size.split(":"))
    picked = choose_backend(to_spec(obstacle_spec(n, k, task)), "auto").backend
    times = {b: measured[b]["cpu"] for b in ("symbolic", "explicit") if b in measured and "stopped" not in measured[b]}
    if len([b for b in ("symbolic", "explicit") if b in measured]) == 1:
        verdict = "(one gisynth backend measured)"
    elif len(times) < 2:
        verdict = "the one that answered" if picked in times else "neither answered" if not times else "not the one that answered"
    else:
        faster = min(times, key=lambda b: times[b])
        verdict = "the faster" if picked == faster else f"not the faster ({faster} {times[faster]} s)"
    return [f"{n}, {k}", task, f"auto: {picked}", "", "", verdict, "", ""]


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


def disagreements(results: list[dict[str, Any]]) -> list[str]:
    """Instances on which two engines that answered differ in verdict (or the gisynth ones in states)."""
    found = []
    for key in sorted({(r["n"], r["k"], r["task"]) for r in results}):
        answered = [r for r in results if (r["n"], r["k"], r["task"]) == key and "stopped" not in r]
        if len({r["won"] for r in answered}) > 1 or len({r["states"] for r in answered if "states" in r}) > 1:
            found.append(f"{key}: " + ", ".join(f"{r['backend']} {r['won']} {r.get('states', '')}" for r in answered))
    return found


def main(argv: list[str] | None = None) -> None:
    parser = family_arguments(__doc__, "backends", BACKENDS)
    parser.add_argument("--tasks", nargs="+", default=["reach", "gr1"], choices=["reach", "patrol", "gr1"])
    parser.add_argument("--timeout", type=float, default=900.0, help="CPU seconds per instance")
    parser.add_argument("--memory-gib", type=float, default=8.0, help="address-space limit per instance")
    parser.add_argument("--tulip-python", default=TULIP_PYTHON, help="the python of a venv with TuLiP and omega")
    parser.add_argument("--slugs", help="the slugs binary (benchmarks/README.md builds it); without it slugs is skipped")
    args = parser.parse_args(argv)
    if args.one:
        return run_here(args.one, run_one)
    backends = [b for b in args.backends if b != "slugs" or args.slugs]
    results: list[dict[str, Any]] = []

    def row(r: dict[str, Any]) -> list[object]:
        results.append(r)
        if "stopped" in r:
            return [f"{r['n']}, {r['k']}", r["task"], r["backend"], "", "", r["stopped"], "", ""]
        states = f"{r['states']:,}" if "states" in r else ""
        return [f"{r['n']}, {r['k']}", r["task"], r["backend"], states, r["won"], r["cpu"], r["wall"] if "wall" in r else "", r["peak_mib"]]

    def rows() -> Iterator[list[object]]:
        for size in args.sizes:
            for task in args.tasks:
                measured = {}
                for backend in backends:
                    measured[backend] = measure(backend, size, task, args.timeout, args.memory_gib, args.tulip_python, args.slugs)
                    yield row(measured[backend])
                if {"symbolic", "explicit"} & set(backends):
                    yield auto_row(size, task, measured)

    table(["N, k", "task", "backend", "reachable states (gisynth)", "won", "CPU s", "wall s", "peak MiB"], rows())
    bad = disagreements(results)
    print("\n" + ("\n".join(["DISAGREE:", *bad]) if bad else "every engine that answered gives the same verdict (and the gisynth backends the same states)"))
    if bad:
        sys.exit(1)


if __name__ == "__main__":
    main()
