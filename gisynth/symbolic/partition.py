"""The environment's step as a conjunction of small relations, quantified as early as it can be.

Stage: the environment's players (``environment.players``, or the one environment player) +
the agent -> ``Schedule``: relations ``R_1 .. R_n`` whose conjunction is the environment's step,
each with the bits that no later relation mentions. Several players give one relation per copy
(its moves or stay, blocked by the agent as its moves' ``blocked_when`` says) and one per group
of copies that a conjunct of the environment's ``where`` or a disjunct of its ``blocked_when``
reads together (``not (o1_row == o2_row and ...)``: the pair o1, o2). The product of the
players' moves, which the explicit backend lists (5^k moves for k obstacles), is never built: a
predecessor conjoins the relations one by one with ``and_exists`` and drops each copy's next bits
as soon as the last relation reading them is in, and a successor does the same with current bits.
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
    """``relations[i]`` with the current bits (``drop_now[i]``) and next bits (``drop_next[i]``)
    that no later relation reads; their conjunction is the environment's step."""

    relations: tuple[BDD, ...]
    drop_now: tuple[tuple[str, ...], ...]
    drop_next: tuple[tuple[str, ...], ...]

    def pre(self, m: Manager, after: BDD) -> BDD:
        """∃ next. step ∧ after (``after`` over the environment's next bits)."""
        out = after
        for rel, bits in zip(self.relations, self.drop_next):
            out = m.and_exists(out, rel, bits)
        return out

    def post(self, m: Manager, before: BDD) -> BDD:
        """∃ current. before ∧ step (over the environment's next bits)."""
        out = before
        for rel, bits in zip(self.relations, self.drop_now):
            out = m.and_exists(out, rel, bits)
        return out


def schedule(m: Manager, spec: Spec, env: SymbolicPlayer, agent: SymbolicPlayer, step: BDD | None) -> Schedule:
    """The environment's schedule: ``step`` alone (one player), else the players' partition."""
    if step is not None:
        return Schedule((step,), (tuple(current(env.fields)),), (tuple(following(env.fields)),))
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
    """Copy i's own relation, then every group whose last copy is i; bits dropped at their last reader."""
    merged: dict[frozenset[int], BDD] = {}
    for copies_read, rel in groups:
        merged[copies_read] = merged[copies_read] & rel if copies_read in merged else rel
    order = sorted(merged, key=lambda g: (max(g, default=-1), len(g)))
    last = {i: max(n for n, g in enumerate(order) if i in g) for i in range(len(parts))}
    relations = tuple(merged[g] for g in order)
    drop_now = tuple(tuple(current(parts[min(g)])) if len(g) == 1 else () for g in order)  # only a copy's own reads its current bits
    drop_next = tuple(tuple(b for i in sorted(g) if last[i] == n for b in following(parts[i])) for n, g in enumerate(order))
    return Schedule(relations, drop_now, drop_next)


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
