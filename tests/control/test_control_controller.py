"""The online controller against its reference, the learning agent of ``learn.session``: driven
by a client that plays the session's adversary, it plays the session's games and learns its model."""

from __future__ import annotations

import json
from functools import cache

import numpy as np
import pytest
from conftest import ROOT
from hypothesis import given, settings
from hypothesis import strategies as st

import gisynth
from gisynth.control.controller import ControlError, Controller, Play
from gisynth.control.protocol import respond
from gisynth.control.session_client import play_session
from gisynth.families import parametric_grid_spec, to_yaml
from gisynth.learn.experiment import prepare
from gisynth.learn.model_file import save_model
from gisynth.learn.outcomes import TIMEOUT, WIN
from gisynth.learn.session import Session
from gisynth.pipeline import builtin_spec_path

SPECS = (builtin_spec_path(), ROOT / "specs" / "door_robot" / "adjacent.yaml",
         *sorted((ROOT / "specs" / "learning").glob("*.yaml")))


@cache
def setup_of(path):
    return prepare(gisynth.load_spec(path))


def in_process(controller: Controller):
    play = Play()

    def send(request):
        return json.loads(respond(controller, play, json.dumps(request).encode(), 65536))

    return send


@settings(max_examples=25, deadline=None)
@given(spec=st.sampled_from(SPECS), seed=st.integers(0, 10_000), games=st.integers(1, 25),
       adversary=st.sampled_from(["optimal", "random"]), max_turns=st.integers(2, 60))
def test_the_controller_plays_the_sessions_games(spec, seed, games, adversary, max_turns):
    assert_same_games(spec, seed, games, adversary, max_turns)


@pytest.mark.parametrize("spec", sorted((ROOT / "specs" / "learning").glob("keeper_*.yaml")), ids=lambda p: p.stem)
def test_the_controller_plays_the_sessions_games_for_every_objective(spec):
    assert_same_games(spec, seed=3, games=40, adversary="optimal", max_turns=60)


def assert_same_games(spec, seed, games, adversary, max_turns):
    setup = setup_of(spec)
    controller = Controller(setup.spec, seed)
    got = play_session(in_process(controller), setup, seed, games, adversary, max_turns)
    session = Session(setup.true_game, setup.true_region, setup.hypothesis, "learning", adversary, seed, max_turns,
                      true_outcome=setup.true_outcome, tier_games=setup.tier_games)
    report = session.run(games)
    expected = list(report.outcomes)
    if setup.true_outcome is not None:  # learn judges a cut game by the agent's strategy, which the client
        expected = [TIMEOUT if o == WIN else o for o in expected]  # does not see: it stays a timeout there
    assert [g[0] for g in got] == expected
    assert [g[1] for g in got] == list(report.game_turns)
    if setup.true_outcome is None:
        assert sum(g[2] for g in got) == report.wins
    assert np.array_equal(controller.planner.switching, session.learned)


def test_with_the_tier_learned_the_controller_follows_the_session_through_each_new_tier():
    """tier_learned.yaml's keeper: the tier shrinks from every door to {close_a, close_b} within
    40 games, and the controller, rebuilding its game as the session does, plays the same games."""
    spec = ROOT / "specs" / "learning" / "tier_learned.yaml"
    assert_same_games(spec, seed=0, games=40, adversary="random", max_turns=60)
    controller = Controller(setup_of(spec).spec, 0)
    play_session(in_process(controller), setup_of(spec), 0, 40, "random")
    assert controller.hypothesis.acceptor.tier == {"close_a", "close_b"}


def test_a_play_waiting_while_the_tier_changes_is_followed_into_the_new_game():
    spec = ROOT / "specs" / "learning" / "tier_learned.yaml"
    controller = Controller(setup_of(spec).spec, 0)
    waiting = Play()
    before = controller.start(waiting, "1", "c")["state"]
    play_session(in_process(controller), setup_of(spec), 0, 40, "random")  # another play: the tier shrinks
    assert controller.hypothesis.acceptor.tier == {"close_a", "close_b"}
    assert controller.describe(waiting.state) == before  # the same start, in the new tier's game
    assert "move" in controller.move(waiting)


def test_with_the_tier_learned_a_model_file_is_refused(tmp_path):
    with pytest.raises(gisynth.errors.LearnError, match="--model needs the tier"):
        Controller(setup_of(ROOT / "specs" / "learning" / "tier_learned.yaml").spec, 0, tmp_path / "m.json")


def test_an_adversary_with_no_reply_ends_the_game_as_the_session_does(monkeypatch):
    """Where the adversary's policy allows no move (its replies all switched off here), the client
    ends the game as ``environment-stuck``, as ``learn``'s session does."""
    def no_replies(game, region, outcome):
        return np.zeros(game.n_transitions, dtype=bool)

    monkeypatch.setattr("gisynth.learn.session.optimal_replies", no_replies)
    setup = setup_of(builtin_spec_path())
    got = play_session(in_process(Controller(setup.spec, 2)), setup, 2, 5)
    report = Session(setup.true_game, setup.true_region, setup.hypothesis, "learning", "optimal", 2).run(5)
    assert [g[0] for g in got] == list(report.outcomes) and "environment-stuck" in report.outcomes


