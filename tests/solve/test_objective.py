"""Every objective's solver (numba and numpy) against the plain fixed points of
``objective_reference``, on random games with dead ends, parallel edges and edge masks; the
strategies are checked to win by playing them."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from objective_reference import buchi_reference, cobuchi_reference, parity_reference, safety_reference, with_lost

from gisynth.automata.acceptance import Acceptance
from gisynth.game.build import game_from_edges
from gisynth.game.compiled import AGENT, Game
from gisynth.game.kernels import numba_available
from gisynth.solve.attractor import DEAD_END_RULES, PAPERS_RULE
from gisynth.solve.objective import lasso, solve_objective
from gisynth.game.packed import PackedStates

BACKENDS = ["numpy", pytest.param("numba", marks=pytest.mark.skipif(not numba_available(), reason="no numba"))]


def own_task_states(game: Game) -> Game:
    """The game with task state q at state q, so an acceptance over task states is per state."""
    components = game.components.astype(np.int64)  # room for a column of state ids
    components[:, 3] = np.arange(game.n_states)
    return replace(game, components=PackedStates.of(components), task_states=tuple(str(q) for q in range(game.n_states)))


@st.composite
def objective_games(draw: st.DrawFn, max_states: int = 10) -> tuple[Game, np.ndarray, np.ndarray | None]:
    n = draw(st.integers(1, max_states))
    turn = draw(st.lists(st.integers(0, 1), min_size=n, max_size=n))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), min_size=n, max_size=3 * n))
    marks = np.array(draw(st.lists(st.integers(0, 5), min_size=n, max_size=n)))
    game = own_task_states(game_from_edges(turn, edges, [False] * n))
    if draw(st.booleans()):  # states lost whatever follows, as after entering an avoided state
        game = with_lost(game, draw(st.lists(st.integers(0, n - 1), max_size=2)))
    mask = None
    if draw(st.booleans()):
        mask = np.array(draw(st.lists(st.booleans(), min_size=game.n_transitions, max_size=game.n_transitions)), bool)
    return game, marks, mask


def acceptance_of(kind: str, values: np.ndarray) -> Acceptance:
    if kind == "parity":
        return Acceptance("parity", np.zeros(len(values), bool), values.astype(np.int32))
    return Acceptance(kind, values % 2 == 1)


REFERENCES = {"safety": safety_reference, "buchi": buchi_reference, "cobuchi": cobuchi_reference,
              "parity": parity_reference}


def check_strategy(game: Game, outcome, mask) -> None:
    """Each winner's strategy edge is enabled, leaves its own state and stays in its region."""
    for q in range(game.n_states):
        e = int(outcome.strategy[q])
        owner_wins = bool(outcome.winning[q]) == (int(game.turn[q]) == AGENT)
        if e < 0:
            continue
        assert owner_wins, q
        assert int(game.source[e]) == q and (mask is None or mask[e])
        assert bool(outcome.winning[game.targets[e]]) == bool(outcome.winning[q])


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("kind", list(REFERENCES))
@settings(max_examples=80, deadline=None)  # 400 random games per objective over both backends
@given(case=objective_games(), dead_ends=st.sampled_from(DEAD_END_RULES))
def test_solver_matches_reference(kind, backend, case, dead_ends):
    game, values, mask = case
    acceptance = acceptance_of(kind, values)
    outcome = solve_objective(game, acceptance, mask, backend=backend, dead_ends=dead_ends)
    marks = acceptance.priority if kind == "parity" else acceptance.marks
    expected = REFERENCES[kind](game, marks, mask, stuck_wins=dead_ends == PAPERS_RULE)
    assert outcome.winning.tolist() == expected.tolist()
    check_strategy(game, outcome, mask)


def lasso_wins(kind: str, acceptance: Acceptance, states: list[int], cycle_start: int | None) -> bool:
    """Whether a lasso play satisfies the objective (states are task states here)."""
    if cycle_start is None:
        return kind != "safety" or not any(acceptance.marks[q] for q in states)
    cycle = states[cycle_start:-1]
    if kind == "safety":
        return not any(acceptance.marks[q] for q in states)
    if kind == "buchi":
        return any(acceptance.marks[q] for q in cycle)
    if kind == "cobuchi":
        return all(acceptance.marks[q] for q in cycle)
    return max(int(acceptance.priority[q]) for q in cycle) % 2 == 0


@pytest.mark.parametrize("kind", list(REFERENCES))
@settings(max_examples=80, deadline=None)
@given(case=objective_games())
def test_lasso_of_a_winning_state_satisfies_the_objective(kind, case):
    game, values, mask = case
    acceptance = acceptance_of(kind, values)
    outcome = solve_objective(game, acceptance, mask, backend="numpy")
    for q in np.flatnonzero(outcome.winning):
        found = lasso(game, outcome, int(q))
        states = list(found.play.states)
        assert lasso_wins(kind, acceptance, states, found.cycle_start), (q, states, found.cycle_start)
        if found.cycle_start is not None:
            assert states[-1] == states[found.cycle_start]
        else:
            assert game.turn[states[-1]] != AGENT


def test_buchi_two_priorities_is_parity():
    # Büchi(B) is parity with priority 2 on B and 1 elsewhere: the two solvers agree.
    rng = np.random.default_rng(7)
    for _ in range(50):
        n = 30
        edges = [(int(rng.integers(n)), int(rng.integers(n))) for _ in range(3 * n)] + [(q, int(rng.integers(n))) for q in range(n)]
        game = own_task_states(game_from_edges(rng.integers(0, 2, n), edges, [False] * n))
        marks = rng.random(n) < 0.2
        b = solve_objective(game, Acceptance("buchi", marks))
        p = solve_objective(game, Acceptance("parity", marks, np.where(marks, 2, 1).astype(np.int32)))
        assert b.winning.tolist() == p.winning.tolist()
