"""Peak memory of compile and solve against the arrays a solve must hold (issue 27, item 4).

Run: ``.venv/bin/python -m benchmarks.memory [--sizes 1e7,1e8] [--families grid,random] [--cli 1e7]``.

Each case runs in a fresh process that first imports everything and loads every kernel
(``phases.warm_up_kernels``); its resident size then is the baseline. The game is made as
``benchmarks.run`` and ``benchmarks.floor`` make it (``CASES``, ``_build``), then solved as
``gisynth solve`` does (``pipeline.solve`` with ``keep_reverse=False``; a spec family also finds
its initial states and a fastest play, what the report walks). Each phase's peak is its own
resident high-water mark minus the baseline, printed beside:

* ``required``: what the issue says a solve must hold: forward ids (4 bytes per edge),
  predecessor ids (4 per edge), one state byte and the ranks (4 per state);
* ``game``: what the compiled ``Game`` holds (every array field), ``resident`` what the process
  holds once it is built (the game and what the build left behind), and ``+ offsets``, required
  plus the two CSR offset arrays (4 bytes per state each), without which neither list is read.

``--cli`` runs ``gisynth solve --backend explicit`` end to end on the grid spec of those tiers
(written to a temporary YAML file) and gives its own peak minus that of the same command on a
tiny grid (imports, numba and its kernels).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path
from typing import Any

from benchmarks.run import CASES, E2E_GRID, MAX_STATES, _build, child_row


def required_bytes(n_states: int, n_transitions: int) -> int:
    """Forward ids, predecessor ids (int32 each), one state byte and int32 ranks."""
    return 8 * n_transitions + 5 * n_states


def held_bytes(game: Any) -> dict[str, int]:
    """The nbytes of every array the game holds (cached derived arrays included)."""
    import numpy as np

    from gisynth.game.packed import PackedStates

    held = {name: value.nbytes for name, value in vars(game).items() if isinstance(value, (np.ndarray, PackedStates))}
    for name, value in vars(game).items():
        if isinstance(value, tuple) and value and all(isinstance(v, np.ndarray) for v in value):
            held[name] = sum(v.nbytes for v in value)
    return held


def run_case(family: str, tier: str) -> dict[str, Any]:
    """One (family, size) in this process: peaks over the baseline, in MiB."""
    from benchmarks.phases import phase, rss_mib, warm_up_kernels
    from gisynth.pipeline import solve
    from gisynth.solve.solution import initial_states
    from gisynth.solve.strategy import fastest_play

    warm_up_kernels()
    baseline = rss_mib()
    peaks: dict[str, float] = {}
    with phase(peaks, "compile"):
        game, _ = _build(family, CASES[family][tier])
    resident = rss_mib() - baseline  # the game, and what the build left behind
    game_mib = sum(held_bytes(game).values()) / 2**20
    breakdown = {name: size / 2**20 for name, size in held_bytes(game).items()}
    with phase(peaks, "solve"):
        region = solve(game, keep_reverse=False)
    if family != "random":
        with phase(peaks, "play"):
            rows = initial_states(game, region)
            won = rows.states[rows.winning]
            if len(won):
                fastest_play(game, region, int(won[0]))
    n, m = game.n_states, game.n_transitions
    return {"family": family, "tier": tier, "states": n, "transitions": m, "baseline_mib": baseline,
            "required_mib": required_bytes(n, m) / 2**20, "offsets_mib": (game.indptr.nbytes + 4 * (n + 1)) / 2**20,
            "game_mib": game_mib, "resident_mib": resident, "breakdown": breakdown,
            **{f"{name}_mib": peak - baseline for name, peak in peaks.items()}, "load": os.getloadavg()[0]}


def run_cli(tier: str) -> dict[str, Any]:
    """``gisynth solve`` on the grid spec of ``tier``: its peak minus a tiny grid's, in MiB."""
    from benchmarks.phases import run_with_peak
    from gisynth.families import grid_spec, to_yaml

    peaks = {}
    with tempfile.TemporaryDirectory() as folder:
        for name, size in (("baseline", 3), ("run", E2E_GRID[tier])):
            path = Path(folder) / f"grid_{size}.yaml"
            path.write_text(to_yaml(grid_spec(size)))
            # The tiny grid loads numba and the kernels too, as the large one does.
            os.environ["GISYNTH_BACKEND"] = "numba" if name == "baseline" else "auto"
            output, status, peak = run_with_peak([sys.executable, "-m", "gisynth", "solve", str(path), "--backend",
                                                  "explicit", "--max-states", str(MAX_STATES)])
            if status != 0:
                raise RuntimeError(f"gisynth solve grid {size} exited {status}:\n{output}")
            peaks[name] = peak
            summary = output.splitlines()[0] if output else ""
    return {"tier": tier, "size": E2E_GRID[tier], "baseline_mib": peaks["baseline"], "absolute_mib": peaks["run"],
            "peak_mib": peaks["run"] - peaks["baseline"], "summary": summary, "load": os.getloadavg()[0]}


