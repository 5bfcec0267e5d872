"""The compiled product against a naive dict-based product built from the definitions.

Def. "Turn-based product": (q1, q2, 1) --sigma--> (T1(q1, sigma), q2, 0) unless sigma is in
U2(q2, q1); (q1, q2, 0) --sigma--> (q1, T2(q2, sigma), 1) unless sigma is in U1(q1, q2).
Def. "Game automaton": the product with A_s, Q0 = I1 x I2 x {1} x I_s, F = {(., ., 0, qs) | qs
in F_s}. The naive side reads U1, U2 off the spec (resources a move uses that the other player's
state blocks, plus the explicit tables), not off ``Interaction``.
"""

from __future__ import annotations

from collections import deque
from dataclasses import replace
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.arrays import narrowest_int
from gisynth.automata.model import Model, build_model
from gisynth.errors import CompileError
from gisynth.families import grid_spec, rooms_spec, to_spec
from gisynth.game import product
from gisynth.game.compiled import Game
from gisynth.game.kernels import numba_available
from gisynth.game.true_game import compile_game
from gisynth.spec.models import Spec

RESOURCES = ["r", "s", "t"]


def _subset(items: list[str]) -> st.SearchStrategy[list[str]]:
    return st.lists(st.sampled_from(items), unique=True, max_size=len(items)) if items else st.just([])


@st.composite
def players(draw: st.DrawFn, prefix: str, actions: list[str], silent: bool) -> dict[str, Any]:
    n = draw(st.integers(1, 4))
    states = [f"{prefix}{i}" for i in range(n)]
    transitions = []
    for q in states:
        for a in actions:
            if draw(st.booleans()):
                transitions.append({"from": q, "action": a, "to": draw(st.sampled_from(states)),
                                    "uses": draw(_subset(RESOURCES))})
    if not transitions:  # an alphabet must not be empty
        transitions.append({"from": states[0], "action": actions[0], "to": draw(st.sampled_from(states))})
    data: dict[str, Any] = {"states": states, "transitions": transitions,
                            "blocks": {q: draw(_subset(RESOURCES)) for q in states}}
    initial = draw(_subset(states))
    data["initial"] = initial if initial else "all"
    if not silent:
        data["silent"] = None
    return data


@st.composite
def specs(draw: st.DrawFn) -> Spec:
    agent = draw(players("a", ["x", "y", "z"], silent=False))
    agent.pop("silent", None)
    env = draw(players("e", ["u", "v"], silent=draw(st.booleans())))
    a_states, e_states = agent["states"], env["states"]

    def rows(actions: list[str]) -> list[dict[str, Any]]:
        out = []
        for _ in range(draw(st.integers(0, 3))):
            chosen = draw(_subset(actions))
            if chosen:
                out.append({"agent": draw(st.sampled_from(a_states)), "environment": draw(st.sampled_from(e_states)),
                            "actions": chosen})
        return out

    a_actions = sorted({t["action"] for t in agent["transitions"]})
    e_actions = sorted({t["action"] for t in env["transitions"]}) + (["epsilon"] if env.get("silent", "epsilon") else [])
    interaction = {"resources": draw(st.booleans()), "agent_blocked": rows(a_actions),
                   "environment_blocked": rows(e_actions)}
    kind = draw(st.sampled_from(["reach", "visit_all", "visit_in_order", "fsa"]))
    if kind == "fsa":
        reads = draw(st.sampled_from(["actions", "states"]))
        symbols = a_states if reads == "states" else a_actions + e_actions
        k = draw(st.integers(1, 3))
        t_states = [f"s{i}" for i in range(k)]
        transitions = [{"from": s, "symbol": y, "to": draw(st.sampled_from(t_states))}
                       for s in t_states for y in symbols if draw(st.booleans())]
        initial: Any = (draw(st.lists(st.sampled_from(t_states), min_size=1, unique=True)) if draw(st.booleans())
                        else {q: draw(st.sampled_from(t_states)) for q in a_states if draw(st.booleans())} or
                        {a_states[0]: t_states[0]})
        task: dict[str, Any] = {"fsa": {"states": t_states, "initial": initial, "reads": reads,
                                        "final": draw(st.lists(st.sampled_from(t_states), min_size=1, unique=True)),
                                        "missing": draw(st.sampled_from(["reject", "stay"])),
                                        "transitions": transitions}}
    elif kind == "visit_in_order":
        task = {kind: draw(st.lists(st.sampled_from(a_states), min_size=1, max_size=3))}
    else:
        task = {kind: draw(st.lists(st.sampled_from(a_states), min_size=1, unique=True))}
    return to_spec({"agent": agent, "environment": env, "interaction": interaction, "task": task})


