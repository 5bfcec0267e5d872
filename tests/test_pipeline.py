"""The paper's case study (Sec. VI-B), end to end through the Python API."""

import numpy as np
import pytest
from conftest import DOOR_SPECS

import gisynth
from gisynth.pipeline import builtin_spec_path
from gisynth.solve.solution import find_initial_state
from gisynth.solve.strategy import environment_replies, optimal_strategy

PAPER_WINNING = {("1", "ad"), ("1", "ce"), ("2", "ad"), ("2", "bf"), ("4", "ce"), ("4", "bf")}
PAPER_PLAY = ["4", "ae", "2", "ce", "1", "ef", "3"]


@pytest.fixture(scope="module")
def opposite():
    return gisynth.solve_spec(DOOR_SPECS / "opposite.yaml")


def test_opposite_winning_initial_states_are_the_papers(opposite):
    assert len(opposite.initial_states) == 24
    won = {(s.agent, s.environment) for s in opposite.initial_states if s.winning}
    assert won == PAPER_WINNING
    assert opposite.winning_fraction == 0.25
    assert all(s.rank == 7 for s in opposite.initial_states if s.winning)
    assert all(s.rank is None for s in opposite.initial_states if not s.winning)
    assert all(s.task == s.agent for s in opposite.initial_states)  # I_s: the start room is visited


def test_fastest_play_from_1_ad_has_seven_turns(opposite):
    game = opposite.game
    assert game.describe(opposite.play.states[0]) == {"agent": "1", "environment": "ad", "turn": 1, "task": "1"}
    assert opposite.play.turns == 7
    assert game.final[opposite.play.states[-1]]
    assert game.describe(opposite.play.states[-1])["task"] == "1234"


def test_the_papers_play_is_a_fastest_play(opposite):
    """Every move of the paper's play is a WS1* move or a most delaying reply of the adversary."""
    game, region = opposite.game, opposite.region
    best = optimal_strategy(game, region) | environment_replies(game, region)
    q = find_initial_state(opposite.initial_states, "1,ad").state
    for action in PAPER_PLAY:
        (edge,) = [e for e in game.edges(q) if game.action_names[game.actions[e]] == action]
        assert best[edge], action
        q = int(game.targets[edge])
    assert game.final[q] and region.rank[q] == 0
    assert game.label(q) == "(3, ef, 0, 1234)"


@pytest.mark.parametrize("rule", ["adjacent", "general"])
def test_adjacent_and_general_have_no_winning_initial_state(rule):
    solution = gisynth.solve_spec(DOOR_SPECS / f"{rule}.yaml")
    assert solution.winning_fraction == 0.0
    assert solution.play is None
    assert len(solution.initial_states) == {"adjacent": 36, "general": 60}[rule]


def test_builtin_example_is_the_opposite_spec():
    builtin = gisynth.solve_spec(builtin_spec_path())
    assert builtin.game.n_states == gisynth.solve_spec(DOOR_SPECS / "opposite.yaml").game.n_states


def test_compile_is_deterministic():
    one = gisynth.compile_game(gisynth.load_spec(DOOR_SPECS / "opposite.yaml"))
    two = gisynth.compile_game(gisynth.load_spec(DOOR_SPECS / "opposite.yaml"))
    for name in ("components", "indptr", "targets", "actions", "switch", "final"):
        assert np.array_equal(getattr(one, name), getattr(two, name))


def test_max_states_is_enforced(opposite):
    with pytest.raises(gisynth.CompileError, match="more than 100 reachable states"):
        gisynth.solve_spec(DOOR_SPECS / "opposite.yaml", max_states=100)


def test_from_unknown_state_suggests_names():
    with pytest.raises(gisynth.SolveError, match=r"^start: '1,zz' is not an initial state.*did you mean"):
        gisynth.solve_spec(DOOR_SPECS / "opposite.yaml", start="1,zz")


def test_from_a_losing_state_has_no_play():
    solution = gisynth.solve_spec(DOOR_SPECS / "opposite.yaml", start="3,ad")
    assert solution.play is None


def test_interaction_blocks_exactly_the_closed_doors(opposite):
    """U2(ab, 1) = {2, 3} in the paper; with doors a, d closed, room 1 can reach only 3 and 4."""
    game = opposite.game
    q = find_initial_state(opposite.initial_states, "1,ad").state
    moves = sorted(game.action_names[game.actions[e]] for e in game.edges(q))
    assert moves == ["3", "4"]
