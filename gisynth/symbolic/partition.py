"""The environment's step as a conjunction of small relations, quantified as early as it can be.

Stage: the environment's players (``environment.players``, or the one environment player) +
the agent -> ``Schedule``: relations ``R_1 .. R_n`` whose conjunction is the environment's step,
each with the bits that no later relation mentions. Several players give one relation per copy
(its moves or stay, blocked by the agent as its moves' ``blocked_when`` says, and the conjuncts
of the environment's ``where`` and disjuncts of its ``blocked_when`` that read that copy alone)
and one for those that read several copies together (``not (o1_row == o2_row and ...)``). The
product of the players' moves, which the explicit backend lists (5^k moves for k obstacles), is
never built: a predecessor conjoins the relations one by one with ``and_exists`` and drops each
copy's next bits as soon as the last relation reading them is in, and a successor does the same
with current bits.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from gisynth.spec.environment_players import copies
from gisynth.spec.expressions import Expression, Node
from gisynth.spec.models import EnvironmentSpec, Spec
from gisynth.spec.parametric import Located, parse_player
from gisynth.symbolic.bdd import BDD, Manager
from gisynth.symbolic.encoding import Field, current, following
from gisynth.symbolic.interaction import moves_unblocked
from gisynth.symbolic.players import SymbolicPlayer, build_player, compile_condition


@dataclass(frozen=True, eq=False)
class Schedule:
    """A successor conjoins ``relations`` in order, dropping ``drop_now[i]`` (current bits no later
    relation reads) at relation i; a predecessor conjoins them in reverse, so the constraints on
    the entered values alone narrow the target first, and drops ``drop_next[i]`` at relation i
    (next bits no relation before it reads). Their conjunction is the mover's step."""

    relations: tuple[BDD, ...]
    drop_now: tuple[tuple[str, ...], ...]
    drop_next: tuple[tuple[str, ...], ...]

    def pre(self, m: Manager, after: BDD) -> BDD:
        """∃ next. step ∧ after (``after`` over the mover's next bits)."""
        out = after
        for rel, bits in reversed(list(zip(self.relations, self.drop_next))):
            out = m.and_exists(out, rel, bits)
        return out

    def post(self, m: Manager, before: BDD) -> BDD:
        """∃ current. before ∧ step (over the mover's next bits)."""
        out = before
        for rel, bits in zip(self.relations, self.drop_now):
            out = m.and_exists(out, rel, bits)
        return out


def single(m: Manager, spec: Spec, mover: SymbolicPlayer, other: SymbolicPlayer, moved: tuple[Field, ...],
           also: BDD) -> Schedule:
    """One player's schedule: its moves (and ``also``, the task's step for the agent), then its
    ``blocked_when``, which reads its entered values and the other player's current ones."""
    relations = [moves_unblocked(m, spec, mover, other, common=False) & also]
    if mover.parametric is not None and mover.parametric.blocked_when is not None:
        reads = {**other.where(False), **mover.where(True)}
        relations.append(~compile_condition(m, spec, mover.parametric.blocked_when, reads, m.true))
    none: tuple[tuple[str, ...], ...] = ((),) * (len(relations) - 1)
    return Schedule(tuple(relations), (tuple(current(moved)),) + none, (tuple(following(moved)),) + none)


def several(m: Manager, spec: Spec, env: SymbolicPlayer, agent: SymbolicPlayer) -> Schedule:
    """The schedule of several environment players (module docstring)."""
    assert spec.environment.players is not None and env.parametric is not None
    by_name = {f.name: f for f in env.fields}
    groups: list[tuple[frozenset[int], BDD]] = []
    parts: list[tuple[Field, ...]] = []
    for player in spec.environment.players:
        for copy in copies(player.model_dump(exclude_none=True)):
            fields = tuple(by_name[v] for v in copy["vars"])
            own = EnvironmentSpec.model_validate({"vars": copy["vars"], "moves": copy["moves"], "silent": copy["silent"]})
            sub = spec.model_copy(update={"environment": own})
            part = build_player(m, sub, "environment", fields, parse_player(sub, "environment"))
            groups.append((frozenset([len(parts)]), moves_unblocked(m, sub, part, agent)))
            parts.append(fields)
    owner = {f.name: i for i, fields in enumerate(parts) for f in fields}
    reads_next = {**agent.where(False), **env.where(True)}
    product = env.parametric
    for located, negate in [(c, False) for c in _split(product.where, "and")] + [(d, True) for d in _split(product.blocked_when, "or")]:
        holds = compile_condition(m, spec, located, reads_next, m.true)
        groups.append((frozenset(owner[n] for n in located.expression.names if n in owner), ~holds if negate else holds))
    return _ordered(m, groups, parts)


def _ordered(m: Manager, groups: list[tuple[frozenset[int], BDD]], parts: list[tuple[Field, ...]]) -> Schedule:
    """Each copy's own relation (with the constraints reading that copy alone), then one
    conjunction of the constraints between copies (or reading none), which read next bits only:
    a copy's bits are dropped at its own relation. One relational product per relation is the
    cost of a step, and the conjunction stays small (138 nodes at (8, 3))."""
    relations = [m.true] * len(parts)
    shared = None
    for copies_read, rel in groups:
        if len(copies_read) == 1:
            relations[min(copies_read)] = relations[min(copies_read)] & rel
        else:
            shared = rel if shared is None else shared & rel
    own = [tuple(f) for f in parts] + ([()] if shared is not None else [])
    if shared is not None:
        relations.append(shared)
    return Schedule(tuple(relations), tuple(tuple(current(f)) for f in own), tuple(tuple(following(f)) for f in own))


def _split(located: Located | None, word: str) -> Iterator[Located]:
    """The top-level conjuncts (``and``) or disjuncts (``or``) of a condition."""
    if located is None:
        return
    stack = [located.expression.root]
    while stack:
        node = stack.pop()
        if node.op == word:
            stack.extend(reversed(node.children))
            continue
        yield Located(Expression(located.expression.text, node, frozenset(_names(node))), located.loc)


def _names(node: Node) -> Iterator[str]:
    if node.op == "var":
        yield str(node.value)
    for child in node.children:
        yield from _names(child)