def _child(*arguments: str) -> dict[str, Any]:
    return child_row([sys.executable, "-m", "benchmarks.memory", *arguments], " ".join(arguments))


def print_rows(rows: list[dict[str, Any]]) -> None:
    """MiB over the post-import baseline, and the solve's peak over the required arrays."""
    print(f"{'family':7} {'size':>5} {'states':>11} {'transitions':>12} {'required':>9} {'+offsets':>9} {'game':>8} "
          f"{'resident':>8} {'compile':>8} {'solve':>8} {'play':>8} {'solve/req':>9} {'solve/(req+off)':>15} {'load':>5}")
    for r in rows:
        play = f"{r['play_mib']:8.0f}" if "play_mib" in r else f"{'-':>8}"
        with_offsets = r["required_mib"] + r["offsets_mib"]
        print(f"{r['family']:7} {r['tier']:>5} {r['states']:>11,} {r['transitions']:>12,} {r['required_mib']:9.0f} "
              f"{with_offsets:9.0f} {r['game_mib']:8.0f} {r['resident_mib']:8.0f} {r['compile_mib']:8.0f} {r['solve_mib']:8.0f} {play} "
              f"{r['solve_mib'] / r['required_mib']:8.2f}x {r['solve_mib'] / with_offsets:14.2f}x {r['load']:5.1f}")
        print("        game holds: " + ", ".join(f"{k} {v:.0f}" for k, v in r["breakdown"].items()))
    print("(MiB over the process's resident size after imports and kernels; peaks are VmHWM per phase)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="1e7", help="comma-separated tiers from 1e4 ... 1e8")
    parser.add_argument("--families", default="grid,random", help="comma-separated, from grid, rooms, random ('none': skip)")
    parser.add_argument("--cli", default="", help="tiers of gisynth solve end to end on the grid spec (1e7, 1e8)")
    parser.add_argument("--case", help=argparse.SUPPRESS)
    parser.add_argument("--cli-case", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.case:
        print(json.dumps(run_case(*args.case.split(":"))))
        return
    if args.cli_case:
        print(json.dumps(run_cli(args.cli_case)))
        return
    print(f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at the start")
    families = [] if args.families == "none" else args.families.split(",")
    rows = [_child("--case", f"{family}:{tier}") for tier in args.sizes.split(",") for family in families
            if tier in CASES[family]]
    if rows:
        print_rows(rows)
    for tier in [t for t in args.cli.split(",") if t]:
        row = _child("--cli-case", tier)
        print(f"gisynth solve grid {row['size']} ({tier}): peak {row['peak_mib']:.0f} MiB over a tiny grid's "
              f"{row['baseline_mib']:.0f} MiB ({row['absolute_mib']:.0f} in all); {row['summary']} (load {row['load']:.1f})")


if __name__ == "__main__":
    main()
