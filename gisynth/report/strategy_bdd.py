"""The symbolic backend's winning strategy as a BDD file a controller loads without gisynth.

Stage: ``SymbolicStrategy`` -> JSON text (format ``gisynth-strategy-bdd``, version 1; docs/export.md):
the state's bits in the manager's order; each field (the turn, the players' variables, the task)
with its bits, most significant first (a value v is stored as v - low; a listed player's field
holds its state's index into ``values``); and four BDDs without complement edges over those bits
and their next (primed) bits: ``moves`` (every move the strategy allows, e.g. WS1*'s:
current bits x the agent's and the task's next bits), ``winning``, ``covered`` and ``ends``. Node
ids 0 and 1 are false and true; node i of ``nodes`` is ``[variable, low, high]``, id i + 2, after
its children. To evaluate a root, follow ``high`` where the node's variable is set, ``low`` where
it is not, until 0 or 1. Unlike the tables of ``export strategy --format json``, nothing is listed,
so it has no state limit.
"""

from __future__ import annotations

import json
from typing import Any

from gisynth.symbolic.encoding import Field
from gisynth.symbolic.game import TURN
from gisynth.symbolic.players import SymbolicPlayer
from gisynth.symbolic.strategy import SymbolicStrategy

FORMAT, VERSION = "gisynth-strategy-bdd", 1


def _field(field: Field, owner: str, player: SymbolicPlayer | None = None) -> dict[str, Any]:
    out: dict[str, Any] = {"name": field.name, "owner": owner, "low": field.low, "high": field.high,
                           "bits": list(field.bits()), "next_bits": list(field.bits(True))}
    if player is not None and player.listed is not None:
        out["values"] = list(player.listed.states)
    return out


def strategy_bdd(strategy: SymbolicStrategy, spec_name: str | None = None) -> str:
    """The file's text (module docstring)."""
    game = strategy.game
    roots = {"moves": strategy.moves, "winning": strategy.winning, "covered": strategy.covered, "ends": strategy.ends}
    nodes, ids = game.manager.nodes(roots.values())
    fields = ([_field(TURN, "turn")] + [_field(f, "agent", game.agent) for f in game.agent.fields]
              + [_field(f, "environment", game.environment) for f in game.environment.fields]
              + [_field(f, "task") for f in game.task.fields])
    data = {"format": FORMAT, "version": VERSION, "spec": spec_name, "objective": strategy.game.task.kind,
            "agent_actions": list(game.agent.actions), "turn": "true: the agent moves", "fields": fields,
            "roots": dict(zip(roots, ids)), "nodes": [list(node) for node in nodes]}
    return json.dumps(data, separators=(",", ":")) + "\n"
