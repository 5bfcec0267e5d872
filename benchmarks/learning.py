"""Benchmark: repeated-game learning sessions on the door game (issue 4, "Speed").

Run: ``.venv/bin/python benchmarks/learning.py [--games 300] [--seeds 10]``.

Prints, per agent, the compute time of a 300-game session on the door game (median over seeds),
the number of re-solves, and, as the baseline measured in the same run, what rebuilding the game
from the spec after every hypothesis change would cost instead of masking the precompiled G^(0).
Then a 300-game learning session on a door game of millions of transitions (the rooms family,
every room an initial state), with incremental re-solves against full re-solves after each
update, both measured. Last, an SL-3 adversary over 8 actions on a game of about 10^6
transitions (``--guard-size``): a guard making king moves on a grid, never the same move three
times running, learned by a session whose re-solves are incremental, against rebuilding G^(i)
after every update and against full re-solves, both measured in the same run.
"""

from __future__ import annotations

import argparse
import statistics
import time

import gisynth
from gisynth.automata.model import build_model
from gisynth.families import rooms_spec, to_spec
from gisynth.learn.experiment import prepare
from gisynth.learn.hypothesis import build_hypothesis
from gisynth.learn.outcomes import AGENTS
from gisynth.learn.session import Session
from gisynth.pipeline import builtin_spec_path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--games", type=int, default=300)
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--rows", type=int, default=3, help="rooms of the large game")
    parser.add_argument("--cols", type=int, default=4)
    parser.add_argument("--guard-size", type=int, default=6, help="grid side of the SL-3 guard game")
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
    sl3_guard(args.games, args.guard_size)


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


KING = {"N": (-1, 0), "NE": (-1, 1), "E": (0, 1), "SE": (1, 1), "S": (1, 0), "SW": (1, -1), "W": (0, -1), "NW": (-1, -1)}


def guard_spec(size: int) -> dict:
    """An agent walking N/S/E/W on a size x size grid to one of two corners; a guard on the grid
    makes king moves (8 actions), blocking its cell, and never makes one move three times
    running: an SL-3 rule over its actions, written as forbidden factors."""
    cells = [f"r{r}c{c}" for r in range(size) for c in range(size)]
    agent_moves, guard_moves = [], []
    for r in range(size):
        for c in range(size):
            for name, (dr, dc) in KING.items():
                if 0 <= r + dr < size and 0 <= c + dc < size:
                    target = f"r{r + dr}c{c + dc}"
                    guard_moves.append({"from": f"r{r}c{c}", "action": f"g{name}", "to": target})
                    if len(name) == 1:
                        agent_moves.append({"from": f"r{r}c{c}", "action": name, "to": target, "uses": [target]})
    goals = [f"r0c{size - 1}", f"r{size - 1}c0"]
    guard_cells = [q for q in cells if q not in goals]
    return {
        "agent": {"states": cells, "initial": [cells[0]], "transitions": agent_moves},
        "environment": {"states": guard_cells, "initial": "all", "blocks": {q: [q] for q in guard_cells},
                        "transitions": [t for t in guard_moves if t["from"] in guard_cells and t["to"] in guard_cells]},
        "task": {"reach": goals},
        "adversary": {"class": "sl", "k": 3, "forbidden": [[f"g{n}"] * 3 for n in KING]},
    }


def sl3_guard(games: int, size: int) -> None:
    """The SL-3 session: incremental re-solves, against full re-solves and against rebuilding."""
    spec = to_spec(guard_spec(size))
    t0 = time.perf_counter()
    setup = prepare(spec)
    prepare_time = time.perf_counter() - t0
    h = setup.hypothesis
    print(f"\nSL-3 guard over 8 actions, {size}x{size} grid: true game {setup.true_game.n_transitions:,} transitions, "
          f"G^(0) {h.game.n_transitions:,} transitions, A2^(0) {h.environment.n_states:,} states; "
          f"prepare {prepare_time:.2f} s")
    t0 = time.perf_counter()
    prepare(spec)
    rebuild_time = time.perf_counter() - t0
    times, reports = {}, {}
    for incremental in (True, False):
        session = Session(setup.true_game, setup.true_region, h, "learning", seed=0, incremental=incremental)
        t0 = time.perf_counter()
        reports[incremental] = session.run(games)
        times[incremental] = time.perf_counter() - t0
        r = reports[incremental]
        print(f"learning, {games} games, {'incremental' if incremental else 'full'} re-solves: {times[incremental]:.2f} s "
              f"({r.turns} turns, {r.solves} solves, {r.wins} wins, identified at turn {r.identified_at_turn})")
    rebuilding = reports[True].solves * rebuild_time
    print(f"rebuilding G^(i) after each update instead: {reports[True].solves} x {rebuild_time:.2f} s = {rebuilding:.1f} s")
    print(f"ratio full / incremental: {times[False] / times[True]:.2f}; "
          f"ratio rebuilding / incremental: {(rebuilding + times[True]) / times[True]:.1f}")


if __name__ == "__main__":
    main()
