"""The physical environment x an acceptor: the projection follows every move, and a rule keeps
exactly the moves whose completed factors it allows (checked word by word on random rules)."""

from pathlib import Path

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import gisynth
from gisynth.automata.acceptors import Acceptor, forbids
from gisynth.automata.environment_product import environment_product

ROOT = Path(__file__).resolve().parent.parent.parent


def ring_model():
    return gisynth.build_model(gisynth.load_spec(ROOT / "specs" / "learning" / "ring_guard.yaml"))


def test_the_projection_is_a_homomorphism_onto_the_physical_environment():
    env = ring_model().environment
    product = environment_product(env, Acceptor("sl", 3, env.states), "states")
    table, physical = product.environment.next, product.projection
    for u, b in zip(*np.nonzero(table >= 0)):
        assert physical[table[u, b]] == env.next[physical[u], b]
    for u in range(product.environment.n_states):  # every physical move is present
        assert ((table[u] >= 0) == (env.next[physical[u]] >= 0)).all()


@settings(max_examples=30, deadline=None)
@given(st.sets(st.tuples(*[st.sampled_from([f"g{i}" for i in range(8)])] * 3), max_size=12))
def test_a_forbidden_rule_keeps_the_moves_a_walk_of_the_words_allows(forbidden):
    env = ring_model().environment
    acceptor = Acceptor("sl", 3, env.states)
    rule = frozenset(forbidden)
    product = environment_product(env, acceptor, "states", lambda f: not forbids(f, rule))
    names = env.states
    # Reference: walk the physical environment with the plain history of positions.
    for u in range(product.environment.n_states):
        q, history = int(product.projection[u]), product.histories[u]
        for b in np.flatnonzero(env.next[q] >= 0):
            target = names[env.next[q, b]]
            window = ("⋊", *history, target) if len(history) < 2 else (*history, target)
            ok = not any(window[i:i + 3] in rule for i in range(len(window) - 2))
            assert (product.environment.next[u, b] >= 0) == ok
