"""Benchmark: every output path on games of 10^6 and 10^7 transitions, against per-row writers.

Run: ``.venv/bin/python -m benchmarks.outputs [--sizes 1e6,1e7] [--baseline 1e6]``.

For each size, two games: the grid family (``grid_spec``, names from a spec) with every cell a
start for both players (a strategy that covers most of the game, the worst case of ``export
strategy``), and a random game whose every state is initial (millions of starts, the worst case of
the ``solve`` report). On
each: the solve (the attractor; not an output, the reference the report is measured beyond), then
each output written to a file in a temporary folder as the command writes it (streamed through
``write_atomic``): ``export pgsolver``, ``export json``, ``export strategy`` in its three formats
and the ``solve`` report (Q0 with verdicts, the JSON report and the console table); then
``export hoa`` on task tables of the same number of cells (``task_tables``: HOA writes the task,
whose size is not the game's; the transitions column holds the task's cells). "CPU s" is
the process's CPU time for the output (user + system): on a shared machine it is what the output
costs, the wall seconds an upper bound. Baselines measured in the same run: "bytes s" is the time to write the same bytes, already made, through
``write_atomic`` (the disk's share, fsync included), and "/ bytes" the output's time over it; at
the ``--baseline`` size the outputs are also written the plain way, one Python string per state
or edge (the writers gisynth had before, kept in the tests as references), and "plain /" is how
many times slower that is. Targets (issue 13): at 10^7 transitions each export under 10 s and the
solve report under 2 s beyond the solve. Peak RSS is the process's ``ru_maxrss`` after each size.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import resource
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np

GRID = {"1e5": 9, "1e6": 16, "1e7": 28}            # grid_spec(N): about 10^5 .. 10^7 transitions
RANDOM = {"1e5": 25_000, "1e6": 250_000, "1e7": 2_500_000}  # random_game(n), 4 edges per state
EXPORT_TARGET_S, REPORT_TARGET_S = 10.0, 2.0


def _peak_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _cpu_timed(work: Callable[[], object]) -> tuple[float, float]:
    """Wall and CPU seconds (this process, user + system) of ``work``: on a shared machine the
    CPU seconds are what the output itself costs, the wall seconds an upper bound."""
    start, cpu = time.perf_counter(), time.process_time()
    work()
    return time.perf_counter() - start, time.process_time() - cpu


def _timed(work: Callable[[], object]) -> tuple[float, object]:
    start = time.perf_counter()
    value = work()
    return time.perf_counter() - start, value


def rewrite_seconds(written: Path, target: Path) -> float:
    """Seconds to write the bytes of ``written`` again, already made, through ``write_atomic``:
    the disk's share of an output (fsync included)."""
    from gisynth.files import write_atomic

    data = written.read_bytes()
    return _timed(lambda: write_atomic(target, data))[0]


def plain_pgsolver(game) -> str:
    """The per-state writer (before issue 13): one f-string per state."""
    from gisynth.game.compiled import AGENT

    n = game.n_states
    lines = [f"parity {n + 1};"]
    for q in range(n):
        agent = game.turn[q] == AGENT
        succ = list(dict.fromkeys(int(t) for t in game.targets[game.indptr[q]:game.indptr[q + 1]]))
        priority, succ = (2, [q]) if game.final[q] else (1, succ or [n if agent else n + 1])
        name = game.label(q).replace('"', "'")
        lines.append(f"{q} {priority} {0 if agent else 1} {','.join(map(str, succ))} \"{name}\";")
    return "\n".join(lines) + "\n"


def plain_game_json(game, region) -> str:
    """The per-item writer: the plain-data document, one ``json.dumps`` per node and edge."""
    from gisynth.report.game_json import game_document

    document = game_document(game, region)
    line = lambda v: json.dumps(v, ensure_ascii=False, separators=(", ", ": "))  # noqa: E731
    return "\n".join(line(item) for key in ("nodes", "edges") for item in document[key]) + "\n"


def plain_report(solution) -> str:
    """Q0 as one dict per start, dumped whole (the solve report before issue 13)."""
    rows = [{"agent": s.agent, "environment": s.environment, "task": s.task, "winning": s.winning, "rank": s.rank}
            for s in solution.initial_states]
    return json.dumps({"initial_states": rows}, indent=2, ensure_ascii=False) + "\n"


