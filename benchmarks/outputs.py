"""Benchmark: every output path on games of 10^6 and 10^7 transitions, against per-row writers.

Run: ``.venv/bin/python -m benchmarks.outputs [--sizes 1e6,1e7] [--baseline 1e6]``.

For each size, two games: the grid family (``grid_spec``, names from a spec) and a random game
whose every state is initial (millions of starts, the worst case of the ``solve`` report). On
each: the solve (the attractor; not an output, the reference the report is measured beyond), then
each output written to a file in a temporary folder: ``export pgsolver``, ``export json`` and the
``solve`` report (Q0 with verdicts, the JSON report and the console table). At the ``--baseline``
size the same outputs are also written the plain way, one Python string per state or edge (the
writers gisynth had before, kept in the tests as references), and the ratio is printed. Targets
(issue 13): at 10^7 transitions each export under 10 s and the solve report under 2 s beyond the
solve. Peak RSS is the process's ``ru_maxrss`` after each size.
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


def _timed(work: Callable[[], object]) -> tuple[float, object]:
    start = time.perf_counter()
    value = work()
    return time.perf_counter() - start, value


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
    from gisynth.pipeline import compile_game

    yield f"grid {tier}", compile_game(to_spec(grid_spec(GRID[tier])), max_states=50_000_000)
    game = random_game(RANDOM[tier], seed=0)
    yield f"random {tier}, Q0 = Q", replace(game, initial=np.arange(game.n_states, dtype=np.int32))


def measure(name: str, game, folder: Path, baseline: bool) -> list[tuple[str, float, float | None]]:
    """(output, seconds, baseline seconds or None) for every output of one game."""
    from rich.console import Console

    from gisynth.pipeline import Solution, initial_states, solve
    from gisynth.report.files import write_atomic
    from gisynth.report.game_json import game_json
    from gisynth.report.pgsolver import pgsolver_text
    from gisynth.report.solution import show_solution, solution_json
    from gisynth.solve.strategy import fastest_play
    from gisynth.pipeline import builtin_spec_path, load_spec

    spec = load_spec(builtin_spec_path())  # the report only takes the spec's name from it
    solve_s, region = _timed(lambda: solve(game))
    rows = initial_states(game, region)
    won = np.flatnonzero(rows.winning)
    play = fastest_play(game, region, int(rows.states[won[0]])) if len(won) else None
    solution = Solution(spec, game, region, rows, play)

    def report() -> None:
        fresh = Solution(spec, game, region, initial_states(game, region), play)
        write_atomic(folder / "report.json", solution_json(fresh))
        show_solution(Console(file=io.StringIO(), width=120), fresh)

    results = [("solve (attractor)", solve_s, None)]
    for output, ours, plain in (
        ("export pgsolver", lambda: write_atomic(folder / "g.pg", pgsolver_text(game)),
         lambda: write_atomic(folder / "plain.pg", plain_pgsolver(game))),
        ("export json", lambda: write_atomic(folder / "g.json", game_json(game, region, name)),
         lambda: write_atomic(folder / "plain.json", plain_game_json(game, region))),
        ("solve report", report, lambda: write_atomic(folder / "plain.report.json", plain_report(solution))),
    ):
        seconds, _ = _timed(ours)
        plain_s = _timed(plain)[0] if baseline else None
        results.append((output, seconds, plain_s))
    return results


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="1e6,1e7", help="comma-separated tiers among 1e5, 1e6, 1e7")
    parser.add_argument("--baseline", default="1e6", help="the tier at which the plain writers run too ('' for none)")
    args = parser.parse_args(argv)
    tiers = [t for t in args.sizes.split(",") if t]
    print(f"gisynth output benchmark: {os.cpu_count()} cores, Python {sys.version.split()[0]}")
    print(f"{'game':24} {'states':>11} {'transitions':>12} {'output':18} {'seconds':>8} {'plain s':>8} {'ratio':>7}")
    verdicts = []
    with tempfile.TemporaryDirectory() as tmp:
        for tier in tiers:
            for name, game in games(tier):
                for output, seconds, plain in measure(name, game, Path(tmp), tier == args.baseline):
                    ratio = f"{plain / seconds:6.1f}x" if plain and plain >= 0.01 else ""
                    print(f"{name:24} {game.n_states:>11,} {game.n_transitions:>12,} {output:18} {seconds:8.2f} "
                          f"{'' if plain is None else f'{plain:8.2f}':>8} {ratio:>7}", flush=True)
                    if tier == "1e7" and output != "solve (attractor)":
                        target = REPORT_TARGET_S if output == "solve report" else EXPORT_TARGET_S
                        verdicts.append(f"{name}, {output}: {seconds:.2f} s, target < {target:g} s: "
                                        f"{'met' if seconds < target else 'MISSED'}")
            print(f"  peak RSS after {tier}: {_peak_mib():,.0f} MiB", flush=True)
    for line in verdicts:
        print(line)
    return 0 if all(v.endswith("met") for v in verdicts) else 1


if __name__ == "__main__":
    raise SystemExit(main())
