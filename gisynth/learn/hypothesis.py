"""The agent's initial model of its adversary, A2^(0), and the precompiled game G^(0) (Sec. IV-D).

Stage: ``Model`` + the adversary class -> ``Hypothesis``. The agent knows the environment's
physical structure (its states, what each blocks, where each action leads) but not which moves
its rule allows when. A2^(0) is the physical environment crossed with the acceptor of the
assumed class (``automata.environment_product``): SL-k remembers the last k-1 symbols, SP-k the
subsequences shorter than k, TSL-k the last k-1 tier symbols. The interaction is evaluated on
the physical component (``compile_game``'s projection), so every interaction form works as it
does for the spec's own environment. G^(0) is compiled once with every move present; the
switching function (eq. extendsw) turns moves on, and a move is on once every factor it
completes has been seen (``learn.switching``).

In the door game (an SL-2 adversary whose actions each enter one state) the pairs are exactly
the paper's D_2 states, so A2^(0) is the paper's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth.automata.acceptors import Acceptor
from gisynth.automata.adversary import adversary_symbols, spec_acceptor
from gisynth.automata.environment_product import EnvironmentProduct, environment_product
from gisynth.automata.model import Model
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.errors import LearnError
from gisynth.game.compiled import Game
from gisynth.game.product import DEFAULT_MAX_STATES, compile_game
from gisynth.learn.exactness import Joint, joint_histories


@dataclass(frozen=True, eq=False)
class Hypothesis:
    """A2^(0), G^(0), and what relates them to the true environment.

    ``stands_for[u]`` is the physical environment state of hypothesis state u; ``start[t]`` the
    hypothesis state a game starting in true environment state t begins in (-1 if t is not
    initial); ``joint`` the histories the true adversary produces, followed in A2^(0)
    (``learn.exactness``: what identification means).
    """

    acceptor: Acceptor
    reads: str
    product: EnvironmentProduct
    game: Game
    start: np.ndarray
    joint: Joint

    @property
    def truth(self) -> np.ndarray:
        """``truth[u, b]``: whether the adversary can really take b after some history ending in u."""
        return self.joint.truth

    @property
    def k(self) -> int:
        return self.acceptor.k

    @property
    def environment(self) -> Semiautomaton:
        return self.product.environment

    @property
    def stands_for(self) -> np.ndarray:
        return self.product.projection

    @property
    def silent(self) -> int | None:
        return self.environment.silent

    def static_switching(self) -> np.ndarray:
        """sw^(0): the moves that complete no factor switched on (the silent action, and a tsl
        adversary's moves off its tier): the paper's naive, static hypothesis."""
        indptr = self.product.factor_indptr
        free = (indptr[1:] == indptr[:-1]).reshape(self.environment.next.shape)
        silent: np.ndarray = free & (self.environment.next >= 0)
        return silent

    def full_switching(self) -> np.ndarray:
        """Every move of A2^(0) switched on (the agent assumes the adversary can do anything)."""
        return self.environment.next >= 0


def build_hypothesis(model: Model, truth: EnvironmentProduct | None = None, language_class: str | None = None,
                     k: int | None = None, tier: tuple[str, ...] | None = None,
                     max_states: int = DEFAULT_MAX_STATES) -> Hypothesis:
    """A2^(0) and G^(0) for the spec's adversary class, or the class, k and tier given; a tsl
    class with no tier (the tier learned, ``learn.learned_tier``) starts on every symbol.

    ``truth`` is the true adversary (``adversary.true_environment``; None: the physical environment).
    """
    spec, env = model.spec, model.environment
    adversary = spec.adversary
    if language_class is None or k is None:
        if adversary is None:
            raise LearnError("the spec has no 'adversary' section: say which class the agent assumes (e.g. class: sl, k: 2)",
                             spec.source.locate(()))
        language_class = language_class or adversary.language_class
        k = k if k is not None else adversary.k
    symbols = adversary_symbols(spec, env, adversary)
    if language_class == "tsl" and tier is None:
        tier = adversary.tier if adversary is not None and adversary.tier is not None else symbols
    reads = adversary.reads if adversary is not None else "actions"
    return hypothesis_for(model, truth, spec_acceptor(spec, symbols, language_class, k, tier), reads, max_states)


def hypothesis_for(model: Model, truth: EnvironmentProduct | None, acceptor: Acceptor, reads: str,
                   max_states: int = DEFAULT_MAX_STATES) -> Hypothesis:
    """A2^(0) and G^(0) for ``acceptor`` over what the adversary ``reads``."""
    env = model.environment
    product = environment_product(env, acceptor, reads)
    game = compile_game(model.agent, product.environment, model.interaction, model.task, max_states,
                        environment_projection=product.projection)
    true_env = env if truth is None else truth.environment
    true_physical = np.arange(env.n_states) if truth is None else truth.projection
    # The initial pairs have distinct physical states: the announced start depends on it alone.
    by_physical = {int(product.projection[u]): int(u) for u in product.environment.initial}
    start = np.full(true_env.n_states, -1, dtype=np.int32)
    for t in true_env.initial:
        start[t] = by_physical[int(true_physical[t])]
    start.setflags(write=False)
    return Hypothesis(acceptor, reads, product, game, start, joint_histories(true_env, product.environment, start))

