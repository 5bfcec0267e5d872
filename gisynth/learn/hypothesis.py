"""The agent's initial model of its adversary, A2^(0), and the precompiled game G^(0) (Sec. IV-D).

Stage: ``Model`` (the true spec) + the adversary class -> ``Hypothesis``. A2^(0) is D_k over
Sigma2 \\ {epsilon} (from ``automata.slk``) with epsilon self-loops, its state lambda dropped: a
game starts after the "blind" first round phi(1) = sigma with T2(lambda, sigma) = q2, so the
hypothesis starts in the D_k state (sigma).

The interaction needs to know which physical environment state a hypothesis state stands for.
gisynth requires what the paper's door game has (its A2 is a Myhill graph): every environment
action enters one and the same state wherever it is taken, so a D_k state stands for the state its
last symbol enters. ``LearnError`` says so when a spec does not have this property.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth.automata.interaction import build_interaction
from gisynth.automata.semiautomaton import Semiautomaton, observable_alphabet
from gisynth.automata.slk import sl_semiautomaton
from gisynth.errors import LearnError
from gisynth.game.compiled import Game
from gisynth.game.product import DEFAULT_MAX_STATES, compile_game
from gisynth.pipeline import Model


@dataclass(frozen=True, eq=False)
class Hypothesis:
    """A2^(0), G^(0), and what relates them to the true environment.

    ``stands_for[u]`` is the true environment state of hypothesis state u; ``start[q2]`` the
    hypothesis state a game starting in true state q2 begins in; ``truth[u, b]`` whether the
    adversary can really take b after the history u stands for (what full identification means).
    """

    k: int
    environment: Semiautomaton
    game: Game
    stands_for: np.ndarray
    start: np.ndarray
    truth: np.ndarray

    @property
    def silent(self) -> int | None:
        return self.environment.silent

    def static_switching(self) -> np.ndarray:
        """sw^(0): only the silent action switched on (the paper's naive, static hypothesis)."""
        sw = np.zeros(self.environment.next.shape, dtype=bool)
        if self.silent is not None:
            sw[:, self.silent] = True
        return sw

    def full_switching(self) -> np.ndarray:
        """Every move of D_k switched on (the agent assumes the adversary can do anything)."""
        return self.environment.next >= 0


def _entered_states(env: Semiautomaton, alphabet: list[int]) -> dict[int, int]:
    entered: dict[int, int] = {}
    for b in alphabet:
        targets = np.unique(env.next[:, b][env.next[:, b] >= 0])
        if len(targets) > 1:
            names = ", ".join(env.states[t] for t in targets[:3])
            raise LearnError(f"environment action {env.actions[b]!r} enters different states ({names}): "
                             "learning needs each action to enter one state, as in the door game")
        if len(targets) == 1:
            entered[b] = int(targets[0])
    return entered


def build_hypothesis(model: Model, k: int | None = None, max_states: int = DEFAULT_MAX_STATES) -> Hypothesis:
    """A2^(0) and G^(0) for the spec's adversary class (SL with its k, or ``k`` if given)."""
    spec, env = model.spec, model.environment
    adversary = spec.adversary
    if adversary is None and k is None:
        raise LearnError("the spec has no 'adversary' section: say which class the agent assumes (e.g. class: sl, k: 2)",
                         spec.source.locate(()))
    if adversary is not None and adversary.language_class != "sl":
        raise LearnError(f"learning sessions support class sl; the spec declares {adversary.language_class}",
                         spec.source.locate(("adversary", "class")))
    k = k if k is not None else adversary.k
    if k < 2:
        raise LearnError("learning needs k >= 2, so that a hypothesis state knows the last move (and so the doors)")
    declared = adversary.alphabet if adversary is not None and adversary.alphabet else None
    alphabet, undeclared = observable_alphabet(env, declared)
    if undeclared:
        raise LearnError(f"the environment takes actions outside the declared alphabet: {', '.join(undeclared)}",
                         spec.source.locate(("adversary", "alphabet")))
    entered = _entered_states(env, alphabet)
    dk = sl_semiautomaton([env.actions[b] for b in alphabet], k)
    n = dk.n_states - 1  # lambda (index 0) is dropped
    table = np.full((n, len(env.actions)), -1, dtype=np.int32)
    table[:, alphabet] = dk.next[1:] - 1
    if env.silent is not None:
        table[:, env.silent] = np.arange(n, dtype=np.int32)
    last = [alphabet[dk.alphabet.index(u[-1])] for u in dk.states[1:]]
    stands_for = np.array([entered.get(b, -1) for b in last], dtype=np.int32)
    start = np.full(env.n_states, -1, dtype=np.int32)
    for b in alphabet:  # the first action entering q2 announces it (phi(1))
        if b in entered and start[entered[b]] < 0:
            start[entered[b]] = dk.state_index((env.actions[b],)) - 1
    for q2 in env.initial:
        if start[q2] < 0:
            raise LearnError(f"initial environment state {env.states[q2]!r} is entered by no action, "
                             "so an SL_k hypothesis cannot start there")
    blocks = tuple(env.blocks[q] if q >= 0 else frozenset() for q in stands_for)
    uses = {(u, b): env.uses[(int(stands_for[u]), b)] for u in range(n) for b in range(len(env.actions))
            if stands_for[u] >= 0 and (int(stands_for[u]), b) in env.uses}
    for array in (table, stands_for, start):
        array.setflags(write=False)
    initial = np.unique(start[env.initial]).astype(np.int32)
    initial.setflags(write=False)
    hyp_env = Semiautomaton(dk.state_names[1:], env.actions, table, initial, env.silent, uses, blocks)
    physical = [env.states[q] if q >= 0 else "" for q in stands_for]
    interaction = build_interaction(spec, model.agent, hyp_env, physical)
    game = compile_game(model.agent, hyp_env, interaction, model.task, max_states)
    return Hypothesis(k, hyp_env, game, stands_for, start, _truth(env, hyp_env, start, alphabet))


def _truth(env: Semiautomaton, hyp: Semiautomaton, start: np.ndarray, alphabet: list[int]) -> np.ndarray:
    """The moves (u, b) the true adversary can make after a history that ends in u: the joint
    reachable pairs (true state, hypothesis state) from the starts, read off their moves."""
    truth = np.zeros(hyp.next.shape, dtype=bool)
    seen = {(int(q2), int(start[q2])) for q2 in env.initial}
    stack = list(seen)
    while stack:
        q2, u = stack.pop()
        for b in alphabet:
            t = int(env.next[q2, b])
            if t >= 0:
                truth[u, b] = True
                pair = (t, int(hyp.next[u, b]))
                if pair not in seen:
                    seen.add(pair)
                    stack.append(pair)
    if hyp.silent is not None:
        truth[:, hyp.silent] = True
    truth.setflags(write=False)
    return truth
