"""Benchmark: compile and solve game families from 10^4 to 10^8 transitions, against references
and, with ``--compare-oink``, against oink.

Run: ``.venv/bin/python -m benchmarks.run [--quick] [--sizes 1e4,1e5,1e6,1e7] [--families
grid,rooms,random] [--budget 60] [--no-e2e] [--compare-oink]``. See benchmarks/README.md.

Each (family, size) runs in a fresh subprocess, which first runs every numba kernel once on a
tiny input (``phases.warm_up_kernels``), so loading them is never timed. In that subprocess, on
the same game: compile from a validated spec (automata + product), a cold solve (numba kernel,
including the predecessor lists), a warm solve, the numpy fallback, each the median of
``REPEAT`` runs, with the peak resident memory of the compile and of the first solve each
measured on its own (``phases.phase``); then the two references of ``gisynth.solve.reference``
(their conversion from arrays is not timed): the networkx fixed point of eq. (attractor) and the
pure-Python counter algorithm, whose ranks must equal ours. A reference whose estimated time (from
the previous size of the same family) is over ``--budget`` seconds is skipped and the table says
so. With ``--compare-oink`` (binary from ``OINK``), oink solves the same game, exported as
PGSolver, ``REPEAT`` times (``benchmarks.oink_compare``), and the ratios are printed. Last,
``gisynth solve`` runs end to end on the grid spec of 10^7 transitions (and of 10^8 when that
size is asked for) written to a temporary YAML file: wall time and peak RSS of the process,
medians of ``REPEAT``. The parametric block (``--parametric 1e6,1e7``, ``--parametric none`` to
skip) compiles the grid family written as parametric players (``families.parametric_grid``) and
the same game in listed form, in one subprocess per size, and checks that both give the same game
size and verdicts.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from benchmarks import tables
from benchmarks.oink_compare import binary as oink_binary
from benchmarks.phases import run_with_peak

# (family, size tier) -> generator parameters: grid N (k = 1 obstacle, reach), rooms
# (rows, cols, closed doors; visit all rooms), random (states; 4 edges per state on average).
CASES: dict[str, dict[str, tuple]] = {
    "grid": {"1e4": (5,), "1e5": (9,), "1e6": (16,), "1e7": (28,), "1e8": (50,)},
    "rooms": {"1e4": (2, 4, 1), "1e5": (3, 3, 1), "1e6": (3, 4, 1), "1e7": (3, 5, 1)},
    "random": {"1e4": (2_500,), "1e5": (25_000,), "1e6": (250_000,), "1e7": (2_500_000,), "1e8": (25_000_000,)},
}
TIERS = ("1e4", "1e5", "1e6", "1e7", "1e8")
DEFAULT_TIERS = ("1e4", "1e5", "1e6", "1e7")
E2E_GRID = {"1e7": 28, "1e8": 50}  # about 1.06 * 10^7 and 1.10 * 10^8 transitions
MAX_STATES = 10**8  # grid_spec(50) has 2.5 * 10^7 states, over the CLI's default limit
LEARNING_UPDATES = 50
REPEAT = 5  # timings are medians of REPEAT runs (the machine is shared)


def _build(family: str, params: tuple):
    """(game, compile seconds) for a spec family, or (game, 0.0) for a random game."""
    from gisynth.families import grid_spec, random_game, rooms_spec, to_spec
    from gisynth.game.true_game import compile_game

    if family == "random":
        return random_game(params[0], mean_degree=4.0, final_fraction=0.01, seed=0), None
    spec = to_spec(grid_spec(*params) if family == "grid" else rooms_spec(*params))
    t0 = time.perf_counter()
    game = compile_game(spec, MAX_STATES)
    return game, time.perf_counter() - t0


def _forget_solver_structures(game) -> None:
    """Make the next solve cold again: drop the cached reverse structures and derived arrays."""
    for cached in ("predecessors", "reverse", "source", "turn", "switch"):
        game.__dict__.pop(cached, None)


def _median_seconds(function, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        function()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def run_case(family: str, tier: str, nx_cost: float, counter_cost: float, budget: float, oink: str | None) -> dict:
    """Measure one game (in this process); the result as a JSON-able dict.

    ``nx_cost`` (seconds per transition and iteration) and ``counter_cost`` (per transition) come
    from the previous size of the family; 0 means unknown (run it).
    """
    import numpy as np

    from benchmarks.phases import phase, rss_mib, warm_up_kernels
    from gisynth.game.kernels import numba_available
    from gisynth.solve import reference
    from gisynth.solve.attractor import attractor

    params = CASES[family][tier]
    fast = "numba" if numba_available() else "numpy"
    warm_up_kernels()
    peaks = {"baseline": rss_mib()}
    with phase(peaks, "compile"):
        game, first_compile = _build(family, params)
    with phase(peaks, "solve"):
        t0 = time.perf_counter()
        region = attractor(game, backend=fast)  # cold: builds the predecessor lists too
        first_solve = time.perf_counter() - t0
    m = game.n_transitions
    compiles, solves = [first_compile], [first_solve]
    for _ in range(REPEAT - 1):
        if first_compile is not None:
            again, seconds = _build(family, params)
            compiles.append(seconds)
            del again
        _forget_solver_structures(game)
        t0 = time.perf_counter()
        attractor(game, backend=fast)
        solves.append(time.perf_counter() - t0)
    warm_s = _median_seconds(lambda: attractor(game, backend=fast), REPEAT)
    numpy_rank = attractor(game, backend="numpy").rank
    numpy_s = _median_seconds(lambda: attractor(game, backend="numpy"), REPEAT)
    assert np.array_equal(numpy_rank, region.rank)
    out = {"backend": fast, "family": family, "tier": tier, "params": list(params), "states": game.n_states, "transitions": m,
           "compile_s": None if first_compile is None else statistics.median(compiles),
           "solve_s": statistics.median(solves), "warm_s": warm_s, "numpy_s": numpy_s, "repeat": REPEAT,
           "iterations": region.max_rank + 2, "peaks": peaks, "winning": float(region.winning.mean())}
    out["networkx_s_estimate"] = nx_cost * m * out["iterations"]
    out["counter_s_estimate"] = counter_cost * m
    if 0 < budget and out["networkx_s_estimate"] <= budget:
        graph = reference.to_networkx(game)
        t0 = time.perf_counter()
        ranks = reference.fixed_point(graph)
        out["networkx_s"] = time.perf_counter() - t0
        del graph
        assert ranks == region.rank.tolist(), "networkx fixed point disagrees"
    if 0 < budget and out["counter_s_estimate"] <= budget:
        lists = reference.to_lists(game)
        t0 = time.perf_counter()
        ranks = reference.counter_ranks(lists)
        out["counter_s"] = time.perf_counter() - t0
        del lists
        assert ranks == region.rank.tolist(), "pure-Python counter attractor disagrees"
    if oink:
        from benchmarks.oink_compare import compare

        _forget_solver_structures(game)
        out["oink"] = dataclasses.asdict(compare(Path(oink), game, region.winning, REPEAT))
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

    from benchmarks.phases import warm_up_kernels

    fast = "numba" if numba_available() else "numpy"
    warm_up_kernels()  # every kernel, the re-solve's included, loaded before the first timed update
    game, _ = _build(family, CASES[family][tier])
    m2 = game.n_environment_actions
    silent = game.action_names.index("epsilon") - game.n_agent_actions
    switched = np.zeros(len(game.environment_states) * m2, dtype=bool)
    switched[np.arange(len(game.environment_states)) * m2 + silent] = True
    mask = game.switch_mask(switched)
    region = attractor(game, edge_mask=mask, backend=fast)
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
    """``gisynth solve`` on the N x N grid spec (a YAML file), in a child process, ``REPEAT``
    times: medians of the wall time and of the peak RSS."""
    from gisynth.families import grid_spec, to_yaml

    walls, peaks = [], []
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / f"grid_{size}.yaml"
        path.write_text(to_yaml(grid_spec(size)))
        for _ in range(REPEAT):
            t0 = time.perf_counter()
            output, status, peak = run_with_peak([sys.executable, "-m", "gisynth", "solve", str(path),
                                                  "--max-states", str(MAX_STATES)])
            walls.append(time.perf_counter() - t0)
            peaks.append(peak)
            if status != 0:
                break
    first = output.splitlines()[0] if output else ""
    return {"size": size, "wall_s": statistics.median(walls), "peak_mib": statistics.median(peaks), "status": status,
            "summary": first, "runs": len(walls)}


PARAMETRIC_TIERS = ("1e6", "1e7")


def run_parametric(tier: str) -> dict:
    """Compile the grid of ``CASES["grid"][tier]`` from its parametric and its listed spec
    (each from a validated ``Spec``: automata + product), median of ``REPEAT``."""
    from gisynth.families import grid_spec, parametric_grid_spec, to_spec
    from gisynth.game.true_game import compile_game
    from gisynth.solve.attractor import attractor

    size = CASES["grid"][tier][0]
    out: dict = {"tier": tier, "size": size}
    for form, data in (("parametric", parametric_grid_spec(size)), ("listed", grid_spec(size))):
        spec = to_spec(data)
        seconds = _median_seconds(lambda spec=spec: compile_game(spec), REPEAT)
        game = compile_game(spec)
        region = attractor(game)
        out[form] = {"compile_s": seconds, "states": game.n_states, "transitions": game.n_transitions,
                     "winning_initial": int(region.winning[game.initial].sum())}
        del game, region
    same = all(out["parametric"][k] == out["listed"][k] for k in ("states", "transitions", "winning_initial"))
    assert same, f"parametric and listed forms differ: {out}"
    return out


def child_row(command: list[str], what: str, env: dict[str, str] | None = None) -> dict[str, Any]:
    """The JSON row a benchmark's child process prints last (each case runs in a fresh process,
    so its peak memory is its own); a failed child raises with its stderr."""
    done = subprocess.run(command, capture_output=True, text=True, check=False, env=env)
    if done.returncode != 0:
        raise RuntimeError(f"{what} failed:\n{done.stderr}")
    row: dict[str, Any] = json.loads(done.stdout.strip().splitlines()[-1])
    return row


def _child(family: str, tier: str, costs: tuple[float, float], budget: float, oink: Path | None) -> dict:
    command = [sys.executable, "-m", "benchmarks.run", "--case", f"{family}:{tier}",
               "--costs", f"{costs[0]!r},{costs[1]!r}", "--budget", str(budget)]
    if oink is not None:
        command += ["--oink", str(oink)]
    return child_row(command, f"{family} {tier}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="sizes 1e4 and 1e5 only, and no end-to-end run")
    parser.add_argument("--sizes", default=",".join(DEFAULT_TIERS), help=f"comma-separated tiers from {', '.join(TIERS)} "
                        "(1e8 needs several GiB: rooms has no such tier)")
    parser.add_argument("--families", default=",".join(CASES), help=f"comma-separated, from {', '.join(CASES)} ('none': only the parametric block)")
    parser.add_argument("--budget", type=float, default=60.0,
                        help="skip a reference estimated to take longer (s; a size's first is run unless this is 0)")
    parser.add_argument("--no-e2e", action="store_true", help="skip gisynth solve end to end")
    parser.add_argument("--compare-oink", action="store_true",
                        help="also solve each game with oink, found through the OINK environment variable")
    parser.add_argument("--oink", help=argparse.SUPPRESS)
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
        print(json.dumps(run_case(family, tier, nx_cost, counter_cost, args.budget, args.oink)))
        return
    tiers = ["1e4", "1e5"] if args.quick else [t.strip() for t in args.sizes.split(",")]
    families = [] if args.families == "none" else [f.strip() for f in args.families.split(",")]
    for name in tiers:
        if name not in TIERS:
            parser.error(f"unknown size {name!r} (choose from {', '.join(TIERS)})")
    for name in families:
        if name not in CASES:
            parser.error(f"unknown family {name!r} (choose from {', '.join(CASES)})")
    oink = None
    if args.compare_oink:
        oink = oink_binary()
        if oink is None:
            parser.error("--compare-oink needs OINK set to oink's binary (bash ../shared/tools/oink/build.sh | tail -1)")
    print(f"gisynth benchmark: {os.cpu_count()} cores, Python {sys.version.split()[0]}, budget {args.budget:.0f} s per "
          f"reference, load average {' '.join(f'{x:.1f}' for x in os.getloadavg())} at the start")
    rows = []
    for family in families:
        costs = (0.0, 0.0)  # the references' cost at the previous size (0: unknown, run them)
        for tier in sorted(tiers, key=TIERS.index):
            if tier not in CASES[family]:
                print(f"  {family} has no {tier} case: skipped", file=sys.stderr)
                continue
            print(f"  {family} {tier} {CASES[family][tier]} ...", file=sys.stderr, flush=True)
            row = _child(family, tier, costs, args.budget, oink)
            rows.append(row)
            m = row["transitions"]
            costs = (row["networkx_s"] / (m * row["iterations"]) if "networkx_s" in row else costs[0],
                     row["counter_s"] / m if "counter_s" in row else costs[1])
    if rows:
        tables.print_table(rows)
    for line in tables.verdicts(rows):
        print(line)
    if oink is not None:
        tables.print_oink(rows, str(oink))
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
        tables.print_parametric(rows_p, REPEAT)
    if not (args.quick or args.no_e2e):
        oink_peaks = {(r["family"], r["tier"]): r["oink"]["peak_mib"] for r in rows if "oink" in r}
        for tier in [t for t in ("1e7", "1e8") if t == "1e7" or t in tiers]:
            print(f"  gisynth solve grid {tier} end to end ...", file=sys.stderr, flush=True)
            tables.print_e2e(run_e2e(E2E_GRID[tier]), tier, oink_peaks.get(("grid", tier)))
    load = " ".join(f"{x:.1f}" for x in os.getloadavg())
    print(f"\nload average {load} at the end (2 cores shared with other work: timings are upper bounds)")


if __name__ == "__main__":
    main()
