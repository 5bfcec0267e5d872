"""Properties of the attractor and of the strategies on random games (hypothesis).

The attractor must be closed as eq. (attractor) says, its complement must be a trap for the
agent, WS1* must lower the rank by one at each agent move and a fastest play must take exactly
rank-many turns.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.game.build import game_from_edges
from gisynth.solve.attractor import DEAD_END_RULES, attractor
from gisynth.solve.strategy import (
    best_moves,
    environment_replies,
    fastest_play,
    optimal_strategy,
    winning_strategy,
)


@st.composite
def games(draw):
    """Random turn-based games with dead ends, self-loops and parallel edges, and a random mask."""
    n = draw(st.integers(1, 14))
    turn = draw(st.lists(st.integers(0, 1), min_size=n, max_size=n))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, 3), st.integers(0, n - 1)), max_size=40))
    edges = list({(s, a, t) for s, a, t in edges})
    final = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    game = game_from_edges(turn, [(s, t) for s, _, t in edges], final, initial=list(range(n)))
    mask = np.array(draw(st.lists(st.booleans(), min_size=len(edges), max_size=len(edges))), dtype=bool)
    return game, mask if draw(st.booleans()) else None


def successors(game, mask, q):
    return [int(game.targets[e]) for e in game.edges(q) if mask is None or mask[e]]


@pytest.mark.parametrize("dead_ends", DEAD_END_RULES)
@settings(max_examples=80, deadline=None)
@given(games())
def test_attractor_is_the_fixed_point_with_its_ranks(dead_ends, case):
    game, mask = case
    region = attractor(game, edge_mask=mask, dead_ends=dead_ends)
    for q in range(game.n_states):
        succ = successors(game, mask, q)
        ranks = [region.rank[t] for t in succ if region.winning[t]]
        if game.final[q]:
            assert region.rank[q] == 0
        elif game.turn[q] == 1:
            # Closed: some move reaches the attractor, and the rank is one more than the best.
            assert region.winning[q] == bool(ranks)
            if ranks:
                assert region.rank[q] == 1 + min(ranks)
        else:
            everywhere = len(ranks) == len(succ) and (bool(succ) or dead_ends == "agent-wins")
            assert region.winning[q] == everywhere
            if everywhere:
                assert region.rank[q] == 1 + max(ranks, default=0)


@pytest.mark.parametrize("dead_ends", DEAD_END_RULES)
@settings(max_examples=60, deadline=None)
@given(games())
def test_complement_is_a_trap_for_the_agent(dead_ends, case):
    game, mask = case
    region = attractor(game, edge_mask=mask, dead_ends=dead_ends)
    for q in np.flatnonzero(~region.winning):
        succ = successors(game, mask, q)
        if game.turn[q] == 1:
            assert not any(region.winning[t] for t in succ)  # every agent move stays outside
        else:
            # the environment can stay outside, or is stuck where that is a loss for the agent
            assert any(not region.winning[t] for t in succ) or (not succ and dead_ends == "agent-loses")


@pytest.mark.parametrize("dead_ends", DEAD_END_RULES)
@settings(max_examples=60, deadline=None)
@given(games())
def test_strategies_lower_the_rank_and_plays_take_rank_turns(dead_ends, case):
    game, mask = case
    region = attractor(game, edge_mask=mask, dead_ends=dead_ends)
    star = optimal_strategy(game, region)
    ws1 = winning_strategy(game, region)
    assert not (star & ~ws1).any()  # WS1* ⊆ WS1
    for e in np.flatnonzero(star):
        assert region.rank[game.targets[e]] == region.rank[game.source[e]] - 1
    replies = environment_replies(game, region)
    for q in range(game.n_states):
        if game.turn[q] == 1 and region.winning[q] and region.rank[q] > 0:
            assert star[list(game.edges(q))].any()  # WS1* is defined on the whole attractor
        if game.turn[q] == 0 and not game.final[q] and successors(game, mask, q):
            assert replies[list(game.edges(q))].any()
    for q in np.flatnonzero(region.winning):
        play = fastest_play(game, region, int(q))
        last = play.states[-1]
        assert play.turns == region.rank[q]  # a stuck environment's last turn counts
        if game.final[last]:
            assert not play.dead_end and play.moves == region.rank[q]
        else:  # the play ended at an environment state with no move, which is rank 1
            assert game.turn[last] == 0 and not successors(game, mask, last)
            assert play.dead_end and play.moves == region.rank[q] - 1
            assert dead_ends == "agent-wins"


@settings(max_examples=80, deadline=None)
@given(games())
def test_best_moves_of_one_state_agree_with_the_global_masks(case):
    game, mask = case
    region = attractor(game, edge_mask=mask)
    best = optimal_strategy(game, region) | environment_replies(game, region)
    for q in range(game.n_states):
        local = best_moves(game, region, q).tolist()
        if game.turn[q] == 1 and not region.winning[q]:
            assert local == []
        else:
            assert local == [e for e in game.edges(q) if best[e]]
