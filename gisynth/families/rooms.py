"""The door game of the case study generalised: n rooms on a grid of rooms, k doors kept closed.

Stage: parameters -> spec data. Rooms ``1 .. rows * cols`` are laid out row by row; a door joins
each pair of horizontally or vertically adjacent rooms (``rows * (cols - 1) + cols * (rows - 1)``
doors named ``d1, d2, ...``). As in the paper, an environment state is the set of k closed doors
(``d1+d4``), which block the agent's moves through them; the adversary moves under the General
rule (``swap-one``: open one closed door and close one open door) or passes. The task is to visit
every room (the starting room counts), or to reach the last room.
"""

from __future__ import annotations

from itertools import combinations
from typing import Any

from gisynth.families.text import FlowList


def rooms_spec(rows: int, cols: int, closed: int = 1, task: str = "visit") -> dict[str, Any]:
    """Spec data of the door game on a ``rows x cols`` grid of rooms with ``closed`` doors shut.

    >>> spec = rooms_spec(1, 3)
    >>> spec["agent"]["links"], spec["environment"]["states"]
    ({'d1': ['1', '2'], 'd2': ['2', '3']}, ['d1', 'd2'])
    """
    rooms = [str(i + 1) for i in range(rows * cols)]
    doors: dict[str, list[str]] = {}
    for r in range(rows):
        for c in range(cols):
            here = r * cols + c
            if c + 1 < cols:
                doors[f"d{len(doors) + 1}"] = FlowList([rooms[here], rooms[here + 1]])
            if r + 1 < rows:
                doors[f"d{len(doors) + 1}"] = FlowList([rooms[here], rooms[here + cols]])
    if not 1 <= closed < len(doors):
        raise ValueError(f"need 1 <= closed < {len(doors)} doors (got {closed})")
    if task not in ("visit", "reach"):
        raise ValueError(f"task is 'visit' or 'reach' (got {task!r})")
    shut = [list(c) for c in combinations(doors, closed)]
    names = ["+".join(c) for c in shut]
    return {
        "name": f"rooms-{rows}x{cols}-closed{closed}-{task}",
        "description": f"A robot in {len(rooms)} rooms must {'visit every room' if task == 'visit' else 'reach the last room'} "
                       f"while an adversary keeps {closed} of {len(doors)} doors closed (General rule).",
        "agent": {"states": FlowList(rooms), "initial": FlowList([rooms[0]]), "links": doors},
        "environment": {
            "states": FlowList(names),
            "initial": "all",
            "blocks": {n: FlowList(c) for n, c in zip(names, shut, strict=True)},
            "moves": "swap-one",
            "silent": "epsilon",
        },
        "interaction": {"resources": True},
        "task": {"visit_all": FlowList(rooms)} if task == "visit" else {"reach": FlowList([rooms[-1]])},
    }
