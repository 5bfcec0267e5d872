"""Several environment players: ``environment.players``, expanded into their product when loaded.

Stage: the environment's raw spec data with ``players`` -> the same data with the product
player's ``vars``, ``where``, ``initial``, ``moves`` and ``blocked_when`` filled in, before it is
validated, so every command reads one parametric environment (grid maps do the same). The
players keep their own list for the symbolic backend, which never builds the product's moves.

Each player is parametric; ``count: k`` makes k copies named ``name1`` .. ``namek`` (without it,
the player is ``name``). A copy's variable ``v`` is ``copy_v`` in the product; inside the player's
own expressions ``v`` means its own variable, and any other name (an agent variable, a constant)
reads as written. The environment's ``where`` and ``blocked_when`` read the prefixed names and
are added to the copies' own. On the environment's turn every player moves at once, as TuLiP's
environment variables all step together: a joint move is one move (or the ``silent`` stay) of
each player, named ``o1.N+o2.S`` by the players that do not stay; the one where all stay is the
environment's ``silent`` action, so every player needs a ``silent`` for the environment to have
one.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from itertools import product
from typing import Any

MAX_JOINT_MOVES = 100_000
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
PRODUCT_KEYS = ("vars", "moves", "initial", "states", "grid")


def copy_names(player: Mapping[str, Any]) -> list[str]:
    """The copies' names: ``name`` alone, or ``name1`` .. ``namek`` under ``count: k``."""
    name, count = str(player.get("name", "")), player.get("count")
    return [name] if count is None else [f"{name}{i + 1}" for i in range(int(count))]


def rename(text: Any, mapping: Mapping[str, str]) -> Any:
    """``text`` (an expression) with each name of ``mapping`` replaced; other values unchanged.

    >>> rename("r < N - 1 and not lit", {"r": "o1_r", "lit": "o1_lit"})
    'o1_r < N - 1 and not o1_lit'
    """
    if not isinstance(text, str):
        return text
    return _NAME.sub(lambda m: mapping.get(m.group(0), m.group(0)), text)


def copies(player: Mapping[str, Any]) -> list[dict[str, Any]]:
    """Each copy of ``player`` as a parametric player over its prefixed variables (``name`` its
    copy's name, ``initial`` its own entry of a per-copy list)."""
    out = []
    names = copy_names(player)
    initial = player.get("initial", "all")
    for index, copy in enumerate(names):
        mapping = {v: f"{copy}_{v}" for v in player.get("vars") or {}}
        own = initial[index] if isinstance(initial, (list, tuple)) and player.get("count") is not None else initial
        if isinstance(own, dict):
            own = {mapping.get(v, v): value for v, value in own.items()}
        moves = {action: {"when": rename(move.get("when", "true"), mapping),
                          "then": {mapping.get(v, v): rename(e, mapping) for v, e in (move.get("then") or {}).items()},
                          "blocked_when": rename(move.get("blocked_when"), mapping)}
                 for action, move in (player.get("moves") or {}).items()}
        out.append({"name": copy, "vars": {mapping[v]: d for v, d in (player.get("vars") or {}).items()},
                    "where": rename(player.get("where"), mapping), "initial": rename(own, mapping), "moves": moves,
                    "blocked_when": rename(player.get("blocked_when"), mapping), "silent": player.get("silent")})
    return out


def expand_environment_players(value: Any) -> Any:
    """The environment's data with ``players`` expanded into the product player (else unchanged)."""
    if not isinstance(value, dict) or not value.get("players"):
        return value
    players = value["players"]
    if not isinstance(players, list) or not all(isinstance(p, dict) for p in players):
        return value  # the model's own validation names what is wrong
    given = [key for key in PRODUCT_KEYS if key in value]
    if given:
        raise ValueError(f"an environment of several players has no '{given[0]}': each player gives its own")
    parts = [c for p in players for c in copies(p)]
    names = [c["name"] for c in parts]
    if len(set(names)) != len(names):
        raise ValueError(f"two environment players are named {next(n for n in names if names.count(n) > 1)!r}")
    stays = all(c["silent"] is not None for c in parts)
    if not stays and value.get("silent") is not None and "silent" in value:
        raise ValueError("the environment's silent move is every player staying: give each player a 'silent' move, "
                         "or set the environment's silent to null")
    out = dict(value)
    if not stays:
        out["silent"] = None
    out["vars"] = {v: d for c in parts for v, d in c["vars"].items()}
    out["where"] = _joined([c["where"] for c in parts] + [value.get("where")], "and")
    out["blocked_when"] = _joined([c["blocked_when"] for c in parts] + [value.get("blocked_when")], "or")
    out["initial"] = _initial([c["initial"] for c in parts])
    out["moves"] = _joint_moves(parts, stays and out.get("silent", "epsilon") is not None)
    return out


def _joined(texts: Sequence[Any], word: str) -> str | None:
    kept = [str(t) if not isinstance(t, bool) else ("true" if t else "false") for t in texts if t is not None]
    if not kept:
        return None
    return kept[0] if len(kept) == 1 else f" {word} ".join(f"({t})" for t in kept)


def _initial(entries: Sequence[Any]) -> Any:
    """One valuation when every copy gives one, else the conjunction of their conditions."""
    if all(isinstance(e, dict) for e in entries):
        return {v: x for e in entries for v, x in e.items()}
    conditions = []
    for e in entries:
        if isinstance(e, dict):
            conditions += [(v if x else f"not {v}") if isinstance(x, bool) else f"{v} == {x}" for v, x in e.items()]
        elif isinstance(e, str) and e != "all":
            conditions.append(e)
    return _joined(conditions, "and") or "all"


def _joint_moves(parts: Sequence[Mapping[str, Any]], silent_is_all_stay: bool) -> dict[str, dict[str, Any]]:
    """Every combination of one move (or the stay) per copy, the all-stay one left to ``silent``."""
    options = [[(c["name"], a, m) for a, m in c["moves"].items()] + ([(c["name"], None, None)] if c["silent"] else [])
               for c in parts]
    total = 1
    for o in options:
        total *= len(o)
    if total > MAX_JOINT_MOVES:
        raise ValueError(f"the environment's players have {total:,} joint moves, more than {MAX_JOINT_MOVES:,}")
    moves = {}
    for choice in product(*options):
        moving = [(copy, a, m) for copy, a, m in choice if a is not None]
        if not moving and silent_is_all_stay:
            continue
        name = "+".join(f"{copy}.{a}" for copy, a, _ in moving) or "+".join(f"{c['name']}.{c['silent']}" for c in parts)
        moves[name] = {"when": _joined([m["when"] for _, _, m in moving if m["when"] != "true"], "and") or "true",
                       "then": {v: e for _, _, m in moving for v, e in m["then"].items()},
                       "blocked_when": _joined([m["blocked_when"] for _, _, m in moving], "or")}
    return moves