def naive_product(model: Model) -> tuple[set, set, set, set]:
    """(states, edges (src, action name, dst, switch), Q0, F) of the reachable game, by BFS."""
    spec, agent, env, task = model.spec, model.agent, model.environment, model.task
    inter = spec.interaction
    m1, m2 = len(agent.actions), len(env.actions)
    table1 = {(r.agent, r.environment, a) for r in inter.agent_blocked for a in r.actions}
    table2 = {(r.agent, r.environment, a) for r in inter.environment_blocked for a in r.actions}

    def u2(q2: int, q1: int) -> set[int]:  # agent actions blocked at q1 while the environment is in q2
        return {a for a in range(m1)
                if (inter.resources and agent.uses.get((q1, a), frozenset()) & env.blocks[q2])
                or (agent.states[q1], env.states[q2], agent.actions[a]) in table1}

    def u1(q1: int, q2: int) -> set[int]:
        return {b for b in range(m2)
                if (inter.resources and env.uses.get((q2, b), frozenset()) & agent.blocks[q1])
                or (agent.states[q1], env.states[q2], env.actions[b]) in table2}

    def step_task(qs: int, symbol: int) -> int:
        return int(task.next[qs, symbol])

    start = {(int(q1), int(q2), 1, qs) for q1 in agent.initial for q2 in env.initial
             for qs in np.flatnonzero(task.initial[q1])}
    seen, edges, queue = set(start), set(), deque(start)
    while queue:
        q1, q2, c, qs = state = queue.popleft()
        moves = []
        if c == 1:
            for a in range(m1):
                t1 = int(agent.next[q1, a])
                if t1 >= 0 and a not in u2(q2, q1):
                    nq = step_task(qs, t1 if task.reads == "states" else a)
                    moves.append((agent.actions[a], (t1, q2, 0, nq), -1))
        else:
            for b in range(m2):
                t2 = int(env.next[q2, b])
                if t2 >= 0 and b not in u1(q1, q2):
                    nq = qs if task.reads == "states" else step_task(qs, m1 + b)
                    moves.append((env.actions[b], (q1, t2, 1, nq), q2 * m2 + b))
        for name, target, switch in moves:
            if target[3] < 0:
                continue  # the task automaton rejects the move
            edges.add((state, name, target, switch))
            if target not in seen:
                seen.add(target)
                queue.append(target)
    final = {s for s in seen if s[2] == 0 and task.final[s[3]]}
    return seen, edges, start, final


def canonical(game: Game) -> tuple[set, set, set, set]:
    comp = [tuple(row) for row in game.components.tolist()]
    src = np.repeat(np.arange(game.n_states), np.diff(game.indptr))
    edges = {(comp[s], game.action_names[a], comp[t], w)
             for s, a, t, w in zip(src.tolist(), game.actions.tolist(), game.targets.tolist(), game.switch.tolist(), strict=True)}
    return (set(comp), edges, {comp[q] for q in game.initial.tolist()}, {comp[q] for q in np.flatnonzero(game.final)})


def check_layout(game: Game) -> None:
    widest = max(len(game.agent_states), len(game.environment_states), len(game.task_states), 2)
    assert game.components.dtype == narrowest_int(widest) and game.targets.dtype == np.int32
    assert game.actions.dtype == narrowest_int(len(game.action_names)) and game.indptr.dtype == np.int32
    assert game.switch.dtype == np.int32 and game.initial.dtype == np.int32
    assert game.indptr[0] == 0 and game.indptr[-1] == game.n_transitions and np.all(np.diff(game.indptr) >= 0)
    for q in range(game.n_states):  # each state's edges in action order, one per action
        assert np.all(np.diff(game.actions[game.indptr[q]:game.indptr[q + 1]]) > 0)
    assert len(set(map(tuple, game.components.tolist()))) == game.n_states
    for array in (game.components.key, game.components.turn, game.indptr, game.targets, game.actions, game.switch, game.final):
        assert not array.flags.writeable


@settings(max_examples=60, deadline=None)
@given(spec=specs())
def test_matches_naive_product(spec: Spec) -> None:
    model = build_model(spec)
    try:
        game = compile_game(model)
    except CompileError as error:
        assert "no initial state" in str(error)
        assert not naive_product(model)[2]
        return
    check_layout(game)
    assert canonical(game) == naive_product(model)


