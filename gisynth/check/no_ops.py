"""The no-op findings of ``gisynth check``: resources and moves that the interaction never uses.

Stage: ``Spec`` + built ``Model`` -> ``Finding`` values. In the attribute form of the interaction
(U1, U2 from resources) a move is blocked when the other player's state ``blocks`` a resource
the move ``uses``. A resource blocked but used by no move of the other player, a ``uses:``
naming a resource nothing blocks, and ``adjacency`` or ``moves:`` rules (which use no resource)
beside the other player's ``blocks`` all look like blocking and block nothing; so does every
``blocks`` and ``uses`` under ``interaction.resources: false``. A target listed twice in a task
that reads its targets as a set (``reach``, ``visit_all``) is a no-op too. A grid player's
blocks and uses come from its map (``spec.grid_map``): they are never reported, and a hint
about them speaks of its cells.
"""

from __future__ import annotations

from collections.abc import Iterable

from gisynth.automata.model import Model
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.check.findings import WARNING, Finding
from gisynth.spec.marks import SpecPath
from gisynth.spec.models import PlayerSpec, Spec

_SHOWN = 5


def _names(resources: Iterable[str]) -> str:
    ordered = sorted(resources)
    shown = ", ".join(repr(r) for r in ordered[:_SHOWN])
    return shown + (f" and {len(ordered) - _SHOWN:,} more" if len(ordered) > _SHOWN else "")


def _held(player: Semiautomaton) -> set[str]:
    return set().union(*player.blocks) if player.blocks else set()


def _used(player: Semiautomaton) -> set[str]:
    return set().union(*player.uses.values()) if player.uses else set()


def _blocks_path(player: PlayerSpec, section: str, resources: set[str]) -> SpecPath:
    """Where the first state blocking one of ``resources`` writes it (``blocks: by-name``: the key)."""
    if isinstance(player.blocks, dict):
        for state, held in player.blocks.items():
            if resources & set(held):
                return (section, "blocks", state)
    return (section, "blocks")


def _uses_path(player: PlayerSpec, section: str, resources: set[str]) -> SpecPath:
    for i, t in enumerate(player.transitions):
        for j, r in enumerate(t.uses):
            if r in resources:
                return (section, "transitions", i, "uses", j)
    return (section,)


def resource_no_ops(spec: Spec, model: Model) -> list[Finding]:
    """The warnings of the module docstring, at most one of each kind per player."""
    players = (("agent", spec.agent, model.agent), ("environment", spec.environment, model.environment))
    locate = spec.source.locate
    if not spec.interaction.resources:
        if any(_held(built) or _used(built) for _, _, built in players):
            return [Finding(WARNING, "interaction.resources is false, so no 'blocks' or 'uses' (links included) "
                            "blocks any move", locate(("interaction", "resources")),
                            "remove them, or set resources: true")]
        return []
    findings = []
    for (section, player, built), (other_section, other_player, other) in zip(players, players[::-1], strict=True):
        # A grid player's blocks and uses are its map's (the collision rule): a cell the other
        # player never enters, or one it avoids, is the map's doing, not a field to fix.
        idle = set() if player.grid is not None else _held(built) - _used(other)
        if idle:
            findings.append(Finding(
                WARNING, f"{section} states block {_names(idle)}, which no {other_section} move uses: "
                f"{'it blocks' if len(idle) == 1 else 'they block'} nothing",
                locate(_blocks_path(player, section, idle)),
                f"the {other_section}'s moves are its map's, each using the cell r{{row}}c{{col}} it enters: "
                "block those, or remove it" if other_player.grid is not None else
                f"add each to the 'uses' of the {other_section} moves it should block, or remove it"))
        declared = set() if player.grid is not None else {r for t in player.transitions for r in t.uses}
        unblocked = declared - _held(other)
        if unblocked:
            findings.append(Finding(
                WARNING, f"{section} moves use {_names(unblocked)}, which no {other_section} state blocks: "
                "those moves are never blocked by them", locate(_uses_path(player, section, unblocked)),
                f"the {other_section}'s states are its map's cells, each blocking its own r{{row}}c{{col}}: "
                "use those, or remove it from 'uses'" if other_player.grid is not None else
                f"add each to the {other_section}'s 'blocks', or remove it from 'uses'"))
        rule = "adjacency" if player.adjacency else "moves" if player.moves is not None else None
        if rule is not None and _held(other):
            written = "adjacency moves" if rule == "adjacency" else f"moves of 'moves: {player.moves}'"
            findings.append(Finding(
                WARNING, f"the {section}'s {written} use no resource, so the {other_section}'s 'blocks' "
                "cannot block them", locate((section, rule)),
                f"write the moves to block as transitions with 'uses' (or links), or list them in "
                f"interaction.{section}_blocked"))
    return findings


def repeated_targets(spec: Spec) -> list[Finding]:
    """A warning for each repeat in ``task.reach`` or ``task.visit_all`` (sets: the repeat is one)."""
    findings = []
    for key in ("reach", "visit_all"):
        targets = getattr(spec.task, key)
        if isinstance(targets, str):  # a condition on a parametric agent's variables, not a list
            continue
        seen: set[str] = set()
        for i, q in enumerate(targets or ()):
            if q in seen:
                findings.append(Finding(WARNING, f"agent state {q!r} is listed twice: the targets are a set",
                                        spec.source.locate(("task", key, i)), "remove the repeat"))
            seen.add(q)
    return findings
