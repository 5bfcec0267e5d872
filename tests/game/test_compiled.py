"""The compiled game's layout: read-only arrays, reverse CSR, names, the switching mask."""

import numpy as np
import pytest
from conftest import DOOR_SPECS

import gisynth
from gisynth.learn.hypothesis import build_hypothesis


@pytest.fixture(scope="module")
def hypothesis():
    return build_hypothesis(gisynth.build_model(gisynth.load_spec(DOOR_SPECS / "opposite.yaml")))


def test_arrays_are_read_only_and_consistent(hypothesis):
    game = hypothesis.game
    for name in ("indptr", "targets", "actions", "switch", "initial", "final"):
        assert not getattr(game, name).flags.writeable, name
    assert not game.components.key.flags.writeable and not game.components.turn.flags.writeable
    assert game.indptr[-1] == game.n_transitions
    rindptr, redges = game.reverse
    for q in range(0, game.n_states, 17):
        into = sorted(int(e) for e in redges[rindptr[q]:rindptr[q + 1]])
        assert into == sorted(np.flatnonzero(game.targets == q).tolist())
    # Turns alternate along every edge.
    assert (game.turn[game.source] != game.turn[game.targets]).all()


def test_switch_mask_is_eq_extendsw(hypothesis):
    """An environment edge of G is on iff sw(q2, sigma) is on for its A2 state and action."""
    game = hypothesis.game
    rng = np.random.default_rng(0)
    sw = rng.random(hypothesis.environment.next.shape) < 0.5
    mask = game.switch_mask(sw)
    for e in range(game.n_transitions):
        q = game.source[e]
        if game.turn[q] == 1:
            assert mask[e]
        else:
            q2 = game.components[q, 1]
            b = game.actions[e] - game.n_agent_actions
            assert mask[e] == sw[q2, b]


def test_describe_and_label():
    game = gisynth.compile_game(gisynth.load_spec(DOOR_SPECS / "opposite.yaml"))
    assert game.describe(0) == {"agent": "1", "environment": "ad", "turn": 1, "task": "1"}
    assert game.label(0) == "(1, ad, 1, 1)"
