"""The symbolic strategies of every objective, checked on the explicit game by a plain one-player
reference: on random specs, the agent's BDD strategy covers only winning states, has a move at
every covered agent state, and the closed loop (the agent taking any move the BDD allows, the
environment free) is won; the environment's counter-strategy fixed leaves the agent no winning
play, and its lost initial states are the explicit counter-strategy's."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import networkx as nx
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_symbolic_agrees import listed_specs, parametric_specs
from test_symbolic_objectives import with_parity_task

from gisynth import pipeline
from gisynth.automata.acceptance import Acceptance
from gisynth.errors import CompileError
from gisynth.families import to_spec
from gisynth.families.obstacles import obstacle_spec
from gisynth.game.compiled import AGENT, ENVIRONMENT, Game
from gisynth.solve.counter import counter_strategy as explicit_counter
from gisynth.solve.objective import on_states
from gisynth.spec.models import Spec
from gisynth.symbolic.counter import counter_strategy
from gisynth.symbolic.game import TURN, compile_symbolic
from gisynth.symbolic.strategy import SymbolicStrategy, winning_strategy

sys.path.insert(0, str(Path(__file__).parents[1] / "solve"))
from one_player_reference import can_win  # noqa: E402

# Slow: a whole-pipeline cross-check of many specs; `.ci/run` runs it with -m slow (the default suite's budget).
pytestmark = pytest.mark.slow

pytest.importorskip("oxidd")
SETTINGS = settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
FORMS = ("reach", "visit_in_order", "patrol", "persist", "ltlf", None)

Key = tuple[str, str, bool, str]


def _keys(game: Game) -> dict[Key, int]:
    c = game.components[:]
    return {(game.agent_states[c[q, 0]], game.environment_states[c[q, 1]], bool(c[q, 2]), game.task_states[c[q, 3]]): q
            for q in range(game.n_states)}


def _states(strategy: SymbolicStrategy, states: Any, index: dict[Key, int]) -> list[int]:
    game = strategy.game
    out = []
    for a in game.manager.assignments(states, game.state_bits):
        agent, environment, task = game.describe(a)
        out.append(index[(agent, environment, a[TURN.bits()[0]], task)])
    return out


def _allowed(strategy: SymbolicStrategy, game: Game) -> tuple[list[list[int]], list[int], list[int]]:
    """(successor lists with the player's covered states held to the moves the BDD allows, the
    covered states, the covered states of the player where the play goes on but the BDD has no move)."""
    sym, m = strategy.game, strategy.game.manager
    index = _keys(game)
    player = AGENT if strategy.player == "agent" else ENVIRONMENT
    succ = [[int(game.targets[e]) for e in game.edges(q)] for q in range(game.n_states)]
    covered, moveless = _states(strategy, strategy.covered, index), []
    for a in m.assignments(strategy.covered & ~strategy.ends & (sym.turn if player == AGENT else ~sym.turn), sym.state_bits):
        q = index[(*sym.describe(a)[:2], a[TURN.bits()[0]], sym.describe(a)[2])]
        allowed = set(_states(strategy, strategy.entered(m.cube(a)), index))
        succ[q] = [t for t in succ[q] if t in allowed]
        if not succ[q]:
            moveless.append(q)
    return succ, covered, moveless


def _cycles(graph: nx.DiGraph[int]) -> list[set[int]]:
    """The strongly connected components of ``graph`` that hold a cycle."""
    return [c for c in nx.strongly_connected_components(graph) if len(c) > 1 or any(q in graph[q] for q in c)]


def _wins_gr1(game: Game, succ: list[list[int]], start: int, acceptance: Acceptance, who: int, stuck_wins: bool) -> bool:
    """Whether ``who``, choosing every move of ``succ``, wins some play of GR(1): a terminal state
    it wins, or a cycle it wins (the environment's avoids J and meets every assumption; the
    agent's meets J or avoids an assumption)."""
    guarantee = on_states(game, acceptance.marks)
    assume = [np.asarray(a)[game.components[:, 1]] for a in acceptance.assume]
    seen, stack = {start}, [start]
    while stack:
        q = stack.pop()
        for t in succ[q]:
            if t not in seen:
                seen.add(t)
                stack.append(t)
    live = {q for q in seen if succ[q] and not (game.lost is not None and game.lost[q])}
    for q in seen - live:
        environment_won = (game.lost is not None and game.lost[q]) or game.turn[q] == AGENT or not stuck_wins
        if environment_won == (who == ENVIRONMENT):
            return True

    def graph(keep: Any) -> nx.DiGraph[int]:
        out: nx.DiGraph[int] = nx.DiGraph()
        out.add_edges_from((q, t) for q in live if keep(q) for t in succ[q] if t in live and keep(t))
        return out

    if who == ENVIRONMENT:
        return any(all(a[list(c)].any() for a in assume) for c in _cycles(graph(lambda q: not guarantee[q])))
    if any(guarantee[list(c)].any() for c in _cycles(graph(lambda q: True))):
        return True
    return any(_cycles(graph(lambda q, a=a: not a[q])) for a in assume)


def distinct(data: dict[str, Any]) -> dict[str, Any]:
    """``data`` with its patrol targets each named once (the task states are named by them, and
    the check matches states by name)."""
    if "patrol" in data["task"]:
        data = {**data, "task": {**data["task"], "patrol": list(dict.fromkeys(data["task"]["patrol"]))}}
    return data


def check_strategies(spec: Spec) -> None:
    solution = pipeline.solve_spec(spec)
    game, region, outcome = solution.game, solution.region, solution.outcome
    acceptance = outcome.acceptance if outcome is not None else Acceptance("reach", np.zeros(len(game.task_states), dtype=bool))
    stuck_wins = spec.task.dead_ends == "agent-wins"
    symbolic = compile_symbolic(spec)
    strategy = winning_strategy(symbolic)
    succ, covered, moveless = _allowed(strategy, game)
    assert region.winning[covered].all() and not moveless
    for q in _states(strategy, strategy.starts, _keys(game)):
        if acceptance.kind == "gr1":
            assert not _wins_gr1(game, succ, q, acceptance, ENVIRONMENT, stuck_wins), game.label(q)
        else:
            assert not can_win(game, succ, q, acceptance, ENVIRONMENT, stuck_wins), game.label(q)
    if acceptance.kind == "gr1" and len(acceptance.assume) > 1:
        with pytest.raises(CompileError, match="several assumptions"):
            counter_strategy(symbolic)
        return
    counter = counter_strategy(symbolic)
    succ, covered, moveless = _allowed(counter, game)
    assert not region.winning[covered].any() and not moveless
    for q in _states(counter, counter.starts, _keys(game)):
        if acceptance.kind == "gr1":
            assert not _wins_gr1(game, succ, q, acceptance, AGENT, stuck_wins), game.label(q)
        else:
            assert not can_win(game, succ, q, acceptance, AGENT, stuck_wins), game.label(q)
    # the explicit backend has no counter-strategy against GR(1): its region is the complement
    lost_region = ~region.winning if acceptance.kind == "gr1" else explicit_counter(game, region, outcome).winning
    lost = sorted(int(q) for q in game.initial if lost_region[q])
    assert sorted(_states(counter, symbolic.initial & counter.winning, _keys(game))) == lost


@pytest.mark.parametrize("form", FORMS)
def test_the_strategies_of_random_listed_specs_win(form: str | None) -> None:
    @SETTINGS
    @given(listed_specs(form))
    def check(data: dict[str, Any]) -> None:
        check_strategies(to_spec(distinct(data)))

    check()


@SETTINGS
@given(parametric_specs())
def test_the_strategies_of_random_parametric_specs_win(data: dict[str, Any]) -> None:
    check_strategies(to_spec(data))


@SETTINGS
@given(listed_specs("patrol"), st.data())
def test_the_parity_strategies_win(data: dict[str, Any], draw: st.DataObject) -> None:
    with with_parity_task(data, draw) as spec:
        check_strategies(to_spec(spec))


@SETTINGS
@given(listed_specs("patrol"), st.data())
def test_the_gr1_strategy_wins(data: dict[str, Any], draw: st.DataObject) -> None:
    assume = draw.draw(st.lists(st.sampled_from(data["environment"]["states"]), min_size=1, max_size=2))
    check_strategies(to_spec(distinct({**data, "task": {**data["task"], "assume": assume}})))


@pytest.mark.parametrize("task", [{"reach": "r == N - 1 and c == N - 1"},
                                  {"patrol": ["r == N - 1 and c == N - 1", "r == 0 and c == 0"],
                                   "assume": ["o1_row == 1 and o1_col == 1"]}], ids=["reach", "gr1"])
def test_the_strategies_among_two_obstacles_win(task: dict[str, Any]) -> None:
    data = obstacle_spec(3, 2)   # several environment players: their joint moves never named
    check_strategies(to_spec({**data, "agent": {**data["agent"], "initial": "all"}, "task": task}))
