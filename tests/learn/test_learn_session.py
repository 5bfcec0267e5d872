"""The repeated-game protocol's rules, observed move by move."""

import json

import numpy as np
import pytest
from conftest import DOOR_SPECS

import gisynth
from gisynth.learn.experiment import Experiment, prepare
from gisynth.learn.model_file import load_model, save_model
from gisynth.learn.outcomes import Move, Resignation
from gisynth.learn.session import Session
from gisynth.solve.attractor import attractor
from gisynth.solve.strategy import optimal_strategy


@pytest.fixture(scope="module")
def setup():
    return prepare(gisynth.load_spec(DOOR_SPECS / "opposite.yaml"))


def traced(setup, agent, games=60, seed=3, **kwargs):
    events = []
    session = Session(setup.true_game, setup.true_region, setup.hypothesis, agent, seed=seed,
                      on_move=events.append, **kwargs)
    report = session.run(games)
    return session, report, events


@pytest.mark.parametrize("agent", ["learning", "no-learning"])
def test_agent_moves_from_its_attractor_by_ws1_star_and_resigns_exactly_outside(setup, agent):
    h = setup.hypothesis
    sw = h.static_switching()
    _, report, events = traced(setup, agent)
    resignations = 0
    for event in events:
        region = attractor(h.game, edge_mask=h.game.switch_mask(sw))
        if isinstance(event, Resignation):
            assert not region.winning[event.plan_state]
            resignations += 1
            continue
        if event.player == 1:
            assert region.winning[event.plan_state]
            star = optimal_strategy(h.game, region)
            moves = [e for e in h.game.edges(event.plan_state) if h.game.actions[e] == event.action]
            assert star[moves[0]]
        elif event.switched_on is not None:
            sw[event.switched_on] = True
    assert resignations == report.resigned
    if agent == "no-learning":
        assert not any(isinstance(e, Move) and e.switched_on for e in events)


def test_learner_only_switches_on_moves_the_adversary_really_took(setup):
    h = setup.hypothesis
    _, report, events = traced(setup, "learning", games=300)
    switched = [e for e in events if isinstance(e, Move) and e.switched_on is not None]
    assert switched
    for event in switched:
        u, b = event.switched_on
        assert event.player == 2
        assert int(h.game.components[event.plan_state, 1]) == u
        assert event.action == h.game.n_agent_actions + b
        assert h.truth[u, b]
    assert len(switched) == len({e.switched_on for e in switched})  # each pair once
    assert report.identified_at_turn is not None and report.curve[-1][1] == 1.0


def test_full_knowledge_never_loses_a_game_that_starts_in_the_true_attractor(setup):
    report = Session(setup.true_game, setup.true_region, setup.hypothesis, "full-knowledge", seed=1).run(300)
    assert report.winning_starts > 0
    assert report.wins == report.wins_from_winning_starts == report.winning_starts
    assert report.timeouts == 0


def test_learning_catches_up_with_full_knowledge(setup):
    learning = Session(setup.true_game, setup.true_region, setup.hypothesis, "learning", seed=4).run(300)
    full = Session(setup.true_game, setup.true_region, setup.hypothesis, "full-knowledge", seed=4).run(300)
    static = Session(setup.true_game, setup.true_region, setup.hypothesis, "no-learning", seed=4).run(300)
    assert learning.winning_starts == full.winning_starts  # the same starts, from the same seed
    assert learning.wins >= 0.9 * full.wins
    assert static.wins < 0.5 * full.wins


def test_same_seed_same_report_different_seed_different_report(setup):
    def run(seed):
        return Experiment(setup, seed=seed).run(50).agents
    assert run(7) == run(7)
    assert run(7) != run(8)


def test_resumed_session_starts_from_exactly_the_saved_hypothesis(setup, tmp_path):
    first = Session(setup.true_game, setup.true_region, setup.hypothesis, "learning", seed=2)
    first.run(10)  # stopped early, as an interrupted session would be
    path = tmp_path / "model.json"
    save_model(path, setup.hypothesis, first.learned, "door")
    loaded = load_model(path, setup.hypothesis)
    assert np.array_equal(loaded, first.learned)
    resumed = Session(setup.true_game, setup.true_region, setup.hypothesis, "learning", seed=5, switching=loaded)
    assert np.array_equal(resumed.learned, first.learned)
    resumed.run(20)
    assert (resumed.learned >= first.learned).all()  # nothing learned is lost


def test_bad_model_files_are_refused(setup, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"version": 1, "k": 3, "alphabet": []}))
    with pytest.raises(gisynth.LearnError, match="model is for class sl, k=3 over"):
        load_model(bad, setup.hypothesis)
    bad.write_text("{not json")
    with pytest.raises(gisynth.LearnError, match="not valid JSON"):
        load_model(bad, setup.hypothesis)
    with pytest.raises(gisynth.LearnError, match="none.json: no such file"):
        load_model(tmp_path / "none.json", setup.hypothesis)


@pytest.mark.parametrize("adversary", ["random", "static"])
def test_other_adversaries(setup, adversary):
    report = Session(setup.true_game, setup.true_region, setup.hypothesis, "learning", adversary, seed=0).run(100)
    assert report.games == 100
    if adversary == "static":
        assert report.curve[-1][1] == 0.0  # epsilon only: nothing to learn


def test_incremental_re_solves_change_nothing_but_the_cost(setup):
    def run(incremental):
        session = Session(setup.true_game, setup.true_region, setup.hypothesis, "learning", seed=6,
                          incremental=incremental)
        return session.run(300)

    fast, full = run(True), run(False)
    assert fast == full
    assert fast.solves == 19  # the first solve and one per update of the 18 transitions


STUCK_ENVIRONMENT = """
agent:
  states: [1, 2, 3, 4]
  initial: [1]
  transitions: [[1, go, 2], [2, go, 3], [3, go, 4]]
environment:
  states: [x, y]
  initial: [x]
  transitions: [[x, a, y]]
  silent: null
task:
  reach: [4]
adversary: {class: sl, k: 1}
"""


@pytest.mark.parametrize("agent", ["learning", "no-learning", "full-knowledge"])
def test_a_play_ending_where_the_environment_cannot_move_says_so(agent):
    setup = prepare(gisynth.loads_spec(STUCK_ENVIRONMENT, "stuck.yaml"))
    report = Session(setup.true_game, setup.true_region, setup.hypothesis, agent, "random").run(4)
    # A dead end of the environment is won, as the solved true game says (Attr(F) holds it).
    assert report.outcomes == ("environment-stuck",) * 4 and report.environment_stuck == 4
    assert report.wins == 4 and report.games == 4


def test_the_blind_no_learning_agent_is_trapped_at_a_closed_door_as_in_the_paper(setup):
    # Sec. VI-B: "For the case of no learning, the robot eventually ... gets trapped": 0 of 300.
    blind = Session(setup.true_game, setup.true_region, setup.hypothesis, "no-learning", no_learning="blind").run(300)
    replan = Session(setup.true_game, setup.true_region, setup.hypothesis, "no-learning").run(300)
    assert (blind.wins, blind.blocked) == (0, 300)
    assert replan.wins == 18 and replan.blocked == 0