@pytest.fixture
def door():
    return Controller(gisynth.load_spec(builtin_spec_path()))


def test_a_move_the_hypothesis_did_not_allow_is_learned_and_named(door):
    play = Play()
    door.start(play, "1", "ad")
    door.move(play)
    reply = door.observe(play, action="ae")
    assert reply["switched_on"] == [["ad", "ae"]]
    assert ["ad", "ae"] in door.switched_on()


def test_the_environment_can_be_reported_by_the_state_it_reached(door):
    play = Play()
    door.start(play, "1", "ad")
    door.move(play)
    assert door.observe(play, state="ae")["action"] == "ae"


def test_an_impossible_move_is_refused_and_the_play_is_unchanged(door):
    play = Play()
    door.start(play, "1", "ad")
    door.move(play)
    before = play.state
    with pytest.raises(ControlError, match="no action bf from ad"):
        door.observe(play, action="bf")
    with pytest.raises(ControlError, match="unknown environment action 'zz'"):
        door.observe(play, action="zz")
    with pytest.raises(ControlError, match="cannot reach bf from ad"):
        door.observe(play, state="bf")
    assert play.state == before


def test_a_move_the_interaction_blocks_is_refused():
    controller = Controller(gisynth.load_spec(ROOT / "tests" / "data" / "control" / "blocked_door.yaml"))
    play = Play()
    controller.start(play, "1", "ad")
    assert controller.move(play)["move"] == "4"
    with pytest.raises(ControlError, match=r"ae is blocked at \(agent 4, environment ad\)"):
        controller.observe(play, action="ae")
    assert controller.observe(play, action="af")["state"]["environment"] == "af"


def test_turns_and_games_are_checked(door):
    play = Play()
    with pytest.raises(ControlError, match="no game is running"):
        door.move(play)
    door.start(play, "1", "ad")
    with pytest.raises(ControlError, match="the agent's turn"):
        door.observe(play, action="ae")
    door.move(play)
    with pytest.raises(ControlError, match="the environment's turn"):
        door.move(play)


def test_a_start_must_be_an_initial_state(door):
    with pytest.raises(ControlError, match=r"unknown agent state '9' \(known: 1, 2, 3, 4\)"):
        door.start(Play(), "9", "ad")
    with pytest.raises(ControlError, match="no environment state has the values x=1"):
        door.start(Play(), "1", {"x": 1})


def test_the_agent_resigns_outside_its_hypothesised_region(tmp_path):
    # With every move switched on, the agent assumes the worst: some starts are lost.
    spec = gisynth.load_spec(builtin_spec_path())
    hypothesis = prepare(spec).hypothesis
    save_model(tmp_path / "full.json", hypothesis, hypothesis.full_switching(), spec.name)
    door = Controller(spec, model_path=tmp_path / "full.json")
    resigned = []
    for agent in "1234":
        for environment in door.physical.states:
            play = Play()
            door.start(play, agent, environment)
            if not door.planner.wins(play.state):
                reply = door.move(play)
                resigned.append((reply["resign"], reply["over"], reply["outcome"]))
    assert resigned and set(resigned) == {(True, True, "resigned")}


def test_a_parametric_game_is_played_by_variable_values(tmp_path):
    data = parametric_grid_spec(3)
    data["adversary"] = {"class": "sl", "k": 2}
    path = tmp_path / "grid.yaml"
    path.write_text(to_yaml(data), encoding="utf-8")
    controller = Controller(gisynth.load_spec(path))
    play = Play()
    started = controller.start(play, {"c": 0, "r": 0}, {"i": 2, "j": 2})
    assert started["state"]["agent"] == "r=0,c=0" and started["state"]["environment"] == "i=2,j=2"
    moved = controller.move(play)
    assert moved["state"]["agent"] in ("r=0,c=1", "r=1,c=0")
    assert controller.observe(play, state={"i": 1, "j": 2})["action"] == "o1N"
    with pytest.raises(ControlError, match="no environment state has the values i=7,j=2"):
        controller.start(Play(), {"r": 0, "c": 0}, {"i": 7, "j": 2})


def test_a_state_two_actions_reach_is_ambiguous():
    controller = Controller(gisynth.load_spec(ROOT / "tests" / "data" / "control" / "two_ways.yaml"))
    play = Play()
    controller.start(play, "1", "x")
    assert controller.move(play)["move"] == "go"
    with pytest.raises(ControlError, match="several actions reach y from x: flip, slide; report the action"):
        controller.observe(play, state="y")
    assert controller.observe(play, action="slide")["switched_on"][0][1] == "slide"
