"""Learn a grammar from a word file and test words against it: what ``gisynth infer`` runs.

Stage: inference (pipeline entry). Consumes a training word file, a class (``sl``, ``sp``,
``tsl``), ``k``, a tier for TSL, and an optional test word file; produces a frozen
``InferenceResult`` that the report layer renders. Nothing is printed here.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from gisynth.automata.dfa import DFA, trim
from gisynth.errors import Location, SpecError, did_you_mean
from gisynth.inference.learner import (
    Grammar,
    StringExtensionLearner,
    check_k,
    learner_for,
)
from gisynth.inference.sample import Sample, read_sample
from gisynth.inference.scoring import rejecting_factor, score
from gisynth.inference.strictly_local import StrictlyLocalLearner
from gisynth.inference.strictly_piecewise import StrictlyPiecewiseLearner
from gisynth.inference.tier_learning import TierLearner
from gisynth.inference.tier_local import TierStrictlyLocalLearner, check_tier

FAMILIES = ("sl", "sp", "tsl")


@dataclass(frozen=True)
class Membership:
    """Whether one test line's word is in the learned language."""

    line: int
    text: str
    word: tuple[str, ...]
    accepted: bool


@dataclass(frozen=True)
class Rejection:
    """A rejected test line and the first factor (``factor_key`` order) the grammar lacks."""

    line: int
    text: str
    factor: tuple[str, ...]


@dataclass(frozen=True, eq=False)
class InferenceResult:
    """A learned grammar with where it came from and the verdict on each test line.

    ``alphabet`` is the symbols of the training words; the grammar's automaton is drawn over it.
    ``accepted`` is a read-only boolean array, one entry per line of ``tests``.
    """

    grammar: Grammar
    sample: Sample
    alphabet: tuple[str, ...]
    tests: Sample | None = None
    accepted: np.ndarray | None = None
    tier_identified: bool | None = None
    """For a learned tier: whether the data identifies tier and grammar (``TierLearner``)."""

    @property
    def n_words(self) -> int:
        return len(self.sample.lines)

    @property
    def test_path(self) -> Path | None:
        return self.tests.path if self.tests is not None else None

    @cached_property
    def membership(self) -> tuple[Membership, ...]:
        """One ``Membership`` per test line (built on demand: a large test file needs only the
        counts and the first rejections)."""
        if self.tests is None or self.accepted is None:
            return ()
        return tuple(Membership(t.line, t.text, t.word, bool(a)) for t, a in zip(self.tests.lines, self.accepted))

    def verdicts(self) -> dict[str, bool]:
        """Test line as written -> whether its word is in L(G) (a repeated line: its last)."""
        if self.tests is None or self.accepted is None:
            return {}
        return dict(zip((t.text for t in self.tests.lines), self.accepted.tolist()))

    @property
    def n_tests(self) -> int:
        return len(self.accepted) if self.accepted is not None else 0

    @property
    def n_accepted(self) -> int:
        return int(self.accepted.sum()) if self.accepted is not None else 0

    def labeled(self) -> tuple[int, int]:
        """How many test lines carry a label, and on how many of those the grammar agrees."""
        if self.tests is None or self.accepted is None:
            return 0, 0
        pairs = [(t.label, bool(a)) for t, a in zip(self.tests.lines, self.accepted) if t.label is not None]
        return len(pairs), sum(label == verdict for label, verdict in pairs)

    def rejections(self, limit: int) -> tuple[Rejection, ...]:
        """The first ``limit`` rejected test lines, each with the factor that rejects it."""
        if self.tests is None or self.accepted is None:
            return ()
        first = np.flatnonzero(~self.accepted)[:limit]
        lines = [self.tests.lines[i] for i in first]
        return tuple(Rejection(t.line, t.text, rejecting_factor(self.grammar, t.word)) for t in lines)

    def automaton(self) -> DFA:
        """The grammar's automaton, trimmed to its useful states (with their names).

        SL: the SL_k-FSA (D_k minus moves and finality); SP: states are the subsequences of
        length < k read so far; TSL: the SL_k-FSA of the tier with off-tier self-loops.
        """
        return trim(learner_for(self.grammar).automaton(self.alphabet))


def make_learner(family: str, k: int, tier: Iterable[str] | None = None) -> StringExtensionLearner | TierLearner:
    """The learner for ``family`` with width ``k`` (and ``tier`` for TSL), checking the options;
    TSL without a tier learns the tier (``TierLearner``).

    Raises ``SpecError`` for an unknown class, ``k < 1`` or a tier for a class other than TSL.
    """
    if family not in FAMILIES:
        raise SpecError(f"unknown grammar class {family!r}", hint=did_you_mean(family, FAMILIES))
    check_k(k)
    if family != "tsl":
        if tier is not None:
            raise SpecError(f"a tier applies only to the tsl class, not to {family!r}")
        return StrictlyLocalLearner(k) if family == "sl" else StrictlyPiecewiseLearner(k)
    if tier is None:
        return TierLearner(k)
    return TierStrictlyLocalLearner(k, check_tier(tier))


def infer_file(path: Path | str, family: str, k: int, tier: Iterable[str] | None = None,
               test: Path | str | None = None, chars: bool = False) -> InferenceResult:
    """Learn ``family``-``k`` from the words of ``path``; decide each word of ``test``.

    Every word of the file is one step of a positive presentation (``Gim_f``); see
    ``gisynth.inference.sample`` for the file format (``test`` may carry labels). The test words
    are decided in bulk (``gisynth.inference.scoring``). Raises ``SpecError`` (a ``SampleError``
    for file problems) naming the file and line; a tier symbol that never occurs in the training
    words is an error, since it is most likely a typo.
    """
    learner = make_learner(family, k, tier)
    sample = read_sample(path, chars)
    if isinstance(learner, TierLearner):
        if not sample.symbols:
            raise SpecError("a tier is learned from the symbols of the data, and it has none", Location(sample.path),
                            "give --tier, or words with symbols")
        learner.extend(sample.words)  # the hypothesis once, not once per word
    else:
        for symbol in learner.tier or ():
            if symbol not in sample.symbols:
                raise SpecError(f"tier symbol {symbol!r} does not occur in the data",
                                Location(sample.path), did_you_mean(symbol, sample.symbols))
        for word in sample.words:
            learner.observe(word)
    grammar = learner.grammar
    identified = learner.identified if isinstance(learner, TierLearner) else None
    if test is None:
        return InferenceResult(grammar, sample, sample.symbols, tier_identified=identified)
    tests = read_sample(test, chars, labels=True)
    accepted = score(grammar, sample.symbols, [t.word for t in tests.lines])
    return InferenceResult(grammar, sample, sample.symbols, tests, accepted, identified)
