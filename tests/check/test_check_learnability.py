"""Learnability findings: the class fit of SP and TSL rules, rule factors without effect, and a
broken rule reported once."""

from pathlib import Path

import pytest

from gisynth.check.checks import check_spec
from gisynth.check.findings import text_line

ROOT = Path(__file__).resolve().parent.parent.parent
LEARNING_DATA = ROOT / "tests" / "data" / "learning"


@pytest.mark.parametrize("name, fit", [
    ("ring_guard", "declared SL_3 fits and is the smallest k"),
    ("grid_obstacle", "declared SL_3 fits and is the smallest k"),
    ("sp_doors", "declared SP_2 fits and is the smallest k"),
    ("tsl_doors", "declared TSL_2 fits and is the smallest k"),
])
def test_the_examples_fit_their_declared_class_exactly(name, fit):
    messages = [f.message for f in check_spec(ROOT / "specs" / "learning" / f"{name}.yaml").findings]
    assert fit in messages
    assert any(m.startswith("gisynth learn can run") for m in messages)


def test_a_rule_factor_without_effect_is_a_warning(monkeypatch):
    monkeypatch.chdir(LEARNING_DATA)
    lines = [text_line(f) for f in check_spec("idle_factor.yaml").findings if f.level == "warning"]
    assert lines == ["idle_factor.yaml:13:15: warning: adversary.forbidden[0]: no move of the environment "
                     "completes b b: this factor has no effect"]


def test_a_broken_rule_is_reported_once_and_stops_the_check(monkeypatch):
    monkeypatch.chdir(LEARNING_DATA)
    assert [text_line(f) for f in check_spec("factor_too_long.yaml").findings] == [
        "factor_too_long.yaml:13:15: error: adversary.permitted[0]: 3 symbols, more than k = 2"]


def test_a_move_the_environment_cannot_make_needs_no_factor_and_learn_agrees(monkeypatch):
    """The door keeper written with ``moves: complete`` cannot close the door that is closed: SP_2
    fits all the same (the learner's game never has that move), and ``learn`` identifies it."""
    import gisynth
    from gisynth.learn.experiment import prepare
    from gisynth.learn.session import Session

    monkeypatch.chdir(LEARNING_DATA)
    assert "declared SP_2 fits and is the smallest k" in [f.message for f in check_spec("keeper_complete.yaml").findings]
    setup = prepare(gisynth.load_spec("keeper_complete.yaml"))
    report = Session(setup.true_game, setup.true_region, setup.hypothesis, "learning", "optimal", 0,
                     true_outcome=setup.true_outcome).run(100)
    assert report.identified_at_game is not None
