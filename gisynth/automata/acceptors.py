"""The natural acceptor of each adversary class, stepped one symbol at a time (docs/inference.md).

Stage: automata. Consumes a class (sl, sp, tsl), ``k``, the symbols and (for tsl) the tier;
produces an ``Acceptor`` whose states are explored lazily, since only the states a product
reaches are ever built. A state is a hashable key:

* SL-k: the last ``k-1`` symbols read (fewer at the start), as in D_k (``automata.slk``);
* SP-k: the set of subsequences of length ``1 .. k-1`` read so far (Rogers et al. 2010);
* TSL-k: the last ``k-1`` tier symbols read; symbols off the tier leave the state alone.

Each move *completes* the factors the class's grammar must contain for the move to be allowed:
the k-factor (SL, TSL; with ``⋊`` while the word is shorter than k-1), every new subsequence of
length ``<= k`` (SP), or nothing (a symbol off the tier). A string extension learner's grammar
is the set of completed factors seen, so a move is in the learned language iff all its factors
are known (Heinz 2010, string extension learning).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, TypeAlias

from gisynth.automata.slk import LEFT, state_name
from gisynth.errors import CompileError

CLASSES = ("sl", "sp", "tsl")

# A window of symbols (sl, tsl) or a set of factors (sp): the class says which.
State: TypeAlias = tuple[Any, ...]
Factor = tuple[str, ...]


@dataclass(frozen=True)
class Acceptor:
    """The acceptor of one class over ``symbols``; ``tier`` is used by tsl only."""

    language_class: str
    k: int
    symbols: tuple[str, ...]
    tier: frozenset[str] = frozenset()

    def __post_init__(self) -> None:
        if self.language_class not in CLASSES:
            raise CompileError(f"unknown class {self.language_class!r} (known: {', '.join(CLASSES)})")
        if self.k < 1:
            raise CompileError(f"k must be at least 1, got {self.k}")

    @property
    def initial(self) -> State:
        """λ: nothing read yet."""
        return ()

    def step(self, state: State, symbol: str) -> tuple[State, tuple[Factor, ...]]:
        """The state after reading ``symbol`` and the factors the move completes.

        >>> Acceptor("sl", 3, ("a", "b")).step(("a",), "b")
        (('a', 'b'), (('⋊', 'a', 'b'),))
        >>> Acceptor("sp", 2, ("a", "b")).step((("a",),), "b")
        ((('a',), ('b',)), (('a', 'b'), ('b',)))
        """
        k = self.k
        if self.language_class == "sp":
            seen = ((), *state)
            factors = tuple(sorted({(*s, symbol) for s in seen}))
            grown = tuple(sorted(set(state) | {f for f in factors if len(f) < k}))
            return grown, factors
        if self.language_class == "tsl" and symbol not in self.tier:
            return state, ()
        window = (*state, symbol)
        # Until k-1 symbols are read the factor starts at ⋊ (a prefix shorter than k when
        # fewer than k-2 are: allowed iff some factor starts with it, as in ``allowed``).
        factor = window if len(state) == k - 1 else (LEFT, *window)
        return window[max(0, len(window) - (k - 1)):] if k > 1 else (), (factor,)

    def order(self, state: State) -> tuple[int, list[int] | list[list[int]]]:
        """A sort key that lists states as D_k does: by length, then in symbol order."""
        rank = {s: i for i, s in enumerate(self.symbols)}
        if self.language_class == "sp":
            return (len(state), [[rank[s] for s in f] for f in state])
        return (len(state), [rank[s] for s in state])

    def name(self, state: State) -> str:
        """``ad`` / ``a1 d`` for SL and TSL states (as the paper's figures), ``{a, b a}`` for SP."""
        if self.language_class == "sp":
            return "{" + ", ".join(state_name(f) for f in state) + "}"
        return state_name(state)


def allowed(factors: Sequence[Factor], grammar: frozenset[Factor], k: int) -> bool:
    """Whether a move completing ``factors`` is in the language of ``grammar`` (permitted factors):
    every factor is in it, a short prefix ``⋊u`` only needing to begin one of its factors."""
    for factor in factors:
        if factor in grammar:
            continue
        if factor and factor[0] == LEFT and len(factor) < k and any(g[:len(factor)] == factor for g in grammar):
            continue
        return False
    return True


def forbids(factors: Sequence[Factor], forbidden: frozenset[Factor]) -> bool:
    """Whether one of ``forbidden`` occurs inside a factor the move completes (a forbidden factor
    shorter than k forbids every factor that contains it)."""
    return any(f[i:i + len(g)] == g for f in factors for g in forbidden for i in range(len(f) - len(g) + 1))
