"""Issue 28's obstacle family as a TuLiP GR(1) spec, solved by omega: run in TuLiP's own venv.

    /work/tulipvenv/bin/python benchmarks/tulip_obstacles.py N K '[[row, col], ...]'

prints one JSON line: whether the agent wins from the initial state, CPU seconds and peak MiB
(of this process, TuLiP's import included, as gisynth's figures include its own). It imports
nothing from gisynth (TuLiP 1.4 needs an older setuptools than gisynth's venv: see
benchmarks/README.md), so ``benchmarks.symbolic`` gives it the obstacles' starts.

The encoding is gisynth's game step for step: a ``turn`` bit (the system's, flipping every step)
says who moves; on the agent's turn the obstacles (environment variables) keep their cells and
the agent steps N/E/S/W, never onto an obstacle; on the environment's turn the agent keeps its
cell and each obstacle steps or stays, never onto the goal, the agent or another obstacle (the
environment's safety). Reaching the goal is the system's liveness with the goal absorbing (the
agent may stay there, and only there), so []<>goal holds exactly when the goal is reached.
"""

from __future__ import annotations

import json
import resource
import sys
import time
from typing import Any


def grspec(n: int, starts: list[list[int]]) -> Any:  # a tulip.spec.GRSpec (TuLiP has no type stubs)
    from tulip.spec import GRSpec  # type: ignore[import-not-found]  # TuLiP lives in its own venv

    k = len(starts)
    obstacles = [f"o{i + 1}" for i in range(k)]
    env_vars = {f"{o}{a}": (0, n - 1) for o in obstacles for a in "rc"}
    sys_vars = {"r": (0, n - 1), "c": (0, n - 1), "turn": "boolean"}

    def keep(names: list[str]) -> str:
        return " & ".join(f"(X {v} = {v})" for v in names)

    def step(row: str, col: str) -> str:
        moves = [f"((X {row} = {row} + 1) & (X {col} = {col}))", f"((X {row} = {row} - 1) & (X {col} = {col}))",
                 f"((X {col} = {col} + 1) & (X {row} = {row}))", f"((X {col} = {col} - 1) & (X {row} = {row}))"]
        return " | ".join(moves)

    goal = f"(r = {n - 1}) & (c = {n - 1})"
    env_safety = [f"turn -> ({keep(list(env_vars))})"]
    for o in obstacles:
        env_safety.append(f"(!turn) -> ({step(o + 'r', o + 'c')} | ({keep([o + 'r', o + 'c'])}))")
        env_safety.append(f"!((X {o}r = r) & (X {o}c = c))")
        env_safety.append(f"!((X {o}r = {n - 1}) & (X {o}c = {n - 1}))")
    for i, a in enumerate(obstacles):
        for b in obstacles[i + 1:]:
            env_safety.append(f"!((X {a}r = X {b}r) & (X {a}c = X {b}c))")
    sys_safety = ["(X turn) <-> (!turn)", f"(!turn) -> ({keep(['r', 'c'])})",
                  f"(turn & !({goal})) -> ({step('r', 'c')})", f"(turn & ({goal})) -> ({keep(['r', 'c'])})"]
    for o in obstacles:
        sys_safety.append(f"!((X r = {o}r) & (X c = {o}c))")
    env_init = [f"({o}r = {r}) & ({o}c = {c})" for o, (r, c) in zip(obstacles, starts)]
    sys_init = ["(r = 0) & (c = 0) & turn"]
    spec = GRSpec(env_vars=env_vars, sys_vars=sys_vars, env_init=env_init, sys_init=sys_init,
                  env_safety=env_safety, sys_safety=sys_safety, env_prog=[], sys_prog=[goal])
    spec.moore = True
    spec.qinit = r"\E \A"
    return spec


def main() -> None:
    n, k_given, starts = int(sys.argv[1]), int(sys.argv[2]), json.loads(sys.argv[3])
    assert len(starts) == k_given
    from tulip import synth  # type: ignore[import-not-found]  # TuLiP lives in its own venv

    start = time.perf_counter()
    won = synth.is_realizable(grspec(n, starts), solver="omega")
    usage = resource.getrusage(resource.RUSAGE_SELF)
    print(json.dumps({"backend": "tulip", "n": n, "k": k_given, "won": f"{int(bool(won))}/1",
                      "wall": round(time.perf_counter() - start, 2), "cpu": round(usage.ru_utime + usage.ru_stime, 2),
                      "peak_mib": round(usage.ru_maxrss / 1024)}))


if __name__ == "__main__":
    main()
