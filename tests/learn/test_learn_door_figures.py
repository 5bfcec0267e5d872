"""The door game's session figures, pinned (seeds 0-2). They were first measured on the Myhill-graph
construction the general hypothesis replaced; since the agent's tie-breaks and the adversary's
replies draw from separate streams (``learn.outcomes.agent_stream``, ``adversary_stream``) they are
re-measured: the learning and the full-knowledge agents' figures are unchanged for these seeds,
the no-learning agent's (whose adversary replies among many moves) are new."""

import pytest

import gisynth
from gisynth.learn.experiment import Experiment, prepare
from gisynth.pipeline import builtin_spec_path

# seed -> agent -> (wins, resigned, turns, identified at turn, identified at game)
FIGURES = {
    0: {"learning": (83, 217, 621, 243, 94), "no-learning": (18, 0, 17046, None, None),
        "full-knowledge": (83, 217, 581, 0, 0)},
    1: {"learning": (66, 234, 506, 79, 19), "no-learning": (12, 0, 17364, None, None),
        "full-knowledge": (67, 233, 469, 0, 0)},
    2: {"learning": (70, 230, 526, 155, 54), "no-learning": (16, 0, 17152, None, None),
        "full-knowledge": (70, 230, 490, 0, 0)},
}


@pytest.fixture(scope="module")
def door_setup():
    return prepare(gisynth.load_spec(builtin_spec_path()))


@pytest.mark.parametrize("seed", sorted(FIGURES))
def test_door_figures_are_pinned(door_setup, seed):
    report = Experiment(door_setup, seed=seed).run(300)
    got = {agent: (r.wins, r.resigned, r.turns, r.identified_at_turn, r.identified_at_game)
           for agent, r in report.agents.items()}
    assert got == FIGURES[seed]
