"""Identified means the model is the adversary: on random rules and random assumed classes, a
session's verdict (identified, or over-general with a count and an example) against a plain
reference that walks the histories the adversary can produce, in the true environment and in
the agent's model together; and check's smallest k against the smallest k with which learn
identifies the adversary."""

from __future__ import annotations

import re

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from test_learn_hypothesis import random_adversaries

from gisynth.automata.adversary import true_environment
from gisynth.automata.model import build_model
from gisynth.check.learnability import class_fit
from gisynth.families import to_spec
from gisynth.learn.experiment import assumption_warnings, prepare
from gisynth.learn.session import Session
from gisynth.learn.switching import FactorSwitching
from gisynth.spec.load import loads_spec


@st.composite
def assumed_classes(draw, data):
    """A class, k and tier the agent assumes: the spec's, or any other."""
    actions = sorted({b for _, b, _ in data["environment"]["transitions"]})
    language_class = draw(st.sampled_from(["sl", "sp", "tsl"]))
    tier = tuple(draw(st.lists(st.sampled_from(actions), min_size=1, unique=True))) if language_class == "tsl" else None
    return language_class, draw(st.integers(1, 3)), tier


def reference(setup, switching):
    """(whether the model allows exactly the adversary's moves, the moves (u, b) it allows that
    the adversary cannot make after some history ending in u), by a plain walk of the pairs
    (true state, model state) the adversary's histories reach."""
    h = setup.hypothesis
    env = _true_environment(setup)
    hyp = h.environment
    moves = [b for b in range(len(hyp.actions)) if b != hyp.silent]
    seen = {(int(t), int(h.start[t])) for t in env.initial}
    todo = list(seen)
    exact, wrong = True, set()
    while todo:
        t, u = todo.pop()
        for b in moves:
            model = hyp.next[u, b] >= 0 and bool(switching[u, b])
            real = env.next[t, b] >= 0
            exact &= model == real
            if model and not real:
                wrong.add((u, b))
            if real:
                pair = (int(env.next[t, b]), int(hyp.next[u, b]))
                if pair not in seen:
                    seen.add(pair)
                    todo.append(pair)
    return exact, wrong


def _true_environment(setup):
    model = build_model(setup.spec)
    truth = true_environment(setup.spec, model.environment)
    return model.environment if truth is None else truth.environment


def replay(env, start, history, move):
    """Whether ``env`` can read ``history`` from ``start`` and then take ``move``."""
    for b in history:
        start = int(env.next[start, b])
        if start < 0:
            return None
    return int(env.next[start, move]) >= 0


@settings(max_examples=60, deadline=None)
@given(st.data())
def test_identified_exactly_when_the_model_is_the_adversary(data):
    spec_data = data.draw(random_adversaries())
    language_class, k, tier = data.draw(assumed_classes(spec_data))
    setup = prepare(to_spec(spec_data), language_class=language_class, k=k, tier=tier)
    h = setup.hypothesis
    initial = data.draw(st.sampled_from([None, h.full_switching()]))
    agent = data.draw(st.sampled_from(["learning", "no-learning"]))
    session = Session(setup.true_game, setup.true_region, h, agent, "random", data.draw(st.integers(0, 3)),
                      max_turns_per_game=12, switching=initial)
    report = session.run(40)
    exact, wrong = reference(setup, session.learned)
    assert (report.identified_at_turn is not None) == (exact and agent == "learning")
    assert report.over_general == len(wrong)
    example = report.over_general_example
    assert (example is None) == (not wrong)
    if example is not None:  # a real history of the adversary, after which it cannot make the move
        hyp, env = h.environment, _true_environment(setup)
        names = list(hyp.actions)
        u = hyp.states.index(example.state)
        assert (u, names.index(example.move)) in wrong
        history, move = [names.index(a) for a in example.history], names.index(example.move)
        starts = [int(t) for t in env.initial if hyp.states[h.start[t]] == example.start]
        assert any(replay(env, t, history, move) is False for t in starts)


def test_an_assumption_below_or_other_than_the_declared_class_is_warned(two_rooms_text):
    spec = loads_spec(two_rooms_text + "adversary: {class: sl, k: 3}\n", "t.yaml")
    assert assumption_warnings(spec) == []
    assert assumption_warnings(spec, "sl", 4) == []
    [below] = assumption_warnings(spec, "sl", 2)
    assert "warning: adversary.k: --k 2 is below the k the spec declares for its adversary (3)" in below
    [other] = assumption_warnings(spec, "sp", 3)
    assert "--class sp is not the class the spec declares for its adversary (sl)" in other


def _fit_k(finding) -> int | None:
    """The smallest k a class-fit finding of ``check`` names (None if it says the class does not fit)."""
    found = re.fullmatch(r"declared \w+_(\d+) fits(?: and is the smallest k|; the smallest k is (\d+))", finding.message)
    return None if found is None else int(found.group(2) or found.group(1))


def identified_in_the_limit(spec, language_class, k, tier) -> bool:
    """Whether the learner of ``language_class``-``k``, shown every move the adversary can make,
    ends with a model that is the adversary (by the plain walk of ``reference``)."""
    setup = prepare(spec, language_class=language_class, k=k, tier=tier)
    h = setup.hypothesis
    learner = FactorSwitching(h, h.static_switching().copy())
    for u, b in zip(*np.nonzero(h.truth)):
        if b != h.silent:
            learner.learn(int(u) * h.truth.shape[1] + int(b))
    return reference(setup, learner.switching)[0]


@settings(max_examples=60, deadline=None)
@given(random_adversaries())
def test_check_names_the_smallest_k_with_which_learn_identifies_the_adversary(data):
    spec = to_spec(data)
    adversary = spec.adversary
    [fit] = class_fit(spec, build_model(spec))
    identified = [j for j in range(1, adversary.k + 1)
                  if identified_in_the_limit(spec, adversary.language_class, j, adversary.tier)]
    assert _fit_k(fit) == (identified[0] if identified else None), fit.message
