"""Benchmark: repeated-game learning sessions on the door game (issue 4, "Speed").

Run: ``.venv/bin/python benchmarks/learning.py [--games 300] [--seeds 10]``.

Prints, per agent, the compute time of a 300-game session on the door game (median over seeds),
the number of re-solves, and, as the baseline measured in the same run, what rebuilding the game
from the spec after every hypothesis change would cost instead of masking the precompiled G^(0).
Then a 300-game learning session on a door game of millions of transitions (the rooms family,
every room an initial state), with incremental re-solves against full re-solves after each
update, both measured.
"""

from __future__ import annotations

import argparse
import statistics
import time

import gisynth
from gisynth.families import rooms_spec, to_spec
from gisynth.learn.experiment import prepare
from gisynth.learn.hypothesis import build_hypothesis
from gisynth.learn.session import AGENTS, Session
from gisynth.pipeline import build_model, builtin_spec_path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--games", type=int, default=300)
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--rows", type=int, default=3, help="rooms of the large game")
    parser.add_argument("--cols", type=int, default=4)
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
    large(args.games, args.rows, args.cols)


def large(games: int, rows: int, cols: int) -> None:
    """A learning session on a large game: incremental against full re-solves."""
    data = rooms_spec(rows, cols, 1)
    data["agent"]["initial"] = "all"
    data["adversary"] = {"class": "sl", "k": 2}
    t0 = time.perf_counter()
    setup = prepare(to_spec(data))
    prepare_time = time.perf_counter() - t0
    print(f"\nrooms {rows}x{cols}, one closed door: true game {setup.true_game.n_transitions:,} transitions, "
          f"G^(0) {setup.hypothesis.game.n_transitions:,}; prepare {prepare_time:.2f} s")
    times = {}
    for incremental in (True, False):
        session = Session(setup.true_game, setup.true_region, setup.hypothesis, "learning", seed=0,
                          incremental=incremental)
        t0 = time.perf_counter()
        report = session.run(games)
        times[incremental] = time.perf_counter() - t0
        print(f"learning, {games} games, {'incremental' if incremental else 'full'} re-solves: "
              f"{times[incremental]:.2f} s ({report.turns} turns, {report.solves} solves, {report.wins} wins)")
    print(f"ratio full / incremental: {times[False] / times[True]:.2f}")


if __name__ == "__main__":
    main()
