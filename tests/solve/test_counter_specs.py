"""The counter-strategy on random specs of every task form (issue 23's acceptance), checked by a
plain one-player reference: with it fixed, the agent wins no play from any state of the
environment's region, and the two regions partition the game (determinacy)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from one_player_reference import can_win, fixed
from random_specs import hoa_folder, random_specs  # noqa: F401 (a fixture)

import gisynth
from gisynth.automata.acceptance import Acceptance
from gisynth.families import to_spec
from gisynth.game.compiled import AGENT, ENVIRONMENT
from gisynth.solve.attractor import PAPERS_RULE
from gisynth.solve.counter import counter_strategy


@settings(max_examples=60, deadline=None)
@given(data=st.data())
def test_the_counter_strategy_of_a_random_spec_leaves_the_agent_no_winning_play(hoa_folder, data):
    spec, form, _ = data.draw(random_specs(hoa_folder, avoiding=data.draw(st.booleans())))
    solution = gisynth.solve_spec(to_spec(spec))
    game, region, outcome = solution.game, solution.region, solution.outcome
    counter = counter_strategy(game, region, outcome)
    assert (counter.winning == ~region.winning).all(), form
    acceptance = outcome.acceptance if outcome is not None else Acceptance("reach", np.zeros(len(game.task_states), dtype=bool))
    stuck_wins = spec["task"]["dead_ends"] == PAPERS_RULE
    against_agent = fixed(game, region.edge_mask, counter.move, ENVIRONMENT)
    for q in np.flatnonzero(counter.winning):
        assert not can_win(game, against_agent, int(q), acceptance, AGENT, stuck_wins), (form, game.label(int(q)))
