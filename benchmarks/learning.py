"""Benchmark: repeated-game learning sessions on the door game (issue 4, "Speed").

Run: ``.venv/bin/python benchmarks/learning.py [--games 300] [--seeds 10]``.

Prints, per agent, the compute time of a 300-game session (median over seeds), the number of
re-solves, and, as the baseline measured in the same run, what rebuilding the game from the spec
after every hypothesis change would cost instead of masking the precompiled G^(0).
"""

from __future__ import annotations

import argparse
import statistics
import time

import gisynth
from gisynth.learn.experiment import prepare
from gisynth.learn.hypothesis import build_hypothesis
from gisynth.learn.session import AGENTS, Session
from gisynth.pipeline import build_model, builtin_spec_path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--games", type=int, default=300)
    parser.add_argument("--seeds", type=int, default=10)
    args = parser.parse_args()
    spec = gisynth.load_spec(builtin_spec_path())
    t0 = time.perf_counter()
    setup = prepare(spec)
    prepare_time = time.perf_counter() - t0
    t0 = time.perf_counter()
    rebuilds = 20
    for _ in range(rebuilds):
        build_hypothesis(build_model(spec))
    rebuild_time = (time.perf_counter() - t0) / rebuilds
    print(f"door game: true game {setup.true_game.n_states} states / {setup.true_game.n_transitions} transitions; "
          f"G^(0) {setup.hypothesis.game.n_states} / {setup.hypothesis.game.n_transitions}; "
          f"prepare (both compiled once) {prepare_time * 1e3:.1f} ms")
    print(f"{'agent':<16}{'session s (median)':>20}{'re-solves':>11}{'rebuild baseline s':>20}{'ratio':>8}")
    total = 0.0
    for agent in AGENTS:
        times, solves = [], []
        for seed in range(args.seeds):
            session = Session(setup.true_game, setup.true_region, setup.hypothesis, agent, seed=seed)
            t0 = time.perf_counter()
            report = session.run(args.games)
            times.append(time.perf_counter() - t0)
            solves.append(report.solves)
        session_time = statistics.median(times)
        total += session_time
        baseline = session_time + statistics.median(solves) * rebuild_time
        print(f"{agent:<16}{session_time:>20.3f}{statistics.median(solves):>11g}{baseline:>20.3f}"
              f"{baseline / session_time:>8.2f}")
    print(f"all three agents, {args.games} games each: {total:.3f} s of compute")


if __name__ == "__main__":
    main()
