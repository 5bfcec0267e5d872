"""Semiautomata built from the compact forms of a player's spec."""

import numpy as np
import pytest
import yaml
from conftest import DOOR_SPECS

import gisynth


def test_links_give_two_way_moves_named_by_the_state_entered():
    model = gisynth.build_model(gisynth.load_spec(DOOR_SPECS / "opposite.yaml"))
    agent = model.agent
    assert agent.actions == ("1", "2", "3", "4")
    assert agent.n_transitions == 12 and agent.silent is None
    one = agent.states.index("1")
    assert {agent.actions[a]: agent.states[agent.next[one, a]] for a in agent.enabled(one)} == {"2": "2", "3": "3", "4": "4"}
    assert agent.uses[(one, agent.actions.index("2"))] == frozenset("a")


def test_swap_one_gives_the_opposite_rule_and_epsilon_everywhere():
    env = gisynth.build_model(gisynth.load_spec(DOOR_SPECS / "opposite.yaml")).environment
    assert env.actions[-1] == "epsilon" and env.silent == len(env.actions) - 1
    assert np.array_equal(env.next[:, env.silent], np.arange(env.n_states))
    moves = {(env.states[q], env.actions[a]) for q in range(env.n_states) for a in env.enabled(q) if a != env.silent}
    assert len(moves) == 18
    assert {a for q, a in moves if q == "ad"} == {"ae", "af"}
    assert {a for q, a in moves if q == "ae"} == {"ad", "af", "ce", "ef"}
    assert env.blocks[env.states.index("ce")] == frozenset("ce")


def test_general_rule_has_every_pair_and_eight_moves_each():
    env = gisynth.build_model(gisynth.load_spec(DOOR_SPECS / "general.yaml")).environment
    assert env.n_states == 15
    assert all(len(env.enabled(q)) == 8 + 1 for q in range(env.n_states))  # 2 x 4 swaps + epsilon


def test_complete_and_adjacency_forms(two_rooms_text):
    text = two_rooms_text.replace("  transitions:\n    - {from: 1, action: go, to: 2}\n    - {from: 2, action: back, to: 1}\n",
                                  "  moves: complete\n").replace("reach: [2]", "reach: ['2']")
    text = text.replace("  transitions:\n    - [x, flip, y]\n    - [y, flip, x]\n", "  adjacency: {x: [y]}\n")
    model = gisynth.build_model(gisynth.loads_spec(text))
    assert model.agent.actions == ("1", "2") and model.agent.n_transitions == 2
    env = model.environment
    assert env.next[env.states.index("x"), env.actions.index("y")] == env.states.index("y")
    assert env.next[env.states.index("y"), env.actions.index("y")] == -1


def test_moves_complete_at_its_limit_is_built_as_arrays_not_tuples():
    # 1,000 states (the documented limit) make 999,000 moves: never one Python object each
    # (issue 29, item 7: 25 s and 340 MB before); a move the other forms define is still an error.
    from gisynth import limits
    from gisynth.spec.expand import expand_transitions

    names = [f"s{i}" for i in range(limits.MAX_MOVES_STATES)]
    spec = gisynth.loads_spec(yaml.safe_dump({"agent": {"states": names, "moves": "complete"},
                                              "environment": {"states": ["e"], "silent": "wait"},
                                              "task": {"reach": ["s1"]}}), "t.yaml")
    assert expand_transitions(spec.agent, "agent") == []
    agent = gisynth.build_model(spec).agent
    assert agent.actions == tuple(names) and agent.n_transitions == len(names) * (len(names) - 1)
    assert agent.next[3, 7] == 7 and agent.next[7, 7] == -1
    twice = yaml.safe_dump({"agent": {"states": ["a", "b"], "moves": "complete", "transitions": [["a", "b", "a"]]},
                            "environment": {"states": ["e"], "silent": "wait"}, "task": {"reach": ["b"]}})
    with pytest.raises(gisynth.SpecError, match=r"t.yaml:\d+:\d+: agent.moves: nondeterministic: a --b--> goes to "
                                                r"both 'a' and 'b' \(first defined at t.yaml:\d+:\d+: agent.transitions\[0\]\)"):
        gisynth.build_model(gisynth.loads_spec(twice, "t.yaml"))
