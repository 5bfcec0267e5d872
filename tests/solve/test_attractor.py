"""The fast attractor (numba kernel and numpy fallback) against the plain references."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from objective_reference import with_lost

from gisynth.automata.model import build_model
from gisynth.families import grid_spec, random_game, to_spec
from gisynth.game.build import game_from_edges
from gisynth.game.compiled import AGENT, Game
from gisynth.game.kernels import group_by, numba_available, predecessor_lists
from gisynth.game.true_game import compile_game
from gisynth.solve.attractor import DEAD_END_RULES, attractor
from gisynth.solve.dead_ends import stuck_environment
from gisynth.solve.reference import counter_attractor, fixed_point_attractor
from gisynth.game.packed import PackedStates

BACKENDS = ["numpy", pytest.param("numba", marks=pytest.mark.skipif(not numba_available(), reason="no numba"))]


@st.composite
def games(draw: st.DrawFn, max_states: int = 12) -> Game:
    """Small turn-based games: any owners, any edges (self-loops, repeats, dead ends), any F."""
    n = draw(st.integers(1, max_states))
    turn = draw(st.lists(st.integers(0, 1), min_size=n, max_size=n))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), max_size=4 * n))
    final = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    game = game_from_edges(turn, edges, final)
    if draw(st.booleans()):  # states lost whatever follows, as after entering an avoided state
        game = with_lost(game, draw(st.lists(st.integers(0, n - 1), max_size=2)))
    return game


@st.composite
def masked_games(draw: st.DrawFn) -> tuple[Game, np.ndarray]:
    game = draw(games())
    mask = draw(st.lists(st.booleans(), min_size=game.n_transitions, max_size=game.n_transitions))
    return game, np.array(mask, dtype=bool)


def two_step_chain() -> Game:
    """0 (agent) -> 1 (environment) -> 2 (agent, final): ranks 2, 1, 0."""
    return game_from_edges([1, 0, 1], [(0, 1), (1, 2), (2, 2)], [False, False, True])


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("dead_ends", DEAD_END_RULES)
@settings(max_examples=60, deadline=None)
@given(case=masked_games(), use_mask=st.booleans())
def test_agrees_with_references(backend: str, dead_ends: str, case: tuple[Game, np.ndarray], use_mask: bool) -> None:
    game, mask = case
    edge_mask = mask if use_mask else None
    fast = attractor(game, edge_mask=edge_mask, backend=backend, dead_ends=dead_ends)
    plain = fixed_point_attractor(game, edge_mask=edge_mask, dead_ends=dead_ends)
    assert fast.rank.tolist() == plain.rank.tolist()
    assert fast.winning.tolist() == plain.winning.tolist()
    assert counter_attractor(game, edge_mask=edge_mask, dead_ends=dead_ends).rank.tolist() == plain.rank.tolist()
    assert (fast.edge_mask is None) == (edge_mask is None)
    assert fast.dead_ends == plain.dead_ends == dead_ends


@settings(max_examples=60, deadline=None)
@given(case=masked_games())
def test_the_rules_differ_only_by_stuck_environments(case: tuple[Game, np.ndarray]) -> None:
    # agent-loses is the paper's attractor with the stuck environment states made agent dead ends:
    # Attr shrinks, and is exactly what the agent wins without relying on a stuck environment.
    game, mask = case
    wins = attractor(game, edge_mask=mask, dead_ends="agent-wins")
    loses = attractor(game, edge_mask=mask, dead_ends="agent-loses")
    assert not (loses.winning & ~wins.winning).any()
    stuck = stuck_environment(game, mask)  # outside F, and not where the play is lost already
    assert wins.winning[stuck].all() and not loses.winning[stuck].any()
    if game.lost is not None:
        assert not (wins.winning | loses.winning)[game.lost].any()
    if not stuck.any():
        assert wins.rank.tolist() == loses.rank.tolist()


@settings(max_examples=60, deadline=None)
@given(game=games(), target=st.data())
def test_explicit_target(game: Game, target: st.DataObject) -> None:
    goal = np.array(target.draw(st.lists(st.booleans(), min_size=game.n_states, max_size=game.n_states)), dtype=bool)
    if game.lost is not None:  # a target is never a lost state (an avoided state's violated is never accepting)
        goal &= ~game.lost
    expected = fixed_point_attractor(game, target=goal).rank.tolist()
    assert attractor(game, target=goal, backend="numpy").rank.tolist() == expected
    if numba_available():
        assert attractor(game, target=goal, backend="numba").rank.tolist() == expected


@pytest.mark.parametrize("backend", BACKENDS)
@settings(max_examples=80, deadline=None)
@given(case=masked_games())
def test_lemma_vprop_and_trap(backend: str, case: tuple[Game, np.ndarray]) -> None:
    # Lemma (Vprop): from V_{i+1} the agent has a move to V_i and every environment move lands
    # in W_i with one of rank exactly i; the complement of Attr(F) is a trap for the agent.
    game, mask = case
    region = attractor(game, edge_mask=mask, backend=backend)
    rank, win = region.rank, region.winning
    for q in range(game.n_states):
        succ = [int(game.targets[e]) for e in game.edges(q) if mask[e]]
        agent = game.turn[q] == AGENT
        if rank[q] > 0:
            if agent:
                assert min(rank[t] for t in succ if win[t]) == rank[q] - 1
            elif succ:
                assert all(win[t] for t in succ) and max(rank[t] for t in succ) == rank[q] - 1
            else:
                assert rank[q] == 1
        elif not win[q]:  # a stuck environment loses only where the play is lost already
            lost = game.lost is not None and game.lost[q]
            assert not any(win[t] for t in succ) if agent else any(not win[t] for t in succ) or (lost and not succ)


@pytest.mark.parametrize("backend", BACKENDS)
def test_dead_ends(backend: str) -> None:
    # State 1 (environment) and 2 (agent) have no move; only the stuck environment state wins.
    game = game_from_edges([1, 0, 1, 1], [(0, 1), (3, 2)], [False, False, False, False])
    region = attractor(game, backend=backend)
    assert region.rank.tolist() == [2, 1, -1, -1]
    assert region.layers()[1].tolist() == [1] and region.max_rank == 2
    # Under agent-loses the stuck environment is lost too, and so is the agent state before it.
    assert attractor(game, backend=backend, dead_ends="agent-loses").rank.tolist() == [-1, -1, -1, -1]


def test_unknown_dead_end_rule_is_refused() -> None:
    with pytest.raises(ValueError, match="dead_ends must be one of agent-wins, agent-loses"):
        attractor(two_step_chain(), dead_ends="draw")


@pytest.mark.parametrize("backend", BACKENDS)
def test_masking_an_edge_off(backend: str) -> None:
    game = two_step_chain()
    assert attractor(game, backend=backend).rank.tolist() == [2, 1, 0]
    # Without its only move the environment state is stuck: rank 1, and the agent still wins.
    assert attractor(game, edge_mask=[True, False, True], backend=backend).rank.tolist() == [2, 1, 0]
    assert attractor(game, edge_mask=[False, True, True], backend=backend).rank.tolist() == [-1, 1, 0]


@pytest.mark.skipif(not numba_available(), reason="no numba")
@pytest.mark.parametrize("seed", range(3))
def test_backends_agree_on_larger_random_games(seed: int) -> None:
    game = random_game(20_000, mean_degree=1.5 + seed, final_fraction=0.01, seed=seed)
    mask = np.random.default_rng(seed).random(game.n_transitions) < 0.8
    for edge_mask in (None, mask):
        a = attractor(game, edge_mask=edge_mask, backend="numba")
        b = attractor(game, edge_mask=edge_mask, backend="numpy")
        assert np.array_equal(a.rank, b.rank)
    assert np.array_equal(a.rank, counter_attractor(game, edge_mask=mask).rank)


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("length", [1, 63, 64, 65, 300])
def test_long_chains_keep_every_rank(backend: str, length: int) -> None:
    """More ranks than the kernel's first table of where each rank begins (64), with an
    environment state stuck at rank 1 beside the chain, masked and not."""
    n = length + 1  # states 0..length: i -> i + 1, the last final; then one stuck environment state
    turn = [i % 2 for i in range(n)] + [0]
    edges = [(i, i + 1) for i in range(length)] + [(length, length)]
    game = game_from_edges(turn, edges, [False] * length + [True, False])
    expected = counter_attractor(game).rank.tolist()
    assert expected[0] == length and expected[-1] == 1
    assert attractor(game, backend=backend).rank.tolist() == expected
    assert attractor(game, np.ones(game.n_states, bool) & game.final, np.ones(game.n_transitions, bool),
                     backend=backend).rank.tolist() == expected


@pytest.mark.parametrize("backend", BACKENDS)
def test_keep_reverse_false_frees_the_reverse_structures_and_changes_nothing(backend: str) -> None:
    game = random_game(3_000, mean_degree=2.0, final_fraction=0.02, seed=5)
    kept = attractor(game, backend=backend)
    assert "predecessors" in vars(game) or "reverse" in vars(game)
    freed = attractor(game, backend=backend, keep_reverse=False)
    assert not {"predecessors", "reverse", "source"} & set(vars(game))
    assert np.array_equal(kept.rank, freed.rank)


def test_result_arrays_are_read_only_and_tight() -> None:
    region = attractor(two_step_chain(), edge_mask=[True, True, True])
    assert region.rank.dtype == np.int32 and not region.rank.flags.writeable
    assert not region.winning.flags.writeable and not region.edge_mask.flags.writeable


@pytest.mark.skipif(not numba_available(), reason="no numba")
@settings(max_examples=50, deadline=None)
@given(keys=st.lists(st.integers(0, 9), max_size=40))
def test_group_by_kernels_agree(keys: list[int]) -> None:
    array = np.array(keys, dtype=np.int32)
    a = group_by(array, 10, kernel="numba")
    b = group_by(array, 10, kernel="numpy")
    assert a[0].tolist() == b[0].tolist() and a[1].tolist() == b[1].tolist()
    assert a[1].dtype == np.int32


@pytest.mark.parametrize("backend", BACKENDS)
@settings(max_examples=80, deadline=None)
@given(game=games())
def test_predecessor_lists_are_the_sources_of_the_reverse_edges(backend: str, game: Game) -> None:
    # Plain definition: for each state t, the source of every edge into t, in edge-id order, a
    # source repeated once per parallel edge; states without in-edges get empty rows.
    rindptr, preds = predecessor_lists(game.indptr, game.targets, kernel=backend)
    for t in range(game.n_states):
        expected = [int(game.source[e]) for e in range(game.n_transitions) if game.targets[e] == t]
        assert preds[rindptr[t]:rindptr[t + 1]].tolist() == expected
    assert rindptr[-1] == game.n_transitions
    assert rindptr.dtype == preds.dtype == np.int32
    rows, edges = game.reverse  # the same rows as the reverse CSR of edge ids
    assert rows.tolist() == rindptr.tolist() and game.source[edges].tolist() == preds.tolist()


def test_parallel_edges_count_once_each_for_the_environment() -> None:
    # Environment state 0 has two moves to 1 (in F) and one to 2 (a trap): it must not join
    # after the two reverse edges from 1; agent state 3 with two moves into F joins at rank 1.
    game = game_from_edges([0, 1, 1, 1], [(0, 1), (0, 1), (0, 2), (1, 1), (2, 2), (3, 1), (3, 1)],
                           [False, True, False, False])
    for backend in ("numpy", "numba") if numba_available() else ("numpy",):
        assert attractor(game, backend=backend).rank.tolist() == [-1, 0, -1, 1]
        masked = attractor(game, edge_mask=[True, True, False, True, True, True, True], backend=backend)
        assert masked.rank.tolist() == [1, 0, -1, 1]


def test_backend_choice(monkeypatch: pytest.MonkeyPatch) -> None:
    from gisynth.game.kernels import backend

    monkeypatch.setenv("GISYNTH_BACKEND", "numpy")
    assert backend(None, 10**9) == "numpy"
    monkeypatch.setenv("GISYNTH_BACKEND", "fortran")
    with pytest.raises(ValueError, match="unknown backend 'fortran'"):
        backend(None, 10)
    monkeypatch.delenv("GISYNTH_BACKEND")
    assert backend(None, 10**9) == ("numba" if numba_available() else "numpy")
    assert backend("numpy", 10**9) == "numpy"


@pytest.mark.parametrize("backend", BACKENDS)
def test_narrow_arrays_give_the_ranks_of_wide_ones(backend: str) -> None:
    # grid_spec(12) has 144 agent states: int16 components, int8 actions, int32 indptr.
    game = compile_game(build_model(to_spec(grid_spec(12))))
    assert (game.components.dtype, game.actions.dtype, game.indptr.dtype) == (np.int16, np.int8, np.int32)
    wide = replace(game, components=PackedStates.of(game.components.astype(np.int32)), actions=game.actions.astype(np.int32),
                   indptr=game.indptr.astype(np.int64))
    mask = np.random.default_rng(0).random(game.n_transitions) < 0.9
    for edge_mask in (None, mask):
        narrow = attractor(game, edge_mask=edge_mask, backend=backend)
        assert np.array_equal(narrow.rank, attractor(wide, edge_mask=edge_mask, backend=backend).rank)
        assert np.array_equal(narrow.rank, counter_attractor(wide, edge_mask=edge_mask).rank)
