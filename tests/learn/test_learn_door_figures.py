"""The door game's session figures, pinned: the hypothesis for any environment reproduces the
figures of the Myhill-graph construction it replaced (measured before the change, seeds 0-2)."""

import pytest

import gisynth
from gisynth.learn.experiment import Experiment, prepare
from gisynth.pipeline import builtin_spec_path

# seed -> agent -> (wins, resigned, turns, identified at turn, identified at game)
BEFORE = {
    0: {"learning": (83, 217, 621, 243, 94), "no-learning": (27, 0, 16569, None, None),
        "full-knowledge": (83, 217, 581, 0, 0)},
    1: {"learning": (66, 234, 506, 79, 19), "no-learning": (17, 0, 17099, None, None),
        "full-knowledge": (67, 233, 469, 0, 0)},
    2: {"learning": (70, 230, 526, 155, 54), "no-learning": (18, 0, 17046, None, None),
        "full-knowledge": (70, 230, 490, 0, 0)},
}


@pytest.fixture(scope="module")
def door_setup():
    return prepare(gisynth.load_spec(builtin_spec_path()))


@pytest.mark.parametrize("seed", sorted(BEFORE))
def test_door_figures_are_unchanged(door_setup, seed):
    report = Experiment(door_setup, seed=seed).run(300)
    got = {agent: (r.wins, r.resigned, r.turns, r.identified_at_turn, r.identified_at_game)
           for agent, r in report.agents.items()}
    assert got == BEFORE[seed]
