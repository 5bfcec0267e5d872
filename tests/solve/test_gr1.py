"""The explicit GR(1) solver against a plain reference (a reduction to parity through an
assumption counter, ``objective_reference.gr1_reference``) on random games with dead ends, lost
states and edge masks; the agent's memoryless strategy is checked to win against every
environment."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from objective_reference import gr1_reference, successors
from test_objective import BACKENDS, check_strategy, objective_games, own_task_states

from gisynth.automata.acceptance import Acceptance
from gisynth.game.build import game_from_edges
from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import DEAD_END_RULES, PAPERS_RULE
from gisynth.solve.objective import solve_objective
from gisynth.game.packed import PackedStates


def environment_escapes(game: Game, strategy: np.ndarray, winning: np.ndarray, mask: np.ndarray | None,
                        guarantee: np.ndarray, assumptions: list[np.ndarray]) -> bool:
    """Whether the environment, against the agent's strategy, can stay among the winning states
    outside J for ever while seeing every assumption: a cycle of such states containing a state of
    each A_i (they are then all in one strongly connected part)."""
    succ = successors(game, mask)
    keep = [q for q in range(game.n_states) if winning[q] and not guarantee[q] and not (game.lost is not None and game.lost[q])]
    allowed = set(keep)
    edges = {q: ([int(game.targets[strategy[q]])] if int(game.turn[q]) == AGENT else succ[q]) for q in keep}
    reach = {q: set() for q in keep}
    for q in keep:
        stack = [t for t in edges[q] if t in allowed]
        while stack:
            t = stack.pop()
            if t not in reach[q]:
                reach[q].add(t)
                stack.extend(u for u in edges[t] if u in allowed)
    for q in keep:
        part = {t for t in reach[q] if q in reach[t]}
        if q in part and all(any(a[t] for t in part) for a in assumptions):
            return True
    return False


def own_environment_states(game: Game) -> Game:
    """The game with environment state q at state q, so the assumptions are per state."""
    components = game.components.astype(np.int64)  # room for a column of state ids
    components[:, 1] = np.arange(game.n_states)
    return replace(game, components=PackedStates.of(components), environment_states=tuple(map(str, range(game.n_states))))


@pytest.mark.parametrize("backend", BACKENDS)
@settings(max_examples=60, deadline=None)
@given(case=objective_games(max_states=8), dead_ends=st.sampled_from(DEAD_END_RULES), data=st.data())
def test_gr1_matches_reference(case, dead_ends, backend, data):
    game, values, mask = case
    game = own_environment_states(game)
    n = game.n_states
    guarantee = values % 2 == 1
    m = data.draw(st.integers(0, 2))
    assumptions = [np.array(data.draw(st.lists(st.booleans(), min_size=n, max_size=n))) for _ in range(m)]
    outcome = solve_objective(game, Acceptance("gr1", guarantee, assume=tuple(assumptions)), mask, backend=backend,
                              dead_ends=dead_ends)
    expected = gr1_reference(game, guarantee, assumptions, mask, stuck_wins=dead_ends == PAPERS_RULE)
    assert outcome.winning.tolist() == expected.tolist()
    check_strategy(game, outcome, mask)
    agent_wins = outcome.winning & (game.turn == AGENT)
    assert (outcome.strategy[agent_wins] >= 0).all()
    assert not environment_escapes(game, outcome.strategy, outcome.winning, mask, guarantee, assumptions)


def test_the_strategy_moves_down_the_rings() -> None:
    # 0 (in A) may loop for ever or move on to J = {1}: staying inside X would see A for ever
    # without J; the strategy moves down to Y_1 = {1}.
    game = own_environment_states(own_task_states(game_from_edges([1, 1], [(0, 0), (0, 1), (1, 1)], [False, False])))
    outcome = solve_objective(game, Acceptance("gr1", np.array([False, True]), assume=(np.array([True, True]),)))
    assert outcome.winning.tolist() == [True, True]
    assert int(game.targets[outcome.strategy[0]]) == 1
