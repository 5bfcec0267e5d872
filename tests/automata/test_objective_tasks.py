"""The task forms avoid, patrol and persist: their automata, and the winning sets of the
example specs in specs/objectives, computed by hand in docs/objectives.md."""

from __future__ import annotations

import pytest
from conftest import ROOT

import gisynth
from gisynth.errors import SpecError

OBJECTIVES = ROOT / "specs" / "objectives"


def winners(name: str) -> dict[tuple[str, str, int], bool]:
    """(room, door state, turn) -> won, over all task states (each must agree)."""
    solution = gisynth.solve_spec(OBJECTIVES / f"{name}.yaml")
    game = solution.game
    verdict: dict[tuple[str, str, int], bool] = {}
    for q in range(game.n_states):
        d = game.describe(q)
        key = (str(d["agent"]), str(d["environment"]), int(d["turn"]))
        won = bool(solution.region.winning[q])
        if d["task"] != "violated":
            assert verdict.setdefault(key, won) == won, (key, d["task"])
    return verdict


def test_patrol_between_two_rooms_under_the_door_adversary():
    # By hand: the agent alternates 1, 2 and never enters 3; from 3 it needs door b open.
    expected = {(room, door, turn): room in ("1", "2") or (door, turn) == ("open", 1)
                for room in "123" for door in ("open", "shut") for turn in (0, 1)}
    found = winners("patrol")
    assert {k: v for k, v in expected.items() if k in found} == found


def test_safety_unsafe_only_through_a_forced_environment_move():
    # By hand: waiting in 1 is safe; in room 2 the agent is safe only if door a is open at its turn.
    found = winners("avoid")
    assert found[("1", "open", 1)] and found[("1", "shut", 1)] and found[("1", "shut", 0)]
    assert found[("2", "open", 1)] and not found[("2", "shut", 1)]
    assert not found[("2", "open", 0)]  # the environment shuts door a: the only move is into 3


def test_cobuchi_persist_in_room_three():
    found = winners("persist")
    assert all(found[k] for k in found if k[0] == "3")
    assert found[("2", "open", 1)] and not found[("2", "shut", 1)]
    assert not any(found[k] for k in found if k[0] == "1")


def test_patrol_automaton_counts_rounds():
    model = gisynth.build_model(gisynth.load_spec(OBJECTIVES / "patrol.yaml"))
    task = model.task
    assert task.states == ("next 1", "next 2", "round")
    assert task.condition().kind == "buchi" and task.condition().marks.tolist() == [False, False, True]
    assert task.next[:, 0].tolist() == [1, 1, 1] and task.next[:, 1].tolist() == [0, 2, 0]


def test_reach_avoid_is_reach_on_the_product_with_a_violated_sink(two_rooms_text):
    text = two_rooms_text.replace("reach: [2]", "reach: [2]\n  avoid: [1]")
    model = gisynth.build_model(gisynth.loads_spec(text))
    assert model.task.states[-1] == "violated" and model.task.condition().kind == "reach"
    solution = gisynth.solve_spec(model)
    won = {s.agent: s.winning for s in solution.initial_states}
    assert won == {"1": False, "2": False}  # from 2 the only move is back into 1
    two_way = text.replace("- {from: 2, action: back, to: 1}", "- {from: 2, action: back, to: 1}\n    - [2, stay, 2]")
    won = {s.agent: s.winning for s in gisynth.solve_spec(gisynth.loads_spec(two_way)).initial_states}
    assert won == {"1": False, "2": True}


def test_avoid_needs_a_task_over_agent_states(two_rooms_text):
    text = two_rooms_text.replace("reach: [2]", """fsa:
    states: [s0, s1]
    initial: [s0]
    final: [s1]
    transitions: [[s0, go, s1]]
  avoid: [1]""")
    with pytest.raises(SpecError, match="avoid names agent states, but this task reads actions"):
        gisynth.build_model(gisynth.loads_spec(text))


@pytest.mark.parametrize("task, message", [
    ("patrol: [1, 9]", r"task.patrol\[1\]: unknown agent state '9'"),
    ("patrol: [1]\n  persist: [2]", r"give exactly one of .* \(got patrol, persist\)"),
])
def test_bad_task_forms(two_rooms_text, task, message):
    with pytest.raises(SpecError, match=message):
        gisynth.build_model(gisynth.loads_spec(two_rooms_text.replace("reach: [2]", task)))
