"""The edge cases of docs/spec.md ("Edge cases"), each decided and pinned here."""

from __future__ import annotations

import re

import pytest

import gisynth
from gisynth.errors import SpecError
from gisynth.pipeline import solve_spec

TWO_TASK_STARTS = """
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x]
task:
  fsa:
    states: [stuck, ready, done]
    initial: [stuck, ready]       # two task starts for every agent state
    final: [done]
    transitions: [[ready, go, done], [done, back, done]]
"""


def test_from_agent_environment_plays_from_the_winning_task_start():
    solution = solve_spec(gisynth.loads_spec(TWO_TASK_STARTS), start="1,x")
    rows = [(r.task, r.winning) for r in solution.initial_states if (r.agent, r.environment) == ("1", "x")]
    assert rows == [("stuck", False), ("ready", True)]
    assert solution.play is not None
    assert solution.game.describe(solution.play.states[0])["task"] == "ready"
    assert solve_spec(gisynth.loads_spec(TWO_TASK_STARTS), start="1,x,stuck").play is None


def test_from_picks_the_lowest_rank_among_winning_task_starts():
    text = TWO_TASK_STARTS.replace("states: [stuck, ready, done]", "states: [far, near, done]")
    text = text.replace("initial: [stuck, ready]       # two task starts for every agent state",
                        "initial: [far, near]\n    missing: stay")
    text = text.replace("[[ready, go, done], [done, back, done]]", "[[far, go, near], [near, go, done]]")
    solution = solve_spec(gisynth.loads_spec(text), start="1,x")
    rows = {r.task: r.rank for r in solution.initial_states if (r.agent, r.environment) == ("1", "x")}
    assert list(rows) == ["far", "near"] and rows["far"] > rows["near"] == 1  # both win; far comes first
    assert solution.game.describe(solution.play.states[0])["task"] == "near" and solution.play.turns == 1


AGENT_WITHOUT_MOVES = """
agent:
  states: [1, 2]
environment:
  states: [x, y]
  transitions: [[x, flip, y]]
task:
  reach: [2]
"""

ENVIRONMENT_WITHOUT_MOVES = """
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x]
  silent: null                    # and no transitions: the environment never moves
task:
  visit_in_order: [1, 2, 1]       # needs three agent moves; the environment is stuck after one
  dead_ends: RULE
"""


def test_an_agent_with_no_move_loses_everywhere():
    solution = solve_spec(gisynth.loads_spec(AGENT_WITHOUT_MOVES))
    assert solution.game.n_transitions == 0 and solution.winning_fraction == 0.0


@pytest.mark.parametrize("rule, fraction", [("agent-wins", 1.0), ("agent-loses", 0.0)])
def test_an_environment_with_no_move_is_stuck_after_the_agents_first_move(rule, fraction):
    solution = solve_spec(gisynth.loads_spec(ENVIRONMENT_WITHOUT_MOVES.replace("RULE", rule)))
    assert solution.winning_fraction == fraction
    assert all(r.by_dead_end == (rule == "agent-wins") for r in solution.initial_states)
    if rule == "agent-wins":
        assert solution.play.dead_end and solution.play.moves == 1 and solution.play.turns == 2


CORRIDOR = """
agent:
  states: [1, 2, 3]
  adjacency: {1: [2], 2: [1, 3], 3: [2]}
environment:
  states: [x, y]
  transitions: [[x, flip, y], [y, flip, x]]
task:
  TASK
"""


@pytest.mark.parametrize("once, twice", [("reach: [3]", "reach: [3, 3]"),
                                         ("visit_all: [1, 3]", "visit_all: [3, 1, 3]")])
def test_repeated_targets_are_one_target(once, twice):
    def ranks(task: str) -> list:
        solution = solve_spec(gisynth.loads_spec(CORRIDOR.replace("TASK", task)))
        return [(r.winning, r.rank) for r in solution.initial_states]

    assert ranks(twice) == ranks(once)
    assert any(rank for _, rank in ranks(once))  # not a game where everything is lost


@pytest.mark.parametrize("names, where", [('[a, " a"]', "agent.states[1]"), ('["b ", a]', "agent.states[0]")])
def test_names_with_surrounding_spaces_are_refused(names, where):
    text = f"agent:\n  states: {names}\nenvironment:\n  states: [x]\ntask:\n  reach: [a]\n"
    message = re.escape(where) + r": the name '.*' begins or ends with a space; write it without"
    with pytest.raises(SpecError, match=message):
        gisynth.loads_spec(text)


def test_spaced_keys_no_longer_collide():
    text = ('agent:\n  states: [a, b]\n  adjacency: {a: [b], " a": [a]}\n'
            "environment:\n  states: [x]\ntask:\n  reach: [b]\n")
    with pytest.raises(SpecError, match=r"begins or ends with a space"):
        gisynth.loads_spec(text)
