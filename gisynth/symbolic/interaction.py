"""The interaction (U1, U2) as one "blocked" BDD per action of the moving player.

Stage: both ``SymbolicPlayer``s + the spec -> ``blocked[a]`` over the mover's current and next
bits and the other player's current bits, the same three forms as ``automata.interaction``,
or-ed: the attribute form (a move using a resource the other's state blocks; one disjunct per
resource, so it costs what the players list), the explicit tables, and ``blocked_when`` (the
mover's entered values against the other's current ones, compiled as an expression).
"""

from __future__ import annotations

from gisynth.errors import CompileError, SpecError
from gisynth.spec.models import Spec
from gisynth.symbolic.bdd import BDD, Manager
from gisynth.symbolic.players import SymbolicPlayer, compile_condition


def blocked(m: Manager, spec: Spec, mover: SymbolicPlayer, other: SymbolicPlayer, common: bool = True) -> tuple[BDD, ...]:
    """Per action of ``mover``: where that move is blocked by ``other`` (without the player's own
    ``blocked_when`` unless ``common``: ``symbolic.partition`` keeps it as conjuncts of its own)."""
    out = [m.false] * len(mover.actions)
    if spec.interaction.resources and mover.listed is not None and other.listed is not None:
        out = _resources(m, mover, other, out)
    out = _tables(m, spec, mover, other, out)
    return tuple(_blocked_when(m, spec, mover, other, out, common))


def _resources(m: Manager, mover: SymbolicPlayer, other: SymbolicPlayer, out: list[BDD]) -> list[BDD]:
    assert mover.listed is not None and other.listed is not None
    other_now = other.fields[0].values(m)
    holders: dict[str, BDD] = {}
    for p, held in enumerate(other.listed.blocks):
        for r in held:
            holders[r] = holders[r] | other_now[p] if r in holders else other_now[p]
    if not holders:
        return out
    mover_now = mover.fields[0].values(m)
    for (q, a), used in sorted(mover.listed.uses.items()):
        hit = m.false
        for r in sorted(used):
            if r in holders:
                hit = hit | holders[r]
        if hit != m.false:
            out[a] = out[a] | (mover_now[q] & hit)
    return out


def _tables(m: Manager, spec: Spec, mover: SymbolicPlayer, other: SymbolicPlayer, out: list[BDD]) -> list[BDD]:
    key = "agent_blocked" if mover.section == "agent" else "environment_blocked"
    rows = getattr(spec.interaction, key)
    if not rows:
        return out
    if mover.listed is None or other.listed is None:
        raise CompileError(f"interaction.{key} with a parametric player is not supported by the symbolic backend",
                           spec.source.locate(("interaction", key)), "use blocked_when, or --backend explicit")
    agent, env = (mover, other) if mover.section == "agent" else (other, mover)
    assert agent.listed is not None and env.listed is not None
    a_index = {q: i for i, q in enumerate(agent.listed.states)}
    e_index = {q: i for i, q in enumerate(env.listed.states)}
    actions = {a: i for i, a in enumerate(mover.actions)}
    for row in rows:
        at = agent.fields[0].equals(m, a_index[row.agent]) & env.fields[0].equals(m, e_index[row.environment])
        for action in row.actions:
            out[actions[action]] = out[actions[action]] | at
    return out


def _blocked_when(m: Manager, spec: Spec, mover: SymbolicPlayer, other: SymbolicPlayer, out: list[BDD],
                  with_common: bool) -> list[BDD]:
    player = mover.parametric
    if player is None:
        return out
    reads = {**other.where(False), **mover.where(True)}
    own = {f.name for f in mover.fields}
    conditions = [player.blocked_when, *(move.blocked_when for move in player.moves)]
    if any(c is not None and c.expression.names - own and other.parametric is None for c in conditions):
        raise SpecError("blocked_when reads the other player's variables, but its states are not given by values",
                        spec.source.locate((mover.section, "blocked_when")))
    common = (m.false if player.blocked_when is None or not with_common else
              compile_condition(m, spec, player.blocked_when, reads, m.true))
    for a, move in enumerate(player.moves):
        owncompile_condition = m.false if move.blocked_when is None else compile_condition(m, spec, move.blocked_when, reads, m.true)
        out[a] = out[a] | common | owncompile_condition
    for a in range(len(player.moves), len(mover.actions)):  # the silent move: the player's condition only
        out[a] = out[a] | common
    return out



def moves_unblocked(m: Manager, spec: Spec, mover: SymbolicPlayer, other: SymbolicPlayer, common: bool = True) -> BDD:
    """The mover's moves not blocked by the other player, one disjunct per action."""
    out = m.false
    for move, stop in zip(mover.moves, blocked(m, spec, mover, other, common)):
        out = out | (move & ~stop)
    return out & other.states
