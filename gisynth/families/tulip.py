"""TuLiP's narrow-passage gridworld as an ASCII map spec, at any N.

Stage: parameters -> spec data. An N x N grid whose walls are the columns floor(0.3 N) ..
N-1-floor(0.3 N) except in row floor(N/2) (two rooms joined by a one-cell tube); the goal G is
the cell (0, N-1). The robot (agent) moves one cell N/E/S/W every turn; the obstacle
(environment) moves one cell or stays (``silent: stay``), never onto G; through the map's
collision rule neither enters the other's cell. Every pair of cells is an initial state. The
parametric form of the same game is ``specs/gallery/tulip_gridworld_40.yaml`` (change N).
"""

from __future__ import annotations

from typing import Any

from gisynth.families.text import Block


def tulip_map(size: int) -> str:
    """The map of the N x N gridworld ('#' walls, 'G' the goal).

    >>> print(tulip_map(4))
    .##G
    .##.
    ....
    .##.
    """
    if size < 4:
        raise ValueError(f"need size >= 4 (got {size})")
    first, last = int(0.3 * size), size - 1 - int(0.3 * size)
    rows = ["".join("#" if first <= c <= last and r != size // 2 else "." for c in range(size)) for r in range(size)]
    rows[0] = rows[0][:-1] + "G"
    return "\n".join(rows)


def tulip_map_spec(size: int) -> dict[str, Any]:
    """Spec data of the gridworld on its map.

    >>> tulip_map_spec(10)["task"]
    {'reach': ['G']}
    """
    grid = Block(tulip_map(size) + "\n")
    return {
        "name": f"tulip-gridworld-map-{size}",
        "agent": {"grid": grid},
        "environment": {"grid": {"map": grid, "avoid": ["G"]}, "silent": "stay"},
        "task": {"reach": ["G"]},
    }
