"""Issue 28's family: an agent among k moving obstacles on an N x N grid, as parametric players.

Stage: (N, k) -> spec data. The agent (r, c) starts in the top left corner and must reach the
bottom right one; the k obstacles are ``count: k`` copies of one environment player (their cells
``o1_row, o1_col``, ...), each moving one cell or staying in every environment turn, all at once
(docs/spec.md "Several environment players"); no obstacle enters the goal (its ``where``),
another obstacle's cell (the environment's ``where``) or the agent's cell (its ``blocked_when``),
and the agent never enters an obstacle's cell; the agent moves first. Both backends read it; the
explicit one while the product's tables fit (5^k joint moves x N^(2k) cells).
"""

from __future__ import annotations

from typing import Any

from gisynth.families.text import Flow

STEPS = {"N": ("r", "-"), "S": ("r", "+"), "E": ("c", "+"), "W": ("c", "-")}
CORNERS = ("bottom left", "top right", "centre", "bottom centre")


def _guard(var: str, sign: str) -> str:
    return f"{var} > 0" if sign == "-" else f"{var} < N - 1"


def starts(size: int, k: int) -> list[tuple[int, int]]:
    cells = [(size - 1, 0), (0, size - 1), (size // 2, size // 2), (size - 1, size // 2)]
    if k > len(cells) or size < 3:
        raise ValueError(f"the family has N >= 3 and at most {len(cells)} obstacles (got N={size}, k={k})")
    return cells[:k]


def obstacle_spec(size: int, k: int) -> dict[str, Any]:
    """Spec data of the (N, k) instance (module docstring).

    >>> spec = obstacle_spec(8, 2)
    >>> spec["environment"]["players"][0]["count"], spec["environment"]["players"][0]["silent"]
    (2, 'stay')
    """
    obstacles = [f"o{i + 1}" for i in range(k)]
    apart = [f"not ({a}_row == {b}_row and {a}_col == {b}_col)" for i, a in enumerate(obstacles) for b in obstacles[i + 1:]]
    axes = {"r": "row", "c": "col"}
    environment: dict[str, Any] = {"players": [{
        "name": "o", "count": k,
        "vars": Flow({"row": "0..N-1", "col": "0..N-1"}),
        "where": "not (row == N - 1 and col == N - 1)",
        "initial": [Flow({"row": r, "col": c}) for r, c in starts(size, k)],
        "moves": {step: Flow({"when": _guard(axes[axis], sign), "then": Flow({axes[axis]: f"{axes[axis]} {sign} 1"})})
                  for step, (axis, sign) in STEPS.items()},
        "silent": "stay",
        "blocked_when": "row == r and col == c",
    }]}
    if apart:
        environment["where"] = " and ".join(apart)
    return {
        "name": f"obstacles-{size}x{size}-k{k}",
        "description": f"An agent reaches the far corner of a {size} x {size} grid among {k} moving obstacles.",
        "constants": {"N": size},
        "agent": {
            "vars": Flow({"r": "0..N-1", "c": "0..N-1"}),
            "initial": Flow({"r": 0, "c": 0}),
            "moves": {step: Flow({"when": _guard(axis, sign), "then": Flow({axis: f"{axis} {sign} 1"})})
                      for step, (axis, sign) in STEPS.items()},
            "blocked_when": " or ".join(f"(r == {o}_row and c == {o}_col)" for o in obstacles),
        },
        "environment": environment,
        "task": {"reach": "r == N - 1 and c == N - 1"},
    }