@settings(max_examples=60, deadline=None)
@given(spec=specs())
def test_hash_map_gives_identical_arrays(spec: Spec) -> None:
    model = build_model(spec)
    try:
        dense = compile_game(model)
    except CompileError:
        return
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(product, "DENSE_MAX_SPACE", 0)
        sparse = compile_game(model)
    for field in ("components", "indptr", "targets", "actions", "switch", "initial", "final"):
        assert np.array_equal(getattr(dense, field), getattr(sparse, field)), field


FIELDS = ("components", "indptr", "targets", "actions", "switch", "initial", "final")


@pytest.mark.skipif(not numba_available(), reason="no numba")
@settings(max_examples=80, deadline=None)
@given(spec=specs(), data=st.data())
def test_compiled_expansion_gives_identical_arrays(spec: Spec, data: st.DataObject) -> None:
    # The kernels of game.product_kernels against the numpy expansion, with and without an
    # environment projection (the learner's hypotheses), on a dense and a hashed id map, and
    # with chunks small enough that a layer spans several.
    model = build_model(spec)
    n2 = model.environment.n_states
    projection = data.draw(st.one_of(st.none(), st.lists(st.integers(0, n2 - 1), min_size=n2, max_size=n2)))
    interaction = model.interaction
    if data.draw(st.booleans()):  # resources only: the interaction the kernels handle themselves
        interaction = replace(interaction, agent=replace(interaction.agent, table=interaction.agent.table[:0]),
                              environment=replace(interaction.environment, table=interaction.environment.table[:0]))
    args = (model.agent, model.environment, interaction, model.task)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(product, "CHUNK_STATES", data.draw(st.sampled_from([1, 3, 1 << 15])))
        patch.setattr(product, "DENSE_MAX_SPACE", data.draw(st.sampled_from([0, product.DENSE_MAX_SPACE])))
        try:
            plain = product.compile_game(*args, environment_projection=projection, backend="numpy")
        except CompileError:
            return
        fast = product.compile_game(*args, environment_projection=projection, backend="numba")
    for field in FIELDS:
        assert np.array_equal(getattr(plain, field), getattr(fast, field)), field
        assert getattr(plain, field).dtype == getattr(fast, field).dtype, field


@pytest.mark.skipif(not numba_available(), reason="no numba")
def test_compiled_expansion_stops_at_max_states() -> None:
    model = build_model(to_spec(grid_spec(3)))
    args = (model.agent, model.environment, model.interaction, model.task)
    full = product.compile_game(*args, backend="numba").n_states
    with pytest.raises(CompileError, match=f"more than {full - 1:,} reachable states"):
        product.compile_game(*args, max_states=full - 1, backend="numba")
    assert product.compile_game(*args, max_states=10**30, backend="numba").n_states == full  # past int64: no limit


@pytest.mark.parametrize("data", [grid_spec(3), grid_spec(3, 2, "visit"), rooms_spec(2, 3, 2), rooms_spec(2, 2, 1, "reach")],
                         ids=["grid", "grid-k2-visit", "rooms", "rooms-reach"])
def test_families_match_naive_product(data: dict) -> None:
    model = build_model(to_spec(data))
    game = compile_game(model)
    check_layout(game)
    assert canonical(game) == naive_product(model)


def test_max_states_fires_before_the_layer_is_stored() -> None:
    model = build_model(to_spec(grid_spec(3)))
    full = compile_game(model).n_states
    assert compile_game(model, max_states=full).n_states == full
    with pytest.raises(CompileError, match=f"more than {full - 1:,} reachable states"):
        compile_game(model, max_states=full - 1)
    with pytest.raises(CompileError, match="Q0 alone has 1 states"):
        compile_game(model, max_states=0)


def test_huge_sparse_space_uses_the_hash_map() -> None:
    # |Q1| x |Q2| x |Qs| x 2 = 5000 * 5000 * 2 * 2 > 2^26 keys, of which 9 are reachable.
    states = [f"q{i}" for i in range(5000)]
    spec = to_spec({
        "agent": {"states": states, "initial": ["q0"], "transitions": [["q0", "go", "q1"], ["q1", "go", "q0"]]},
        "environment": {"states": states, "initial": ["q5"], "transitions": [["q5", "move", "q6"]]},
        "task": {"reach": ["q1"]},
    })
    model = build_model(spec)
    assert model.agent.n_states * model.environment.n_states * model.task.n_states * 2 > product.DENSE_MAX_SPACE
    game = compile_game(model)
    assert canonical(game) == naive_product(model)
    assert game.n_states == 9  # of 10^8 keys
