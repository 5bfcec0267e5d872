"""Benchmark: ``solve --explain`` and ``--repairs`` against the solve they explain.

Run: ``.venv/bin/python benchmarks/explain.py [--spec FILE ...]``. For each spec (default: the
door game and the 40x40 TuLiP gridworld, ~10^7 transitions), it times in CPU seconds (user+sys
of the process) the solve (``pipeline.solve_spec``), the spoiling plays of every lost initial
state (``explain.spoiling.explain``: the counter-strategy and both players' moves as arrays,
then every play walked in one kernel, each cause line from array lookups), and 3 repairs of the
first lost state (``explain.repairs``) against one re-solve, and prints the load beside them. The issue's goals, printed beside
the figures, never asserted: explaining all lost starts within 2x the solve, 3 repairs within
20 re-solves.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

from gisynth import pipeline
from gisynth.automata.model import build_model
from gisynth.explain.repair_kinds import Resolver
from gisynth.explain.repairs import repairs
from gisynth.explain.spoiling import explain
from gisynth.spec.load import load_spec

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_SPECS = [pipeline.builtin_spec_path(), ROOT / "specs" / "gallery" / "tulip_gridworld_40.yaml"]


def cpu() -> float:
    """CPU seconds (user + sys) of this process so far: the machine is shared."""
    return time.process_time()


def measure(spec: Path) -> None:
    model = build_model(load_spec(spec))
    began = cpu()
    solution = pipeline.solve_spec(model)
    solve_s = cpu() - began
    game = solution.game
    lost = [int(q) for q in game.initial[~solution.region.winning[game.initial]]]
    began = cpu()
    plays = explain(solution)
    explain_s = cpu() - began
    longest = max((p.length for _, p in plays if p is not None), default=0)
    print(f"{spec.name}: {game.n_transitions:,} transitions, {len(lost):,} lost of {len(game.initial):,} starts"
          f" (load {os.getloadavg()[0]:.1f})")
    print(f"  solve {solve_s:.2f} CPU s; explain all {len(plays):,} lost starts {explain_s:.2f} CPU s"
          f" (longest play {longest} turns) = {explain_s / solve_s:.2f}x the solve; goal <= 2x")
    if not lost:
        return
    resolver = Resolver(solution)
    began = cpu()
    for _ in range(3):
        resolver.wins(lost[0], frozenset())
    one_s = (cpu() - began) / 3
    resolver.solves = 0
    began = cpu()
    found = repairs(solution, lost[0], 3, resolver)
    repairs_s = cpu() - began
    print(f"  3 repairs of {game.label(lost[0])}: {len(found)} found, {resolver.solves} re-solves, {repairs_s:.2f} CPU s"
          f" = {repairs_s / max(one_s, 1e-9):.1f} re-solves' worth (one re-solve {one_s:.3f} CPU s; goal <= 20)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", type=Path, action="append", help="a spec to measure (repeatable)")
    args = parser.parse_args()
    for spec in args.spec or DEFAULT_SPECS:
        measure(spec)


if __name__ == "__main__":
    main()