def games(tier: str):
    """(name, game) pairs of one size: the grid from its spec, and a random game with Q0 = Q."""
    from gisynth.families import grid_spec, random_game, to_spec
    from gisynth.game.true_game import compile_game

    grid = grid_spec(GRID[tier])
    for player in ("agent", "environment"):  # every start: the strategy covers most of the game
        grid[player]["initial"] = "all"
    yield f"grid {tier}, Q0 = all", compile_game(to_spec(grid), max_states=50_000_000)
    game = random_game(RANDOM[tier], seed=0)
    yield f"random {tier}, Q0 = Q", replace(game, initial=np.arange(game.n_states, dtype=np.int32))


def task_tables(tier: str):
    """(name, task) pairs of task automata with about ``tier`` cells over 100 symbols, for
    ``export hoa`` (a task, not a game): as the task builders make them (each state keeps most
    symbols on itself, three lead elsewhere: ``visit_all`` and LTLf tasks), and dense random
    tables (half the symbols to one of three states, half anywhere: labels of quadratic size,
    written only up to 10^6 cells)."""
    from gisynth.automata.task_automaton import TaskAutomaton

    k = 100
    n = int(float(tier)) // k
    rng = np.random.default_rng(0)
    names, symbols = tuple(f"t{i}" for i in range(n)), tuple(f"a{j}" for j in range(k))
    initial, final = (np.arange(n) == 0)[None, :], np.arange(n) % 7 == 0
    built = np.repeat(np.arange(n, dtype=np.int32)[:, None], k, axis=1)
    for column in rng.integers(0, k, (3, n)):
        built[np.arange(n), column] = rng.integers(0, n, n)
    yield f"task {tier}, as built", TaskAutomaton(names, symbols, "actions", built, initial, final)
    if float(tier) <= 1e6:
        dense = rng.integers(0, n, (n, k)).astype(np.int32)
        dense[:, :k // 2] = rng.integers(0, 3, (n, k // 2))
        yield f"task {tier}, dense", TaskAutomaton(names, symbols, "actions", dense, initial, final)


def measure_hoa(task, folder: Path) -> tuple[float, float, float]:
    """Wall and CPU seconds of ``export hoa`` for ``task``, and seconds to write its bytes."""
    from gisynth.files import write_atomic
    from gisynth.report.hoa import task_hoa

    seconds, cpu = _cpu_timed(lambda: write_atomic(folder / "t.hoa", task_hoa(task, ("q",), "bench")))
    raw = rewrite_seconds(folder / "t.hoa", folder / "raw")
    for leftover in folder.iterdir():
        leftover.unlink()
    return seconds, cpu, raw


def measure(name: str, game, folder: Path, baseline: bool) -> list[tuple[str, float, float, float, float | None]]:
    """(output, seconds, CPU seconds, seconds to write the same bytes, plain writer's seconds or None) for
    every output of one game, each written as the command writes it (chunks streamed through
    ``write_atomic``). The solve's row has the solve itself in the bytes column."""
    from rich.console import Console

    from gisynth.control.strategy_table import strategy_table
    from gisynth.files import write_atomic
    from gisynth.pipeline import builtin_spec_path, load_spec, solve
    from gisynth.report.controller import strategy_json, strategy_mealy, strategy_python
    from gisynth.report.game_json import game_json_chunks
    from gisynth.report.pgsolver import pgsolver_chunks
    from gisynth.report.solution import show_solution, solution_json_chunks
    from gisynth.solve.solution import Solution, initial_states
    from gisynth.solve.strategy import fastest_play

    spec = load_spec(builtin_spec_path())  # the report only takes the spec's name from it
    solve_s, region = _timed(lambda: solve(game))
    rows = initial_states(game, region)
    won = np.flatnonzero(rows.winning)
    play = fastest_play(game, region, int(rows.states[won[0]])) if len(won) else None
    solution = Solution(spec, game, region, rows, play)

    def report() -> None:  # a fresh Q0: nothing computed for one report is reused by the next
        fresh = Solution(spec, game, region, initial_states(game, region), play)
        write_atomic(folder / "report.json", solution_json_chunks(fresh))
        show_solution(Console(file=io.StringIO(), width=120), fresh)

    def strategy(render: Callable) -> Callable[[], None] | None:
        if name.startswith("random"):  # a controller alternates agent and environment, as a spec's game does
            return None
        return lambda: write_atomic(folder / "strategy", render(strategy_table(game, region), name))

    solve_s, solve_cpu = _cpu_timed(lambda: solve(game))  # again, timed as the outputs are
    results: list[tuple[str, float, float, float, float | None]] = [("solve (attractor)", solve_s, solve_cpu, solve_s, None)]
    for output, path, ours, plain in (
        ("export pgsolver", "g.pg", lambda: write_atomic(folder / "g.pg", pgsolver_chunks(game)),
         lambda: write_atomic(folder / "plain.pg", plain_pgsolver(game))),
        ("export json", "g.json", lambda: write_atomic(folder / "g.json", game_json_chunks(game, region, name)),
         lambda: write_atomic(folder / "plain.json", plain_game_json(game, region))),
        ("strategy json", "strategy", strategy(strategy_json), None),
        ("strategy python", "strategy", strategy(strategy_python), None),
        ("strategy mealy", "strategy", strategy(strategy_mealy), None),
        ("solve report", "report.json", report, lambda: write_atomic(folder / "plain.report.json", plain_report(solution))),
    ):
        if ours is None:
            continue
        seconds, cpu = _cpu_timed(ours)
        raw_s = rewrite_seconds(folder / path, folder / "raw")
        plain_s = _timed(plain)[0] if baseline and plain is not None else None
        results.append((output, seconds, cpu, raw_s, plain_s))
        for leftover in folder.iterdir():
            leftover.unlink()
    return results


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="1e6,1e7", help="comma-separated tiers among 1e5, 1e6, 1e7")
    parser.add_argument("--baseline", default="1e6", help="the tier at which the plain writers run too ('' for none)")
    args = parser.parse_args(argv)
    tiers = [t for t in args.sizes.split(",") if t]
    print(f"gisynth output benchmark: {os.cpu_count()} cores, Python {sys.version.split()[0]}")
    print(f"{'game':24} {'states':>11} {'transitions':>12} {'output':18} {'seconds':>8} {'CPU s':>7} {'bytes s':>8} "
          f"{'/ bytes':>7} {'plain s':>8} {'plain /':>7}")
    verdicts = []
    with tempfile.TemporaryDirectory() as tmp:
        for tier in tiers:
            for name, game in games(tier):
                for output, seconds, cpu, raw, plain in measure(name, game, Path(tmp), tier == args.baseline):
                    over = f"{seconds / raw:6.1f}x" if raw >= 0.01 else ""
                    ratio = f"{plain / seconds:6.1f}x" if plain and seconds >= 0.01 else ""
                    print(f"{name:24} {game.n_states:>11,} {game.n_transitions:>12,} {output:18} {seconds:8.2f} "
                          f"{cpu:7.2f} {raw:8.2f} {over:>7} {'' if plain is None else f'{plain:8.2f}':>8} {ratio:>7}", flush=True)
                    if tier == "1e7" and output != "solve (attractor)":
                        target = REPORT_TARGET_S if output == "solve report" else EXPORT_TARGET_S
                        verdicts.append(f"{name}, {output}: {seconds:.2f} s, target < {target:g} s: "
                                        f"{'met' if seconds < target else 'MISSED'}")
            for name, task in task_tables(tier):
                seconds, cpu, raw = measure_hoa(task, Path(tmp))
                cells = task.next.size
                print(f"{name:24} {task.n_states:>11,} {cells:>12,} {'export hoa':18} {seconds:8.2f} {cpu:7.2f} {raw:8.2f} "
                      f"{f'{seconds / raw:6.1f}x' if raw >= 0.01 else '':>7}", flush=True)
                if tier == "1e7":
                    verdicts.append(f"{name}, export hoa: {seconds:.2f} s, target < {EXPORT_TARGET_S:g} s: "
                                    f"{'met' if seconds < EXPORT_TARGET_S else 'MISSED'}")
            print(f"  peak RSS after {tier}: {_peak_mib():,.0f} MiB", flush=True)
    for line in verdicts:
        print(line)
    return 0 if all(v.endswith("met") for v in verdicts) else 1


if __name__ == "__main__":
    raise SystemExit(main())
