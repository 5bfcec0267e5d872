"""Learn a grammar from a word file and test words against it: what ``gisynth infer`` runs.

Stage: inference (pipeline entry). Consumes a training word file, a class (``sl``, ``sp``,
``tsl``), ``k``, a tier for TSL, and an optional test word file; produces a frozen
``InferenceResult`` that the report layer renders. Nothing is printed here.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from gisynth.automata.dfa import DFA, trim
from gisynth.errors import Location, SpecError, did_you_mean
from gisynth.inference.learner import (
    Grammar,
    StringExtensionLearner,
    check_k,
    learner_for,
)
from gisynth.inference.sample import Sample, read_sample
from gisynth.inference.strictly_local import StrictlyLocalLearner
from gisynth.inference.strictly_piecewise import StrictlyPiecewiseLearner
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
class InferenceResult:
    """A learned grammar with where it came from and the verdict on each test line.

    ``alphabet`` is the symbols of the training words; the grammar's automaton is drawn over it.
    """

    grammar: Grammar
    sample: Sample
    alphabet: tuple[str, ...]
    membership: tuple[Membership, ...] = ()
    test_path: Path | None = None

    @property
    def n_words(self) -> int:
        return len(self.sample.lines)

    def automaton(self) -> DFA:
        """The grammar's automaton, trimmed to its useful states (with their names).

        SL: the SL_k-FSA (D_k minus moves and finality); SP: states are the subsequences of
        length < k read so far; TSL: the SL_k-FSA of the tier with off-tier self-loops.
        """
        return trim(learner_for(self.grammar).automaton(self.alphabet))


def make_learner(family: str, k: int, tier: Iterable[str] | None = None) -> StringExtensionLearner:
    """The learner for ``family`` with width ``k`` (and ``tier`` for TSL), checking the options.

    Raises ``SpecError`` for an unknown class, ``k < 1``, a tier for a class other than TSL, or
    TSL without a tier.
    """
    if family not in FAMILIES:
        raise SpecError(f"unknown grammar class {family!r}", hint=did_you_mean(family, FAMILIES))
    check_k(k)
    if family != "tsl":
        if tier is not None:
            raise SpecError(f"a tier applies only to the tsl class, not to {family!r}")
        return StrictlyLocalLearner(k) if family == "sl" else StrictlyPiecewiseLearner(k)
    if tier is None:
        raise SpecError("the tsl class needs a tier (the symbols to project onto)")
    return TierStrictlyLocalLearner(k, check_tier(tier))


def infer_file(path: Path | str, family: str, k: int, tier: Iterable[str] | None = None,
               test: Path | str | None = None, chars: bool = False) -> InferenceResult:
    """Learn ``family``-``k`` from the words of ``path``; decide each word of ``test``.

    Every word of the file is one step of a positive presentation (``Gim_f``); see
    ``gisynth.inference.sample`` for the file format. Raises ``SpecError`` (a ``SampleError``
    for file problems) naming the file and line; a tier symbol that never occurs in the training
    words is an error, since it is most likely a typo.
    """
    learner = make_learner(family, k, tier)
    sample = read_sample(path, chars)
    if learner.tier is not None:
        for symbol in learner.tier:
            if symbol not in sample.symbols:
                raise SpecError(f"tier symbol {symbol!r} does not occur in the data",
                                Location(sample.path), did_you_mean(symbol, sample.symbols))
    for word in sample.words:
        learner.observe(word)
    membership: tuple[Membership, ...] = ()
    test_path = None
    if test is not None:
        tests = read_sample(test, chars)
        test_path = tests.path
        membership = tuple(Membership(t.line, t.text, t.word, learner.accepts(t.word)) for t in tests.lines)
    return InferenceResult(learner.grammar, sample, sample.symbols, membership, test_path)
