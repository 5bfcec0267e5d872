"""The symbolic backend's strategies as ``StrategyTable``s: their covered states listed.

Stage: ``SymbolicStrategy`` -> ``StrategyTable`` over a ``Game`` holding only the covered
states: each state of the strategy's player with its one move, the first of its actions in the
spec's order that the strategy allows (the tie ``solve.strategy.first_choice`` breaks the same
way), each state of the other player with every move it has. So ``report.controller`` writes it
as json, python or mealy (and ``report.export_dot`` draws a counter-strategy) as it writes the
explicit backend's: the agent's (``export strategy``) and the environment's (``symbolic.counter``,
``export counterstrategy``). Listing is the one step that enumerates: past ``max_states``
covered states it refuses in one line, and the BDD file (``report.strategy_bdd``) is the form
without a limit.
"""

from __future__ import annotations

import numpy as np

from gisynth.errors import CompileError, SolveError
from gisynth.game.compiled import AGENT, ENVIRONMENT, Game
from gisynth.game.packed import PackedStates
from gisynth.solve.attractor import DEAD_END_RULES, Region
from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.game import TURN
from gisynth.symbolic.strategy import SymbolicStrategy
from gisynth.symbolic.strategy_moves import Mover, union
from gisynth.control.strategy_table import StrategyTable


def symbolic_strategy_table(strategy: SymbolicStrategy, max_states: int) -> StrategyTable:
    """The covered part of ``strategy`` as a table (module docstring).

    Raises
    ------
    SolveError
        When the player wins no initial state, or more than ``max_states`` states are covered.
    CompileError
        For several environment players, whose joint moves the symbolic backend never names (a
        move of the environment that none of its actions' relations holds).
    """
    game, m = strategy.game, strategy.game.manager
    movers = {"agent": Mover(game, "agent"), "environment": Mover(game, "environment")}
    if (movers["environment"].step & ~union(list(game.environment.moves), m.false)) != m.false:
        raise CompileError("a strategy table of several environment players needs their joint moves, which the "
                           "symbolic backend never lists",
                           hint="export strategy --format bdd, or --backend explicit" if strategy.player == "agent" else "use --backend explicit")
    if (game.initial & strategy.winning) == m.false:
        raise SolveError("no initial state is winning: there is no winning strategy to export" if strategy.player == "agent"
                         else "every initial state is won by the agent: the environment has no winning strategy to export")
    covered = game.count(strategy.covered)
    if covered > max_states:
        raise SolveError(f"the strategy's winning moves cover {covered:,} states, more than --max-states "
                         f"{max_states:,}", hint="raise --max-states, or export --format bdd")
    bits = game.state_bits
    turn = TURN.bits()[0]
    actions = {"agent": (0, game.agent.moves), "environment": (len(game.agent.actions), game.environment.moves)}
    ids: dict[tuple[bool, ...], int] = {}
    states: list[dict[str, bool]] = []

    def state_id(assignment: dict[str, bool]) -> int:
        key = tuple(assignment[b] for b in bits)
        if key not in ids:
            ids[key] = len(states)
            states.append(assignment)
        return ids[key]

    start_ids = [state_id(a) for a in sorted(m.assignments(strategy.starts, bits), key=lambda a: game.describe(a))]
    edges: list[list[tuple[int, int]]] = []   # per state: (action, target)
    while len(edges) < len(states):
        assignment = states[len(edges)]
        cube = m.cube(assignment)
        out: list[tuple[int, int]] = []
        if (strategy.ends & cube) == m.false:
            who = "agent" if assignment[turn] else "environment"
            first, moves = actions[who]
            mover = movers[who]
            for a, via in enumerate(moves):
                if who == strategy.player:
                    after = strategy.entered(cube, via)
                    if after != m.false:
                        out.append((first + a, state_id(next(m.assignments(after, bits)))))
                        break
                else:
                    out += [(first + a, state_id(t)) for t in m.assignments(mover.entered(mover.step, cube, via), bits)]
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
    player = AGENT if strategy.player == "agent" else ENVIRONMENT
    move = np.full(len(states), -1, dtype=np.int64)
    for q, out in enumerate(edges):
        if out and components[q, 2] == player:
            move[q] = indptr[q]
    rule = next(r for r in DEAD_END_RULES if r == game.dead_ends)
    region = Region(np.ones(len(states), dtype=bool), rank, None, rule)
    return StrategyTable(compiled, region, move, np.ones(len(states), dtype=bool), ends, np.array(starts, dtype=np.int64),
                         game.task.kind, player, game.count(game.reachable()))
