"""The symbolic backend's winning strategy as a ``StrategyTable``: its covered states listed.

Stage: ``SymbolicStrategy`` -> ``StrategyTable`` over a ``Game`` holding only the covered
states: each agent state with its one move, the first of its actions in the spec's order that
the strategy allows (the tie ``solve.strategy.first_choice`` breaks the same way), each
environment state with every move it has. So ``report.controller`` writes it as json, python or
mealy as it writes the explicit backend's, and covers the same states. Listing is the one step
that enumerates: past ``max_states`` covered states it refuses in one line, and the BDD file
(``report.strategy_bdd``) is the form without a limit.
"""

from __future__ import annotations

import numpy as np

from gisynth.errors import CompileError, SolveError
from gisynth.game.compiled import Game
from gisynth.game.packed import PackedStates
from gisynth.solve.attractor import DEAD_END_RULES, Region
from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.encoding import current, to_current
from gisynth.symbolic.game import TURN
from gisynth.symbolic.strategy import SymbolicStrategy
from gisynth.control.strategy_table import StrategyTable


def symbolic_strategy_table(strategy: SymbolicStrategy, max_states: int) -> StrategyTable:
    """The covered part of ``strategy`` as a table (module docstring).

    Raises
    ------
    SolveError
        When no initial state is winning, or more than ``max_states`` states are covered.
    CompileError
        For several environment players, whose joint moves the symbolic backend never names.
    """
    game, m = strategy.game, strategy.game.manager
    if not game.environment.actions:
        raise CompileError("a strategy table of several environment players needs their joint moves, which the "
                           "symbolic backend never lists", hint="export strategy --format bdd, or --backend explicit")
    starts = game.initial & strategy.winning
    if starts == m.false:
        raise SolveError("no initial state is winning: there is no winning strategy to export")
    covered = game.count(strategy.covered)
    if covered > max_states:
        raise SolveError(f"the strategy's winning moves cover {covered:,} states, more than --max-states "
                         f"{max_states:,}", hint="raise --max-states, or export --format bdd")
    bits = game.state_bits
    turn = TURN.bits()[0]
    env_step = ~game.turn & game.agent.states & game.environment.states
    for relation in game.environment_steps.relations:
        env_step = env_step & relation
    env_fields = game.environment.fields

    def replies(cube: BDD, via: BDD) -> BDD:
        after = m.and_exists(m.restrict(cube & env_step, {turn: False}), via, current(env_fields))
        return m.rename(after, to_current(env_fields)) & game.turn

    ids: dict[tuple[bool, ...], int] = {}
    states: list[dict[str, bool]] = []

    def state_id(assignment: dict[str, bool]) -> int:
        key = tuple(assignment[b] for b in bits)
        if key not in ids:
            ids[key] = len(states)
            states.append(assignment)
        return ids[key]

    start_ids = [state_id(a) for a in sorted(m.assignments(starts, bits), key=lambda a: game.describe(a))]
    edges: list[list[tuple[int, int]]] = []   # per state: (action, target)
    n_agent = len(game.agent.actions)
    while len(edges) < len(states):
        assignment = states[len(edges)]
        cube = m.cube(assignment)
        out: list[tuple[int, int]] = []
        if (strategy.ends & cube) == m.false:
            if assignment[turn]:
                for a, via in enumerate(game.agent.moves):
                    after = strategy.entered(cube, via)
                    if after != m.false:
                        out.append((a, state_id(next(m.assignments(after, bits)))))
                        break
            else:
                for b, via in enumerate(game.environment.moves):
                    out += [(n_agent + b, state_id(t)) for t in m.assignments(replies(cube, via), bits)]
        edges.append(out)
    return _table(strategy, states, edges, start_ids)


def _table(strategy: SymbolicStrategy, states: list[dict[str, bool]], edges: list[list[tuple[int, int]]],
           starts: list[int]) -> StrategyTable:
    game, m = strategy.game, strategy.game.manager
    names: tuple[dict[str, int], dict[str, int], dict[str, int]] = ({}, {}, {})
    components = np.zeros((len(states), 4), dtype=np.int32)
    rank = np.full(len(states), -1, dtype=np.int64)
    ends = np.zeros(len(states), dtype=bool)
    for q, assignment in enumerate(states):
        described = game.describe(assignment)
        cube = m.cube(assignment)
        a, e, t = (table.setdefault(name, len(table)) for table, name in zip(names, described))
        components[q] = (a, e, int(assignment[TURN.bits()[0]]), t)
        rank[q] = next((i for i, ring in enumerate(strategy.rings) if (ring & cube) != m.false), -1)
        ends[q] = (strategy.ends & cube) != m.false
    indptr = np.zeros(len(states) + 1, dtype=np.int64)
    indptr[1:] = np.cumsum([len(out) for out in edges])
    flat = [edge for out in edges for edge in out]
    actions = np.array([a for a, _ in flat], dtype=np.int32)
    targets = np.array([t for _, t in flat], dtype=np.int32)
    compiled = Game(PackedStates.of(components), indptr, targets, actions, np.array(starts, dtype=np.int32), rank == 0,
                    tuple(names[0]), tuple(names[1]), tuple(names[2]), game.agent.actions + game.environment.actions,
                    len(game.agent.actions))
    move = np.full(len(states), -1, dtype=np.int64)
    for q, out in enumerate(edges):
        if out and components[q, 2]:
            move[q] = indptr[q]
    rule = next(r for r in DEAD_END_RULES if r == game.dead_ends)
    region = Region(np.ones(len(states), dtype=bool), rank, None, rule)
    return StrategyTable(compiled, region, move, np.ones(len(states), dtype=bool), ends, np.array(starts, dtype=np.int64),
                         "reach" if strategy.rings else "safety", game_states=game.count(game.reachable()))
