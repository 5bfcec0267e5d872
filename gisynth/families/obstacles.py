"""Issue 28's family: an agent among k moving obstacles on an N x N grid, as parametric players.

Stage: (N, k, task) -> spec data. The agent (r, c) starts in the top left corner; the k obstacles
are ``count: k`` copies of one environment player (their cells ``o1_row, o1_col``, ...), each
moving one cell or staying in every environment turn, all at once (docs/spec.md "Several
environment players"); no obstacle enters the bottom right corner (its ``where``), another
obstacle's cell (the environment's ``where``) or the agent's cell (its ``blocked_when``), and the
agent never enters an obstacle's cell; the agent moves first. The task (``TASKS``):

- ``reach``: reach the bottom right corner (the agent must move every turn);
- ``patrol``: visit both corners of the diagonal infinitely often, the agent free to stay; an
  obstacle that parks on the start corner wins for the environment;
- ``gr1``: the same patrol under the assumption that each obstacle returns to its start cell
  (its dock) infinitely often, so it cannot park for ever (GR(1), docs/symbolic.md).

Both backends read it; the explicit one while the product's tables fit (5^k joint moves x N^(2k)
cells).
"""

from __future__ import annotations

from typing import Any

from gisynth.families.text import Flow

STEPS = {"N": ("r", "-"), "S": ("r", "+"), "E": ("c", "+"), "W": ("c", "-")}
TASKS = ("reach", "patrol", "gr1")


def _guard(var: str, sign: str) -> str:
    return f"{var} > 0" if sign == "-" else f"{var} < N - 1"


def starts(size: int, k: int) -> list[tuple[int, int]]:
    """The obstacles' start cells (their docks under ``gr1``): the other corners, the centre, the bottom centre."""
    cells = [(size - 1, 0), (0, size - 1), (size // 2, size // 2), (size - 1, size // 2)]
    if k > len(cells) or size < 3:
        raise ValueError(f"the family has N >= 3 and at most {len(cells)} obstacles (got N={size}, k={k})")
    return cells[:k]


def first_cells(size: int, k: int, task: str = "reach") -> list[tuple[int, int]]:
    """The agent's cells after its first move (it moves first, from the top left corner): the
    initial condition of the peers' GR(1) form, whose step is the environment's move then the agent's."""
    cells = [(1, 0), (0, 1)] + ([(0, 0)] if task != "reach" else [])
    return [cell for cell in cells if cell not in starts(size, k)]


def _task(task: str, obstacles: list[str], docks: list[tuple[int, int]]) -> dict[str, Any]:
    goal = "r == N - 1 and c == N - 1"
    if task == "reach":
        return {"reach": goal}
    if task not in TASKS:
        raise ValueError(f"the family's tasks are {', '.join(TASKS)} (got {task!r})")
    patrol: dict[str, Any] = {"patrol": ["r == 0 and c == 0", goal]}
    if task == "gr1":
        patrol["assume"] = [f"{o}_row == {r} and {o}_col == {c}" for o, (r, c) in zip(obstacles, docks)]
    return patrol


def obstacle_spec(size: int, k: int, task: str = "reach") -> dict[str, Any]:
    """Spec data of the (N, k) instance with one of ``TASKS`` (module docstring).

    >>> spec = obstacle_spec(8, 2, "gr1")
    >>> spec["environment"]["players"][0]["count"], spec["task"]["assume"][1]
    (2, 'o2_row == 0 and o2_col == 7')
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
    agent: dict[str, Any] = {
        "vars": Flow({"r": "0..N-1", "c": "0..N-1"}),
        "initial": Flow({"r": 0, "c": 0}),
        "moves": {step: Flow({"when": _guard(axis, sign), "then": Flow({axis: f"{axis} {sign} 1"})})
                  for step, (axis, sign) in STEPS.items()},
        "blocked_when": " or ".join(f"(r == {o}_row and c == {o}_col)" for o in obstacles),
    }
    if task != "reach":   # waiting beside a corner until it is free: the agent has no silent move, so a move that keeps both
        agent["moves"]["stay"] = Flow({"then": Flow({"r": "r"})})
    return {
        "name": f"obstacles-{size}x{size}-k{k}-{task}",
        "description": f"An agent on a {size} x {size} grid among {k} moving obstacles: task {task} (gisynth.families.obstacles).",
        "constants": {"N": size},
        "agent": agent,
        "environment": environment,
        "task": _task(task, obstacles, starts(size, k)),
    }
