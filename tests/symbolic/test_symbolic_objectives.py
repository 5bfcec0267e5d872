"""The symbolic backend's infinite objectives against the explicit one: parity from random HOA
files (Zielonka on BDDs), GR(1) (patrol beside random assumptions, listed and parametric), and the shipped keeper specs of every objective played against the
physical keeper (their adversary's rule dropped; test_symbolic_adversary.py plays the rules)."""

from __future__ import annotations

import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pytest
from agreement import verdicts
from conftest import ROOT
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_symbolic_agrees import listed_specs, parametric_specs

from gisynth.families import to_spec
from gisynth.spec.load import load_spec

PARITY = "Fin(3) & (Inf(2) | (Fin(1) & Inf(0)))"   # parity max even 4
KEEPERS = sorted((ROOT / "specs" / "learning").glob("keeper_*.yaml"))


def parity_hoa(states: list[str], colour: list[int], memory: bool) -> str:
    """A deterministic HOA automaton over the agent states: state i is "last entered states[i]"
    with colour[i]; with ``memory`` a second copy, entered and left by entering states[0], shifts
    each colour up by one (capped at 3)."""
    n = len(states)
    copies = 2 if memory else 1
    aps = " ".join(f'"at_{q}"' for q in states)
    lines = ["HOA: v1", f"States: {n * copies}"] + [f"Start: {i}" for i in range(n)]
    lines += [f"AP: {n} {aps}", "acc-name: parity max even 4", f"Acceptance: 4 {PARITY}",
              "properties: trans-labels explicit-labels state-acc deterministic", "gisynth-reads: states",
              "gisynth-initial: " + " ".join(f'"{q}" {i}' for i, q in enumerate(states)), "--BODY--"]
    for c in range(copies):
        for i in range(n):
            lines.append(f"State: {c * n + i} {{{min(colour[i] + c, 3)}}}")
            flip = (1 - c) if memory else c
            lines.append(" ".join(f"[{j}] {(flip if j == 0 else c) * n + j}" for j in range(n)))
    return "\n".join(lines + ["--END--"]) + "\n"


@contextmanager
def with_parity_task(data: dict[str, Any], draw: st.DataObject) -> Iterator[dict[str, Any]]:
    """The listed spec ``data`` with a random parity HOA task (its file kept while the context is
    open), and the spec's avoid beside it or not."""
    states = data["agent"]["states"]
    colour = draw.draw(st.lists(st.integers(0, 3), min_size=len(states), max_size=len(states)))
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "task.hoa"
        path.write_text(parity_hoa(states, colour, draw.draw(st.booleans())))
        task = {"hoa": str(path), "dead_ends": data["task"]["dead_ends"]}
        if "avoid" in data["task"] and draw.draw(st.booleans()):
            task["avoid"] = data["task"]["avoid"]
        yield {**data, "task": task}


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(listed_specs("patrol"), st.data())
def test_parity_tasks_agree(data: dict[str, Any], draw: st.DataObject) -> None:
    with with_parity_task(data, draw) as spec:
        explicit, symbolic = verdicts(to_spec(spec))
    assert symbolic == explicit


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(listed_specs("patrol"), st.data())
def test_gr1_tasks_agree(data: dict[str, Any], draw: st.DataObject) -> None:
    env_states = data["environment"]["states"]
    assume = draw.draw(st.lists(st.sampled_from(env_states), min_size=1, max_size=2))
    explicit, symbolic = verdicts(to_spec({**data, "task": {**data["task"], "assume": assume}}))
    assert symbolic == explicit


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(parametric_specs(), st.data())
def test_parametric_gr1_agrees(data: dict[str, Any], draw: st.DataObject) -> None:
    # conditions and valuations on both sides: the environment's compiled over its bits
    patrol = draw.draw(st.sampled_from([["x == 0", "x == 1"], ["x=0,lit=true", "x > 0"], ["lit", "not lit"]]))
    assume = draw.draw(st.sampled_from([["y == 0"], ["y=0"], ["y == 0", "y > 0"], ["y != 1"]]))
    task = {"patrol": patrol, "assume": assume, "dead_ends": data["task"]["dead_ends"]}
    explicit, symbolic = verdicts(to_spec({**data, "task": task}))
    assert symbolic == explicit


@pytest.mark.parametrize("path", KEEPERS, ids=lambda p: p.name)
def test_keeper_specs_agree(path: Path) -> None:
    spec = load_spec(path)
    explicit, symbolic = verdicts(spec.model_copy(update={"adversary": None}))
    assert symbolic == explicit
