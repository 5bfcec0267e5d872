"""Benchmark: ``solve --explain`` and ``--repairs`` against the solve they explain.

Run: ``.venv/bin/python benchmarks/explain.py [--spec FILE ...] [--max-starts N]``. For each spec
(default: the door game and the 40x40 TuLiP gridworld, ~10^7 transitions), it times the solve
(``pipeline.solve_spec``), the spoiling plays of every lost initial state (``explain.spoiling``;
with ``--max-starts`` only the first N, and the time for all extrapolated), and 3 repairs of the
first lost state (``explain.repairs``) against one re-solve. The issue's goals, printed beside
the figures, never asserted: explaining all lost starts within 2x the solve, 3 repairs within
20 re-solves.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from gisynth import pipeline
from gisynth.automata.model import build_model
from gisynth.explain.repairs import Resolver, repairs
from gisynth.explain.spoiling import spoiler, spoiling_play

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_SPECS = [pipeline.builtin_spec_path(), ROOT / "specs" / "gallery" / "tulip_gridworld_40.yaml"]


def measure(spec: Path, max_starts: int | None) -> None:
    model = build_model(pipeline.load_spec(spec))
    began = time.perf_counter()
    solution = pipeline.solve_spec(model)
    solve_s = time.perf_counter() - began
    game = solution.game
    lost = [int(q) for q in game.initial[~solution.region.winning[game.initial]]]
    began = time.perf_counter()
    shared = spoiler(solution)
    chosen = lost if max_starts is None else lost[:max_starts]
    for q in chosen:
        spoiling_play(solution, q, shared)
    explain_s = time.perf_counter() - began
    all_s = explain_s * len(lost) / max(len(chosen), 1)
    print(f"{spec.name}: {game.n_transitions:,} transitions, {len(lost):,} lost of {len(game.initial):,} starts")
    print(f"  solve {solve_s:.2f} s; explain {len(chosen):,} starts {explain_s:.2f} s"
          f" (all {len(lost):,}: {all_s:.2f} s, {all_s / solve_s:.2f}x the solve; goal <= 2x)")
    if not lost:
        return
    resolver = Resolver(solution)
    began = time.perf_counter()
    resolver.wins(lost[0], frozenset())
    one_s = time.perf_counter() - began
    resolver.solves = 0
    began = time.perf_counter()
    found = repairs(solution, lost[0], 3, resolver)
    repairs_s = time.perf_counter() - began
    print(f"  3 repairs of {game.label(lost[0])}: {len(found)} found, {resolver.solves} re-solves, {repairs_s:.2f} s"
          f" = {repairs_s / one_s:.1f} re-solves' worth (one re-solve {one_s:.3f} s; goal <= 20)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", type=Path, action="append", help="a spec to measure (repeatable)")
    parser.add_argument("--max-starts", type=int, default=None, help="explain only the first N lost starts")
    args = parser.parse_args()
    for spec in args.spec or DEFAULT_SPECS:
        measure(spec, args.max_starts)


if __name__ == "__main__":
    main()
