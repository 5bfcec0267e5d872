"""A grid world: the agent walks an N x N grid to reach (or visit) cells; k obstacles move.

Stage: parameters -> spec data. Cells are named ``r{row}c{col}``. The agent starts in the top left corner and moves N/S/E/W into a
neighbouring cell and the move uses that cell; each environment state is a placement of the k
obstacles on distinct cells, blocking them, and one environment move shifts one obstacle by one
cell (``o1N`` moves obstacle 1 north) or passes (``epsilon``). Obstacles keep off the goal cells
(else one would park on a goal and win trivially). Through the interaction an obstacle blocks
the agent's moves into its cell and the agent blocks obstacles from entering its own cell. The
game has about 2 N^2 (N^2 choose k) (task states) states, so N and k set its size.
"""

from __future__ import annotations

from itertools import combinations
from typing import Any

from gisynth.families.text import Flow, FlowList

_STEPS = {"N": (-1, 0), "S": (1, 0), "E": (0, 1), "W": (0, -1)}


def cell(row: int, col: int) -> str:
    """The name of a grid cell.

    >>> cell(2, 0)
    'r2c0'
    """
    return f"r{row}c{col}"


def _neighbours(size: int, row: int, col: int) -> list[tuple[str, int, int]]:
    out = []
    for name, (dr, dc) in _STEPS.items():
        r, c = row + dr, col + dc
        if 0 <= r < size and 0 <= c < size:
            out.append((name, r, c))
    return out


def grid_spec(size: int, obstacles: int = 1, task: str = "reach") -> dict[str, Any]:
    """Spec data of the N x N grid world with ``obstacles`` moving obstacles.

    Parameters
    ----------
    size:
        N, the side of the grid (at least 2).
    obstacles:
        k, the number of obstacles the environment moves (at least 1, fewer than N^2 - 1).
    task:
        ``reach`` one of the corners next to the agent's start (0, 0) along an edge of the grid
        (top right or bottom left: one obstacle cannot guard both), or ``visit`` all four
        corners in any order.

    >>> spec = grid_spec(2)
    >>> spec["agent"]["initial"], spec["environment"]["initial"], spec["task"]["reach"]
    (['r0c0'], ['r1c1'], ['r0c1', 'r1c0'])
    """
    if task not in ("reach", "visit"):
        raise ValueError(f"task is 'reach' or 'visit' (got {task!r})")
    corners = [cell(0, 0), cell(0, size - 1), cell(size - 1, 0), cell(size - 1, size - 1)]
    goals = set(corners[1:3]) if task == "reach" else set(corners)
    cells = [(r, c) for r in range(size) for c in range(size)]
    free = [i for i, (r, c) in enumerate(cells) if cell(r, c) not in goals]
    if size < 2 or not 1 <= obstacles < len(free):
        raise ValueError(f"need size >= 2 and 1 <= obstacles < {len(free)} free cells (got {size}, {obstacles})")
    agent_moves = [Flow({"from": cell(r, c), "action": a, "to": cell(r2, c2), "uses": FlowList([cell(r2, c2)])})
                   for r, c in cells for a, r2, c2 in _neighbours(size, r, c)]
    placements = list(combinations(free, obstacles))

    def name(placement: tuple[int, ...]) -> str:
        return "+".join(cell(*cells[i]) for i in placement)

    env_moves = []
    for placement in placements:
        occupied = set(placement)
        for k, i in enumerate(placement):
            for a, r2, c2 in _neighbours(size, *cells[i]):
                j = r2 * size + c2
                if j in occupied or cell(r2, c2) in goals:
                    continue
                moved = tuple(sorted(occupied - {i} | {j}))
                env_moves.append(Flow({"from": name(placement), "action": f"o{k + 1}{a}",
                                       "to": name(moved), "uses": FlowList([cell(r2, c2)])}))
    # Obstacles start on the free cells furthest along in row-major order, away from the agent.
    start = tuple(sorted(free[::-1][:obstacles]))
    return {
        "name": f"grid-{size}x{size}-k{obstacles}-{task}",
        "description": f"An agent on a {size}x{size} grid must {'reach the top-right or bottom-left corner' if task == 'reach' else 'visit all four corners'} "
                       f"while the environment moves {obstacles} obstacle{'s' if obstacles > 1 else ''} that block cells.",
        "agent": {
            "states": FlowList(cell(r, c) for r, c in cells),
            "initial": FlowList([cell(0, 0)]),
            "blocks": {cell(r, c): FlowList([cell(r, c)]) for r, c in cells},
            "transitions": agent_moves,
        },
        "environment": {
            "states": FlowList(name(p) for p in placements),
            "initial": FlowList([name(start)]),
            "blocks": {name(p): FlowList(cell(*cells[i]) for i in p) for p in placements},
            "transitions": env_moves,
            "silent": "epsilon",
        },
        "interaction": {"resources": True},
        "task": {"reach": FlowList(corners[1:3])} if task == "reach" else {"visit_all": FlowList(corners)},
    }
