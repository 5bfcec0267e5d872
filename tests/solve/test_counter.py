"""Both players' strategies for every objective, checked against a plain one-player reference on
random games: fix one player's strategy and the other wins no play from anywhere in the first
one's region; the two regions partition the game; the environment's ranks are a progress measure."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from one_player_reference import can_win, fixed
from test_objective import BACKENDS, acceptance_of, objective_games

from gisynth.automata.acceptance import Acceptance
from gisynth.game.compiled import AGENT, ENVIRONMENT
from gisynth.solve.attractor import DEAD_END_RULES, PAPERS_RULE, attractor
from gisynth.solve.counter import counter_strategy
from gisynth.solve.objective import region_of, solve_objective
from gisynth.solve.strategies import agent_moves

KINDS = ["reach", "safety", "buchi", "cobuchi", "parity"]


def solved(game, kind, values, mask, backend, dead_ends):
    """(game, acceptance, region, outcome) of one random case; reach's F is the odd values off
    the lost states (an avoided state's ``violated`` is never accepting)."""
    if kind == "reach":
        lost = np.zeros(game.n_states, dtype=bool) if game.lost is None else game.lost
        game = replace(game, final=(values % 2 == 1) & ~lost)
        return game, Acceptance("reach", game.final), attractor(game, None, mask, backend=backend, dead_ends=dead_ends), None
    acceptance = acceptance_of(kind, values)
    outcome = solve_objective(game, acceptance, mask, backend=backend, dead_ends=dead_ends)
    return game, acceptance, region_of(outcome, dead_ends), outcome


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("kind", KINDS)
@settings(max_examples=120, deadline=None)
@given(case=objective_games(), dead_ends=st.sampled_from(DEAD_END_RULES))
def test_each_strategy_leaves_the_other_player_no_winning_play(kind, backend, case, dead_ends):
    game, acceptance, region, outcome = solved(case[0], kind, case[1], case[2], backend, dead_ends)
    mask = case[2]
    stuck_wins = dead_ends == PAPERS_RULE
    counter = counter_strategy(game, region, outcome)
    assert (counter.winning == ~region.winning).all()  # determinacy: the regions partition the game
    against_agent = fixed(game, mask, counter.move, ENVIRONMENT)
    for q in np.flatnonzero(counter.winning):
        assert not can_win(game, against_agent, int(q), acceptance, AGENT, stuck_wins), q
    against_environment = fixed(game, mask, agent_moves(game, region, outcome), AGENT)
    for q in np.flatnonzero(region.winning):
        assert not can_win(game, against_environment, int(q), acceptance, ENVIRONMENT, stuck_wins), q


@pytest.mark.parametrize("kind", ["safety", "cobuchi"])
@settings(max_examples=120, deadline=None)
@given(case=objective_games(), dead_ends=st.sampled_from(DEAD_END_RULES))
def test_the_environments_ranks_fall_along_its_strategy_whatever_the_agent_does(kind, case, dead_ends):
    game, acceptance, region, outcome = solved(case[0], kind, case[1], case[2], "numpy", dead_ends)
    mask = case[2]
    counter = counter_strategy(game, region, outcome)
    rank = counter.rank
    assert ((rank >= 0) == counter.winning).all()
    for e in range(game.n_transitions):
        q, t = int(game.source[e]), int(game.targets[e])
        if (mask is not None and not mask[e]) or rank[q] <= 0:
            continue
        if game.turn[q] == AGENT:
            assert 0 <= rank[t] < rank[q]  # every move of the agent comes closer
        elif counter.move[q] == e:
            assert rank[t] == rank[q] - 1
    for q in np.flatnonzero(counter.winning & (game.turn != AGENT) & (rank > 0)):
        assert counter.move[q] >= 0
