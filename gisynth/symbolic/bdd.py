"""The BDD manager the symbolic backend runs on: dd.cudd (CUDD) with a fixed variable order.

Why dd.cudd and not oxidd: docs/symbolic.md (measured by ``benchmarks/bdd_libraries.py``).
Every other module reaches the library through ``Manager`` only, so the choice is this module's.
Dynamic reordering is off: the spec gives a good order (players grouped, current and next bits
interleaved), and sifting tripled the time of the obstacle family.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from typing import Any

from gisynth.errors import CompileError

INSTALL_HINT = "install the symbolic extra: pip install 'gisynth[symbolic]' (dd with its CUDD extension)"

BDD = Any  # a dd.cudd.Function


def available() -> bool:
    """Whether dd.cudd can be imported (the ``symbolic`` extra is installed)."""
    try:
        import dd.cudd  # noqa: F401
    except ImportError:
        return False
    return True


class Manager:
    """One CUDD manager: variables declared in order, the few operations the solvers use."""

    def __init__(self) -> None:
        try:
            import dd.cudd
        except ImportError:
            raise CompileError("the symbolic backend needs dd.cudd, which is not installed", hint=INSTALL_HINT) from None
        self._and_exists = dd.cudd.and_exists
        self.bdd = dd.cudd.BDD()
        self.bdd.configure(reordering=False)
        self.true: BDD = self.bdd.true
        self.false: BDD = self.bdd.false
        self.names: list[str] = []

    def declare(self, names: Iterable[str]) -> None:
        """Add variables below those declared so far (the order is declaration order)."""
        names = list(names)
        self.bdd.declare(*names)
        self.names.extend(names)

    def var(self, name: str) -> BDD:
        return self.bdd.var(name)

    def exists(self, names: Iterable[str], f: BDD) -> BDD:
        return self.bdd.exist(set(names), f)

    def and_exists(self, f: BDD, g: BDD, names: Iterable[str]) -> BDD:
        """∃ names. f ∧ g, in one pass (CUDD's relational product)."""
        return self._and_exists(f, g, set(names))

    def rename(self, f: BDD, mapping: Mapping[str, str]) -> BDD:
        return self.bdd.let(dict(mapping), f)

    def restrict(self, f: BDD, values: Mapping[str, bool]) -> BDD:
        """f with some variables fixed (a cofactor)."""
        return self.bdd.let(dict(values), f)

    def cube(self, values: Mapping[str, bool]) -> BDD:
        return self.bdd.cube(dict(values))

    def count(self, f: BDD, names: Iterable[str]) -> int:
        """How many assignments of ``names`` (a superset of f's support) satisfy f."""
        return int(self.bdd.count(f, nvars=len(list(names))))

    def assignments(self, f: BDD, names: Iterable[str]) -> Iterator[dict[str, bool]]:
        """Every assignment of ``names`` that satisfies f (f's support must lie inside them)."""
        return self.bdd.pick_iter(f, care_vars=set(names))

    def size(self, f: BDD) -> int:
        """Nodes of f's BDD."""
        return len(f)
