"""Benchmark: the reply latency of ``gisynth control`` (issue 14, "Speed").

Run: ``.venv/bin/python -m benchmarks.control [--games 300] [--size 12] [--big-games 30]``.

Each game is a ``gisynth control`` process driven through its pipes by learn's side of a session
(``control.session_client``: learn's starts and optimal adversary on the true game), and every
request's round trip is timed: write the line, read the reply. The baseline, measured in the same
run, is the same session inside one process (``learn.session.Session``, what ``gisynth learn``
runs): its compute time per turn, the cost of the decisions without the protocol.

1. The door game (the built-in spec), ``--games`` games: median and 99th percentile latency per
   request type (target: 1 ms at the median).
2. A game of about 10^6 transitions: the grid family (``families.grid_spec(--size, 1)``, an
   N x N grid and one moving obstacle) with an SL-2 adversary class. The first reply pays for the
   first solve; the figure is the median over the replies from the first re-solve on (the first
   move after learning switched a move on, and every reply after it; target: 10 ms).

Prints figures, never asserts them; timings on a shared machine are upper bounds.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import gisynth
from gisynth.control.session_client import Send, pipe_sender, play_session
from gisynth.families import grid_spec, to_spec, to_yaml
from gisynth.learn.experiment import LearningSetup, prepare
from gisynth.learn.session import Session
from gisynth.pipeline import builtin_spec_path


def _timed(send: Send, log: list[tuple[str, float, dict[str, Any]]]) -> Send:
    def timed(request: dict[str, Any]) -> dict[str, Any]:
        t0 = time.perf_counter()
        reply = send(request)
        log.append((request["type"], time.perf_counter() - t0, reply))
        return reply

    return timed


def _drive(spec_path: Path, setup: LearningSetup, seed: int, games: int) -> tuple[list, float]:
    """Play ``games`` games against a controller process; the request log and its start-up time."""
    t0 = time.perf_counter()
    process = subprocess.Popen([sys.executable, "-m", "gisynth", "control", str(spec_path), "--seed", str(seed)],
                               stdin=subprocess.PIPE, stdout=subprocess.PIPE)
    log: list[tuple[str, float, dict[str, Any]]] = []
    send = _timed(pipe_sender(process.stdin, process.stdout), log)
    first = send({"type": "end"})  # answered once the controller has built G^(0)
    assert first["type"] == "ended", first
    startup = time.perf_counter() - t0
    log.clear()
    play_session(send, setup, seed, games)
    process.stdin.close()
    process.wait()
    return log, startup


def _baseline(setup: LearningSetup, seed: int, games: int) -> tuple[float, int]:
    """Seconds per turn of the same session in-process, and its turns."""
    session = Session(setup.true_game, setup.true_region, setup.hypothesis, "learning", seed=seed)
    t0 = time.perf_counter()
    report = session.run(games)
    return (time.perf_counter() - t0) / max(report.turns, 1), report.turns


def _ms(seconds: float) -> str:
    return f"{seconds * 1e3:8.3f}"


def _table(log: list, per_turn: float) -> None:
    print(f"{'request':<14}{'count':>7}{'median ms':>11}{'p99 ms':>9}{'ratio to in-process turn':>26}")
    kinds = sorted({kind for kind, _, _ in log})
    for kind in [*kinds, "all"]:
        times = sorted(t for k, t, _ in log if kind in (k, "all"))
        median, p99 = statistics.median(times), times[min(len(times) - 1, int(0.99 * len(times)))]
        print(f"{kind:<14}{len(times):>7}{_ms(median):>11}{_ms(p99):>9}{median / per_turn:>26.1f}")


def door(games: int, seed: int) -> None:
    path = builtin_spec_path()
    setup = prepare(gisynth.load_spec(path))
    per_turn, turns = _baseline(setup, seed, games)
    log, startup = _drive(path, setup, seed, games)
    print(f"door game: G^(0) {setup.hypothesis.game.n_transitions:,} transitions, {games} games, {len(log)} requests; "
          f"controller start-up {startup:.2f} s")
    print(f"baseline: in-process session {per_turn * 1e3:.3f} ms per turn ({turns} turns)")
    _table(log, per_turn)


def big(size: int, games: int, seed: int) -> None:
    data = grid_spec(size, 1)
    data["adversary"] = {"class": "sl", "k": 2}
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / f"grid-{size}.yaml"
        path.write_text(to_yaml(data), encoding="utf-8")
        setup = prepare(to_spec(data))
        per_turn, turns = _baseline(setup, seed, games)
        log, startup = _drive(path, setup, seed, games)
    print(f"\ngrid {size}x{size}, one obstacle, SL-2: G^(0) {setup.hypothesis.game.n_transitions:,} transitions, "
          f"{games} games, {len(log)} requests; controller start-up {startup:.2f} s; first reply (first solve) "
          f"{log[0][1] * 1e3:.1f} ms")
    print(f"baseline: in-process session {per_turn * 1e3:.3f} ms per turn ({turns} turns)")
    learned = next((i for i, (kind, _, reply) in enumerate(log) if reply.get("switched_on")), None)
    resolve = next((i for i in range(learned + 1, len(log)) if log[i][0] == "move"), None) if learned is not None else None
    if resolve is None:
        print("no re-solve happened: nothing was learned in these games")
        return
    print(f"from the first re-solve on (request {resolve + 1} of {len(log)}):")
    _table(log[resolve:], per_turn)
    after = [t for kind, t, _ in log[resolve:]]
    print(f"slowest reply after the first re-solve: {max(after) * 1e3:.1f} ms")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--games", type=int, default=300, help="games on the door game")
    parser.add_argument("--size", type=int, default=12, help="side of the big grid (12: 1.2 x 10^6 transitions)")
    parser.add_argument("--big-games", type=int, default=30, help="games on the big grid")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    door(args.games, args.seed)
    big(args.size, args.big_games, args.seed)


if __name__ == "__main__":
    main()
