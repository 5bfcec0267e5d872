"""``learn --backend symbolic`` on random listed specs (the generator of test_symbolic_agrees):
the planner on BDDs plays the explicit planner's games (tests/learn/test_learn_symbolic.py plays
the shipped ones)."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from test_symbolic_agrees import listed_specs

from gisynth.errors import GisynthError
from gisynth.families import to_spec
from gisynth.learn.experiment import Experiment, prepare

# Slow: a whole-pipeline cross-check of many specs; `.ci/run` runs it with -m slow (the default suite's budget).
pytestmark = pytest.mark.slow

pytest.importorskip("oxidd")



@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(["reach", "visit_all", None]), st.sampled_from(["sl", "sp", "tsl"]), st.integers(1, 3),
       st.sampled_from(["optimal", "random"]), st.integers(0, 99), st.data())
def test_random_specs_play_the_same_games(form: str | None, language_class: str, k: int, adversary: str, seed: int,
                                          data: st.DataObject) -> None:
    """Random listed specs (dead ends, resources, no silent action, safety with None) under a
    random class and a random rule over the environment's actions."""
    spec = data.draw(listed_specs(form))
    spec["adversary"] = {"class": language_class, "k": k, "tier": ["b0"] if language_class == "tsl" else None,
                         "forbidden": data.draw(st.lists(st.lists(st.sampled_from(["b0"] if language_class == "tsl" else
                                                                                  ["b0", "b1"]), min_size=1, max_size=k),
                                                         max_size=2)) or None}
    try:
        explicit = prepare(to_spec(spec))
    except GisynthError:  # a spec learn refuses (an action it never takes, no initial state, ...)
        assume(False)
    symbolic = prepare(explicit.spec, backend="symbolic")
    runs = [Experiment(s, seed=seed, adversary=adversary).run(4, max_turns=120) for s in (explicit, symbolic)]
    assert runs[0] == runs[1]
