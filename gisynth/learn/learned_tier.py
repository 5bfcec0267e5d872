"""The agent's hypothesis when the tier of a TSL adversary is learned (``class: tsl``, no ``tier``).

Stage: ``Model`` + the adversary's words -> the ``Hypothesis`` of the learned tier and its
switching function. A TSL-k hypothesis is a game only once its tier is fixed: A2^(0) remembers the
last k-1 tier symbols, and for k >= 2 the last k-1 symbols of the whole word do not determine
them, so one game compiled for the largest tier (every symbol, i.e. SL-k) cannot carry a smaller
tier's grammar (docs/inference.md, as measured there). The agent plays on
A2^(0) and G^(0) built for the tier its ``TierLearner`` holds, rebuilt (and kept, by tier) when the
tier changes; on a tier, the grammar learned is the switching function, as with a given tier.

What the learner reads, per game: the blind first round's symbol (``environment_product``'s
announced start), then the symbol of each adversary move (its action, or the state it enters);
the word so far is fed at the start and after every move, since a play is cut, never ended.
"""

from __future__ import annotations

import numpy as np

from gisynth.automata.acceptors import Acceptor, allowed
from gisynth.automata.environment_product import EnvironmentProduct, announced, move_symbols
from gisynth.automata.model import Model
from gisynth.errors import LearnError
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.inference.tier_learning import TierLearner
from gisynth.learn.hypothesis import Hypothesis, hypothesis_for
from gisynth.spec.models import Spec


def tier_games_for(model: Model, truth: EnvironmentProduct | None, hypothesis: Hypothesis,
                   tier: tuple[str, ...] | None, max_states: int = DEFAULT_MAX_STATES) -> TierGames | None:
    """The games of a learned tier when the agent assumes tsl and neither ``tier`` (an override)
    nor the spec's ``adversary.tier`` says it (``hypothesis`` is then the one on every symbol)."""
    adversary = model.spec.adversary
    if hypothesis.acceptor.language_class != "tsl" or tier is not None or (adversary is not None and adversary.tier is not None):
        return None
    return TierGames(model, truth, hypothesis.k, hypothesis.acceptor.symbols, hypothesis.reads, max_states)


def needs_tier(spec: Spec, what: str) -> LearnError:
    """The refusal of ``what`` (a model file, an initial switching function) for an agent that
    learns the tier: a switching function belongs to one tier's A2^(0)."""
    return LearnError(f"{what} needs the tier: a model is a switching function of one tier's A2^(0), and this "
                      "agent learns the tier", spec.source.locate(("adversary", "class")), "give adversary.tier or --tier")


class TierGames:
    """The hypotheses of every tier a learner has held (built once each, shared by sessions), and
    what a move reads. ``learner()`` gives a fresh ``TierLearner`` for one agent's session."""

    def __init__(self, model: Model, truth: EnvironmentProduct | None, k: int, symbols: tuple[str, ...],
                 reads: str, max_states: int = DEFAULT_MAX_STATES):
        self._model, self._truth, self._max_states = model, truth, max_states
        self.k, self.symbols, self.reads = k, symbols, reads
        env = model.environment
        self._symbol = move_symbols(env, reads, symbols)
        self._announced = {int(q): announced(env, reads, symbols, int(q)) for q in env.initial}
        self._games: dict[tuple[str, ...], Hypothesis] = {}

    @property
    def spec(self) -> Spec:
        """The spec whose adversary says the tier is learned (a sweep's plan may have said it)."""
        return self._model.spec

    def learner(self) -> TierLearner:
        """A learner that has seen the empty play: a play is cut, so every prefix is a word of
        the adversary, λ too (without it no symbol could be free: deleting the only symbol of
        a one-symbol word would leave a word never seen)."""
        learner = TierLearner(self.k, self.symbols)
        learner.observe(())
        return learner

    def hypothesis(self, tier: tuple[str, ...]) -> Hypothesis:
        """A2^(0) and G^(0) on ``tier`` (built on first use)."""
        if tier not in self._games:
            acceptor = Acceptor("tsl", self.k, self.symbols, frozenset(tier))
            self._games[tier] = hypothesis_for(self._model, self._truth, acceptor, self.reads, self._max_states)
        return self._games[tier]

    def first_word(self, physical: int) -> list[str]:
        """The word a game starting in physical state ``physical`` begins with (the blind round)."""
        sigma = self._announced.get(physical)
        return [] if sigma is None else [sigma]

    def symbol(self, physical: int, b: int) -> str | None:
        """What the adversary's move ``b`` from physical state ``physical`` reads (None: nothing)."""
        index = int(self._symbol[physical, b])
        return None if index < 0 else self.symbols[index]

    def switching(self, hypothesis: Hypothesis, learner: TierLearner) -> np.ndarray:
        """The learner's grammar on ``hypothesis`` (its tier): a move is on when every factor it
        completes is allowed, so the moves off the tier are on from the start."""
        product = hypothesis.product
        grammar = learner.grammar.factors
        ok = np.array([allowed((f,), grammar, self.k) for f in product.factors], dtype=bool)
        indptr, ids = product.factor_indptr, product.factor_ids
        moves = np.repeat(np.arange(len(indptr) - 1), np.diff(indptr))
        missing = np.bincount(moves[~ok[ids]], minlength=len(indptr) - 1).reshape(hypothesis.environment.next.shape)
        on: np.ndarray = (missing == 0) & (hypothesis.environment.next >= 0)
        return on
