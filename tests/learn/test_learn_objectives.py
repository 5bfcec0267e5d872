"""Learning with every objective: the planner re-solves for the task's objective, the optimal
adversary and the true region follow it, and a cut play is judged by the certificate of
``learn.judge``, cross-checked here against a plain pair-graph reference."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest
import yaml
from conftest import ROOT
from hypothesis import given, settings
from hypothesis import strategies as st
from test_learn_hypothesis import random_adversaries

import gisynth
from gisynth.families import to_spec
from gisynth.game.compiled import AGENT
from gisynth.learn.experiment import Experiment, prepare
from gisynth.learn.judge import Judge
from gisynth.learn.planner import Planner
from gisynth.learn.outcomes import Move
from gisynth.learn.session import Session
from gisynth.learn.switching import FactorSwitching
from gisynth.solve.objective import on_states, solve_objective

LEARNING_SPECS = [ROOT / "specs" / "learning" / f"keeper_{name}.yaml"
                  for name in ("avoid", "reach_avoid", "patrol", "persist", "parity")]
LEARNING_SPECS.append(ROOT / "specs" / "objectives" / "ltlf.yaml")


@pytest.mark.parametrize("path", LEARNING_SPECS, ids=lambda p: p.stem)
def test_the_learning_agent_wins_as_often_as_the_full_knowledge_agent(path):
    setup = prepare(gisynth.load_spec(path))
    report = Experiment(setup, agents=("learning", "full-knowledge"), seed=0).run(300)
    learning, full = report.agents["learning"], report.agents["full-knowledge"]
    assert full.winning_starts > 0
    # The full-knowledge agent's winning strategy is certified exactly where the true game is won.
    assert full.wins == full.wins_from_winning_starts == full.winning_starts
    assert learning.winning_starts == full.winning_starts  # the same starts, from the same seed
    assert learning.wins >= 0.97 * full.wins


def test_a_patrol_is_not_won_by_a_strategy_the_true_adversary_could_beat(monkeypatch):
    # The static model thinks the keeper never moves. With the numpy backend's strategies (the
    # backend a game this size gets) every patrol it plans is one the keeper could break: the
    # non-learning agent reaches the turn cap without one certified win.
    monkeypatch.setenv("GISYNTH_BACKEND", "numpy")
    setup = prepare(gisynth.load_spec(ROOT / "specs" / "learning" / "keeper_patrol.yaml"))
    report = Experiment(setup, agents=("no-learning", "full-knowledge"), seed=0).run(100)
    assert report.agents["full-knowledge"].wins > 0
    assert report.agents["no-learning"].wins == 0 and report.agents["no-learning"].timeouts > 0


def test_learn_used_to_plan_for_reach_on_a_task_without_final_states():
    # Before issue 12 every agent resigned at once on a safety task (no final state to reach).
    setup = prepare(gisynth.load_spec(ROOT / "specs" / "learning" / "keeper_avoid.yaml"))
    assert not setup.true_game.final.any() and setup.true_outcome.acceptance.kind == "safety"
    report = Experiment(setup, agents=("full-knowledge",), seed=0).run(20).agents["full-knowledge"]
    assert report.wins == report.winning_starts > 0 and report.turns > 0


@pytest.mark.parametrize("adversary", ["optimal", "random", "static"])
def test_no_agent_ever_enters_an_avoided_state(adversary):
    setup = prepare(gisynth.load_spec(ROOT / "specs" / "learning" / "keeper_avoid.yaml"))
    true = setup.true_game
    unsafe = on_states(true, setup.true_outcome.acceptance.marks)
    for agent in ("learning", "no-learning", "full-knowledge"):
        entered = []
        session = Session(true, setup.true_region, setup.hypothesis, agent, adversary, seed=2,
                          on_move=entered.append, true_outcome=setup.true_outcome)
        session.run(40)
        moves = [e for e in entered if isinstance(e, Move)]
        assert moves and not any(unsafe[int(true.targets[_edge(true, m.true_state, m.action)])] for m in moves)


def test_the_optimal_adversary_plays_its_winning_strategy_where_it_wins():
    setup = prepare(gisynth.load_spec(ROOT / "specs" / "learning" / "keeper_patrol.yaml"))
    true, outcome = setup.true_game, setup.true_outcome
    events = []
    Session(true, setup.true_region, setup.hypothesis, "learning", seed=1, on_move=events.append,
            true_outcome=outcome).run(30)
    replies = [e for e in events if isinstance(e, Move) and e.player == 2 and not outcome.winning[e.true_state]]
    assert replies
    for e in replies:
        assert int(outcome.strategy[e.true_state]) == _edge(true, e.true_state, e.action)


def _edge(game, q, action):
    return next(e for e in game.edges(q) if game.actions[e] == action)


# -- random games: the planner, and the certificate against a plain reference --------------

TASKS = [{"patrol": ["1", "3"]}, {"patrol": ["3"]}, {"persist": ["2", "3"]}, {"persist": ["1", "2"]},
         {"avoid": ["3"]}, {"avoid": ["1"]}, {"patrol": ["1", "3"], "avoid": ["2"]}, {"reach": ["3"], "avoid": ["1"]}]


@st.composite
def random_objective_games(draw):
    data = draw(random_adversaries())
    data["task"] = draw(st.sampled_from(TASKS))
    return data


def _plan_starts(setup):
    h = setup.hypothesis
    by = {tuple(int(x) for x in h.game.components[p]): int(p) for p in h.game.initial}
    out = []
    for q in setup.true_game.initial:
        q1, q2, c, qs = (int(x) for x in setup.true_game.components[q])
        out.append((int(q), by[(q1, int(h.start[q2]), c, qs)]))
    return out


@settings(max_examples=60, deadline=None)
@given(random_objective_games())
def test_after_learning_every_true_move_the_planner_wins_where_the_true_game_does(data):
    setup = prepare(to_spec(data))
    h = setup.hypothesis
    acceptance = None if setup.true_outcome is None else setup.true_outcome.acceptance
    sw = h.static_switching().copy()
    planner = Planner(h.game, sw, FactorSwitching(h, sw), dead_ends=setup.true_region.dead_ends, acceptance=acceptance)
    planner.solve()
    env_of = h.game.components[:, 1]
    for u, b in zip(*np.nonzero(h.truth)):
        holders = np.flatnonzero(env_of == u)
        if len(holders) and b != h.silent:
            planner.observe(int(holders[0]), h.game.n_agent_actions + int(b))
    for q, p in _plan_starts(setup):
        assert planner.wins(p) == bool(setup.true_region.winning[q])
    if acceptance is not None:  # a full re-solve under the learned mask, nothing else
        expected = solve_objective(h.game, acceptance, h.game.switch_mask(sw)).winning
        assert np.array_equal(planner.solve().winning, expected)


def reference_certificate(true, acceptance, planner, root) -> bool:
    """The frozen strategy wins from ``root`` against every true adversary move: explore the
    pairs, then look for a reachable losing end or a reachable cycle the objective loses."""
    plan = planner.game
    graph = nx.DiGraph()
    graph.add_node(root)
    stack, lost_end = [root], False
    while stack:
        q, p = stack.pop()
        succ = []
        if true.turn[q] == AGENT:
            if not planner.wins(p):
                lost_end = True
                continue
            e = planner.move(p)
            same = [t for t in true.edges(q) if true.actions[t] == plan.actions[e]]
            if not same:
                lost_end = True
                continue
            succ.append((int(true.targets[same[0]]), int(plan.targets[e])))
        else:
            if true.indptr[q] == true.indptr[q + 1]:
                continue  # the environment is stuck: this path is won
            for t in true.edges(q):
                f = next(f for f in plan.edges(p) if plan.actions[f] == true.actions[t])
                succ.append((int(true.targets[t]), int(plan.targets[f])))
        for s in succ:
            if s not in graph:
                stack.append(s)
            graph.add_edge((q, p), s)
    if lost_end:
        return False
    task = {v: int(true.components[v[0], 3]) for v in graph}
    if acceptance.kind == "safety":
        return not any(acceptance.marks[task[v]] for v in graph)
    priority = acceptance.priorities()

    def cycle_through(nodes, targets):
        sub = graph.subgraph(nodes)
        for component in nx.strongly_connected_components(sub):
            looped = len(component) > 1 or any(sub.has_edge(v, v) for v in component)
            if looped and any(v in targets for v in component):
                return True
        return False

    for d in {int(priority[task[v]]) for v in graph if priority[task[v]] % 2 == 1}:
        below = [v for v in graph if priority[task[v]] <= d]
        if cycle_through(below, {v for v in below if priority[task[v]] == d}):
            return False
    return True


@settings(max_examples=60, deadline=None)
@given(random_objective_games(), st.integers(0, 3), st.sampled_from(["optimal", "random"]))
def test_the_certificate_agrees_with_a_plain_pair_graph_reference(data, seed, adversary):
    setup = prepare(to_spec(data))
    if setup.true_outcome is None:
        return  # reach: a cut play is never won, nothing to certify
    true, acceptance = setup.true_game, setup.true_outcome.acceptance
    for agent in ("learning", "no-learning", "full-knowledge"):
        session = Session(true, setup.true_region, setup.hypothesis, agent, adversary, seed,
                          max_turns_per_game=6, true_outcome=setup.true_outcome)
        session.run(3)  # part of the adversary learned, or not
        judge, planner = Judge(true, setup.true_outcome), session.planner
        starts = [(q, q) for q in map(int, true.initial)] if agent == "full-knowledge" else _plan_starts(setup)
        for q, p in starts:
            certified = judge.won_when_cut(q, p, planner)
            assert certified == reference_certificate(true, acceptance, planner, (q, p))
            if agent == "full-knowledge":  # a memoryless winning strategy wins exactly on the region
                assert certified == bool(setup.true_outcome.winning[q])


@pytest.mark.parametrize("name", ["patrol", "parity", "avoid"])
@pytest.mark.parametrize("agent", ["learning", "no-learning"])
def test_the_certificate_agrees_with_the_reference_where_a_model_is_partial(name, agent, monkeypatch):
    # The door keeper's games: the static model's strategies can be refuted (the patrol's are,
    # with the numpy backend's strategies).
    monkeypatch.setenv("GISYNTH_BACKEND", "numpy")
    setup = prepare(gisynth.load_spec(ROOT / "specs" / "learning" / f"keeper_{name}.yaml"))
    true, outcome = setup.true_game, setup.true_outcome
    session = Session(true, setup.true_region, setup.hypothesis, agent, seed=0, true_outcome=outcome)
    session.run(2)
    judge = Judge(true, outcome)
    verdicts = []
    for q, p in _plan_starts(setup):
        verdicts.append(judge.won_when_cut(q, p, session.planner))
        assert verdicts[-1] == reference_certificate(true, outcome.acceptance, session.planner, (q, p))
        assert not verdicts[-1] or outcome.winning[q]  # sound: a certified start is truly won
    if name == "patrol" and agent == "no-learning":
        assert not any(verdicts) and outcome.winning[true.initial].any()


def test_a_sweep_cell_of_an_objective_is_the_session_learn_runs(tmp_path):
    from gisynth.sweep.cells import COUNTS, SetupCache, expand, run_cell
    from gisynth.sweep.plan import load_plan

    spec = ROOT / "specs" / "learning" / "keeper_patrol.yaml"
    (tmp_path / "keeper_patrol.yaml").write_text(spec.read_text())
    plan = tmp_path / "plan.yaml"
    plan.write_text("specs: [keeper_patrol.yaml]\nobjectives: [{}, {patrol: null, avoid: ['4']}]\n"
                    "agents: learning\ngames: 40\nseeds: [1]\n")
    cells = expand(*load_plan(plan))
    assert len(cells) == 2
    for cell, task in zip(cells, ({"patrol": ["1", "4"]}, {"avoid": ["4"]})):
        data = yaml.safe_load(spec.read_text()) | {"task": task}
        expected = Experiment(prepare(to_spec(data)), agents=("learning",), seed=1).run(40).agents["learning"]
        assert run_cell(cell, SetupCache()).counts == {name: getattr(expected, name) for name in COUNTS}
        assert expected.wins > 0
