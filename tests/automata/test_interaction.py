"""U1 and U2: resources and explicit tables."""

import numpy as np
from conftest import DOOR_SPECS

import gisynth


def blocked_agent_moves(model, room, doors):
    agent, env = model.agent, model.environment
    q1, q2 = agent.states.index(room), env.states.index(doors)
    return {agent.actions[a] for a in range(len(agent.actions))
            if model.interaction.agent_blocked(np.array([q1]), np.array([q2]), a)[0]}


def test_u2_of_ab_at_room_1_is_2_and_3_as_in_the_paper():
    model = gisynth.build_model(gisynth.load_spec(DOOR_SPECS / "general.yaml"))
    assert blocked_agent_moves(model, "1", "ab") == {"2", "3"}
    assert blocked_agent_moves(model, "4", "ab") == set()
    assert blocked_agent_moves(model, "3", "cd") == {"2", "4"}


def test_explicit_tables_add_to_resources(two_rooms_text):
    text = two_rooms_text + ("interaction:\n  agent_blocked:\n    - {agent: 1, environment: y, actions: [go]}\n"
                             "  environment_blocked:\n    - {agent: 2, environment: x, actions: [flip]}\n")
    model = gisynth.build_model(gisynth.loads_spec(text))
    inter, agent, env = model.interaction, model.agent, model.environment
    go, flip = agent.actions.index("go"), env.actions.index("flip")
    q1 = np.array([0, 0, 1, 1])
    q2 = np.array([0, 1, 0, 1])
    assert list(inter.agent_blocked(q1, q2, go)) == [False, True, False, False]
    assert list(inter.environment_blocked(q1, q2, flip)) == [False, False, True, False]
    game = gisynth.compile_game(model)
    solution = gisynth.solve_game(game)
    assert solution.winning[game.initial].any()


def test_resources_off_disables_the_attribute_form():
    text = (DOOR_SPECS / "opposite.yaml").read_text().replace("resources: true", "resources: false")
    model = gisynth.build_model(gisynth.loads_spec(text))
    assert blocked_agent_moves(model, "1", "ad") == set()
