"""task.dead_ends reaches learning sessions: the true region and every re-solve use the spec's rule."""

from pathlib import Path

import pytest

import gisynth
from gisynth.learn.experiment import Experiment, prepare

DATA = Path(__file__).parent.parent / "data" / "dead_ends"


@pytest.mark.parametrize("name, stuck_wins", [("stuck_environment", True), ("stuck_environment_loses", False)])
def test_a_stuck_environment_is_won_or_resigned_as_the_rule_says(name, stuck_wins):
    setup = prepare(gisynth.load_spec(DATA / f"{name}.yaml"), language_class="sl", k=2)
    assert setup.true_region.dead_ends == ("agent-wins" if stuck_wins else "agent-loses")
    report = Experiment(setup, seed=0).run(20)
    for agent, r in report.agents.items():
        if stuck_wins:  # the only way to win is the environment getting stuck
            assert r.wins == r.environment_stuck > 0, agent
        else:  # the agent knows it cannot win and resigns where it can move at all
            assert r.wins == r.environment_stuck == 0, agent
            assert r.resigned + r.agent_stuck == r.games, agent
