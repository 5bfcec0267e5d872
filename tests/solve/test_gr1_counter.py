"""The environment's counter-strategy against GR(1) (``solve.gr1_counter``), checked by a plain
one-player reference: with it fixed on the game beside its counter, the agent has no play that
satisfies "every assumption infinitely often => the guarantee infinitely often" from any state
of the environment's region (no cycle through J, no cycle that misses an assumption, no end it
wins), and the regions are the complement of the agent's GR(1) solver's, for every counter."""

from __future__ import annotations

from typing import Any

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from one_player_reference import fixed
from random_specs import hoa_folder, random_specs  # noqa: F401 (a fixture)
from test_gr1 import own_environment_states
from test_objective import objective_games, own_task_states

import gisynth
from gisynth.automata.acceptance import Acceptance
from gisynth.families import to_spec
from gisynth.game.build import game_from_edges
from gisynth.game.compiled import AGENT, ENVIRONMENT, Game
from gisynth.solve.attractor import DEAD_END_RULES, PAPERS_RULE
from gisynth.solve.counter import counter_strategy
from gisynth.solve.objective import region_of, solve_objective


def _reach(succ: list[list[int]], s: int, inside: set[int]) -> set[int]:
    """The states of ``inside`` that ``s`` reaches in one step or more through ``inside``."""
    out: set[int] = set()
    todo = [t for t in succ[s] if t in inside]
    while todo:
        t = todo.pop()
        if t not in out:
            out.add(t)
            todo.extend(u for u in succ[t] if u in inside)
    return out


def _on_a_cycle(succ: list[list[int]], states: set[int], inside: set[int]) -> bool:
    """Whether some state of ``states`` reaches itself through ``inside``."""
    return any(s in _reach(succ, s, inside) for s in states)


def agent_can_win(product: Game, succ: list[list[int]], start: int, base: np.ndarray, guarantee: np.ndarray,
                  assumptions: list[np.ndarray], stuck_wins: bool) -> bool:
    """Whether the agent, choosing every move of ``succ`` (the environment's fixed), has a play
    from ``start`` with J infinitely often, or some A_i finitely often, or an end it wins
    (``base[p]``: the game's state under product state p)."""
    lost = product.lost if product.lost is not None else np.zeros(product.n_states, dtype=bool)
    seen, stack = {start}, [start]
    while stack:  # the play ends at a lost state or a dead end
        q = stack.pop()
        if not lost[q]:
            fresh = [t for t in succ[q] if t not in seen]
            seen.update(fresh)
            stack.extend(fresh)
    if any(not lost[q] and not succ[q] and int(product.turn[q]) != AGENT and stuck_wins for q in seen):
        return True
    live = {q for q in seen if not lost[q] and succ[q]}
    if _on_a_cycle(succ, {s for s in live if guarantee[base[s]]}, live):
        return True
    return any(_on_a_cycle(succ, inside, inside) for inside in ({q for q in live if not a[base[q]]} for a in assumptions))


def check_counter(game: Game, acceptance: Acceptance, outcome: Any, dead_ends: str) -> None:
    counter = counter_strategy(game, region_of(outcome, dead_ends), outcome)
    memory = counter.memory
    assert memory is not None
    product = memory.game
    base = memory.states(np.arange(product.n_states))
    assert (counter.winning == ~outcome.winning[base]).all()  # determinacy, whatever the counter
    assumptions = [np.asarray(a)[game.components[:, 1]] for a in acceptance.assume]
    guarantee = np.asarray(acceptance.marks)[game.components[:, 3]]
    for p in np.flatnonzero(counter.move >= 0):  # the environment's own, enabled, staying in its region
        f = int(counter.move[p])
        assert product.source[f] == p and int(product.turn[p]) == ENVIRONMENT and counter.winning[product.targets[f]]
        assert counter.edge_mask is None or counter.edge_mask[f]
    succ = fixed(product, counter.edge_mask, counter.move, ENVIRONMENT)
    for p in np.flatnonzero(counter.winning):
        assert not agent_can_win(product, succ, int(p), base, guarantee, assumptions, dead_ends == PAPERS_RULE), \
            product.label(int(p))


@settings(max_examples=80, deadline=None)
@given(case=objective_games(max_states=7), dead_ends=st.sampled_from(DEAD_END_RULES), data=st.data())
def test_the_gr1_counter_strategy_leaves_the_agent_no_winning_play(case, dead_ends, data):
    game, values, mask = case
    game = own_environment_states(game)
    n = game.n_states
    m = data.draw(st.integers(0, 3))
    assumptions = tuple(np.array(data.draw(st.lists(st.booleans(), min_size=n, max_size=n))) for _ in range(m))
    acceptance = Acceptance("gr1", values % 2 == 1, assume=assumptions)
    outcome = solve_objective(game, acceptance, mask, dead_ends=dead_ends)
    check_counter(game, acceptance, outcome, dead_ends)


@settings(max_examples=30, deadline=None)
@given(data=st.data())
def test_the_gr1_counter_strategy_of_a_random_spec(hoa_folder, data):
    spec, _, _ = data.draw(random_specs(hoa_folder, forms=("patrol",), avoiding=data.draw(st.booleans())))
    env_states = list(spec["environment"]["states"])
    spec["task"]["assume"] = data.draw(st.lists(st.sampled_from(env_states), min_size=1, max_size=3))
    solution = gisynth.solve_spec(to_spec(spec))
    assert solution.outcome is not None and solution.outcome.acceptance.kind == "gr1"
    check_counter(solution.game, solution.outcome.acceptance, solution.outcome, spec["task"]["dead_ends"])


def test_the_environment_alternates_between_its_assumptions() -> None:
    # one environment state e choosing a (A_0) or b (A_1), both back to e, J nowhere: the
    # environment wins only by alternating, which a memoryless strategy on the game cannot do
    game = own_environment_states(own_task_states(game_from_edges([0, 0, 0], [(0, 1), (0, 2), (1, 0), (2, 0)],
                                                                  [False] * 3)))
    acceptance = Acceptance("gr1", np.zeros(3, dtype=bool), assume=(np.array([False, True, False]),
                                                                    np.array([False, False, True])))
    outcome = solve_objective(game, acceptance)
    check_counter(game, acceptance, outcome, PAPERS_RULE)
    counter = counter_strategy(game, region_of(outcome), outcome)
    assert counter.memory is not None and counter.memory.size == 2
    first, second = (int(counter.memory.game.targets[counter.move[p]]) for p in (0, 1))
    assert {first // 2, second // 2} == {1, 2}   # counter 0 heads for a, counter 1 for b
