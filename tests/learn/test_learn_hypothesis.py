"""A2^(0) and G^(0) for the door game, and the conditions learning needs."""

import numpy as np
import pytest
from conftest import DOOR_SPECS

import gisynth
from gisynth.errors import LearnError
from gisynth.learn.hypothesis import build_hypothesis


@pytest.fixture(scope="module")
def opposite_model():
    return gisynth.build_model(gisynth.load_spec(DOOR_SPECS / "opposite.yaml"))


def test_sl2_hypothesis_states_are_the_door_pairs(opposite_model):
    h = build_hypothesis(opposite_model)
    assert h.k == 2
    assert set(h.environment.states) == {"ad", "ae", "af", "bf", "ce", "ef"}
    # D_2 has every move between pairs; only 18 of the 36 are real (plus the 6 epsilons).
    assert (h.environment.next >= 0).sum() == 6 * 7
    assert h.truth.sum() == 18 + 6
    assert [h.environment.states[u] for u in h.stands_for] == [opposite_model.environment.states[q] for q in h.stands_for]


def test_static_hypothesis_switches_on_only_epsilon(opposite_model):
    h = build_hypothesis(opposite_model)
    sw = h.static_switching()
    assert sw[:, h.silent].all() and sw.sum() == h.environment.n_states
    assert h.full_switching().sum() == 6 * 7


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
    with pytest.raises(LearnError, match="k >= 2"):
        build_hypothesis(model, k=1)


def test_actions_must_enter_one_state(two_rooms_text):
    text = two_rooms_text + "adversary: {class: sl, k: 2}\n"
    model = gisynth.build_model(gisynth.loads_spec(text, "t.yaml"))
    with pytest.raises(LearnError, match=r"environment action 'flip' enters different states \(x, y\)"):
        build_hypothesis(model)
