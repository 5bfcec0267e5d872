"""Writing task automata as HOA v1, and reading them back: the same language, the same game.

Round trips are compared as canonical minimal DFAs per agent initial state (gisynth.automata.dfa),
and on random tables also table for table, since the writer keeps state numbers.
"""

import os
from pathlib import Path

import numpy as np
import pytest
from conftest import DATA, DOOR_SPECS
from hypothesis import given, settings
from hypothesis import strategies as st

import gisynth
from gisynth.automata.dfa import determinize, equivalent
from gisynth.automata.hoa_parser import parse_hoa
from gisynth.automata.hoa_task import task_from_hoa
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.automata.task_automaton import TaskAutomaton
from gisynth.report.hoa import table_labels, task_hoa

EXPORT = DATA / "export"


def languages(task, agent_rows):
    return [determinize(task.symbols, task.next, np.flatnonzero(task.initial[j]), task.final) for j in agent_rows]


def round_trip(model):
    text = task_hoa(model.task, model.agent.states, model.spec.name)
    return text, task_from_hoa(parse_hoa(text), model.agent, model.environment)


@pytest.mark.parametrize("path", [DOOR_SPECS / "opposite.yaml", DATA / "two_rooms.yaml", EXPORT / "corridor.yaml"])
def test_round_trip_keeps_the_language_from_every_agent_start(path):
    model = gisynth.build_model(gisynth.load_spec(path))
    _, back = round_trip(model)
    assert back.reads == model.task.reads and back.symbols == model.task.symbols
    rows = range(model.agent.n_states)
    assert all(equivalent(a, b) for a, b in zip(languages(model.task, rows), languages(back, rows), strict=True))


def test_a_task_reading_actions_round_trips():
    text = (DATA / "two_rooms.yaml").read_text().replace("reach: [2]", """fsa:
    states: [s0, s1]
    initial: [s0]
    final: [s1]
    transitions: [[s0, go, s1], [s1, flip, s1], [s0, epsilon, s0]]""")
    model = gisynth.build_model(gisynth.loads_spec(text))
    hoa, back = round_trip(model)
    assert "gisynth-reads: actions" in hoa and 'AP: 4 "go" "back" "flip" "epsilon"' in hoa
    assert np.array_equal(back.next, model.task.next) and back.reads == "actions"


def test_visit_all_keeps_its_agent_dependent_start():
    model = gisynth.build_model(gisynth.load_spec(DOOR_SPECS / "opposite.yaml"))
    text, back = round_trip(model)
    assert 'gisynth-initial: "1" 0 "2" 1 "3" 2 "4" 3' in text  # only reachable visited sets: no ∅
    assert np.array_equal(back.initial, model.task.initial)


def test_the_exported_task_gives_the_same_game(tmp_path):
    model = gisynth.build_model(gisynth.load_spec(DOOR_SPECS / "opposite.yaml"))
    (tmp_path / "task.hoa").write_text(task_hoa(model.task, model.agent.states))
    text = (DOOR_SPECS / "opposite.yaml").read_text().replace("visit_all: [1, 2, 3, 4]", "hoa: task.hoa")
    (tmp_path / "spec.yaml").write_text(text)
    imported = gisynth.solve_spec(tmp_path / "spec.yaml")
    original = gisynth.solve_spec(DOOR_SPECS / "opposite.yaml")
    assert imported.game.n_states == original.game.n_states == 327
    assert imported.initial_states == original.initial_states


def test_golden_corridor_task():
    model = gisynth.build_model(gisynth.load_spec(EXPORT / "corridor.yaml"))
    text = task_hoa(model.task, model.agent.states, model.spec.name)
    golden = EXPORT / "corridor.task.hoa"
    if os.environ.get("GISYNTH_UPDATE_GOLDEN"):
        golden.write_text(text, encoding="utf-8")
    assert golden.read_text(encoding="utf-8") == text, "regenerate with GISYNTH_UPDATE_GOLDEN=1"


NAMES = st.text(st.sampled_from('ab1 "\\\n\t{}[]&|!@'), min_size=1, max_size=4).filter(lambda s: s.strip() == s)


@st.composite
def tasks(draw):
    """Random deterministic tasks over hostile symbol names, with an agent-dependent start."""
    symbols = tuple(draw(st.lists(NAMES, min_size=1, max_size=4, unique=True)))
    n = draw(st.integers(1, 5))
    table = np.array(draw(st.lists(st.integers(-1, n - 1), min_size=n * len(symbols), max_size=n * len(symbols))),
                     dtype=np.int32).reshape(n, len(symbols))
    rows = draw(st.integers(1, 3))
    initial = np.array(draw(st.lists(st.booleans(), min_size=rows * n, max_size=rows * n)), dtype=bool).reshape(rows, n)
    final = np.array(draw(st.lists(st.booleans(), min_size=n, max_size=n)), dtype=bool)
    reads = draw(st.sampled_from(["states", "actions"]))
    return TaskAutomaton(tuple(f"q{i}" for i in range(n)), symbols, reads, table, initial, final), rows


def players(task, rows):
    """An agent and environment whose names give exactly the task's symbols."""
    def player(states, actions):
        return Semiautomaton(tuple(states), tuple(actions), np.full((len(states), len(actions)), -1, dtype=np.int32),
                             np.arange(len(states), dtype=np.int32), None, {}, tuple(frozenset() for _ in states))

    if task.reads == "states":
        return player(task.symbols, ("x",)), player(("e",), ("y",))
    split = len(task.symbols) // 2
    agent_states = tuple(f"room{j}" for j in range(rows))
    return player(agent_states, task.symbols[:split]), player(("e",), task.symbols[split:])


@settings(max_examples=150, deadline=None)
@given(tasks())
def test_random_tasks_round_trip_table_for_table(case):
    task, rows = case
    agent, environment = players(task, rows)
    if task.reads == "states":  # one initial row per agent state
        initial = np.resize(task.initial, (agent.n_states, task.n_states))
        task = TaskAutomaton(task.states, task.symbols, task.reads, task.next, initial, task.final)
    back = task_from_hoa(parse_hoa(task_hoa(task, agent.states), Path("r.hoa")), agent, environment)
    assert back.symbols == task.symbols and back.states == task.states
    assert np.array_equal(back.next, task.next) and np.array_equal(back.final, task.final)
    assert np.array_equal(back.initial, task.initial)


def plain_compact_labels(row):
    """The rule of ``report.hoa`` written per symbol, as the exporter once did."""
    groups = {}
    for a, target in enumerate(row.tolist()):
        if target >= 0:
            groups.setdefault(target, []).append(a)
    complete = len(row) == sum(len(g) for g in groups.values())
    order = sorted(groups, key=lambda t: (len(groups[t]), t))
    edges, earlier = [], []
    for i, target in enumerate(order):
        negations = [f"!{a}" for a in sorted(earlier)]
        if complete and i == len(order) - 1:
            label = "&".join(negations) or "t"
        else:
            members = groups[target]
            first = str(members[0]) if len(members) == 1 else "(" + "|".join(map(str, members)) + ")"
            label = "&".join([first] + negations)
        edges.append((label, target))
        earlier += groups[target]
    return edges


@settings(max_examples=200, deadline=None)
@given(st.integers(0, 6), st.integers(0, 7), st.data())
def test_table_labels_equal_the_per_symbol_rule(n, k, data):
    cells = data.draw(st.lists(st.integers(-1, max(n - 1, -1)), min_size=n * k, max_size=n * k))
    table = np.array(cells, dtype=np.int32).reshape(n, k)
    assert table_labels(table) == [plain_compact_labels(row) for row in table]
