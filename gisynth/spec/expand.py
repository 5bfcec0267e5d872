"""Expand a player's compact transition forms into one explicit list, each with its spec path.

Stage: ``PlayerSpec`` -> ``[ExpandedTransition]``. Names only; integer tables are built in
``automata.semiautomaton``. Keeping the path of the form that produced a transition lets a
nondeterminism error point at the line that caused it.
"""

from __future__ import annotations

from typing import NamedTuple

from gisynth.spec.models import PlayerSpec


class ExpandedTransition(NamedTuple):
    """One transition by name (a tuple: tens of thousands are made per spec, a frozen dataclass
    costs several times more to build)."""

    source: str
    action: str
    target: str
    uses: tuple[str, ...]
    loc: tuple[str | int, ...]


def blocked_resources(player: PlayerSpec) -> dict[str, frozenset[str]]:
    """The resources each state blocks (``blocks``; ``by-name``: each character of its name)."""
    if player.blocks is None:
        return {}
    if player.blocks == "by-name":
        return {state: frozenset(state) for state in player.states}
    return {state: frozenset(resources) for state, resources in player.blocks.items()}


def expand_transitions(player: PlayerSpec, section: str) -> list[ExpandedTransition]:
    """All transitions of ``player`` (``section`` is its spec key), in spec order, silent excluded,
    but those of ``moves: complete``: its n(n-1) moves are one array operation of
    ``automata.semiautomaton``, never a million tuples."""
    out: list[ExpandedTransition] = []
    for index, t in enumerate(player.transitions):
        out.append(ExpandedTransition(t.source, t.action, t.target, t.uses, (section, "transitions", index)))
    for link, (one, other) in player.links.items():
        loc = (section, "links", link)
        out.append(ExpandedTransition(one, other, other, (link,), loc))
        out.append(ExpandedTransition(other, one, one, (link,), loc))
    for source, targets in player.adjacency.items():
        for index, target in enumerate(targets):
            out.append(ExpandedTransition(source, target, target, (), (section, "adjacency", source, index)))
    if player.moves == "swap-one":
        blocks = blocked_resources(player)
        for source in player.states:
            for target in player.states:
                a, b = blocks.get(source, frozenset()), blocks.get(target, frozenset())
                if len(a) == len(b) and len(a - b) == 1:
                    out.append(ExpandedTransition(source, target, target, (), (section, "moves")))
    return out


def player_actions(player: PlayerSpec, section: str) -> list[str]:
    """The player's actions: those named by a state in the order of ``states``, then the others
    in first-seen order, the silent action (if any) last."""
    named = dict.fromkeys(t.action for t in expand_transitions(player, section))
    if player.moves == "complete" and len(player.states) > 1:  # each move is named by the state entered
        named.update(dict.fromkeys(player.states))
    if isinstance(player.moves, dict):  # a parametric player's guarded moves, in spec order
        named.update(dict.fromkeys(player.moves))
    seen = {q: None for q in player.states if q in named}
    seen.update(named)
    if player.silent is not None:
        seen.pop(player.silent, None)
        seen[player.silent] = None
    return list(seen)
