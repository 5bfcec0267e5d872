"""The adversary's true rule on BDDs (``symbolic.adversary``) against the explicit true game: the
shipped learning specs, and random rules of each class over the door keeper's actions and over
the cells a ring guard enters."""

from __future__ import annotations

from pathlib import Path

import pytest
from agreement import verdicts
from conftest import ROOT
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gisynth.errors import CompileError
from gisynth.spec.load import load_spec
from gisynth.symbolic.game import compile_symbolic

# Slow: a whole-pipeline cross-check of many specs; `.ci/run` runs it with -m slow (the default suite's budget).
pytestmark = pytest.mark.slow

LEARNING = sorted((ROOT / "specs" / "learning").glob("*.yaml"))
DOORS = [f"close_{x}" for x in "abcdef"]
CELLS = [f"g{i}" for i in range(8)]


@pytest.mark.parametrize("path", LEARNING, ids=lambda p: p.name)
def test_learning_specs_agree(path: Path) -> None:
    explicit, symbolic = verdicts(load_spec(path))
    assert symbolic == explicit


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(["sl", "sp", "tsl"]), st.integers(1, 3), st.booleans(), st.data())
def test_random_rules_agree(language_class: str, k: int, permitted: bool, data: st.DataObject) -> None:
    k = min(k, 2) if language_class == "sp" else k   # SP-3's histories over six doors: millions of sets
    states = language_class == "sl" and data.draw(st.booleans())
    spec = load_spec(ROOT / "specs" / "learning" / ("ring_guard.yaml" if states else "sp_doors.yaml"))
    symbols = CELLS if states else DOORS
    tier = data.draw(st.lists(st.sampled_from(symbols), min_size=1, max_size=3, unique=True)) if language_class == "tsl" else None
    on = tier or symbols
    factors = data.draw(st.lists(st.lists(st.sampled_from(on), min_size=1, max_size=k), min_size=1, max_size=6))
    assert spec.adversary is not None
    adversary = spec.adversary.model_copy(update={"language_class": language_class, "k": k, "tier": tier,
                                                 "reads": "states" if states else "actions",
                                                 "permitted": factors if permitted else None,
                                                 "forbidden": None if permitted else factors})
    explicit, symbolic = verdicts(spec.model_copy(update={"adversary": adversary}))
    assert symbolic == explicit


def test_a_rule_beside_an_assumption_is_refused_by_name() -> None:
    spec = load_spec(ROOT / "specs" / "learning" / "sp_doors.yaml")
    with pytest.raises(CompileError, match="task.assume beside an adversary's true rule"):
        compile_symbolic(spec.model_copy(update={"task": spec.task.model_copy(update={"assume": ["a"]})}))
