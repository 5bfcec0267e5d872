"""Property tests: the symbolic backend agrees with the explicit one (the reference) on random
small specs of every objective it supports, listed and parametric, under both dead-end rules."""

from __future__ import annotations

from typing import Any

import pytest
from agreement import verdicts
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gisynth.families import to_spec
from gisynth.families.obstacles import obstacle_spec

SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


FORMS = ("reach", "visit_all", "visit_in_order", "patrol", "persist", "fsa", "ltlf", None)


@st.composite
def tasks(draw: st.DrawFn, states: list[str], form: str | None) -> dict[str, Any]:
    """A task of the form ``form`` (None: avoid alone), with or without avoid, under either
    dead-end rule."""
    task: dict[str, Any] = {"dead_ends": draw(st.sampled_from(["agent-wins", "agent-loses"]))}
    some = st.lists(st.sampled_from(states), min_size=1, max_size=3)
    if form == "fsa":
        fsa = ["s0", "s1", "s2"]
        task["fsa"] = {"states": fsa, "initial": ["s0"], "final": draw(st.lists(st.sampled_from(fsa), min_size=1, unique=True)),
                       "reads": "states", "missing": draw(st.sampled_from(["stay", "reject"])),
                       "transitions": [[a, q, draw(st.sampled_from(fsa))] for a in fsa for q in states if draw(st.booleans())]}
    elif form == "ltlf":
        p, q = draw(st.sampled_from(states)), draw(st.sampled_from(states))
        task["ltlf"] = draw(st.sampled_from([f"F at_{p} & G !at_{q}", f"F (at_{p} & X F at_{q})", f"at_{p} U at_{q}"]))
    elif form is not None:
        task[form] = draw(some)
    if form is None or draw(st.booleans()):
        task["avoid"] = draw(st.lists(st.sampled_from(states), min_size=1, max_size=2, unique=True))
    return task


@st.composite
def listed_specs(draw: st.DrawFn, form: str | None = "reach") -> dict[str, Any]:
    """Two listed players with random moves, resources, silent moves, and a task of the form
    ``form`` (``tasks``; some players may get stuck, so dead ends occur)."""
    n1, n2 = draw(st.integers(1, 4)), draw(st.integers(1, 3))
    agent_states = [f"q{i}" for i in range(n1)]
    env_states = [f"e{i}" for i in range(n2)]
    resources = ["x", "y"]

    def moves(states: list[str], actions: list[str], every: str | None = None) -> list[dict[str, Any]]:
        out = []
        for q in states:
            for a in actions:
                if a == every or draw(st.booleans()):
                    out.append({"from": q, "action": a, "to": draw(st.sampled_from(states)),
                                "uses": draw(st.lists(st.sampled_from(resources), max_size=1, unique=True))})
        return out

    live = "a0" if form in ("patrol", "persist") else None   # a move everywhere: fewer dead ends

    def blocks(states: list[str]) -> dict[str, list[str]]:
        return {q: draw(st.lists(st.sampled_from(resources), max_size=2, unique=True)) for q in states}

    environment: dict[str, Any] = {"states": env_states, "transitions": moves(env_states, ["b0", "b1"]),
                                   "blocks": blocks(env_states)}
    if draw(st.booleans()):
        environment["silent"] = None
    task = draw(tasks(agent_states, form))
    return {
        "agent": {"states": agent_states, "transitions": moves(agent_states, ["a0", "a1"], live), "blocks": blocks(agent_states),
                  "initial": draw(st.lists(st.sampled_from(agent_states), min_size=1, unique=True))},
        "environment": environment,
        "interaction": {"resources": draw(st.booleans())},
        "task": task,
    }


@st.composite
def parametric_specs(draw: st.DrawFn) -> dict[str, Any]:
    """A parametric agent (x, lit) against a parametric environment (y): guarded steps, a
    ``where``, ``blocked_when`` both ways, a reach condition, sometimes a stuck player."""
    hi, hj = draw(st.integers(1, 3)), draw(st.integers(1, 3))
    guard = st.sampled_from(["true", "x < 2", "lit", "not lit or x == 0", "x % 2 == 0"])
    agent_moves = {"up": {"when": f"x < {hi}", "then": {"x": "x + 1"}},
                   "down": {"when": draw(guard), "then": {"x": "x - x / 2"}},
                   "flip": {"when": draw(guard), "then": {"lit": "not lit"}}}
    agent: dict[str, Any] = {"vars": {"x": f"0..{hi}", "lit": "bool"}, "moves": agent_moves,
                             "initial": draw(st.sampled_from(["all", "x == 0", "lit"]))}
    if draw(st.booleans()):
        agent["blocked_when"] = draw(st.sampled_from(["x == y", "x + y == 3", "lit and y > x"]))
    environment: dict[str, Any] = {"vars": {"y": f"0..{hj}"},
                                   "moves": {"go": {"when": f"y < {hj}", "then": {"y": "y + 1"}},
                                             "back": {"when": "y > 0", "then": {"y": "y - 1"},
                                                      "blocked_when": draw(st.sampled_from(["y == x", "false", "x * 2 > y"]))}},
                                   "where": draw(st.sampled_from(["true", "y != 1"]))}
    if draw(st.booleans()):
        environment["silent"] = None
    reach = draw(st.sampled_from(["x == 2", f"x == {hi} and lit", "not lit and x > 0"]))
    return {"agent": agent, "environment": environment,
            "task": {"reach": reach, "dead_ends": draw(st.sampled_from(["agent-wins", "agent-loses"]))}}


@pytest.mark.parametrize("form", FORMS)
def test_listed_specs_agree(form: str | None) -> None:
    @settings(SETTINGS, max_examples=8)
    @given(listed_specs(form))
    def agree(data: dict[str, Any]) -> None:
        explicit, symbolic = verdicts(to_spec(data))
        assert symbolic == explicit

    agree()


@SETTINGS
@given(parametric_specs())
def test_parametric_specs_agree(data: dict[str, Any]) -> None:
    explicit, symbolic = verdicts(to_spec(data))
    assert symbolic == explicit


def test_the_obstacle_family_agrees() -> None:
    for n, k in [(3, 1), (4, 1), (3, 2)]:
        explicit, symbolic = verdicts(to_spec(obstacle_spec(n, k)))
        assert symbolic == explicit


def test_the_obstacle_familys_assumption_decides() -> None:
    """Without it an obstacle parks on the start corner; with it (it must return to its dock) the patrol is won."""
    won = {}
    for task in ("patrol", "gr1"):
        explicit, symbolic = verdicts(to_spec(obstacle_spec(4, 1, task)))
        assert symbolic == explicit
        won[task] = [winning for winning, _ in explicit.values()]
    assert won == {"patrol": [False], "gr1": [True]}
