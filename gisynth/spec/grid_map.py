"""Grid maps: a player written as an ASCII map, expanded into listed states and moves.

Stage: a player's raw spec data with ``grid:`` -> the same data with ``states``, ``transitions``
(each move uses the cell it enters) and ``blocks`` (each state blocks its cell), before it is
validated. So a grid player is an ordinary listed player and every command works on it.

The map: ``#`` is a wall, ``.`` a free cell, a letter or digit a named free cell (each name once).
Row 0 is the top line; N decreases the row, S increases it, E increases the column, W decreases
it. A named cell's state is its name, any other cell's ``r{row}c{col}``. The collision rule:
the resource of a cell is ``r{row}c{col}`` whatever its name, so with ``interaction.resources``
on (the default) two players on maps of the same shape never enter the cell the other is on.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

WALL, FREE = "#", "."
STEPS = {"N": (-1, 0), "E": (0, 1), "S": (1, 0), "W": (0, -1)}


class MapError(ValueError):
    """A bad cell of a map, with its row and column, so the loader can point at it in the file."""

    def __init__(self, message: str, row: int, column: int):
        super().__init__(message)
        self.row, self.column = row, column


def cell_resource(row: int, col: int) -> str:
    """The resource (and default state name) of a cell.

    >>> cell_resource(3, 5)
    'r3c5'
    """
    return f"r{row}c{col}"


@dataclass(frozen=True)
class GridMap:
    """The free cells of a map in row-major order, with their state names."""

    rows: int
    cols: int
    cells: tuple[tuple[int, int], ...]
    names: tuple[str, ...]

    def index(self) -> dict[tuple[int, int], int]:
        return {rc: i for i, rc in enumerate(self.cells)}


def parse_map(text: str) -> GridMap:
    """The cells of an ASCII map (see the module docstring); ``ValueError`` saying where it is bad.

    >>> parse_map("#A.\\n..#").names
    ('A', 'r0c2', 'r1c0', 'r1c1')
    """
    lines = [line.rstrip() for line in str(text).splitlines()]
    while lines and not lines[-1]:
        lines.pop()
    while lines and not lines[0]:
        lines.pop(0)
    if not lines:
        raise ValueError("the grid map is empty")
    width = len(lines[0])
    cells, names, seen = [], [], set()
    for r, line in enumerate(lines):
        if len(line) != width:
            raise ValueError(f"grid map row {r} has {len(line)} cells, row 0 has {width} (every row is as wide)")
        for c, char in enumerate(line):
            if char == WALL:
                continue
            if char != FREE and not char.isalnum():
                raise MapError(f"grid map row {r} column {c}: {char!r} is not '#', '.', a letter or a digit", r, c)
            if char != FREE:
                if char in seen:
                    raise MapError(f"grid map names cell {char!r} twice (row {r} column {c})", r, c)
                seen.add(char)
            cells.append((r, c))
            names.append(cell_resource(r, c) if char == FREE else char)
    if not cells:
        raise ValueError("the grid map has no free cell")
    return GridMap(len(lines), width, tuple(cells), tuple(names))


# A map gives the player its states and moves: none of these fields may stand beside ``grid``.
NOT_WITH_GRID = ("states", "transitions", "links", "adjacency", "moves", "blocks", "vars")


def expand_grid_player(value: Any, default_prefix: str) -> Any:
    """A player's data with ``grid`` expanded into states, transitions and blocks (else unchanged)."""
    if not isinstance(value, dict) or value.get("grid") is None:
        return value
    grid = value["grid"]
    if isinstance(grid, str):
        grid = {"map": grid}
    if not isinstance(grid, dict) or "map" not in grid:
        return value  # the model's own validation names what is wrong
    given = [key for key in NOT_WITH_GRID if key in value]
    if given:
        raise ValueError(f"a grid player has no '{given[0]}': the map gives its states and moves")
    world = parse_map(grid["map"])
    avoid = set(grid.get("avoid") or ())
    unknown = sorted(avoid - set(world.names))
    if unknown:
        raise ValueError(f"grid avoid names {unknown[0]!r}, which is no named cell of the map")
    prefix = grid.get("prefix")
    prefix = default_prefix if prefix is None else str(prefix)
    index = world.index()
    kept = [i for i, name in enumerate(world.names) if name not in avoid]
    kept_set = set(kept)
    transitions = []
    for i in kept:
        r, c = world.cells[i]
        for step, (dr, dc) in STEPS.items():
            j = index.get((r + dr, c + dc))
            if j is not None and j in kept_set:
                transitions.append({"from": world.names[i], "action": prefix + step, "to": world.names[j],
                                    "uses": [cell_resource(r + dr, c + dc)]})
        if grid.get("stay"):
            transitions.append({"from": world.names[i], "action": prefix + "stay", "to": world.names[i]})
    out = dict(value)
    out["grid"] = grid
    out["states"] = [world.names[i] for i in kept]
    out["transitions"] = transitions
    out["blocks"] = {world.names[i]: [cell_resource(*world.cells[i])] for i in kept}
    return out
