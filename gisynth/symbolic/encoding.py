"""Bit vectors: a finite integer domain as BDD variables, current and next bit side by side.

Stage: a name and a domain ``low..high`` -> ``Field``, whose bits (most significant first) are
declared in the manager as ``name.i`` and ``name.i'``, side by side, so that a relation between a
field's current and next value stays as small as the field. A value ``v`` is stored as ``v -
low``; codes past ``high - low`` are not values (``Field.domain`` excludes them).
"""

from __future__ import annotations

from dataclasses import dataclass

from gisynth.symbolic.bdd import BDD, Manager


@dataclass(frozen=True)
class Field:
    name: str
    low: int
    high: int

    @property
    def width(self) -> int:
        return max(1, (self.high - self.low).bit_length())

    def bits(self, nxt: bool = False) -> tuple[str, ...]:
        return tuple(f"{self.name}.{i}" + ("'" if nxt else "") for i in range(self.width))

    def declare(self, m: Manager) -> None:
        m.declare(name for pair in zip(self.bits(), self.bits(True)) for name in pair)

    def equals(self, m: Manager, value: int, nxt: bool = False) -> BDD:
        """The field holds ``value`` (false outside the domain)."""
        if not self.low <= value <= self.high:
            return m.false
        code = value - self.low
        width = self.width
        return m.cube({bit: bool(code >> (width - 1 - i) & 1) for i, bit in enumerate(self.bits(nxt))})

    def values(self, m: Manager, nxt: bool = False) -> dict[int, BDD]:
        """value -> where the field holds it, for every value of the domain."""
        return {v: self.equals(m, v, nxt) for v in range(self.low, self.high + 1)}

    def domain(self, m: Manager, nxt: bool = False) -> BDD:
        """The codes that are values."""
        out = m.false
        for f in self.values(m, nxt).values():
            out = out | f
        return out

    def unchanged(self, m: Manager) -> BDD:
        """next == current, bit by bit."""
        out = m.true
        for a, b in zip(self.bits(), self.bits(True)):
            x, y = m.var(a), m.var(b)
            out = out & ((x & y) | (~x & ~y))
        return out

    def decode(self, assignment: dict[str, bool], nxt: bool = False) -> int:
        code = 0
        for bit in self.bits(nxt):
            code = code * 2 + int(assignment[bit])
        return code + self.low


def current(fields: tuple[Field, ...]) -> list[str]:
    return [b for f in fields for b in f.bits()]


def following(fields: tuple[Field, ...]) -> list[str]:
    return [b for f in fields for b in f.bits(True)]


def to_next(fields: tuple[Field, ...]) -> dict[str, str]:
    return dict(zip(current(fields), following(fields)))


def to_current(fields: tuple[Field, ...]) -> dict[str, str]:
    return dict(zip(following(fields), current(fields)))


def declare(m: Manager, groups: list[tuple[Field, ...]]) -> None:
    """Declare the fields in order, each field's bits together, except the last group's (the
    players'), declared bit by bit: every field's most significant bit, then the next, ... So
    ``r == o1_row`` (the agent on an obstacle's row) is a chain as long as a field, where with each
    player's bits grouped it grows with every bit in between (docs/symbolic.md: 100x fewer nodes)."""
    for group in groups[:-1]:
        for f in group:
            f.declare(m)
    players = groups[-1]
    for i in range(max((f.width for f in players), default=0)):
        for f in players:
            if i < f.width:
                m.declare([f.bits()[i], f.bits(True)[i]])
