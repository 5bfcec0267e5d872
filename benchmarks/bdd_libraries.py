"""Which BDD library for the symbolic backend: dd.cudd against oxidd on one hand-built game.

The obstacle family of issue 28 (an agent on an N x N grid, k obstacles that each move or stay
and never enter the goal, reach the far corner without collision, the agent moves first, no one enters another's cell),
written straight as bit-vector relations over the same variable order in both libraries, so the
figures compare the libraries and nothing else: forward reachability from the start, then the
attractor of the goal inside the reachable states (pre-exists for the agent, pre-forall for the
obstacles), with the relation partitioned by player as ``gisynth.symbolic.game`` keeps it, each
instance in a fresh process for its peak memory.

    python -m benchmarks.bdd_libraries --sizes 8:1 16:1 32:1 16:2 8:3 --libraries cudd oxidd
"""

from __future__ import annotations

import json
import resource
import subprocess
import sys
import time
from collections.abc import Callable
from typing import Any

from benchmarks.symbolic import family_arguments, run_here, table


class Cudd:
    """dd.cudd (CUDD 3, complement edges), the calls the benchmark needs."""

    def __init__(self, names: list[str]) -> None:
        import dd.cudd

        self.module = dd.cudd
        self.bdd = dd.cudd.BDD()
        self.bdd.configure(reordering=False)  # the same fixed order as oxidd (sifting tripled the time here)
        self.bdd.declare(*names)
        self.true, self.false = self.bdd.true, self.bdd.false

    def var(self, name: str) -> Any:
        return self.bdd.var(name)

    def exists(self, names: list[str], f: Any) -> Any:
        return self.bdd.exist(names, f)

    def and_exists(self, f: Any, g: Any, names: list[str]) -> Any:
        return self.module.and_exists(f, g, names)

    def rename(self, f: Any, mapping: dict[str, str]) -> Any:
        return self.bdd.let(mapping, f)

    def restrict(self, f: Any, name: str, value: bool) -> Any:
        return self.bdd.let({name: value}, f)

    def count(self, f: Any, nvars: int) -> int:
        return int(self.bdd.count(f, nvars))


class Oxidd:
    """oxidd's BDDs with complement edges (BCDD), two worker threads."""

    def __init__(self, names: list[str]) -> None:
        import oxidd.bcdd
        from oxidd.util import BooleanOperator

        self.and_op = BooleanOperator.AND
        self.manager = oxidd.bcdd.BCDDManager(1 << 24, 1 << 22, 2)
        self.manager.add_named_vars(names)
        self.true, self.false = self.manager.true(), self.manager.false()
        self._substitutions: dict[tuple[tuple[str, str], ...], Any] = {}

    def var(self, name: str) -> Any:
        return self.manager.var(name)

    def _cube(self, names: list[str]) -> Any:
        cube = self.true
        for name in names:
            cube = cube & self.var(name)
        return cube

    def exists(self, names: list[str], f: Any) -> Any:
        return f.exists(self._cube(names))

    def and_exists(self, f: Any, g: Any, names: list[str]) -> Any:
        return f.apply_exists(self.and_op, g, self._cube(names))

    def rename(self, f: Any, mapping: dict[str, str]) -> Any:
        key = tuple(sorted(mapping.items()))
        if key not in self._substitutions:
            self._substitutions[key] = f.make_substitution(
                [(self.manager.name_to_var(old), self.var(new)) for old, new in key])
        return f.substitute(self._substitutions[key])

    def restrict(self, f: Any, name: str, value: bool) -> Any:
        var = self.manager.name_to_var(name)
        return f.substitute(f.make_substitution([(var, self.true if value else self.false)]))

    def count(self, f: Any, nvars: int) -> int:
        return int(f.sat_count_float(nvars))


LIBRARIES: dict[str, Callable[[list[str]], Any]] = {"cudd": Cudd, "oxidd": Oxidd}


