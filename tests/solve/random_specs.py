"""Random specs for the property tests of the objectives: small players that may get stuck
anywhere, and a task of every form, with or without ``avoid``."""

from __future__ import annotations

import zlib
from pathlib import Path
from typing import Any

import pytest
from hypothesis import strategies as st

from gisynth.solve.attractor import DEAD_END_RULES

FORMS = ("reach", "visit_all", "visit_in_order", "ltlf", "fsa", "patrol", "persist", "hoa", "avoid")
INFINITE = ("patrol", "persist", "hoa")


def parity_hoa(colours: list[int]) -> str:
    """A HOA parity task over agent states: in state i the colour ``colours[i]`` (max even)."""
    n, top = len(colours), max(colours) + 1
    edges = " ".join(f"[{j}] {j}" for j in range(n))
    body = "".join(f'State: {i} "in {i + 1}" {{{c}}}\n{edges}\n' for i, c in enumerate(colours))
    aps = " ".join(f'"at_{i + 1}"' for i in range(n))
    starts = " ".join(f'"{i + 1}" {i}' for i in range(n))
    return (f"HOA: v1\nStates: {n}\n" + "".join(f"Start: {i}\n" for i in range(n)) + f"AP: {n} {aps}\n"
            f"acc-name: parity max even {top}\nAcceptance: {top} {_parity_max_even(top)}\n"
            f"properties: trans-labels explicit-labels state-acc deterministic\ngisynth-reads: states\n"
            f"gisynth-initial: {starts}\n--BODY--\n{body}--END--\n")


def _parity_max_even(top: int) -> str:
    formula = "Inf(0)"
    for c in range(1, top):
        formula = f"Inf({c}) | ({formula})" if c % 2 == 0 else f"Fin({c}) & ({formula})"
    return formula


@st.composite
def random_specs(draw: st.DrawFn, folder: Path, forms: tuple[str, ...] = FORMS,
                 avoiding: bool = True) -> tuple[dict[str, Any], str, tuple[str, ...]]:
    """(spec data with task ``form`` (+ ``avoid`` when ``avoiding``), the form, the avoided
    states): an agent of 2-4 states with random moves (some without any), an environment of
    random moves that block agent states and no silent move, so either player may get stuck
    anywhere. A HOA task is written into ``folder``."""
    n = draw(st.integers(2, 4))
    states = [str(i + 1) for i in range(n)]
    moves = draw(st.lists(st.tuples(st.sampled_from(states), st.sampled_from(states)), min_size=1, max_size=8,
                          unique=True))
    m = draw(st.integers(1, 3))
    env_states = [f"e{i}" for i in range(m)]
    env_moves = draw(st.lists(st.tuples(st.sampled_from(env_states), st.sampled_from(["x", "y"]),
                                        st.sampled_from(env_states)), max_size=5, unique_by=lambda t: t[:2]))
    avoid = tuple(draw(st.lists(st.sampled_from(states), min_size=1, max_size=n - 1, unique=True)))
    some = st.lists(st.sampled_from(states), min_size=1, max_size=n, unique=True)
    form = draw(st.sampled_from(forms))
    if form == "ltlf":
        a, b = draw(st.sampled_from(states)), draw(st.sampled_from(states))
        task: dict[str, Any] = {"ltlf": draw(st.sampled_from([f"F at_{a}", f"F at_{a} & F at_{b}", f"!at_{a} U at_{b}"]))}
    elif form == "fsa":
        target = draw(st.sampled_from(states))
        task = {"fsa": {"states": ["s", "t"], "initial": ["s"], "final": ["t"], "reads": "states",
                        "transitions": [["s", target, "t"]]}}
    elif form == "hoa":
        text = parity_hoa(draw(st.lists(st.integers(0, 3), min_size=n, max_size=n)))
        path = folder / f"{zlib.crc32(text.encode())}.hoa"
        path.write_text(text, encoding="utf-8")
        task = {"hoa": str(path)}
    elif form == "avoid":  # alone: safety
        task = {}
    else:
        task = {form: draw(some)}
    if avoiding or form == "avoid":
        task["avoid"] = list(avoid)
    task["dead_ends"] = draw(st.sampled_from(DEAD_END_RULES))
    data = {
        "agent": {"states": states, "initial": "all",
                  "transitions": [{"from": a, "action": f"to{b}", "to": b, "uses": [b]} for a, b in moves]},
        "environment": {"states": env_states, "initial": "all", "transitions": [list(t) for t in env_moves],
                        "blocks": {s: draw(st.lists(st.sampled_from(states), max_size=1)) for s in env_states},
                        "silent": None},
        "task": task,
    }
    return data, form, avoid




@pytest.fixture(scope="module")
def hoa_folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Where ``random_specs`` writes its HOA tasks."""
    return tmp_path_factory.mktemp("hoa")
