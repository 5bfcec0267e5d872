"""``task.dead_ends`` is honoured by every objective, end to end: solve, check and learn agree."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import ROOT

from gisynth.check.checks import check_spec
from gisynth.learn.experiment import Experiment, prepare
from gisynth.pipeline import solve_spec
from gisynth.spec.load import load_spec

STUCK = (ROOT / "tests" / "data" / "dead_ends" / "stuck_doors.yaml").read_text(encoding="utf-8")
TASKS = {"patrol": "  patrol: [1, 2]", "persist": "  persist: [1, 2]", "avoid": "  avoid: [4]"}


def spec_with(tmp_path: Path, task: str, rule: str) -> Path:
    """The door game whose adversary can never move, with ``task`` and the dead-end rule ``rule``."""
    path = tmp_path / f"{rule}.yaml"
    text = STUCK.replace("  visit_all: [1, 2, 3, 4]", f"{TASKS[task]}\n  dead_ends: {rule}")
    path.write_text(text + "adversary: {class: sl, k: 2}\n", encoding="utf-8")
    return path


@pytest.mark.parametrize("task", list(TASKS))
def test_a_stuck_environment_is_won_or_lost_as_the_rule_says(tmp_path, task):
    # The environment cannot move at all: after the agent's first move the play is over.
    for rule in ("agent-wins", "agent-loses"):
        path = spec_with(tmp_path, task, rule)
        solution = solve_spec(path)
        n = len(solution.initial_states)
        won = sum(s.winning for s in solution.initial_states)
        if rule == "agent-wins":  # every start but one inside the avoided room
            assert won == (n - 1 if task == "avoid" else n)
        else:
            assert won == 0
        setup = prepare(load_spec(path))
        assert setup.true_region.winning.tolist() == solution.region.winning.tolist()
        report = Experiment(setup, ("learning",)).run(8).agents["learning"]
        assert report.wins == report.winning_starts == report.wins_from_winning_starts
        infos = [f.message for f in check_spec(path).findings]
        said = f"{won} of {n} initial states are winning" if won else "no initial state is winning"
        assert any(said in m for m in infos), infos
