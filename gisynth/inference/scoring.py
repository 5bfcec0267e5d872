"""Bulk membership: decide many test words against one grammar in a few numpy passes.

Stage: inference. Consumes a ``Grammar``, the alphabet it was learned over and a list of words;
produces a read-only boolean array (word i is in ``L(G)``) and, for the first rejected words, the
factor that rejects each. Deciding word by word (``Grammar.accepts``) builds every factor as a
tuple, which costs microseconds per symbol; here every word becomes integers once:

* SL-k and TSL-k: the words (projected onto the tier for TSL) are laid end to end as ``⋊w⋉``
  segments, padded to at least k symbols; every k-window is one integer in base |alphabet| + 4,
  looked up among the grammar's factors encoded the same way (one pass over the windows);
* SP-k: every word matches the grammar's minimal forbidden subsequences, all words and patterns
  at once, one position per numpy step (so the cost is the total length times the patterns,
  plus one step per symbol of the longest word). The grammar's DFA would do, but it can have
  exponentially many states.

A grammar whose windows do not fit in 63 bits (a huge alphabet with a large k) is decided word
by word.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from gisynth.arrays import readonly
from gisynth.automata.slk import LEFT, RIGHT
from gisynth.inference.learner import Factor, Grammar, factor_key, learner_for

Word = tuple[str, ...]


@dataclass(frozen=True)
class Encoded:
    """Words as one flat int64 array of symbol ids and their lengths; an unknown symbol is
    ``len(alphabet)``."""

    symbols: np.ndarray
    lengths: np.ndarray

    @classmethod
    def of(cls, words: Sequence[Word], alphabet: Sequence[str]) -> Encoded:
        index = {s: i for i, s in enumerate(alphabet)}
        unknown = len(alphabet)
        flat = [index.get(s, unknown) for word in words for s in word]
        return cls(np.array(flat, dtype=np.int64), np.array([len(w) for w in words], dtype=np.int64))


def score(grammar: Grammar, alphabet: Sequence[str], words: Sequence[Word]) -> np.ndarray:
    """Whether each word is in ``L(grammar)``, as a read-only boolean array.

    ``alphabet`` names the symbol ids (the training symbols); any other symbol is unknown, which
    rejects an SL or SP word and is off the tier (free) for TSL, as ``Grammar.accepts`` says.
    """
    alphabet = tuple(alphabet)
    # symbols of the grammar (or its tier) the alphabet lacks get ids too
    named = {s for f in grammar.factors for s in f} | set(grammar.tier or ())
    alphabet += tuple(sorted(named - set(alphabet) - {LEFT, RIGHT}))
    if grammar.family == "sp":
        return readonly(_sp_scores(grammar, alphabet, Encoded.of(words, alphabet)))
    if (len(alphabet) + 4) ** grammar.k >= 2 ** 63:
        return readonly(np.array([grammar.accepts(w) for w in words], dtype=bool))
    encoded = Encoded.of(words, alphabet)
    if grammar.family == "tsl":
        encoded = _project(encoded, alphabet, grammar.tier or ())
    return readonly(_window_scores(grammar, alphabet, encoded))


def rejecting_factor(grammar: Grammar, word: Word) -> Factor:
    """The first factor (``factor_key`` order) of ``word`` that the grammar lacks; the word must
    be rejected."""
    return min(learner_for(grammar).factors(word) - grammar.factors, key=factor_key)


def _project(encoded: Encoded, alphabet: tuple[str, ...], tier: Sequence[str]) -> Encoded:
    """Erase the symbols off the tier (unknown symbols included) from every word."""
    on_tier = np.zeros(len(alphabet) + 1, dtype=bool)
    on_tier[[i for i, s in enumerate(alphabet) if s in set(tier)]] = True
    keep = on_tier[encoded.symbols]
    word_of = np.repeat(np.arange(len(encoded.lengths)), encoded.lengths)
    lengths = np.bincount(word_of[keep], minlength=len(encoded.lengths)).astype(np.int64)
    return Encoded(encoded.symbols[keep], lengths)


def _window_scores(grammar: Grammar, alphabet: tuple[str, ...], encoded: Encoded) -> np.ndarray:
    """SL-k membership of every word of ``encoded``: all k-windows of ``⋊w⋉`` in the grammar."""
    k, n = grammar.k, len(encoded.lengths)
    left, right, pad = len(alphabet) + 1, len(alphabet) + 2, len(alphabet) + 3
    base = len(alphabet) + 4
    ids = {s: i for i, s in enumerate(alphabet)} | {LEFT: left, RIGHT: right}
    codes = np.array(sorted(_code([ids[s] for s in f], k, pad, base) for f in grammar.factors), dtype=np.int64)
    # one segment per word: ⋊ w ⋉, padded to k so that a short word is one (padded) window
    segment = np.maximum(encoded.lengths + 2, k)
    start = np.cumsum(segment) - segment
    augmented = np.full(int(segment.sum()), pad, dtype=np.int64)
    augmented[start] = left
    augmented[start + encoded.lengths + 1] = right
    offsets = np.cumsum(encoded.lengths) - encoded.lengths
    word_of_symbol = np.repeat(np.arange(n), encoded.lengths)
    position = np.arange(len(encoded.symbols)) - offsets[word_of_symbol] + start[word_of_symbol] + 1
    augmented[position] = encoded.symbols
    m = max(len(augmented) - k + 1, 0)  # every segment holds at least one window
    window = np.zeros(m, dtype=np.int64)
    for j in range(k):
        window = window * base + augmented[j:j + m]
    word_of = np.repeat(np.arange(n), segment)[:m]
    valid = np.arange(m) - start[word_of] <= segment[word_of] - k
    found = np.searchsorted(codes, window)
    hit = (found < len(codes)) & (codes[np.minimum(found, len(codes) - 1)] == window) if len(codes) else \
        np.zeros(m, dtype=bool)
    accepted = np.ones(n, dtype=bool)
    accepted[word_of[valid & ~hit]] = False
    return accepted


def _code(ids: list[int], k: int, pad: int, base: int) -> int:
    """The integer of one window: its symbol ids in base ``base``, padded on the right to k."""
    value = 0
    for i in ids + [pad] * (k - len(ids)):
        value = value * base + i
    return value


def _sp_scores(grammar: Grammar, alphabet: tuple[str, ...], encoded: Encoded) -> np.ndarray:
    """SP-k membership: no word may hold a *minimal* forbidden subsequence (one not in G whose
    shorter subsequences all are). Every word tracks, for each such pattern, how much of it it
    has matched; all words advance one position per numpy step."""
    patterns = sorted(_minimal_forbidden(grammar.factors, grammar.k, alphabet), key=factor_key)
    n = len(encoded.lengths)
    if () in patterns or not n:
        return np.zeros(n, dtype=bool)
    index = {a: i for i, a in enumerate(alphabet)}
    width = max(len(p) for p in patterns) if patterns else 0
    # wanted[p, j]: the symbol id pattern p needs after matching j symbols (-1 once complete)
    wanted = np.full((len(patterns), width + 1), -1, dtype=np.int64)
    for i, pattern in enumerate(patterns):
        wanted[i, :len(pattern)] = [index[a] for a in pattern]
    order = np.argsort(-encoded.lengths, kind="stable")
    lengths = encoded.lengths[order]
    first = (np.cumsum(encoded.lengths) - encoded.lengths)[order]
    matched = np.zeros((n, len(patterns)), dtype=np.int64)
    rows = np.arange(len(patterns))
    unknown = np.zeros(n, dtype=bool)
    active = np.searchsorted(-lengths, -np.arange(int(lengths[0])), side="left")  # words longer than t
    for t, a in enumerate(active):
        symbol = encoded.symbols[first[:a] + t]
        unknown[:a] |= symbol == len(alphabet)
        matched[:a] += wanted[rows, matched[:a]] == symbol[:, None]
    complete = (matched == np.array([len(p) for p in patterns], dtype=np.int64)).any(axis=1)
    accepted = np.empty(n, dtype=bool)
    accepted[order] = ~(complete | unknown)
    return accepted


def _minimal_forbidden(grammar: frozenset[Factor], k: int, alphabet: tuple[str, ...]) -> set[Factor]:
    """The subsequences of length <= k over ``alphabet`` not in G whose one-shorter
    subsequences are all in G (``()`` when λ itself is missing)."""
    if () not in grammar:
        return {()}
    candidates = {g[:i] + (a,) + g[i:] for g in grammar if len(g) < k for i in range(len(g) + 1) for a in alphabet}
    return {c for c in candidates - grammar if all(c[:i] + c[i + 1:] in grammar for i in range(len(c)))}
