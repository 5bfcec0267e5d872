"""``--adversary counter`` plays the counter-strategy where the environment wins, the optimal
adversary's replies elsewhere; the all-knowing agent still wins exactly its winning starts."""

import numpy as np
from conftest import ROOT

import gisynth
from gisynth.game.compiled import AGENT
from gisynth.learn.experiment import Experiment, prepare
from gisynth.learn.objective import counter_replies, optimal_replies
from gisynth.solve.counter import counter_strategy

SPECS = [ROOT / "specs/door_robot/opposite.yaml", ROOT / "specs/learning/keeper_patrol.yaml",
         ROOT / "specs/learning/keeper_persist.yaml"]


def test_counter_replies_are_the_counter_strategy_where_it_wins():
    for path in SPECS:
        setup = prepare(gisynth.load_spec(path))
        game, region, outcome = setup.true_game, setup.true_region, setup.true_outcome
        counter = counter_strategy(game, region, outcome)
        replies = counter_replies(game, region, outcome)
        optimal = optimal_replies(game, region, outcome)
        for q in np.flatnonzero(game.turn != AGENT):
            edges = np.arange(game.indptr[q], game.indptr[q + 1])
            chosen = set(edges[replies[edges]].tolist())
            if counter.winning[q] and counter.move[q] >= 0:
                assert chosen == {int(counter.move[q])}, path
            else:
                assert chosen == set(edges[optimal[edges]].tolist()), path


def test_full_knowledge_wins_its_winning_starts_against_the_counter_adversary():
    setup = prepare(gisynth.load_spec(SPECS[0]))
    report = Experiment(setup, agents=("full-knowledge",), seed=3, adversary="counter").run(60)
    agent = report.agents["full-knowledge"]
    assert agent.wins == agent.winning_starts == agent.wins_from_winning_starts
