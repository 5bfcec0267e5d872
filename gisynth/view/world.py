"""The world the page draws, as plain data: a grid map's cells, or a room world's polygons and
doors, with where each player's state puts it (the agent's cell or room, the cells or doors the
environment's state holds).

Stage: report. Consumes the spec's automata (``automata.model.Model``) and, for rooms, the hybrid
layer's ``World``; produces JSON-ready dicts for ``view.data``.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

from gisynth.automata.model import Model
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.pipeline import blocked_places_of
from gisynth.spec.grid_map import parse_map
from gisynth.spec.world import World

CELL_RESOURCE = re.compile(r"r(\d+)c(\d+)")


def cells_of_names(names: Sequence[str]) -> dict[str, list[int]] | None:
    """``r{row}c{col}`` names as cells, when every name is one (a generated grid family)."""
    cells = {}
    for name in names:
        match = CELL_RESOURCE.fullmatch(name)
        if match is None:
            return None
        cells[name] = [int(match[1]), int(match[2])]
    return cells


def cells_of_variables(player: Semiautomaton) -> dict[str, list[int]] | None:
    """A parametric player with exactly two integer variables as cells: (first, second) is
    (row, column), as TuLiP's gridworlds write (r, c). None for any other player."""
    values = player.variables
    if values is None or len(values.variables) != 2:
        return None
    rows, cols = (values.values[v.name] for v in values.variables)
    if rows.dtype == bool or cols.dtype == bool:
        return None
    return {name: [int(r), int(c)] for name, r, c in zip(player.states, rows, cols)}


def _environment_cells(model: Model) -> dict[str, list[list[int]]]:
    """The cells each environment state holds: its two integer variables (a parametric obstacle),
    else the ``r{row}c{col}`` resources it blocks (the collision rule of grid maps, and of the
    generated grid families)."""
    env = model.environment
    own = cells_of_variables(env)
    if own is not None:
        return {name: [cell] for name, cell in own.items()}
    out = {}
    for q, name in enumerate(env.states):
        cells = [[int(m[1]), int(m[2])] for m in (CELL_RESOURCE.fullmatch(r) for r in sorted(env.blocks[q])) if m]
        out[name] = sorted(cells)
    return out


def grid_world(map_text: str | None, model: Model, marks: dict[str, list[str]],
               cells: dict[str, list[int]] | None = None) -> dict[str, Any]:
    """A map: its size, free cells and named cells, the agent's cell per state, the cells each
    environment state holds, and the task's goal and avoided cells. With no map text, the free
    cells are the agent's ``r{R}c{C}`` states themselves."""
    if map_text is not None:
        grid = parse_map(map_text)
        rows, cols = grid.rows, grid.cols
        free = [list(rc) for rc in grid.cells]
        names = {name: list(rc) for name, rc in zip(grid.names, grid.cells)}
    else:
        assert cells is not None
        free = sorted(cells.values())
        rows = max(r for r, _ in free) + 1
        cols = max(c for _, c in free) + 1
        names = cells
    agent = {name: names[name] for name in model.agent.states if name in names}
    labels = {name: rc for name, rc in names.items() if map_text is not None and not CELL_RESOURCE.fullmatch(name)}
    return {"kind": "grid", "rows": rows, "cols": cols, "free": free, "labels": labels, "agent": agent,
            "environment": _environment_cells(model),
            "goal": [names[n] for n in marks["goal"] if n in names],
            "avoid": [names[n] for n in marks["avoid"] if n in names]}


def _round(values: Any) -> list[list[float]]:
    return [[round(float(x), 4), round(float(y), 4)] for x, y in values]


def rooms_world(world: World, model: Model, marks: dict[str, list[str]]) -> dict[str, Any]:
    """Rooms as polygons, doors as segments, and the doors each environment state keeps closed."""
    closed = blocked_places_of(model, world).closed_doors
    points = [p for room in world.rooms for p in room.polygon]
    xs, ys = [float(p[0]) for p in points], [float(p[1]) for p in points]
    return {"kind": "rooms",
            "bounds": [round(min(xs), 4), round(min(ys), 4), round(max(xs), 4), round(max(ys), 4)],
            "rooms": [{"name": r.name, "polygon": _round(r.polygon), "centre": _round([r.centre])[0]}
                      for r in world.rooms],
            "doors": [{"name": d.name, "rooms": list(d.rooms), "ends": _round(d.ends)} for d in world.doors],
            "environment": {name: sorted(closed(name)) for name in model.environment.states},
            "goal": marks["goal"], "avoid": marks["avoid"]}