def obstacle_game(lib_name: str, n: int, k: int) -> dict[str, Any]:
    """Build and solve one instance; the figures and the verdict."""
    bits = max(1, (n - 1).bit_length())
    players = ["a"] + [f"o{i}" for i in range(k)]
    coords = [(p, axis) for p in players for axis in "xy"]
    names = ["turn", "turn'"]
    for p, axis in coords:  # players grouped, current and next bits interleaved
        for b in range(bits):
            names += [f"{p}{axis}{b}", f"{p}{axis}{b}'"]
    lib = LIBRARIES[lib_name](names)
    start, cpu = time.perf_counter(), time.process_time()

    def vec(p: str, axis: str, nxt: bool) -> list[Any]:
        return [lib.var(f"{p}{axis}{b}" + ("'" if nxt else "")) for b in range(bits)]

    def const(v: list[Any], c: int) -> Any:
        out = lib.true
        for b, bit in enumerate(v):
            out = out & (bit if c >> b & 1 else ~bit)
        return out

    def equal(u: list[Any], v: list[Any]) -> Any:
        out = lib.true
        for a, b in zip(u, v):
            out = out & ((a & b) | (~a & ~b))
        return out

    def step(p: str, axis: str, delta: int) -> Any:
        cur, nxt = vec(p, axis, False), vec(p, axis, True)
        if delta == 0:
            return equal(cur, nxt)
        out = lib.false
        for v in range(n):
            if 0 <= v + delta < n:
                out = out | (const(cur, v) & const(nxt, v + delta))
        return out

    def moves(p: str, with_stay: bool) -> Any:
        stays = {axis: step(p, axis, 0) for axis in "xy"}
        out = lib.false
        for axis in "xy":
            other = "y" if axis == "x" else "x"
            for delta in (-1, 1):
                out = out | (step(p, axis, delta) & stays[other])
        return out | (stays["x"] & stays["y"]) if with_stay else out

    def cell(p: str, nxt_p: bool, q: str, nxt_q: bool) -> Any:
        return equal(vec(p, "x", nxt_p), vec(q, "x", nxt_q)) & equal(vec(p, "y", nxt_p), vec(q, "y", nxt_q))

    # Partitioned as gisynth.symbolic.game keeps it: a player's step reads the other's current
    # bits and changes only its own, so no frame ("the others keep their cells") is built.
    agent = moves("a", False)
    env = lib.true
    for o in players[1:]:
        goal_cell = const(vec(o, "x", True), n - 1) & const(vec(o, "y", True), n - 1)
        agent = agent & ~cell("a", True, o, False)
        env = env & moves(o, True) & ~cell(o, True, "a", False) & ~goal_cell
    for i, o in enumerate(players[1:]):
        for q in players[i + 2:]:
            env = env & ~cell(o, True, q, True)

    def bits_of(ps: list[str], nxt: bool) -> list[str]:
        return [f"{p}{axis}{b}" + ("'" if nxt else "") for p in ps for axis in "xy" for b in range(bits)]

    steps = {True: (agent, ["a"]), False: (env, players[1:])}
    turn = lib.var("turn")

    def pre(agent_moves: bool, target: Any) -> Any:
        step, movers = steps[agent_moves]
        after = lib.rename(lib.restrict(target, "turn", not agent_moves), dict(zip(bits_of(movers, False), bits_of(movers, True))))
        return lib.and_exists(step, after, bits_of(movers, True)) & (turn if agent_moves else ~turn)

    def post(agent_moves: bool, source: Any) -> Any:
        step, movers = steps[agent_moves]
        moved = lib.and_exists(lib.restrict(source, "turn", agent_moves), step, bits_of(movers, False))
        return lib.rename(moved, dict(zip(bits_of(movers, True), bits_of(movers, False)))) & (~turn if agent_moves else turn)

    corners = [(n - 1, 0), (0, n - 1), (n // 2, n // 2), (n - 1, n // 2)]
    init = turn & const(vec("a", "x", False), 0) & const(vec("a", "y", False), 0)
    for o, (x, y) in zip(players[1:], corners):
        init = init & const(vec(o, "x", False), x) & const(vec(o, "y", False), y)
    reach, frontier = init, init
    while frontier != lib.false:
        frontier = (post(True, frontier) | post(False, frontier)) & ~reach
        reach = reach | frontier
    goal = ~turn & const(vec("a", "x", False), n - 1) & const(vec("a", "y", False), n - 1) & reach
    win, rings = goal, 0
    while True:
        new = (win | pre(True, win) | (~turn & ~pre(False, ~win))) & reach
        if new == win:
            break
        win, rings = new, rings + 1
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
    nvars = 1 + len(bits_of(players, False))
    return {"library": lib_name, "n": n, "k": k, "states": lib.count(reach, nvars),
            "rings": rings, "won": (init & ~win) == lib.false, "seconds": round(seconds, 3), "cpu": round(cpu, 3),
            "peak_mib": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)}


def main(argv: list[str] | None = None) -> None:
    args = family_arguments(__doc__, "libraries", list(LIBRARIES)).parse_args(argv)
    if args.one:
        return run_here(args.one, obstacle_game)

    def row(lib_name: str, size: str) -> list[object]:
        done = subprocess.run([sys.executable, "-m", "benchmarks.bdd_libraries", "--one", f"{lib_name}:{size}"],
                              capture_output=True, text=True, check=True)
        r = json.loads(done.stdout)
        return [f"{r['n']}, {r['k']}", f"{r['states']:,}", lib_name, r["seconds"], r["cpu"], r["peak_mib"], r["won"]]

    table(["N, k", "states", "library", "wall s", "CPU s", "peak MiB", "won"],
          (row(lib_name, size) for size in args.sizes for lib_name in args.libraries))


if __name__ == "__main__":
    main()
