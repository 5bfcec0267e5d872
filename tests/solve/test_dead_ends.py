"""solve.dead_ends against the plain reference attractor under both dead-end rules."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from test_attractor import masked_games

from gisynth.game.build import game_from_edges
from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import attractor
from gisynth.solve.dead_ends import dead_end_states, stuck_environment, won_by_dead_ends
from gisynth.solve.reference import fixed_point_attractor


@settings(max_examples=60, deadline=None)
@given(case=masked_games())
def test_won_by_dead_ends_is_what_agent_loses_takes_away(case: tuple[Game, np.ndarray]) -> None:
    game, mask = case
    wins = fixed_point_attractor(game, edge_mask=mask, dead_ends="agent-wins")
    loses = fixed_point_attractor(game, edge_mask=mask, dead_ends="agent-loses")
    assert won_by_dead_ends(game, attractor(game, edge_mask=mask)).tolist() == (wins.winning & ~loses.winning).tolist()
    assert not won_by_dead_ends(game, attractor(game, edge_mask=mask, dead_ends="agent-loses")).any()


@settings(max_examples=100, deadline=None)
@given(case=masked_games())
def test_dead_end_states_are_the_states_without_an_enabled_move(case: tuple[Game, np.ndarray]) -> None:
    game, mask = case
    stuck = dead_end_states(game, mask)
    for q in range(game.n_states):
        moves = [e for e in game.edges(q) if mask[e]]
        assert stuck[q] == (not moves and not game.final[q])
    lost = np.zeros(game.n_states, dtype=bool) if game.lost is None else game.lost
    assert stuck_environment(game, mask).tolist() == (stuck & (game.turn != AGENT) & ~lost).tolist()


def test_a_final_state_without_moves_is_no_dead_end() -> None:
    game = game_from_edges([1, 0], [(0, 1)], [False, True])
    assert not dead_end_states(game).any()


def test_the_spec_offers_exactly_the_solvers_rules() -> None:
    from typing import get_args

    from gisynth.solve.attractor import DEAD_END_RULES, PAPERS_RULE
    from gisynth.spec.models import TaskSpec

    field = TaskSpec.model_fields["dead_ends"]
    assert get_args(field.annotation) == DEAD_END_RULES and field.default == PAPERS_RULE
