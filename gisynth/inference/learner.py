"""String extension learners (Heinz 2010): the grammar is the union of the factors observed.

Stage: inference. Consumes words (tuples of symbol names) one at a time or in batch; produces a
frozen ``Grammar``. Def. "String Extension Learner": ``Gim_f(phi[0]) = {}`` and
``Gim_f(phi[i]) = Gim_f(phi[i-1]) ∪ f(phi(i))``, with a pause ``#`` leaving the grammar as it is;
the language of a grammar G is ``L_f(G) = {w : f(w) ⊆ G}``. For each class of the family (SL-k,
SP-k, TSL-k) the learner identifies the class in the limit from positive presentations: once the
content of the presentation covers every factor of the target's useful grammar ``f(L)``, the
hypothesis is exactly ``f(L)`` and no later word of ``L`` changes it.

Subclasses give the string extension function ``factors`` and register themselves by ``family``
so that a stored ``Grammar`` can answer membership on its own (``Grammar.accepts``).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import ClassVar, Final

from gisynth.automata.dfa import DFA
from gisynth.automata.slk import BOUNDARIES, LEFT, RIGHT
from gisynth.errors import SpecError

Word = tuple[str, ...]
Factor = tuple[str, ...]


class _Pause:
    """The pause ``#`` of a positive presentation: "no data" at this step."""

    _instance: ClassVar[_Pause | None] = None

    def __new__(cls) -> _Pause:
        if cls._instance is None:
            cls._instance = super().__new__(cls)
        return cls._instance

    def __repr__(self) -> str:
        return "PAUSE"


PAUSE: Final = _Pause()

_RANK = {LEFT: 0, RIGHT: 2}


def factor_key(factor: Factor) -> tuple[int, tuple[tuple[int, str], ...]]:
    """Sort key for factors: shorter first, then symbol by symbol with ``⋊`` first and ``⋉`` last.

    >>> sorted([("b", "⋉"), ("⋊", "a"), ("a", "b")], key=factor_key)
    [('⋊', 'a'), ('a', 'b'), ('b', '⋉')]
    """
    return (len(factor), tuple((_RANK.get(s, 1), s) for s in factor))


@dataclass(frozen=True)
class Grammar:
    """A string extension grammar: a finite set of factors and the function that defines them.

    ``family`` names the string extension function (``sl``, ``sp``, ``tsl``), ``k`` its width and
    ``tier`` the tier alphabet of a TSL grammar (sorted; ``None`` otherwise). Iterating gives the
    factors in ``factor_key`` order, which is what reports print.
    """

    family: str
    k: int
    factors: frozenset[Factor]
    tier: tuple[str, ...] | None = None

    def __post_init__(self) -> None:
        # freeze on the way in: any collection of factor sequences becomes a frozenset of tuples
        object.__setattr__(self, "factors", frozenset(tuple(f) for f in self.factors))
        if self.tier is not None:
            object.__setattr__(self, "tier", tuple(sorted(set(self.tier))))

    def __iter__(self) -> Iterator[Factor]:
        return iter(self.sorted())

    def __len__(self) -> int:
        return len(self.factors)

    def __contains__(self, factor: object) -> bool:
        return factor in self.factors

    def sorted(self) -> tuple[Factor, ...]:
        """The factors in a deterministic order (``factor_key``)."""
        return tuple(sorted(self.factors, key=factor_key))

    def accepts(self, word: Sequence[str]) -> bool:
        """Membership in ``L_f(G) = {w : f(w) ⊆ G}``."""
        return learner_for(self).accepts(word)


def check_word(word: Sequence[str]) -> Word:
    """Return ``word`` as a tuple of symbols, refusing strings and boundary symbols.

    A bare ``str`` is refused because ``"ab"`` could mean one symbol or two.
    """
    if isinstance(word, str):
        raise TypeError(f"a word is a sequence of symbols, not the string {word!r}")
    word = tuple(word)
    for symbol in word:
        if not isinstance(symbol, str) or not symbol:
            raise SpecError(f"symbols must be non-empty strings, got {symbol!r} in {word!r}")
        if symbol in BOUNDARIES:
            raise SpecError(f"the boundary symbol {symbol!r} cannot occur inside a word")
    return word


def check_k(k: int) -> int:
    """Validate the width ``k`` of a string extension function."""
    if isinstance(k, bool) or not isinstance(k, int) or k < 1:
        raise SpecError(f"k must be a positive integer, got {k!r}")
    return k


class StringExtensionLearner(ABC):
    """The learner ``Gim_f`` for one string extension function ``f`` (``factors``).

    The learner is the one mutable object of the inference stage: ``observe`` grows its grammar;
    ``grammar`` is a frozen snapshot. ``accepts`` asks about the current hypothesis.
    """

    family: ClassVar[str]
    _registry: ClassVar[dict[str, type[StringExtensionLearner]]] = {}

    def __init__(self, k: int) -> None:
        self.k = check_k(k)
        self._grammar: set[Factor] = set()

    def __init_subclass__(cls, **kwargs: object) -> None:
        super().__init_subclass__(**kwargs)
        if "family" in cls.__dict__:
            StringExtensionLearner._registry[cls.family] = cls

    @abstractmethod
    def factors(self, word: Sequence[str]) -> frozenset[Factor]:
        """The string extension function ``f(word)``."""

    @property
    def tier(self) -> tuple[str, ...] | None:
        return None

    @classmethod
    def from_grammar(cls, grammar: Grammar) -> StringExtensionLearner:
        """A learner of the grammar's family whose hypothesis is ``grammar``."""
        learner = cls(grammar.k)
        learner._grammar = set(grammar.factors)
        return learner

    def observe(self, word: Sequence[str] | _Pause | None) -> bool:
        """Add ``f(word)`` to the grammar; a pause (``PAUSE`` or ``None``) adds nothing.

        Returns whether the grammar grew, which is how a session tells new behaviour from old.
        """
        if word is None or isinstance(word, _Pause):  # PAUSE is its only instance
            return False
        new = self.factors(word) - self._grammar
        self._grammar |= new
        return bool(new)

    @property
    def grammar(self) -> Grammar:
        return Grammar(self.family, self.k, frozenset(self._grammar), self.tier)

    def accepts(self, word: Sequence[str]) -> bool:
        """Whether ``word`` is in the language of the current hypothesis."""
        return self.factors(word) <= self._grammar

    @abstractmethod
    def automaton(self, alphabet: Sequence[str] | None = None) -> DFA:
        """An FSA for the current hypothesis over ``alphabet`` (default: the grammar's symbols)."""


def learner_for(grammar: Grammar) -> StringExtensionLearner:
    """The learner of ``grammar.family`` holding ``grammar`` as its hypothesis."""
    cls = StringExtensionLearner._registry.get(grammar.family)
    if cls is None:
        known = ", ".join(sorted(StringExtensionLearner._registry))
        raise SpecError(f"unknown grammar class {grammar.family!r} (known: {known})")
    return cls.from_grammar(grammar)


def learn(learner: Callable[..., StringExtensionLearner],
          words: Iterable[Sequence[str] | _Pause | None], **params: object) -> Grammar:
    """Batch learning: ``Gim_f`` applied to the whole finite presentation ``words``.

    ``learner`` is a learner class (called with ``params``, e.g. ``k=3``) or a factory.

    >>> from gisynth.inference.strictly_local import StrictlyLocalLearner
    >>> learn(StrictlyLocalLearner, [("a",), PAUSE], k=2).sorted()
    (('⋊', 'a'), ('a', '⋉'))
    """
    gim = learner(**params)
    for word in words:
        gim.observe(word)
    return gim.grammar
