"""The hybrid world of a grid map: one square room per free cell, a door on every shared edge.

Stage: ``GridSpec`` (a player's ``grid:``) -> ``World`` for ``gisynth simulate``, so a grid spec
needs no hand-written geometry. Row 0 of the map is the top row; cells are ``CELL`` metres wide.
Rooms are named as the grid player's states (a named cell by its letter, any other cell
``r{row}c{col}``); the door between two cells is named ``{a}|{b}`` (row-major order), and
``cell_places`` maps each cell's resource to its room, so a cell blocked by the other player
has a place in the world (an obstacle there).
"""

from __future__ import annotations

from gisynth.spec.grid_map import STEPS, cell_resource, parse_map
from gisynth.spec.models import GridSpec
from gisynth.spec.world import World, compile_world
from gisynth.spec.world_spec import WorldSpec

CELL = 0.5          # metres: fits the default robot (clearance 0.07 m) with room to turn
DOOR_MARGIN = 0.1   # metres of wall kept on either side of a door


def grid_world(grid: GridSpec) -> World:
    """The checked world of ``grid``'s map (every free cell, avoided ones too)."""
    cells = parse_map(grid.map)
    top = cells.rows * CELL
    rooms = {}
    for (r, c), name in zip(cells.cells, cells.names):
        x0, y1 = c * CELL, top - r * CELL
        rooms[name] = [[x0, y1 - CELL], [x0 + CELL, y1 - CELL], [x0 + CELL, y1], [x0, y1]]
    index = cells.index()
    doors = {}
    for (r, c), name in zip(cells.cells, cells.names):
        for step in ("E", "S"):  # each shared edge once
            dr, dc = STEPS[step]
            j = index.get((r + dr, c + dc))
            if j is None:
                continue
            other = cells.names[j]
            x0, y1 = c * CELL, top - r * CELL
            if step == "E":
                segment = [[x0 + CELL, y1 - CELL + DOOR_MARGIN], [x0 + CELL, y1 - DOOR_MARGIN]]
            else:
                segment = [[x0 + DOOR_MARGIN, y1 - CELL], [x0 + CELL - DOOR_MARGIN, y1 - CELL]]
            doors[f"{name}|{other}"] = {"between": [name, other], "segment": segment}
    return compile_world(WorldSpec.model_validate({"rooms": rooms, "doors": doors}))


def cell_places(grid: GridSpec) -> dict[str, str]:
    """resource ``r{row}c{col}`` -> the room of that cell.

    >>> cell_places(GridSpec(map="A."))
    {'r0c0': 'A', 'r0c1': 'r0c1'}
    """
    cells = parse_map(grid.map)
    return {cell_resource(r, c): name for (r, c), name in zip(cells.cells, cells.names)}
