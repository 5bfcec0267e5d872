"""The compiled game as JSON for other tools: ``gisynth export json`` (format ``gisynth-game`` v1).

Stage: ``Game`` + ``Region`` -> JSON text. The document is networkx node-link data
(``networkx.node_link_graph(data, edges="edges")`` loads it as a ``MultiDiGraph``) with two
extra top-level keys, ``format`` and ``version``, that node-link readers ignore. Node ids are the
game's integer state ids; every node carries its components by name, and every edge its action
name as the multigraph ``key`` (the game is deterministic, so an action names at most one edge
between two states). See docs/export.md for every field.

One node or edge per line, in id order and edge order (the compiled CSR order), so the same spec
gives the same bytes and a change to a game reads as a short diff.
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import Region
from gisynth.solve.strategy import environment_replies, optimal_strategy

FORMAT = "gisynth-game"
VERSION = 1


def _owner(turn: int) -> str:
    return "agent" if turn == AGENT else "environment"


def game_nodes(game: Game, region: Region) -> list[dict[str, Any]]:
    """One dict per state: id, components by name, owner, rank (null outside Attr(F)), flags."""
    initial = np.zeros(game.n_states, dtype=bool)
    initial[game.initial] = True
    nodes = []
    for q in range(game.n_states):
        d = game.describe(q)
        win = bool(region.winning[q])
        nodes.append({
            "id": q,
            "label": game.label(q),
            "agent": d["agent"],
            "environment": d["environment"],
            "turn": d["turn"],
            "task": d["task"],
            "owner": _owner(int(d["turn"])),
            "winning": win,
            "rank": int(region.rank[q]) if win else None,
            "initial": bool(initial[q]),
            "final": bool(game.final[q]),
        })
    return nodes


def game_edges(game: Game, region: Region) -> list[dict[str, Any]]:
    """One dict per transition: source, target, the action as key and name, who moves, and
    whether it is a WS1* move (eq. shortestws) or a best environment reply."""
    optimal = optimal_strategy(game, region)
    replies = environment_replies(game, region)
    edges = []
    src = game.source
    for e in range(game.n_transitions):
        action = game.action_names[int(game.actions[e])]
        edges.append({
            "source": int(src[e]),
            "target": int(game.targets[e]),
            "key": action,
            "action": action,
            "player": _owner(int(game.turn[src[e]])),
            "optimal": bool(optimal[e]),
            "best_reply": bool(replies[e]),
        })
    return edges


def game_document(game: Game, region: Region, name: str | None = None) -> dict[str, Any]:
    """The whole ``gisynth-game`` v1 document as plain data."""
    return {
        "format": FORMAT,
        "version": VERSION,
        "directed": True,
        "multigraph": True,
        "graph": {
            "name": name,
            "states": game.n_states,
            "transitions": game.n_transitions,
            "initial_states": int(len(game.initial)),
            "final_states": int(game.final.sum()),
            "attractor_states": int(region.winning.sum()),
            "max_rank": region.max_rank,
            "agent_actions": list(game.action_names[:game.n_agent_actions]),
            "environment_actions": list(game.action_names[game.n_agent_actions:]),
        },
        "nodes": game_nodes(game, region),
        "edges": game_edges(game, region),
    }


def _line(value: Any) -> str:
    return json.dumps(value, ensure_ascii=False, separators=(", ", ": "))


def game_json(game: Game, region: Region, name: str | None = None) -> str:
    """The document as JSON text: the header indented, one node or edge per line.

    >>> from gisynth.game.build import game_from_edges
    >>> from gisynth.solve.attractor import attractor
    >>> g = game_from_edges([1, 0], [(0, 1)], [False, True])
    >>> json.loads(game_json(g, attractor(g)))["nodes"][0]["rank"]
    1
    """
    document = game_document(game, region, name)
    head = {k: v for k, v in document.items() if k not in ("nodes", "edges")}
    parts = ["{"]
    for key, value in head.items():
        if isinstance(value, dict):  # the graph attributes: one per line, lists kept on it
            parts.append(f"  {json.dumps(key)}: {{")
            inner = [f"    {json.dumps(k)}: {_line(v)}" for k, v in value.items()]
            parts.append(",\n".join(inner))
            parts.append("  },")
        else:
            parts.append(f"  {json.dumps(key)}: {_line(value)},")
    for key in ("nodes", "edges"):
        items = document[key]
        closing = "]," if key == "nodes" else "]"
        if not items:
            parts.append(f'  "{key}": []' + ("," if key == "nodes" else ""))
            continue
        parts.append(f'  "{key}": [')
        parts.extend(f"    {_line(item)}" + ("," if i + 1 < len(items) else "") for i, item in enumerate(items))
        parts.append(f"  {closing}")
    parts.append("}")
    return "\n".join(parts) + "\n"
