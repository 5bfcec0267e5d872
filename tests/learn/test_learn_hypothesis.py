"""A2^(0) and G^(0) for the door game, and the conditions learning needs."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from conftest import DOOR_SPECS

import gisynth
from gisynth.families import to_spec
from gisynth.errors import LearnError
from gisynth.learn.experiment import prepare
from gisynth.learn.hypothesis import build_hypothesis
from gisynth.solve.objective import solve_objective


@pytest.fixture(scope="module")
def opposite_model():
    return gisynth.build_model(gisynth.load_spec(DOOR_SPECS / "opposite.yaml"))


def test_sl2_hypothesis_states_are_the_door_pairs(opposite_model):
    h = build_hypothesis(opposite_model)
    assert h.k == 2
    assert set(h.environment.states) == {"ad", "ae", "af", "bf", "ce", "ef"}
    # The agent knows where each action leads: the 18 real moves between pairs (plus the 6
    # epsilons) of D_2's 36, and the true adversary (no rule) can take all of them.
    assert (h.environment.next >= 0).sum() == 18 + 6
    assert h.truth.sum() == 18 + 6
    assert [h.environment.states[u] for u in h.stands_for] == [opposite_model.environment.states[q] for q in h.stands_for]


def test_static_hypothesis_switches_on_only_epsilon(opposite_model):
    h = build_hypothesis(opposite_model)
    sw = h.static_switching()
    assert sw[:, h.silent].all() and sw.sum() == h.environment.n_states
    assert h.full_switching().sum() == 18 + 6


def test_with_the_true_switching_the_hypothesis_game_wins_where_the_truth_does(opposite_model):
    h = build_hypothesis(opposite_model)
    true_game = gisynth.compile_game(opposite_model)
    truth = gisynth.solve_game(true_game)
    hyp = gisynth.solve_game(h.game, h.game.switch_mask(h.truth))

    def won(game, region):
        return {(game.agent_states[a], game.environment_states[e]) for q in game.initial
                for a, e, _, _ in [game.components[q]] if region.winning[q]}

    assert won(h.game, hyp) == won(true_game, truth)
    static = gisynth.solve_game(h.game, h.game.switch_mask(h.static_switching()))
    assert static.winning[h.game.initial].sum() > 6  # the naive agent is over-confident


def test_precompiled_game_is_not_rebuilt_by_masks(opposite_model):
    h = build_hypothesis(opposite_model)
    before = h.game.targets.copy()
    h.game.switch_mask(h.full_switching())
    assert np.array_equal(before, h.game.targets) and not h.game.targets.flags.writeable


def test_learning_needs_an_adversary_class(two_rooms_text):
    model = gisynth.build_model(gisynth.loads_spec(two_rooms_text, "t.yaml"))
    with pytest.raises(LearnError, match="no 'adversary' section"):
        build_hypothesis(model)
    assert build_hypothesis(model, language_class="sl", k=1).k == 1


def test_an_action_entering_different_states_is_learned_per_history(two_rooms_text):
    # 'flip' enters x or y: no Myhill graph, so a D_k state alone cannot say where the
    # environment is; the pair (physical state, history) can.
    text = two_rooms_text + "adversary: {class: sl, k: 2}\n"
    model = gisynth.build_model(gisynth.loads_spec(text, "t.yaml"))
    h = build_hypothesis(model)
    env, hyp = model.environment, h.environment
    assert {env.states[q] for q in h.stands_for} == set(env.states)
    for u, b in zip(*np.nonzero(hyp.next >= 0)):  # the projection follows every move
        assert h.stands_for[hyp.next[u, b]] == env.next[h.stands_for[u], b]
    assert (hyp.next >= 0).sum() == sum((env.next[q] >= 0).sum() for q in h.stands_for)


LEARNING = DOOR_SPECS.parent / "learning"


@pytest.mark.parametrize("path", [*sorted(LEARNING.glob("*.yaml")), *sorted(DOOR_SPECS.glob("*.yaml"))],
                         ids=lambda p: p.stem)
def test_knowing_the_truth_the_hypothesis_wins_exactly_where_the_true_game_does(path):
    # G^(0) (interaction through the projection) masked by the true moves against the true
    # game compiled on its own: same verdict from every initial state.
    setup = prepare(gisynth.load_spec(path))
    h, true = setup.hypothesis, setup.true_game
    if setup.true_outcome is None:
        hyp_region = gisynth.solve_game(h.game, h.game.switch_mask(h.truth))
    else:  # the task's own objective (safety, Büchi, ...)
        hyp_region = solve_objective(h.game, setup.true_outcome.acceptance, h.game.switch_mask(h.truth))
    start_of = {tuple(int(x) for x in h.game.components[p]): int(p) for p in h.game.initial}
    for q in true.initial:
        q1, q2, c, qs = (int(x) for x in true.components[q])
        p = start_of[(q1, int(h.start[q2]), c, qs)]
        assert hyp_region.winning[p] == setup.true_region.winning[q]


@st.composite
def random_adversaries(draw):
    """A small agent walking a line, an environment of random moves that block agent states,
    and a random forbidden rule of a random class, as spec data."""
    n, m = draw(st.integers(2, 4)), draw(st.integers(1, 3))
    states, actions = [f"s{i}" for i in range(n)], [f"e{j}" for j in range(m)]
    moves = draw(st.lists(st.tuples(st.sampled_from(states), st.sampled_from(actions), st.sampled_from(states)),
                          min_size=1, max_size=10, unique_by=lambda t: t[:2]))
    actions = sorted({b for _, b, _ in moves})  # an action is one the environment takes
    language_class = draw(st.sampled_from(["sl", "sp", "tsl"]))
    k = draw(st.integers(1, 3))
    tier = draw(st.lists(st.sampled_from(actions), min_size=1, unique=True)) if language_class == "tsl" else None
    symbols = tier or actions
    forbidden = draw(st.lists(st.lists(st.sampled_from(symbols), min_size=1, max_size=k), max_size=3))
    adversary = {"class": language_class, "k": k, "forbidden": forbidden}
    if tier:
        adversary["tier"] = tier
    return {
        "agent": {"states": ["1", "2", "3"], "initial": ["1"],
                  "transitions": [{"from": a, "action": f"go{b}", "to": b, "uses": [b]}
                                  for a, b in (("1", "2"), ("2", "3"), ("2", "1"), ("3", "2"))]},
        "environment": {"states": states, "initial": "all", "transitions": [list(t) for t in moves],
                        "blocks": {s: [draw(st.sampled_from(["1", "2", "3"]))] for s in states},
                        "silent": draw(st.sampled_from(["epsilon", None]))},
        "task": {"reach": ["3"]},
        "adversary": adversary,
    }


@settings(max_examples=40, deadline=None)
@given(random_adversaries())
def test_on_random_rules_the_hypothesis_with_the_true_moves_agrees_with_the_true_game(data):
    setup = prepare(to_spec(data))
    h, true = setup.hypothesis, setup.true_game
    hyp_region = gisynth.solve_game(h.game, h.game.switch_mask(h.truth))
    start_of = {tuple(int(x) for x in h.game.components[p]): int(p) for p in h.game.initial}
    for q in true.initial:
        q1, q2, c, qs = (int(x) for x in true.components[q])
        assert hyp_region.winning[start_of[(q1, int(h.start[q2]), c, qs)]] == setup.true_region.winning[q]
