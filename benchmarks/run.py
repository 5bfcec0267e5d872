"""Benchmark: compile and solve game families from 10^4 to 10^7 transitions, against references.

Run: ``.venv/bin/python -m benchmarks.run [--quick] [--sizes 1e4,1e5,1e6,1e7]
[--families grid,rooms,random] [--budget 60] [--no-e2e]``. See benchmarks/README.md.

Each (family, size) runs in a fresh subprocess, so its peak RSS (``ru_maxrss``, taken right after
gisynth's own compile and solve, before any reference runs) is its own. In that subprocess, on
the same game: compile from a validated spec (automata + product), a cold solve (numba kernel,
including the reverse CSR), the numpy fallback, then the two references of
``gisynth.solve.reference`` (their conversion from arrays is not timed): the networkx fixed
point of eq. (attractor) and the pure-Python counter algorithm, whose ranks must equal ours. A
reference whose estimated time (from the previous size of the same family) is over ``--budget``
seconds is skipped and the table says so. Last, ``gisynth solve`` runs end to end on a
10^7-transition grid spec written to a temporary YAML file: wall time and peak RSS of the process.
The parametric block (``--parametric 1e6,1e7``, ``--parametric none`` to skip) compiles the grid
family written as parametric players (``families.parametric_grid``) and the same game in listed
form, in one subprocess per size, and checks that both give the same game size and verdicts.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# (family, size tier) -> generator parameters: grid N (k = 1 obstacle, reach), rooms
# (rows, cols, closed doors; visit all rooms), random (states; 4 edges per state on average).
CASES: dict[str, dict[str, tuple]] = {
    "grid": {"1e4": (5,), "1e5": (9,), "1e6": (16,), "1e7": (28,)},
    "rooms": {"1e4": (2, 4, 1), "1e5": (3, 3, 1), "1e6": (3, 4, 1), "1e7": (3, 5, 1)},
    "random": {"1e4": (2_500,), "1e5": (25_000,), "1e6": (250_000,), "1e7": (2_500_000,)},
}
TIERS = ("1e4", "1e5", "1e6", "1e7")
E2E_GRID = 28  # about 1.06 * 10^7 transitions
LEARNING_UPDATES = 50
REPEAT = 3  # compile and solve timings are the best of REPEAT runs
TARGETS = {"grid": 60.0, "random": 250.0}  # solve ns per transition at 10^7 (issue #7)


def _maxrss_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _build(family: str, params: tuple):
    """(game, compile seconds) for a spec family, or (game, 0.0) for a random game."""
    from gisynth.families import grid_spec, random_game, rooms_spec, to_spec
    from gisynth.pipeline import compile_game

    if family == "random":
        return random_game(params[0], mean_degree=4.0, final_fraction=0.01, seed=0), None
    spec = to_spec(grid_spec(*params) if family == "grid" else rooms_spec(*params))
    t0 = time.perf_counter()
    game = compile_game(spec)
    return game, time.perf_counter() - t0


def run_case(family: str, tier: str, nx_cost: float, counter_cost: float, budget: float) -> dict:
    """Measure one game (in this process); the result as a JSON-able dict.

    ``nx_cost`` (seconds per transition and iteration) and ``counter_cost`` (per transition) come
    from the previous size of the family; 0 means unknown (run it).
    """
    import numpy as np

    from gisynth.families import random_game
    from gisynth.game.kernels import numba_available
    from gisynth.solve import reference
    from gisynth.solve.attractor import attractor

    params = CASES[family][tier]
    baseline = _maxrss_mib()
    fast = "numba" if numba_available() else "numpy"
    if numba_available():  # load the cached kernels once, as any long-running process would
        warm = random_game(64, seed=1)
        attractor(warm, backend="numba")
        warm.reverse  # noqa: B018
    game, compile_s = _build(family, params)
    m = game.n_transitions
    t0 = time.perf_counter()
    region = attractor(game, backend=fast)  # cold: builds source and the reverse CSR too
    solve_s = time.perf_counter() - t0
    peak = _maxrss_mib()  # one compile and one solve; the repeats below hold two games at once
    warm_s = numpy_s = float("inf")
    for i in range(REPEAT):  # best of REPEAT: the machine is shared
        if i:
            again, seconds = _build(family, params)
            compile_s = None if seconds is None else min(compile_s, seconds)
            del again
            for cached in ("source", "reverse", "turn"):  # cold again: rebuild source, reverse CSR
                game.__dict__.pop(cached, None)
            t0 = time.perf_counter()
            attractor(game, backend=fast)
            solve_s = min(solve_s, time.perf_counter() - t0)
        t0 = time.perf_counter()
        attractor(game, backend=fast)
        warm_s = min(warm_s, time.perf_counter() - t0)
        t0 = time.perf_counter()
        numpy_rank = attractor(game, backend="numpy").rank
        numpy_s = min(numpy_s, time.perf_counter() - t0)
    assert np.array_equal(numpy_rank, region.rank)
    out = {"backend": fast, "family": family, "tier": tier, "params": list(params), "states": game.n_states, "transitions": m,
           "compile_s": compile_s, "solve_s": solve_s, "warm_s": warm_s, "numpy_s": numpy_s,
           "iterations": region.max_rank + 2, "peak_mib": peak, "baseline_mib": baseline,
           "winning": float(region.winning.mean())}
    out["networkx_s_estimate"] = nx_cost * m * out["iterations"]
    out["counter_s_estimate"] = counter_cost * m
    if out["networkx_s_estimate"] <= budget:
        graph = reference.to_networkx(game)
        t0 = time.perf_counter()
        ranks = reference.fixed_point(graph)
        out["networkx_s"] = time.perf_counter() - t0
        del graph
        assert ranks == region.rank.tolist(), "networkx fixed point disagrees"
    if out["counter_s_estimate"] <= budget:
        lists = reference.to_lists(game)
        t0 = time.perf_counter()
        ranks = reference.counter_ranks(lists)
        out["counter_s"] = time.perf_counter() - t0
        del lists
        assert ranks == region.rank.tolist(), "pure-Python counter attractor disagrees"
    return out


def run_learning(family: str, tier: str, updates: int) -> dict:
    """Re-solves after switch-ons, as a learning session does (Sec. IV-D, E): the hypothesis
    starts with only the silent action switched on and gains one adversary pair (q2, b) per
    update, each time solved by ``resolve_after_switch_on`` and, for comparison, by a full
    ``attractor`` under the same mask (the two must agree exactly)."""
    import numpy as np

    from gisynth.game.kernels import numba_available
    from gisynth.solve.attractor import attractor
    from gisynth.solve.incremental import resolve_after_switch_on

    fast = "numba" if numba_available() else "numpy"
    game, _ = _build(family, CASES[family][tier])
    m2 = game.n_environment_actions
    silent = game.action_names.index("epsilon") - game.n_agent_actions
    switched = np.zeros(len(game.environment_states) * m2, dtype=bool)
    switched[np.arange(len(game.environment_states)) * m2 + silent] = True
    mask = game.switch_mask(switched)
    region = attractor(game, edge_mask=mask, backend=fast)
    attractor(game, edge_mask=mask, backend=fast)
    resolve_after_switch_on(game, region, [], backend=fast)
    by_pair = np.argsort(game.switch, kind="stable")
    cuts = np.searchsorted(game.switch[by_pair], np.arange(len(switched) + 1))
    used = np.flatnonzero((np.diff(cuts) > 0) & ~switched)
    order = np.random.default_rng(0).permutation(used)[:updates]
    local = full = 0.0
    for pair in order:
        edges = by_pair[cuts[pair]:cuts[pair + 1]]
        mask = mask.copy()
        mask[edges] = True
        t0 = time.perf_counter()
        region = resolve_after_switch_on(game, region, edges, backend=fast)
        local += time.perf_counter() - t0
        t0 = time.perf_counter()
        expected = attractor(game, edge_mask=mask, backend=fast)
        full += time.perf_counter() - t0
        assert np.array_equal(region.rank, expected.rank), "re-solve disagrees with a full solve"
    return {"family": family, "tier": tier, "transitions": game.n_transitions, "updates": len(order),
            "local_ms": local / len(order) * 1e3, "full_ms": full / len(order) * 1e3,
            "winning": float(region.winning.mean())}


def run_e2e(size: int) -> dict:
    """``gisynth solve`` on the N x N grid spec (a YAML file), in a child process."""
    from gisynth.families import grid_spec, to_yaml

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / f"grid_{size}.yaml"
        path.write_text(to_yaml(grid_spec(size)))
        t0 = time.perf_counter()
        child = subprocess.Popen([sys.executable, "-m", "gisynth", "solve", str(path)],
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        output = child.stdout.read() if child.stdout else ""
        _, status, usage = os.wait4(child.pid, 0)
        wall = time.perf_counter() - t0
    first = output.splitlines()[0] if output else ""
    return {"size": size, "wall_s": wall, "peak_mib": usage.ru_maxrss / 1024, "status": status, "summary": first}


PARAMETRIC_TIERS = ("1e6", "1e7")
PARAMETRIC_TARGET = 500.0  # compile ns per transition at 10^7 from the parametric form (issue #11)


def run_parametric(tier: str) -> dict:
    """Compile the grid of ``CASES["grid"][tier]`` from its parametric and its listed spec
    (each from a validated ``Spec``: automata + product), best of ``REPEAT``."""
    from gisynth.families import grid_spec, parametric_grid_spec, to_spec
    from gisynth.pipeline import compile_game
    from gisynth.solve.attractor import attractor

    size = CASES["grid"][tier][0]
    out: dict = {"tier": tier, "size": size}
    for form, data in (("parametric", parametric_grid_spec(size)), ("listed", grid_spec(size))):
        spec = to_spec(data)
        best = float("inf")
        for _ in range(REPEAT):
            t0 = time.perf_counter()
            game = compile_game(spec)
            best = min(best, time.perf_counter() - t0)
        region = attractor(game)
        out[form] = {"compile_s": best, "states": game.n_states, "transitions": game.n_transitions,
                     "winning_initial": int(region.winning[game.initial].sum())}
        del game, region
    same = all(out["parametric"][k] == out["listed"][k] for k in ("states", "transitions", "winning_initial"))
    assert same, f"parametric and listed forms differ: {out}"
    return out


def _print_parametric(rows: list[dict]) -> None:
    print("\nparametric grid (vars + guarded moves + blocked_when) vs the same game in listed form, compile from a validated spec:")
    for row in rows:
        p, q = row["parametric"], row["listed"]
        m = p["transitions"]
        ns_p, ns_l = p["compile_s"] / m * 1e9, q["compile_s"] / m * 1e9
        print(f"  {row['tier']} (N={row['size']}, {p['states']:,} states, {m:,} transitions): parametric "
              f"{p['compile_s']:.2f} s = {ns_p:.0f} ns/tr, listed {q['compile_s']:.2f} s = {ns_l:.0f} ns/tr "
              f"(parametric / listed {ns_p / ns_l:.2f}x); same winning initial states: {p['winning_initial']}")
        if row["tier"] == "1e7":
            print(f"  compile parametric grid 10^7: {ns_p:.0f} ns/transition, target <= {PARAMETRIC_TARGET:.0f}: "
                  + ("met" if ns_p <= PARAMETRIC_TARGET else f"MISSED by {ns_p / PARAMETRIC_TARGET:.1f}x"))


def _child(family: str, tier: str, costs: tuple[float, float], budget: float) -> dict:
    command = [sys.executable, "-m", "benchmarks.run", "--case", f"{family}:{tier}",
               "--costs", f"{costs[0]!r},{costs[1]!r}", "--budget", str(budget)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise RuntimeError(f"{family} {tier} failed:\n{done.stderr}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def _reference_cell(row: dict, key: str, ours: float) -> str:
    if key in row:
        return f"{row[key]:8.2f} s {row[key] / ours:7.0f}x"
    return f"skipped (est. {row[key + '_estimate']:.0f} s)"


def _print_table(rows: list[dict]) -> None:
    head = (f"{'family':<7}{'size':>5}{'params':>11}{'states':>11}{'transitions':>12}{'compile s':>10}"
            f"{'ns/tr':>7}{'solve s':>9}{'ns/tr':>7}{'warm':>6}{'numpy':>7}{'peak MiB':>9}"
            f"{'networkx fixed point':>21}{'pure-Python counter':>21}")
    print(head)
    print("-" * len(head))
    for row in rows:
        m = row["transitions"]
        compile_s = row["compile_s"]
        compile_cells = (f"{compile_s:10.2f}{compile_s / m * 1e9:7.0f}" if compile_s is not None
                         else f"{'(direct)':>10}{'-':>7}")
        params = "x".join(str(p) for p in row["params"])
        print(f"{row['family']:<7}{row['tier']:>5}{params:>11}{row['states']:>11,}{m:>12,}{compile_cells}"
              f"{row['solve_s']:9.3f}{row['solve_s'] / m * 1e9:7.0f}{row['warm_s'] / m * 1e9:6.0f}"
              f"{row['numpy_s'] / m * 1e9:7.0f}{row['peak_mib']:9.0f}"
              f"{_reference_cell(row, 'networkx_s', row['solve_s']):>21}"
              f"{_reference_cell(row, 'counter_s', row['solve_s']):>21}")
    print(f"ns/tr: nanoseconds per transition. solve: first (cold) {rows[0]['backend']} solve, reverse CSR included; "
          "warm: again on the same game; numpy: the fallback backend.\n"
          "Reference columns: seconds and (reference time / our cold solve). peak MiB: ru_maxrss of the "
          "subprocess after gisynth's own work (Python + numpy + numba loaded: "
          f"~{min(r['baseline_mib'] for r in rows):.0f} MiB before any game).")


def _verdicts(rows: list[dict]) -> list[str]:
    out = []
    for row in rows:
        m = row["transitions"]
        if row["tier"] == "1e7" and row["family"] in TARGETS:
            ns, goal = row["solve_s"] / m * 1e9, TARGETS[row["family"]]
            out.append(f"solve {row['family']} 10^7: {ns:.0f} ns/transition, target <= {goal:.0f}: "
                       + ("met" if ns <= goal else f"MISSED by {ns / goal:.1f}x"))
        if row["tier"] == "1e7" and row["compile_s"] is not None:
            ns = row["compile_s"] / m * 1e9
            out.append(f"compile {row['family']} 10^7: {ns:.0f} ns/transition, target <= 500: "
                       + ("met" if ns <= 500 else f"MISSED by {ns / 500:.1f}x"))
        if row["tier"] == "1e6" and "networkx_s" in row:
            ratio = row["networkx_s"] / row["solve_s"]
            out.append(f"vs networkx fixed point, {row['family']} 10^6: {ratio:.0f}x faster, target >= 100x: "
                       + ("met" if ratio >= 100 else "MISSED"))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="sizes 1e4 and 1e5 only, and no end-to-end run")
    parser.add_argument("--sizes", default=",".join(TIERS), help=f"comma-separated tiers from {', '.join(TIERS)}")
    parser.add_argument("--families", default=",".join(CASES), help=f"comma-separated, from {', '.join(CASES)} ('none': only the parametric block)")
    parser.add_argument("--budget", type=float, default=60.0, help="skip a reference estimated to take longer (s)")
    parser.add_argument("--no-e2e", action="store_true", help="skip gisynth solve end to end")
    parser.add_argument("--case", help=argparse.SUPPRESS)
    parser.add_argument("--costs", default="0,0", help=argparse.SUPPRESS)
    parser.add_argument("--learning", help=argparse.SUPPRESS)
    parser.add_argument("--parametric", default=",".join(PARAMETRIC_TIERS),
                        help="tiers of the parametric-vs-listed grid block (comma-separated; 'none' to skip)")
    parser.add_argument("--parametric-case", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.parametric_case:  # child mode: one parametric-vs-listed measurement
        print(json.dumps(run_parametric(args.parametric_case)))
        return
    if args.learning:  # child mode: re-solves after switch-ons
        family, tier = args.learning.split(":")
        print(json.dumps(run_learning(family, tier, LEARNING_UPDATES)))
        return
    if args.case:  # child mode: one measurement, one JSON line
        family, tier = args.case.split(":")
        nx_cost, counter_cost = (float(x) for x in args.costs.split(","))
        print(json.dumps(run_case(family, tier, nx_cost, counter_cost, args.budget)))
        return
    tiers = ["1e4", "1e5"] if args.quick else [t.strip() for t in args.sizes.split(",")]
    families = [] if args.families == "none" else [f.strip() for f in args.families.split(",")]
    for name in tiers:
        if name not in TIERS:
            parser.error(f"unknown size {name!r} (choose from {', '.join(TIERS)})")
    for name in families:
        if name not in CASES:
            parser.error(f"unknown family {name!r} (choose from {', '.join(CASES)})")
    print(f"gisynth benchmark: {os.cpu_count()} cores, Python {sys.version.split()[0]}, budget {args.budget:.0f} s per reference")
    rows = []
    for family in families:
        costs = (0.0, 0.0)  # the references' cost at the previous size (0: unknown, run them)
        for tier in sorted(tiers, key=TIERS.index):
            print(f"  {family} {tier} {CASES[family][tier]} ...", file=sys.stderr, flush=True)
            row = _child(family, tier, costs, args.budget)
            rows.append(row)
            m = row["transitions"]
            costs = (row["networkx_s"] / (m * row["iterations"]) if "networkx_s" in row else costs[0],
                     row["counter_s"] / m if "counter_s" in row else costs[1])
    if rows:
        _print_table(rows)
    for line in _verdicts(rows):
        print(line)
    if families:
        print(f"\nre-solve after switching one adversary pair (q2, b) on, {LEARNING_UPDATES} updates, "
              "mean per update (resolve_after_switch_on vs a full attractor under the same mask):")
        for family in [f for f in families if f in ("grid", "rooms")]:
            tier = max(tiers, key=TIERS.index) if args.quick else "1e6"
            done = subprocess.run([sys.executable, "-m", "benchmarks.run", "--learning", f"{family}:{tier}"],
                                  capture_output=True, text=True, check=True)
            row = json.loads(done.stdout.strip().splitlines()[-1])
            print(f"  {family} {tier} ({row['transitions']:,} transitions): re-solve {row['local_ms']:.2f} ms, "
                  f"full solve {row['full_ms']:.2f} ms ({row['full_ms'] / row['local_ms']:.1f}x), "
                  f"winning at the end {row['winning']:.0%}")
    parametric = [] if args.parametric == "none" else [t.strip() for t in args.parametric.split(",")]
    if args.quick and args.parametric == parser.get_default("parametric"):
        parametric = ["1e4", "1e5"]
    for name in parametric:
        if name not in TIERS:
            parser.error(f"unknown parametric size {name!r} (choose from {', '.join(TIERS)})")
    if parametric:
        rows_p = []
        for tier in parametric:
            print(f"  parametric grid {tier} ...", file=sys.stderr, flush=True)
            done = subprocess.run([sys.executable, "-m", "benchmarks.run", "--parametric-case", tier],
                                  capture_output=True, text=True, check=True)
            rows_p.append(json.loads(done.stdout.strip().splitlines()[-1]))
        _print_parametric(rows_p)
    if not (args.quick or args.no_e2e):
        e2e = run_e2e(E2E_GRID)
        mib = e2e["peak_mib"]
        print(f"\ngisynth solve end to end on grid_spec({e2e['size']}) as YAML: {e2e['summary']}")
        print(f"wall {e2e['wall_s']:.1f} s (target < 15 s: {'met' if e2e['wall_s'] < 15 else 'MISSED'}), "
              f"peak RSS {mib:.0f} MiB (target < 1536 MiB: {'met' if mib < 1536 else 'MISSED'}), exit status {e2e['status']}")


if __name__ == "__main__":
    main()
