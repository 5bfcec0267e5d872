"""PGSolver text <-> gisynth games for the cross-checks: read a parity game (oink's test games,
random games) into a ``Game`` with a parity ``Acceptance``, and read oink's solutions."""

from __future__ import annotations

import os
import re
import subprocess
from dataclasses import replace
from pathlib import Path

import numpy as np

from gisynth.automata.acceptance import Acceptance
from gisynth.game.build import game_from_edges
from gisynth.game.compiled import AGENT, ENVIRONMENT, Game
from gisynth.game.packed import PackedStates

NODE = re.compile(r"^\s*(\d+)\s+(\d+)\s+([01])\s+([\d,]+)(?:\s+\"[^\"]*\")?\s*;\s*$")


def game_of_pgsolver(text: str) -> tuple[Game, Acceptance]:
    """Node v becomes state v with task state v; owner 0 (Even) is the agent."""
    rows = {}
    for line in text.splitlines()[1:]:
        if line.strip():
            match = NODE.match(line)
            assert match, line
            v, p, owner, succ = match.groups()
            rows[int(v)] = (int(p), int(owner), [int(s) for s in succ.split(",")])
    n = max(rows) + 1
    turn = [AGENT if rows[v][1] == 0 else ENVIRONMENT for v in range(n)]
    edges = [(v, s) for v in range(n) for s in rows[v][2]]
    game = game_from_edges(turn, edges, [False] * n)
    components = game.components.astype(np.int64)  # room for a column of state ids
    components[:, 3] = np.arange(n)
    game = replace(game, components=PackedStates.of(components), task_states=tuple(map(str, range(n))))
    priority = np.array([rows[v][0] for v in range(n)], dtype=np.int32)
    return game, Acceptance("parity", np.zeros(n, dtype=bool), priority)


def oink() -> Path | None:
    """oink's binary from the OINK environment variable, if it names an executable."""
    path = os.environ.get("OINK")
    return Path(path) if path and os.access(path, os.X_OK) else None


def oink_even_region(binary: Path, text: str, folder: Path, solver: str = "--zlk") -> set[int]:
    """The nodes Even wins, by oink on the PGSolver ``text``."""
    game, solution = folder / "game.pg", folder / "game.sol"
    game.write_text(text)
    subprocess.run([str(binary), solver, str(game), "-o", str(solution)], check=True, capture_output=True)
    even = set()
    for line in solution.read_text().splitlines()[1:]:
        parts = line.rstrip(";").split()
        if len(parts) >= 2 and parts[1] == "0":
            even.add(int(parts[0]))
    return even
