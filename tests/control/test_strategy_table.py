"""The covered strategy against a plain reference: a Python BFS over the same moves, on random games."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.control.strategy_table import strategy_table
from gisynth.errors import SolveError
from gisynth.game.build import game_from_edges
from gisynth.game.compiled import AGENT
from gisynth.game.true_game import compile_game
from gisynth.pipeline import builtin_spec_path, load_spec, solve


@st.composite
def games(draw):
    n = draw(st.integers(1, 14))
    turn = draw(st.lists(st.integers(0, 1), min_size=n, max_size=n))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), max_size=40))
    final = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    initial = draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=n, unique=True))
    game = game_from_edges(turn, edges, final, initial)
    mask = np.array(draw(st.lists(st.booleans(), min_size=len(edges), max_size=len(edges))), dtype=bool)
    return game, mask if draw(st.booleans()) else None


def reference_controller(game, region):
    """Python BFS: the agent takes its lowest-numbered rank-lowering move, the environment any.
    Returns the covered states and the move of each covered agent state."""
    enabled = [True] * game.n_transitions if region.edge_mask is None else list(region.edge_mask)
    seen = {int(q) for q in game.initial if region.winning[q]}
    moves = {}
    stack = list(seen)
    while stack:
        q = stack.pop()
        if region.rank[q] == 0:
            continue
        out = [e for e in game.edges(q) if enabled[e]]
        if game.turn[q] == AGENT:
            out = [e for e in out if region.rank[game.targets[e]] == region.rank[q] - 1][:1]
            moves[q] = out[0]
        for e in out:
            t = int(game.targets[e])
            if t not in seen:
                seen.add(t)
                stack.append(t)
    return seen, moves


@settings(max_examples=300, deadline=None)
@given(games())
def test_covered_states_are_the_reference_closure_and_every_step_lowers_the_rank(case):
    game, mask = case
    region = solve(game, mask)
    if not region.winning[game.initial].any():
        with pytest.raises(SolveError, match="no initial state is winning"):
            strategy_table(game, region)
        return
    table = strategy_table(game, region)
    covered, moves = reference_controller(game, region)
    assert set(np.flatnonzero(table.covered).tolist()) == covered
    assert {int(q): int(table.move[q]) for q in table.agent_states} == moves
    assert region.winning[table.covered].all()
    enabled = np.ones(game.n_transitions, dtype=bool) if mask is None else mask
    for q in np.flatnonzero(table.covered & ~table.ends):
        if game.turn[q] == AGENT:
            e = int(table.move[q])
            assert game.source[e] == q and enabled[e]
            successors = [int(game.targets[e])]
        else:
            successors = [int(game.targets[e]) for e in game.edges(int(q)) if enabled[e]]
            assert successors, "an environment state without a move ends the play"
        for t in successors:  # closed, and every step lowers the rank: plays end within the rank
            assert table.covered[t] and region.rank[t] < region.rank[q]


def test_the_door_game_controller_starts_at_the_papers_six_winning_states():
    game = compile_game(load_spec(builtin_spec_path()))
    table = strategy_table(game, solve(game))
    starts = sorted(f"{game.describe(int(q))['agent']},{game.describe(int(q))['environment']}" for q in table.starts)
    assert starts == ["1,ad", "1,ce", "2,ad", "2,bf", "4,bf", "4,ce"]
    assert table.covered.sum() < game.n_states
