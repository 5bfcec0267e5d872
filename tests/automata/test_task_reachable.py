"""visit_all builds only the visited sets the agent can reach, and agrees with the 2^n table."""

import numpy as np
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

import gisynth


def spec_text(n: int, edges: list[tuple[int, int]], initial: list[int], targets: list[int]) -> str:
    adjacency: dict[str, list[str]] = {}
    for a, b in edges:
        if a != b and f"q{b}" not in adjacency.get(f"q{a}", []):
            adjacency.setdefault(f"q{a}", []).append(f"q{b}")
    return yaml.safe_dump({
        "agent": {"states": [f"q{i}" for i in range(n)], "initial": [f"q{i}" for i in initial],
                  "adjacency": adjacency},
        "environment": {"states": ["e"], "silent": "wait"},
        "task": {"visit_all": [f"q{i}" for i in targets]},
    })


def reference_state(targets: list[str], start: str, entered: list[str]) -> tuple[frozenset[str], bool]:
    """The visited set after a walk, and whether every target is visited (the definition)."""
    visited = {q for q in [start, *entered] if q in targets}
    return frozenset(visited), visited == set(targets)


def any_order(agent, targets: list[int]) -> list[int]:
    """``task._visited_in_any_order`` of the agent with the targets ``q<i>``."""
    from gisynth.automata.task import _visited_in_any_order

    state, action = np.nonzero(agent.next >= 0)
    indptr = np.zeros(agent.n_states + 1, dtype=np.int64)
    np.cumsum(np.bincount(state, minlength=agent.n_states), out=indptr[1:])
    bit_of = np.zeros(agent.n_states, dtype=np.int64)
    for bit, i in enumerate(targets):
        bit_of[agent.states.index(f"q{i}")] = 1 << bit
    return _visited_in_any_order(indptr, agent.next[state, action].astype(np.int64), bit_of,
                                 np.unique(agent.initial).astype(np.int64))


@settings(max_examples=60, deadline=None)
@given(st.data())
def test_walks_agree_with_the_definition(data):
    n = data.draw(st.integers(2, 7))
    edges = [(0, 1)] + data.draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), max_size=14))
    initial = data.draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=3, unique=True))
    targets = data.draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=n, unique=True))
    model = gisynth.build_model(gisynth.loads_spec(spec_text(n, edges, initial, targets)))
    agent, task = model.agent, model.task
    # The estimate that refuses a visit_all before its sets are searched is a lower bound.
    free = any_order(agent, targets)
    assert len(free) < 2 or task.n_states >= 2 ** (len(free) - 1)
    names = [f"q{i}" for i in targets]
    q = int(data.draw(st.sampled_from(sorted(agent.initial.tolist()))))
    (qs,) = np.flatnonzero(task.initial[q])
    start, entered = agent.states[q], []
    for _ in range(data.draw(st.integers(0, 12))):
        if not agent.enabled(q):
            break
        q = int(agent.next[q, data.draw(st.sampled_from(agent.enabled(q)))])
        entered.append(agent.states[q])
        qs = task.next[qs, q]
        assert qs >= 0  # every reachable visited set has its row
    visited, done = reference_state(names, start, entered)
    assert bool(task.final[qs]) == done
    order = [s for s in agent.states if s in names]
    assert task.states[qs] == ("".join if all(len(s) == 1 for s in order) else ",".join)(
        [s for s in order if s in visited]) or (not visited and task.states[qs] == "∅")


def test_a_path_of_twenty_targets_makes_twenty_one_task_states():
    n = 200
    text = spec_text(n, [(i, i + 1) for i in range(n - 1)], [0], list(range(1, 21)))
    model = gisynth.build_model(gisynth.loads_spec(text))
    assert model.task.n_states == 21
    assert gisynth.solve_spec(model).winning_fraction == 1.0
