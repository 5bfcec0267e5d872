"""The compiled game as JSON for other tools: ``gisynth export json`` (format ``gisynth-game`` v1).

Stage: ``Game`` + ``Region`` -> JSON text. The document is networkx node-link data
(``networkx.node_link_graph(data, edges="edges")`` loads it as a ``MultiDiGraph``) with two
extra top-level keys, ``format`` and ``version``, that node-link readers ignore. Node ids are the
game's integer state ids; every node carries its components by name, and every edge its action
name as the multigraph ``key`` (the game is deterministic, so an action names at most one edge
between two states). See docs/export.md for every field.

One node or edge per line, in id order and edge order (the compiled CSR order), so the same spec
gives the same bytes and a change to a game reads as a short diff. ``game_document`` builds the
same document as plain data, one dict per node and edge; the tests hold the two equal.
"""

from __future__ import annotations

import json
from collections.abc import Iterator, Sequence
from typing import Any

import numpy as np

from gisynth.game.compiled import AGENT, Game
from gisynth.report.columns import Choice, Const, Ints, json_strings, text_chunks
from gisynth.solve.attractor import Region
from gisynth.solve.objective import Outcome
from gisynth.solve.strategies import agent_edges, reply_edges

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
            "rank": int(region.rank[q]) if win and region.rank[q] >= 0 else None,
            "initial": bool(initial[q]),
            "final": bool(game.final[q]),
        })
    return nodes


def game_edges(game: Game, region: Region, outcome: Outcome | None = None) -> list[dict[str, Any]]:
    """One dict per transition: source, target, the action as key and name, who moves, and
    whether it is the agent's strategy (WS1*, eq. shortestws, for reach; the objective's
    strategy otherwise) or a best environment reply (``solve.strategies``)."""
    optimal = agent_edges(game, region, outcome)
    replies = reply_edges(game, region, outcome)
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


def game_document(game: Game, region: Region, name: str | None = None, items: bool = True,
                  outcome: Outcome | None = None) -> dict[str, Any]:
    """The whole ``gisynth-game`` v1 document as plain data (without nodes and edges when not
    ``items``: ``game_json`` writes those from the arrays)."""
    head = {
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
    }
    return head | {"nodes": game_nodes(game, region), "edges": game_edges(game, region, outcome)} if items else head


def _line(value: Any) -> str:
    return json.dumps(value, ensure_ascii=False, separators=(", ", ": "))


def _escaped(names: Sequence[str]) -> list[bytes]:
    """Each name as the inside of a JSON string (escaping is per character, so pieces concatenate)."""
    return json_strings(names, quoted=False)


_BOOL = [b"false", b"true"]


def _separators(n: int) -> Const:
    """``,`` after every item but the last."""
    where = np.ones(n, dtype=bool)
    if n:
        where[-1] = False
    return Const(b",", where)


def _node_lines(game: Game, region: Region) -> Iterator[bytes | bytearray]:
    """``game_nodes`` as text, one node per line, written from the arrays (``report.columns``)."""
    n = game.n_states
    c = game.components[:]  # decoded once: every column is written twice
    initial = np.zeros(n, dtype=bool)
    initial[game.initial] = True
    win = np.asarray(region.winning, dtype=bool)
    ranked = win & (region.rank >= 0)  # an infinite objective's winners have no rank
    agent, environment, task = (_escaped(names) for names in (game.agent_states, game.environment_states, game.task_states))
    owner = (game.turn == AGENT).astype(np.int64)
    return text_chunks([
        Const(b'    {"id": '), Ints(np.arange(n)), Const(b', "label": "('), Choice(c[:, 0], agent), Const(b", "),
        Choice(c[:, 1], environment), Const(b", "), Ints(c[:, 2]), Const(b", "), Choice(c[:, 3], task),
        Const(b')", "agent": "'), Choice(c[:, 0], agent), Const(b'", "environment": "'), Choice(c[:, 1], environment),
        Const(b'", "turn": '), Ints(c[:, 2]), Const(b', "task": "'), Choice(c[:, 3], task), Const(b'", "owner": '),
        Choice(owner, [b'"environment"', b'"agent"']), Const(b', "winning": '), Choice(win.astype(np.int64), _BOOL),
        Const(b', "rank": '), Ints(region.rank, ranked), Const(b"null", ~ranked), Const(b', "initial": '),
        Choice(initial.astype(np.int64), _BOOL), Const(b', "final": '), Choice(game.final.astype(np.int64), _BOOL),
        Const(b"}"), _separators(n), Const(b"\n"),
    ], n)


def _edge_lines(game: Game, region: Region, outcome: Outcome | None) -> Iterator[bytes | bytearray]:
    """``game_edges`` as text, one edge per line. Everything after the target depends only on
    (action, player, optimal, best reply): one pick from a table of those tails."""
    m = game.n_transitions
    player = (game.turn[game.source] == AGENT).astype(np.int64)
    optimal = agent_edges(game, region, outcome).astype(np.int64)
    replies = reply_edges(game, region, outcome).astype(np.int64)
    tails = [f', "key": "{action}", "action": "{action}", "player": "{who}", "optimal": {o}, "best_reply": {r}}}'.encode()
             for action in (a.decode() for a in _escaped(game.action_names))
             for who in ("environment", "agent") for o in ("false", "true") for r in ("false", "true")]
    tail = ((game.actions.astype(np.int64) * 2 + player) * 2 + optimal) * 2 + replies
    return text_chunks([
        Const(b'    {"source": '), Ints(game.source), Const(b', "target": '), Ints(game.targets),
        Choice(tail, tails), _separators(m), Const(b"\n"),
    ], m)


def game_json_chunks(game: Game, region: Region, name: str | None = None,
                     outcome: Outcome | None = None) -> Iterator[bytes | bytearray]:
    """The document (``game_document``) as UTF-8 JSON, in chunks: the header indented, one node
    or edge per line. Nodes and edges are written straight from the arrays and streamed, so
    10^7 edges take seconds and a chunk of memory."""
    head = game_document(game, region, name, items=False)
    parts = ["{"]
    for key, value in head.items():
        if isinstance(value, dict):  # the graph attributes: one per line, lists kept on it
            parts.append(f"  {json.dumps(key)}: {{")
            inner = [f"    {json.dumps(k)}: {_line(v)}" for k, v in value.items()]
            parts.append(",\n".join(inner))
            parts.append("  },")
        else:
            parts.append(f"  {json.dumps(key)}: {_line(value)},")
    yield ("\n".join(parts) + "\n").encode()
    if game.n_states:
        yield b'  "nodes": [\n'
        yield from _node_lines(game, region)
        yield b"  ],\n"
    else:
        yield b'  "nodes": [],\n'
    if game.n_transitions:
        yield b'  "edges": [\n'
        yield from _edge_lines(game, region, outcome)
        yield b"  ]\n"
    else:
        yield b'  "edges": []\n'
    yield b"}\n"


def game_json(game: Game, region: Region, name: str | None = None, outcome: Outcome | None = None) -> str:
    """The document (``game_document``) as JSON text (``game_json_chunks``, joined).

    >>> from gisynth.game.build import game_from_edges
    >>> from gisynth.solve.attractor import attractor
    >>> g = game_from_edges([1, 0], [(0, 1)], [False, True])
    >>> json.loads(game_json(g, attractor(g)))["nodes"][0]["rank"]
    1
    """
    return b"".join(game_json_chunks(game, region, name, outcome)).decode()
