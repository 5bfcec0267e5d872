"""The learned grammar as a switching function, against a plain reference: a move is on iff
every factor it completes has been seen (or it completes none)."""

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import gisynth
from gisynth.automata.adversary import true_environment
from gisynth.learn.hypothesis import build_hypothesis
from gisynth.learn.switching import FactorSwitching

LEARNING = Path(__file__).resolve().parent.parent.parent / "specs" / "learning"


@pytest.fixture(scope="module", params=["sp_doors", "tsl_doors", "ring_guard"])
def hypothesis_of(request):
    model = gisynth.build_model(gisynth.load_spec(LEARNING / f"{request.param}.yaml"))
    return build_hypothesis(model, true_environment(model.spec, model.environment))


def reference(h, seen):
    product = h.product
    known = set()
    for m in seen:
        known.update(product.factor_ids[product.factor_indptr[m]:product.factor_indptr[m + 1]].tolist())
    on = h.static_switching().reshape(-1).copy()
    for m in range(on.size):
        ids = product.factor_ids[product.factor_indptr[m]:product.factor_indptr[m + 1]]
        if len(ids) and set(ids.tolist()) <= known:
            on[m] = True
    return on


@settings(max_examples=25, deadline=None)
@given(st.data())
def test_switching_follows_the_known_factors(hypothesis_of, data):
    h = hypothesis_of
    moves = np.flatnonzero(h.environment.next.reshape(-1) >= 0)
    seen = data.draw(st.lists(st.sampled_from(moves.tolist()), max_size=30))
    switching = FactorSwitching(h, h.static_switching())
    for m in seen:
        switched = switching.learn(m)
        assert switched == [] or switched[0] == m
    assert np.array_equal(switching.switching.reshape(-1), reference(h, seen))


def test_a_full_hypothesis_stays_full(hypothesis_of):
    switching = FactorSwitching(hypothesis_of, hypothesis_of.full_switching())
    assert np.array_equal(switching.switching, hypothesis_of.full_switching())
