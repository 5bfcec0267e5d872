"""Issue 28's family: an agent among k moving obstacles on an N x N grid, as parametric players.

Stage: (N, k) -> spec data. The agent (r, c) starts in the top left corner and must reach the
bottom right one; the k obstacles are one environment player (their cells ``o1r, o1c``, ...)
whose every move moves each obstacle one cell or keeps it (5^k moves, all keeping it being the
silent one); no obstacle enters the goal or another obstacle's cell (``where``) or the agent's
cell, and the agent never enters an obstacle's cell (``blocked_when``); the agent moves first.
Both backends read it; the explicit one while its player tables fit (5^k moves x N^(2k) cells).
"""

from __future__ import annotations

from itertools import product
from typing import Any

from gisynth.families.text import Flow

STEPS = {"N": ("r", "-"), "S": ("r", "+"), "E": ("c", "+"), "W": ("c", "-")}
CORNERS = ("bottom left", "top right", "centre", "bottom centre")


def _guard(var: str, sign: str) -> str:
    return f"{var} > 0" if sign == "-" else f"{var} < N - 1"


def _starts(size: int, k: int) -> list[tuple[int, int]]:
    cells = [(size - 1, 0), (0, size - 1), (size // 2, size // 2), (size - 1, size // 2)]
    if k > len(cells) or size < 3:
        raise ValueError(f"the family has N >= 3 and at most {len(cells)} obstacles (got N={size}, k={k})")
    return cells[:k]


def obstacle_spec(size: int, k: int) -> dict[str, Any]:
    """Spec data of the (N, k) instance (module docstring).

    >>> spec = obstacle_spec(8, 2)
    >>> len(spec["environment"]["moves"]), spec["environment"]["silent"]
    (24, 'stay')
    """
    obstacles = [f"o{i + 1}" for i in range(k)]
    moves: dict[str, Flow] = {}
    for choice in product(["stay", *STEPS], repeat=k):
        if all(step == "stay" for step in choice):
            continue
        guards, updates = [], {}
        for o, step in zip(obstacles, choice):
            if step != "stay":
                axis, sign = STEPS[step]
                guards.append(_guard(o + axis, sign))
                updates[o + axis] = f"{o + axis} {sign} 1"
        name = "_".join(f"{o}{step}" for o, step in zip(obstacles, choice) if step != "stay")
        moves[name] = Flow({"when": " and ".join(guards), "then": Flow(updates)})
    apart = [f"not ({a}r == {b}r and {a}c == {b}c)" for i, a in enumerate(obstacles) for b in obstacles[i + 1:]]
    off_goal = [f"not ({o}r == N - 1 and {o}c == N - 1)" for o in obstacles]
    return {
        "name": f"obstacles-{size}x{size}-k{k}",
        "description": f"An agent reaches the far corner of a {size} x {size} grid among {k} moving obstacles.",
        "constants": {"N": size},
        "agent": {
            "vars": Flow({"r": "0..N-1", "c": "0..N-1"}),
            "initial": Flow({"r": 0, "c": 0}),
            "moves": {step: Flow({"when": _guard(axis, sign), "then": Flow({axis: f"{axis} {sign} 1"})})
                      for step, (axis, sign) in STEPS.items()},
            "blocked_when": " or ".join(f"(r == {o}r and c == {o}c)" for o in obstacles),
        },
        "environment": {
            "vars": Flow({f"{o}{axis}": "0..N-1" for o in obstacles for axis in "rc"}),
            "where": " and ".join(off_goal + apart),
            "initial": Flow({f"{o}{axis}": v for o, cell in zip(obstacles, _starts(size, k)) for axis, v in zip("rc", cell)}),
            "moves": moves,
            "silent": "stay",
            "blocked_when": " or ".join(f"({o}r == r and {o}c == c)" for o in obstacles),
        },
        "task": {"reach": "r == N - 1 and c == N - 1"},
    }
