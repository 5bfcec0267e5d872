"""The grid world of ``families.grid`` (one obstacle, reach) written as parametric players.

Stage: parameters -> spec data. The same game as ``grid_spec(size)``, state for state: the
agent (r, c) starts in the top left corner and must reach the top right or bottom left corner;
the obstacle (i, j) starts in the bottom right corner, moves one cell or stays, never onto a goal
corner; neither enters the other's cell. Its spec is a dozen lines at every N, where the listed
form grows with N^2, which is what the benchmark compares.
"""

from __future__ import annotations

from typing import Any

from gisynth.families.text import Flow


def _moves(row: str, col: str, prefix: str) -> dict[str, Flow]:
    return {
        f"{prefix}N": Flow({"when": f"{row} > 0", "then": Flow({row: f"{row} - 1"})}),
        f"{prefix}S": Flow({"when": f"{row} < N - 1", "then": Flow({row: f"{row} + 1"})}),
        f"{prefix}E": Flow({"when": f"{col} < N - 1", "then": Flow({col: f"{col} + 1"})}),
        f"{prefix}W": Flow({"when": f"{col} > 0", "then": Flow({col: f"{col} - 1"})}),
    }


def parametric_grid_spec(size: int) -> dict[str, Any]:
    """Spec data of the N x N grid world with one obstacle, as parametric players.

    >>> spec = parametric_grid_spec(2)
    >>> spec["task"]["reach"]
    '(r == 0 and c == N - 1) or (r == N - 1 and c == 0)'
    """
    if size < 2:
        raise ValueError(f"need size >= 2 (got {size})")
    return {
        "name": f"parametric-grid-{size}x{size}-k1-reach",
        "constants": {"N": size},
        "agent": {
            "vars": Flow({"r": "0..N-1", "c": "0..N-1"}),
            "initial": Flow({"r": 0, "c": 0}),
            "moves": _moves("r", "c", ""),
            "blocked_when": "r == i and c == j",
        },
        "environment": {
            "vars": Flow({"i": "0..N-1", "j": "0..N-1"}),
            "where": "not (i == 0 and j == N - 1) and not (i == N - 1 and j == 0)",
            "initial": Flow({"i": size - 1, "j": size - 1}),
            "moves": _moves("i", "j", "o1"),
            "blocked_when": "i == r and j == c",
            "silent": "epsilon",
        },
        "task": {"reach": "(r == 0 and c == N - 1) or (r == N - 1 and c == 0)"},
    }
