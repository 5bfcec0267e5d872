"""Learning the tier of a TSL-k language together with its grammar, from positive data.

Stage: inference. Consumes words one at a time; produces, after each, a TSL-k ``Grammar`` whose
tier is learned, and whether the data seen identifies it. The problem and its answer follow
Jardine and Heinz (2016, the 2-TSL learner 2TSLIA), Jardine and McMullin (2017, k-TSLIA) and
Lambert (2021): a symbol belongs to the tier iff it is not *free*, where sigma is free in L when
inserting or deleting one sigma anywhere never changes membership. The tier of a TSL-k language
is not unique (a free symbol may be put on the tier with a grammar that ignores it), but its set
of non-free symbols is, and the language is TSL-k on exactly that tier: that is the tier learned.

The test on the data (our formulation of those learners' "freely distributed" test). Project the
words onto the current tier T and collect their k-factors ``F_k`` and (k+1)-factors ``F_k+1``
(the SL factors of ``⋊π_T(w)⋉``). A symbol sigma of T is judged free when

* deleting any sigma from any (k+1)-factor leaves a k-factor of ``F_k`` (deletion is harmless), and
* inserting sigma anywhere in any k-factor (not before ``⋊`` nor after ``⋉``) gives a
  (k+1)-factor of ``F_k+1`` (insertion was seen).

Starting from every symbol on the tier, the first symbol (in sorted order) judged free is taken
off and the test repeats until no symbol is free; the grammar is ``F_k`` of the final tier. If L
is TSL-k with non-free symbols T* and the data holds every k- and (k+1)-factor of ``π_T(L)`` for
each tier T between T* and the alphabet, exactly the free symbols leave, in any order: a free
symbol passes on every tier, and a symbol of T* fails on every tier that contains T* (a word of
L without free symbols that becomes illegal by one insertion or deletion is a witness; its
factors consist of T* symbols, so they are the same on every such tier). The result is then the
true tier and the true grammar ``f_k(π_T*(L))``.

*Identified* means the data holds every (k+1)-factor the hypothesis allows (``F_k+1`` equals the
(k+1)-factors of ``L(T, F_k)``): the data is a characteristic sample of the hypothesis itself.
A characteristic sample of the target always makes it true; positive data can never rule out a
larger target, so "identified" is a statement about the data, not a proof about the target.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence

from gisynth.automata.dfa import DFA
from gisynth.automata.slk import LEFT, RIGHT
from gisynth.inference.learner import PAUSE, Factor, Grammar, check_k, check_word
from gisynth.inference.strictly_local import sl_factors
from gisynth.inference.tier_local import project, tsl_automaton

Word = tuple[str, ...]


def window_sets(words: Iterable[Word], k: int, tier: Iterable[str]) -> tuple[set[Factor], set[Factor]]:
    """``F_k`` and ``F_k+1``: the SL factors of width k and k+1 of the words projected on ``tier``."""
    tier = frozenset(tier)
    narrow: set[Factor] = set()
    wide: set[Factor] = set()
    for projected in {project(w, tier) for w in words}:
        narrow |= sl_factors(projected, k)
        wide |= sl_factors(projected, k + 1)
    return narrow, wide


def is_free(symbol: str, narrow: set[Factor], wide: set[Factor], holding: dict[str, list[Factor]]) -> bool:
    """The data's verdict on ``symbol`` (module docstring): harmless to delete, seen inserted.
    A symbol the data never shows is not free (without data, nothing is seen inserted).
    ``holding`` lists the (k+1)-factors that hold each symbol."""
    if symbol not in holding:
        return False
    for factor in holding[symbol]:
        for i, s in enumerate(factor):
            if s == symbol and factor[:i] + factor[i + 1:] not in narrow:
                return False
    for factor in narrow:
        first = 1 if factor[0] == LEFT else 0
        last = len(factor) - 1 if factor[-1] == RIGHT else len(factor)
        for i in range(first, last + 1):
            if factor[:i] + (symbol,) + factor[i:] not in wide:
                return False
    return True


def allowed_windows(grammar: set[Factor], k: int) -> set[Factor]:
    """The (k+1)-factors of the words of ``L(grammar)`` (an SL-k grammar all of whose factors
    are used): its whole short words, and every two k-factors that overlap in k-1 symbols."""
    whole = {f for f in grammar if f[0] == LEFT and f[-1] == RIGHT}
    full = [f for f in grammar if len(f) == k and not (f[0] == LEFT and f[-1] == RIGHT)]
    by_prefix: dict[Factor, list[Factor]] = {}
    for z in full:
        if z[0] != LEFT:
            by_prefix.setdefault(z[:-1], []).append(z)
    joined = {y + z[-1:] for y in full if y[-1] != RIGHT for z in by_prefix.get(y[1:], ())}
    return whole | joined


def learn_tier(words: Iterable[Word], k: int, alphabet: Iterable[str]) -> tuple[tuple[str, ...], set[Factor], bool]:
    """The learned tier (sorted), its grammar ``F_k`` and whether the data identifies them."""
    words = list(words)
    return settle(alphabet, k, lambda tier: window_sets(words, k, tier))


def settle(alphabet: Iterable[str], k: int,
           windows: Callable[[list[str]], tuple[set[Factor], set[Factor]]]) -> tuple[tuple[str, ...], set[Factor], bool]:
    """``learn_tier`` on the data whose ``window_sets`` on a tier ``windows`` gives."""
    tier = sorted(set(alphabet))
    while True:
        narrow, wide = windows(tier)
        holding: dict[str, list[Factor]] = {}
        for factor in wide:
            for s in set(factor):
                holding.setdefault(s, []).append(factor)
        free = next((s for s in tier if is_free(s, narrow, wide, holding)), None)
        if free is None:
            return tuple(tier), narrow, wide == allowed_windows(narrow, k)
        tier.remove(free)


class TierLearner:
    """A TSL-k learner that learns the tier too: the hypothesis is recomputed from the distinct
    words seen whenever a new one arrives (the tier may shrink, so the grammar is not a union).
    The window sets of each tier tried are kept and grown with the new words only, so that a
    stream of words (``learn`` feeds every prefix of a play) costs in proportion to its length.

    ``alphabet`` holds symbols known before any data (an adversary's actions): they start on
    the tier, so a symbol never seen is forbidden, as a string extension learner would have it.

    >>> gim = TierLearner(2)
    >>> for word in ["", "a", "b", "ab", "ba", "bb", "bab", "abb", "bba", "bbb"]:
    ...     _ = gim.observe(tuple(word))
    >>> gim.tier, gim.identified, gim.accepts(tuple("bab")), gim.accepts(tuple("abba"))
    (('a',), True, True, False)
    """

    family = "tsl"

    def __init__(self, k: int, alphabet: Iterable[str] = ()) -> None:
        self.k = check_k(k)
        self.alphabet = tuple(sorted(set(alphabet)))
        self._words: dict[Word, None] = {}
        self._windows: dict[tuple[str, ...], tuple[set[Factor], set[Factor]]] = {}
        self._tier, self._grammar, self._identified = learn_tier((), self.k, self.alphabet)

    def observe(self, word: Sequence[str] | object | None) -> bool:
        """Take one word (a pause or ``None`` adds nothing); return whether the tier or the
        grammar changed."""
        return self.extend([word])

    def extend(self, words: Iterable[Sequence[str] | object | None]) -> bool:
        """Take many words, recomputing the hypothesis once; return whether it changed."""
        new = [check_word(w) for w in words if w is not None and w is not PAUSE]  # type: ignore[arg-type]  # a word, once None and pauses are out
        new = [w for w in new if w not in self._words]
        if not new:
            return False
        new = list(dict.fromkeys(new))
        self._words.update(dict.fromkeys(new))
        for tier, (narrow, wide) in self._windows.items():
            more_narrow, more_wide = window_sets(new, self.k, tier)
            narrow |= more_narrow
            wide |= more_wide
        symbols = sorted(set(self.alphabet) | {s for w in self._words for s in w})
        before = (self._tier, self._grammar)
        self._tier, self._grammar, self._identified = settle(symbols, self.k, self._windows_on)
        return (self._tier, self._grammar) != before

    def _windows_on(self, tier: list[str]) -> tuple[set[Factor], set[Factor]]:
        key = tuple(tier)
        if key not in self._windows:
            self._windows[key] = window_sets(self._words, self.k, tier)
        narrow, wide = self._windows[key]
        return set(narrow), wide

    @property
    def tier(self) -> tuple[str, ...]:
        return self._tier

    @property
    def identified(self) -> bool:
        """Whether the data seen is a characteristic sample of the current hypothesis."""
        return self._identified

    @property
    def grammar(self) -> Grammar:
        return Grammar("tsl", self.k, frozenset(self._grammar), self._tier)

    def factors(self, word: Sequence[str]) -> frozenset[Factor]:
        return sl_factors(project(word, self._tier), self.k)

    def accepts(self, word: Sequence[str]) -> bool:
        return self.factors(word) <= self._grammar

    def automaton(self, alphabet: Sequence[str] | None = None) -> DFA:
        return tsl_automaton(self._grammar, self.k, self._tier or (), alphabet)
