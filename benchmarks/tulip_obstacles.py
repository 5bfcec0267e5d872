"""Issue 28's obstacle family as a TuLiP GR(1) spec, solved by omega: run in TuLiP's own venv.

    /work/tulipvenv/bin/python benchmarks/tulip_obstacles.py N K TASK '[[row, col], ...]' '[[row, col], ...]'

(TASK one of reach, patrol, gr1; the obstacles' starts; the agent's first cells) prints one JSON
line: whether the agent wins, CPU seconds and peak MiB (of this process, TuLiP's import included,
as gisynth's figures include its own). It imports nothing from gisynth (TuLiP 1.4 needs an older
setuptools than gisynth's venv: see benchmarks/README.md), so ``benchmarks.symbolic`` gives it
the starts and the agent's first cells.

The encoding is the standard GR(1) form (no turn bit), as TuLiP reads a spec: one step is the
environment moving every obstacle one cell or not at all, never onto the bottom right corner, the
agent's cell or another obstacle's next cell (its safety), then the agent stepping N/E/S/W (or,
on a patrol, staying), never onto an obstacle's next cell, which it sees (Mealy). A GR(1) state is
then gisynth's state at the environment's turn, and gisynth's first move, the agent's, is the
system's initial condition: its first cells, given. ``reach`` is the system's liveness with the
corner absorbing (the agent may stay there, and only there), so []<>goal holds exactly when it is
reached; ``patrol`` two liveness guarantees (the diagonal's corners); ``gr1`` adds each
obstacle's return to its dock (its start) as the environment's liveness.
"""

from __future__ import annotations

import json
import resource
import sys
import time
from typing import Any


def grspec(n: int, task: str, starts: list[list[int]], first: list[list[int]]) -> Any:  # a tulip.spec.GRSpec (no type stubs)
    from tulip.spec import GRSpec  # type: ignore[import-not-found]  # TuLiP lives in its own venv

    obstacles = [f"o{i + 1}" for i in range(len(starts))]
    env_vars = {f"{o}{a}": (0, n - 1) for o in obstacles for a in "rc"}
    sys_vars = {"r": (0, n - 1), "c": (0, n - 1)}

    def at(row: str, col: str, cell: tuple[object, object]) -> str:
        return f"({row} = {cell[0]}) & ({col} = {cell[1]})"

    def keep(row: str, col: str) -> str:
        return f"(X {row} = {row}) & (X {col} = {col})"

    def step(row: str, col: str) -> str:
        return " | ".join([f"((X {row} = {row} + 1) & (X {col} = {col}))", f"((X {row} = {row} - 1) & (X {col} = {col}))",
                           f"((X {col} = {col} + 1) & (X {row} = {row}))", f"((X {col} = {col} - 1) & (X {row} = {row}))"])

    goal = at("r", "c", (n - 1, n - 1))
    env_safety = []
    for o in obstacles:
        env_safety += [f"({step(o + 'r', o + 'c')}) | ({keep(o + 'r', o + 'c')})", f"!({at('X ' + o + 'r', 'X ' + o + 'c', ('r', 'c'))})",
                       f"!({at('X ' + o + 'r', 'X ' + o + 'c', (n - 1, n - 1))})"]
    env_safety += [f"!((X {a}r = X {b}r) & (X {a}c = X {b}c))" for i, a in enumerate(obstacles) for b in obstacles[i + 1:]]
    if task == "reach":
        sys_safety = [f"({goal}) -> ({keep('r', 'c')})", f"!({goal}) -> ({step('r', 'c')})"]
        sys_prog, env_prog = [goal], []
    else:
        sys_safety = [f"({step('r', 'c')}) | ({keep('r', 'c')})"]
        sys_prog = [at("r", "c", (0, 0)), goal]
        env_prog = [at(o + "r", o + "c", (r, c)) for o, (r, c) in zip(obstacles, starts)] if task == "gr1" else []
    sys_safety += [f"!((X r = X {o}r) & (X c = X {o}c))" for o in obstacles]
    spec = GRSpec(env_vars=env_vars, sys_vars=sys_vars, env_init=[at(o + "r", o + "c", (r, c)) for o, (r, c) in zip(obstacles, starts)],
                  sys_init=[" | ".join(f"({at('r', 'c', (r, c))})" for r, c in first)], env_safety=env_safety,
                  sys_safety=sys_safety, env_prog=env_prog, sys_prog=sys_prog)
    spec.moore = False
    spec.qinit = r"\A \E"
    return spec


def main() -> None:
    n, k, task, starts, first = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3], json.loads(sys.argv[4]), json.loads(sys.argv[5])
    assert len(starts) == k
    from tulip import synth  # type: ignore[import-not-found]  # TuLiP lives in its own venv

    start = time.perf_counter()
    won = bool(first) and synth.is_realizable(grspec(n, task, starts, first), solver="omega")
    usage = resource.getrusage(resource.RUSAGE_SELF)
    print(json.dumps({"backend": "tulip", "n": n, "k": k, "task": task, "won": f"{int(bool(won))}/1",
                      "wall": round(time.perf_counter() - start, 2), "cpu": round(usage.ru_utime + usage.ru_stime, 2),
                      "peak_mib": round(usage.ru_maxrss / 1024)}))


if __name__ == "__main__":
    main()
