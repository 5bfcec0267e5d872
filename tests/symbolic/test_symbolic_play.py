"""Plays on both backends, checked by the explicit game: every play ``solve --from`` reports on the
symbolic backend (``symbolic.play``), and every winning and spoiling play the explicit backend
reports, is a legal play of the explicit game (each step one of its edges, by the named action)
and has the reported outcome (won from a winning start, within its rank for reach; a lost start's
play ends in the violation, at a dead end the agent loses, or on a cycle that never reaches the
target), on shipped specs and random listed and parametric ones."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import ROOT
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_symbolic_agrees import listed_specs, parametric_specs

from gisynth import pipeline
from gisynth.explain.spoiling import explain
from gisynth.families import to_spec
from gisynth.game.compiled import AGENT, Game
from gisynth.solve.objective import on_states
from gisynth.solve.solution import Solution
from gisynth.spec.load import load_spec
from gisynth.spec.models import Spec
from gisynth.symbolic.counter import counter_strategy
from gisynth.symbolic.game import compile_symbolic
from gisynth.symbolic.play import JOINT, find_start, symbolic_play
from gisynth.symbolic.solution import solve_symbolic
from gisynth.symbolic.strategy import winning_strategy

# Slow: a whole-pipeline cross-check of many specs; `.ci/run` runs it with -m slow (the default suite's budget).
pytestmark = pytest.mark.slow

SHIPPED = [ROOT / "specs" / p for p in ("objectives/avoid.yaml", "grid/two_obstacles.yaml", "grid/grid_5x5.yaml",
                                         "door_robot/opposite.yaml")]
MAX_STARTS = 6


def _bad(game: Game, solution: Solution) -> np.ndarray:
    """The states where a play is lost whatever follows: an avoided (or unsafe) state entered."""
    bad = np.zeros(game.n_states, dtype=bool) if game.lost is None else np.asarray(game.lost, dtype=bool).copy()
    if solution.outcome is not None and solution.outcome.acceptance.kind == "safety":
        bad |= on_states(game, solution.outcome.acceptance.marks)
    return bad


def _cycle_won(game: Game, solution: Solution, cycle: list[int]) -> bool:
    """Whether the agent wins the play that repeats ``cycle`` forever (infinite objectives)."""
    assert solution.outcome is not None
    acceptance = solution.outcome.acceptance
    if game.lost is not None and game.lost[cycle].any():
        return False
    if acceptance.kind == "gr1":   # J seen again and again, or some assumption never on the cycle
        guarantee = on_states(game, acceptance.marks)[cycle].any()
        return bool(guarantee or any(not np.asarray(a)[game.components[cycle, 1]].any() for a in acceptance.assume))
    return bool(on_states(game, acceptance.priorities())[cycle].max() % 2 == 0)


def check_outcome(game: Game, solution: Solution, states: list[int], won: bool, end: str, cycle: int | None) -> None:
    """The play over explicit ``states`` ends as ``end`` says, with the agent winning iff ``won``."""
    reach = solution.objective == "reach"
    bad, last = _bad(game, solution), states[-1]
    assert won == bool(solution.region.winning[states[0]])
    if end == "target":
        assert won and game.final[last] and not game.final[states[:-1]].any()
    elif end == "violation":
        assert not won and bad[last] and not bad[states[:-1]].any()
    elif end == "cycle":
        assert cycle is not None and states[-1] == states[cycle]
        if solution.objective in ("reach", "safety"):
            assert won != reach   # reach is won by the target, safety by a cycle
            assert not bad[states].any() if won else not game.final[states].any()   # a lost reach play may sit in "violated"
        else:
            assert won == _cycle_won(game, solution, states[cycle:])
    else:
        assert not any(True for _ in game.edges(last) if solution.region.edge_mask is None)
        assert (game.turn[last] == AGENT) == (end == "agent-stuck")


def symbolic_checked(spec: Spec, explicit: Solution) -> None:
    game = explicit.game
    ids = {game.label(q): q for q in range(game.n_states)}
    symbolic = compile_symbolic(spec)
    solved, strategy, counter = solve_symbolic(spec, symbolic), winning_strategy(symbolic), counter_strategy(symbolic)
    for q in explicit.game.initial[:MAX_STARTS]:
        d = game.describe(int(q))
        start = find_start(symbolic, solved, f"{d['agent']},{d['environment']},{d['task']}")
        play = symbolic_play(spec, strategy, counter, start)
        states = [ids[play.label(i)] for i in range(len(play.states))]
        assert states[0] == q
        for i, action in enumerate(play.actions):
            edges = [e for e in game.edges(states[i]) if int(game.targets[e]) == states[i + 1]]
            names = {game.action_names[game.actions[e]] for e in edges}
            assert names and (action == JOINT or action in names), (play.label(i), action, names)
        check_outcome(game, explicit, states, play.won, play.end, play.cycle_start)
        if play.won and explicit.objective == "reach":
            assert len(play.actions) <= explicit.region.rank[q]


def explicit_checked(spec: Spec, explicit: Solution) -> None:
    game = explicit.game
    for q, spoiled in explain(explicit) if not explicit.region.winning[game.initial].all() else []:
        assert spoiled is not None
        states = list(spoiled.states)
        assert states[0] == q and all(game.source[e] == s and game.targets[e] == t
                                      for e, s, t in zip(spoiled.edges, states, states[1:]))
        end = {"cycle": "cycle", "violation": "violation"}.get(spoiled.end, spoiled.end)
        check_outcome(game, explicit, states, False, end, spoiled.cycle_start)
    if explicit.play is not None:   # the winning play solve prints: reach ends in F, safety is a lasso of safe states
        states = list(explicit.play.states)
        assert explicit.region.winning[states[0]]
        assert all(game.source[e] == s and game.targets[e] == t for e, s, t in zip(explicit.play.edges, states, states[1:]))
        if explicit.objective == "reach":
            assert game.final[states[-1]] or not any(True for _ in game.edges(states[-1]))
        else:
            assert not _bad(game, explicit)[states].any()


def check_both(spec: Spec) -> None:
    explicit = pipeline.solve_spec(spec)
    symbolic_checked(spec, explicit)
    explicit_checked(spec, explicit)


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_shipped_plays_are_legal_and_end_as_reported(path: Path) -> None:
    check_both(load_spec(path))


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(listed_specs("reach"), listed_specs(None), parametric_specs()))
def test_random_plays_are_legal_and_end_as_reported(data: dict[str, Any]) -> None:
    check_both(to_spec(data))


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(listed_specs("patrol"), listed_specs("persist")), st.data())
def test_random_infinite_plays_are_legal_and_end_as_reported(data: dict[str, Any], draw: st.DataObject) -> None:
    form = "patrol" if "patrol" in data["task"] else "persist"
    data["task"][form] = list(dict.fromkeys(data["task"][form]))   # a repeated target names two task states alike
    if form == "patrol" and draw.draw(st.booleans()):   # GR(1), one assumption
        data["task"]["assume"] = [draw.draw(st.sampled_from(data["environment"]["states"]))]
    check_both(to_spec(data))
