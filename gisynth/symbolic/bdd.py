"""The BDD manager the symbolic backend runs on: oxidd's BDDs with complement edges.

Why oxidd and not dd.cudd: docs/symbolic.md (measured by ``benchmarks/bdd_libraries.py``: the
same partitioned game in both, oxidd 2-3x less CPU time on the larger instances). Every other
module reaches the library through ``Manager`` only, so the choice is this module's. The
variable order is the declaration order (oxidd does not reorder): the spec gives a good one.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from contextlib import contextmanager
import resource
from itertools import product
from typing import Any

from gisynth.errors import CompileError, Location, SolveError, install_hint

INSTALL_HINT = install_hint("symbolic")
NODES = 1 << 26       # inner nodes the manager may hold, fewer under an address-space limit
MIN_NODES = 1 << 16
BYTES_PER_NODE = 64   # address space oxidd reserves per node of capacity (node and unique tables, cache)
RESERVED = 2560 << 20  # and once, whatever the capacity (measured: 2.1 GiB for its worker pool and arenas)
# The apply cache is allocated and touched up front: 2^22 entries are 75 MiB and 0.2 CPU s before
# the first operation, more than a small game needs; a large one needs them all (the obstacles'
# (16, 3), 34 state bits, took 1.4x the time with 2^20 entries and 6x with 2^18: an evicted entry
# makes an operation redo shared work). Games of up to SMALL_GAME state bits get 2^20.
CACHE, SMALL_CACHE, SMALL_GAME = 1 << 22, 1 << 20, 28
THREADS = 1  # two took 8-12% more CPU seconds on the obstacle family, (4, 4) to (16, 3)

BDD = Any  # an oxidd.bcdd.BCDDFunction


def available() -> bool:
    """Whether oxidd can be imported (the ``symbolic`` extra is installed)."""
    try:
        import oxidd.bcdd  # noqa: F401
    except ImportError:
        return False
    return True


@contextmanager
def full_table_is_an_error() -> Iterator[None]:
    """oxidd's DDMemoryError (a MemoryError: the manager's node table is full, ``node_capacity``)
    as the solver's one-line error, never a traceback."""
    try:
        yield
    except MemoryError:
        raise SolveError("the symbolic game outgrew the BDD manager's node table", Location(path="task"),
                         "shrink the instance") from None


def node_capacity() -> int:
    """``NODES``, halved until it fits the address-space limit (``ulimit -v``): oxidd reserves its
    tables up front and aborts the process, past any exception, when the reservation fails."""
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    if soft == resource.RLIM_INFINITY:
        return NODES
    try:
        with open("/proc/self/statm", encoding="ascii") as statm:
            used = int(statm.read().split()[0]) * resource.getpagesize()
    except OSError:
        used = 0
    spare = soft - used - RESERVED
    nodes = NODES
    while nodes > MIN_NODES and nodes * BYTES_PER_NODE > spare:
        nodes //= 2
    if nodes * BYTES_PER_NODE > spare:
        raise CompileError(f"the symbolic backend needs {(MIN_NODES * BYTES_PER_NODE + RESERVED) >> 20} MiB of address "
                           f"space beyond what is in use, and the limit leaves {max(spare, 0) >> 20} MiB",
                           hint="raise ulimit -v, or use --backend explicit")
    return nodes


class Manager:
    """One oxidd manager: variables declared in order, the few operations the solvers use."""

    def __init__(self, state_bits: int | None = None) -> None:
        """``state_bits``: how many bits a game state has (sizes the cache; None: the largest)."""
        try:
            import oxidd.bcdd
            from oxidd.util import BooleanOperator
        except ImportError:
            raise CompileError("the symbolic backend needs oxidd, which is not installed", hint=INSTALL_HINT) from None
        self._and = BooleanOperator.AND
        nodes = node_capacity()
        cache = SMALL_CACHE if state_bits is not None and state_bits <= SMALL_GAME else CACHE
        self.dd = oxidd.bcdd.BCDDManager(nodes, min(cache, nodes // 16), THREADS)
        self.true: BDD = self.dd.true()
        self.false: BDD = self.dd.false()
        self._index: dict[str, int] = {}
        self._substitutions: dict[tuple[tuple[str, Any], ...], Any] = {}

    def declare(self, names: Iterable[str]) -> None:
        """Add variables below those declared so far (the order is declaration order)."""
        names = list(names)
        for name, var in zip(names, self.dd.add_named_vars(names)):
            self._index[name] = var

    def var(self, name: str) -> BDD:
        return self.dd.var(self._index[name])

    def _cube(self, names: Iterable[str]) -> BDD:
        out = self.true
        for name in names:
            out = out & self.var(name)
        return out

    def and_exists(self, f: BDD, g: BDD, names: Iterable[str]) -> BDD:
        """∃ names. f ∧ g, in one pass (the relational product)."""
        return f.apply_exists(self._and, g, self._cube(names))

    def _substitute(self, f: BDD, pairs: tuple[tuple[str, Any], ...]) -> BDD:
        if pairs not in self._substitutions:
            def value(v: Any) -> BDD:
                return v if not isinstance(v, (str, bool)) else (self.var(v) if isinstance(v, str) else
                                                                   (self.true if v else self.false))
            self._substitutions[pairs] = f.make_substitution([(self._index[k], value(v)) for k, v in pairs])
        return f.substitute(self._substitutions[pairs])

    def rename(self, f: BDD, mapping: Mapping[str, str]) -> BDD:
        return self._substitute(f, tuple(sorted(mapping.items())))

    def restrict(self, f: BDD, values: Mapping[str, bool]) -> BDD:
        """f with some variables fixed (a cofactor)."""
        return self._substitute(f, tuple(sorted(values.items())))

    def cube(self, values: Mapping[str, bool]) -> BDD:
        out = self.true
        for name, value in values.items():
            out = out & (self.var(name) if value else ~self.var(name))
        return out

    def count(self, f: BDD, names: Iterable[str]) -> int:
        """How many assignments of ``names`` (a superset of f's support) satisfy f."""
        return int(f.sat_count(len(list(names))))

    def nodes(self, roots: Iterable[BDD]) -> tuple[list[tuple[str, int, int]], list[int]]:
        """The BDDs of ``roots`` as plain nodes (variable, low id, high id), without complement
        edges, each after its children; ids 0 and 1 are false and true, node i is id i + 2. Also
        each root's id. For a file a controller evaluates without oxidd (``report.strategy_bdd``)."""
        names = {index: name for name, index in self._index.items()}
        ids: dict[Any, int] = {self.false: 0, self.true: 1}
        out: list[tuple[str, int, int]] = []
        for root in roots:
            stack = [root]
            while stack:
                f = stack[-1]
                if f in ids:
                    stack.pop()
                    continue
                high, low = f.cofactor_true(), f.cofactor_false()
                waiting = [g for g in (high, low) if g not in ids]
                if waiting:
                    stack.extend(waiting)
                    continue
                stack.pop()
                ids[f] = len(out) + 2
                out.append((names[f.node_var()], ids[low], ids[high]))
        return out, [ids[root] for root in roots]

    def assignments(self, f: BDD, names: Iterable[str]) -> Iterator[dict[str, bool]]:
        """Every assignment of ``names`` that satisfies f (f's support must lie inside them)."""
        names = list(names)
        while f != self.false:
            picked = f.pick_cube()
            fixed = {n: picked[self._index[n]] for n in names if picked[self._index[n]] is not None}
            free = [n for n in names if n not in fixed]
            for values in product((False, True), repeat=len(free)):
                yield {**fixed, **dict(zip(free, values))}
            f = f & ~self.cube(fixed)
