"""Task builders and written-out task automata."""

import numpy as np
import pytest
from conftest import DOOR_SPECS

import gisynth


def model_with_task(task_yaml: str):
    text = (DOOR_SPECS / "opposite.yaml").read_text().replace("  visit_all: [1, 2, 3, 4]", task_yaml)
    return gisynth.build_model(gisynth.loads_spec(text, "t.yaml"))


def run(task, start, rooms):
    """The task state after starting in ``start`` and entering ``rooms``."""
    q1 = task.symbols.index(start)
    (qs,) = np.flatnonzero(task.initial[q1])
    for room in rooms:
        qs = task.next[qs, task.symbols.index(room)]
    return task.states[qs], bool(task.final[qs])


def test_visit_all_is_the_union_of_shuffle_ideals_with_the_start_visited():
    task = model_with_task("  visit_all: [1, 2, 3, 4]").task
    assert len(task.states) == 15 and task.reads == "states"  # every start visits its room: no ∅
    assert run(task, "1", []) == ("1", False)
    assert run(task, "1", ["4", "2"]) == ("124", False)
    assert run(task, "1", ["4", "1", "2", "1", "3"]) == ("1234", True)
    assert run(task, "3", ["1", "2", "4"]) == ("1234", True)


def test_visit_in_order():
    task = model_with_task("  visit_in_order: [2, 4]").task
    assert run(task, "1", ["4", "2"]) == ("2", False)
    assert run(task, "1", ["4", "2", "3", "4"]) == ("24", True)
    assert run(task, "2", ["4"])[1]  # the start counts when it is the first target


def test_reach():
    task = model_with_task("  reach: [3]").task
    assert run(task, "1", ["2"]) == ("not reached", False)
    assert run(task, "1", ["2", "3"]) == ("reached", True)
    assert run(task, "3", []) == ("reached", True)


def test_written_out_task_with_initial_by_agent_state():
    yaml = ("  fsa:\n    states: [far, near, done]\n    initial: {1: far, 2: near, 3: near, 4: far}\n"
            "    final: [done]\n    reads: states\n    missing: stay\n"
            "    transitions:\n      - [near, 4, done]\n      - [far, 2, near]\n")
    task = model_with_task(yaml).task
    assert run(task, "1", ["2", "4"]) == ("done", True)
    assert run(task, "2", ["1"]) == ("near", False)  # missing: stay


def test_written_out_task_reading_actions_blocks_missing_moves():
    yaml = ("  fsa:\n    states: [s0, s1]\n    initial: [s0]\n    final: [s1]\n"
            "    transitions:\n      - [s0, '2', s1]\n      - [s0, '3', s0]\n")
    game = gisynth.compile_game(model_with_task(yaml))
    moves = {game.action_names[a] for a in game.actions}
    assert moves <= {"2", "3"}  # every other symbol is rejected by the task, so the move is gone


def test_nondeterministic_task_is_located():
    yaml = ("  fsa:\n    states: [s0, s1]\n    initial: [s0]\n    final: [s1]\n"
            "    transitions:\n      - [s0, '2', s1]\n      - [s0, '2', s0]\n")
    with pytest.raises(gisynth.SpecError, match=r"t.yaml:\d+:\d+: task.fsa.transitions\[1\]: nondeterministic task"):
        model_with_task(yaml)


def test_visit_all_size_is_bounded(monkeypatch):
    from gisynth import limits
    monkeypatch.setattr(limits, "MAX_TASK_CELLS", 40)  # over 4 x 2^3 (the estimate) but not 4 x 15 (the sets)
    with pytest.raises(gisynth.SpecError, match=r"t.yaml:\d+:\d+: task.visit_all: visit_all reaches more than \d+ sets"):
        model_with_task("  visit_all: [1, 2, 3, 4]")


def test_visit_all_in_any_order_is_refused_before_its_sets_are_searched(monkeypatch):
    # Eight states, each a target, all reachable from each other: at least 2^7 visited sets, so
    # over a limit of 512 cells before any set is enumerated (21 such targets took minutes).
    from gisynth import limits
    monkeypatch.setattr(limits, "MAX_TASK_CELLS", 512)
    names = ", ".join(f"s{i}" for i in range(8))
    text = (f"agent: {{states: [{names}], moves: complete}}\nenvironment: {{states: [e], silent: wait}}\n"
            f"task: {{visit_all: [{names}]}}\n")
    with pytest.raises(gisynth.SpecError, match=r"task.visit_all: the agent can visit 8 of the targets \(s0, .*\) in "
                                                r"any order, so at least 2\^7 sets"):
        gisynth.build_model(gisynth.loads_spec(text, "t.yaml"))
