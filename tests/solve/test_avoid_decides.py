"""A play that enters an avoided state is lost whatever follows (issue 29, item 1): on random
specs, every ``+ avoid`` form under both dead-end rules against ``avoid`` alone, and the
solver's own strategy played against every environment move."""

from __future__ import annotations

import os
from unittest import mock

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from random_specs import INFINITE, hoa_folder, random_specs  # noqa: F401 (a fixture)

import gisynth
from gisynth.families import to_spec
from gisynth.game.compiled import AGENT
from gisynth.game.kernels import numba_available
from gisynth.solve.strategy import optimal_strategy

BACKENDS = ["numpy", pytest.param("numba", marks=pytest.mark.skipif(not numba_available(), reason="no numba"))]


def _by_start(solution: gisynth.Solution) -> dict[tuple[str, str], bool]:
    """(agent, environment) -> won, over the initial states."""
    won: dict[tuple[str, str], bool] = {}
    for row in solution.initial_states:
        key = (row.agent, row.environment)
        won[key] = won.get(key, False) or row.winning
    return won


def _strategy_edges(solution: gisynth.Solution) -> np.ndarray:
    """Per state, the agent's winning move (reach: its WS1* moves; else the outcome's edge)."""
    game = solution.game
    chosen = np.zeros(game.n_transitions, dtype=bool)
    if solution.outcome is None:
        chosen |= optimal_strategy(game, solution.region)
    else:
        played = solution.outcome.strategy[game.turn == AGENT]
        chosen[played[played >= 0]] = True
    return chosen


def _entered_while_winning(solution: gisynth.Solution) -> list[str]:
    """The states that the agent's strategy, against every environment move, reaches from a
    winning initial state before the task is done, whose task is violated (none, if right)."""
    game = solution.game
    chosen = _strategy_edges(solution)
    seen = set()
    stack = [int(q) for q in game.initial if solution.region.winning[q]]
    while stack:
        q = stack.pop()
        if q in seen or game.final[q]:
            continue
        seen.add(q)
        for e in game.edges(q):
            if game.turn[q] != AGENT or chosen[e]:
                stack.append(int(game.targets[e]))
    return [game.label(q) for q in sorted(seen) if game.describe(q)["task"] == "violated"]


@pytest.mark.parametrize("backend", BACKENDS)
@settings(max_examples=100, deadline=None)
@given(data=st.data())
def test_no_avoided_state_is_entered_by_a_winning_strategy(hoa_folder, backend, data):
    spec, form, avoid = data.draw(random_specs(hoa_folder))
    with mock.patch.dict(os.environ, {"GISYNTH_BACKEND": backend}):
        solution = gisynth.solve_spec(to_spec(spec))
    assert _entered_while_winning(solution) == []
    play = solution.play
    if play is not None:  # the reported play too, up to the end of the task
        entered = [solution.game.describe(q)["agent"] for q in play.states if not solution.game.final[q]]
        assert not set(entered) & set(avoid), (form, entered)


@settings(max_examples=60, deadline=None)
@given(data=st.data())
def test_an_infinite_objective_beside_avoid_is_won_only_where_avoid_alone_is(hoa_folder, data):
    spec, form, _ = data.draw(random_specs(hoa_folder, INFINITE))
    solution = gisynth.solve_spec(to_spec(spec))
    assume(solution.objective != "reach")  # a HOA whose accepting states are closed is read as reach
    both = _by_start(solution)
    spec["task"] = {k: spec["task"][k] for k in ("avoid", "dead_ends")}
    alone = _by_start(gisynth.solve_spec(to_spec(spec)))
    assert all(alone[key] for key, won in both.items() if won), (form, both, alone)


@settings(max_examples=80, deadline=None)
@given(data=st.data())
def test_persisting_anywhere_beside_avoid_is_avoid_alone(hoa_folder, data):
    spec, _, _ = data.draw(random_specs(hoa_folder))
    spec["task"] = {"persist": spec["agent"]["states"], **{k: spec["task"][k] for k in ("avoid", "dead_ends")}}
    both = _by_start(gisynth.solve_spec(to_spec(spec)))
    spec["task"] = {k: spec["task"][k] for k in ("avoid", "dead_ends")}
    assert both == _by_start(gisynth.solve_spec(to_spec(spec)))
