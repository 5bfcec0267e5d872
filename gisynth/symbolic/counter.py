"""The environment's counter-strategy on BDDs: its winning region and a winning strategy there.

Stage: ``SymbolicGame`` -> ``SymbolicStrategy`` with ``player`` "environment", the dual game's
strategy as ``solve.counter`` builds it on arrays: against reach it keeps the play outside
Attr(F); against safety it attracts to the unsafe states and the stuck players it wins (its
rings are its ranks, ring 0 where the agent has lost already); against persist (co-Büchi) it
attracts, inside its region, to the states outside the persist set (and the lost and stuck
ones), and from there stays in its region: its rings are the turns it needs at most to push the
play out again, as the explicit ranks; against Büchi, parity and GR(1) with one assumption the
strategies of ``symbolic.strategy_infinite`` (co-Büchi, Zielonka's twice). Against GR(1) with
several assumptions it refuses (that strategy needs a memory). Its controller starts after the
agent's first move from a lost initial state (the environment moves second), as
``control.counter_table``'s does.
"""

from __future__ import annotations

from gisynth.symbolic.attractor import safety
from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.game import SymbolicGame
from gisynth.symbolic.solve import solve_game
from gisynth.symbolic.strategy import SymbolicStrategy, covering
from gisynth.symbolic.strategy_infinite import infinite_split
from gisynth.symbolic.strategy_moves import Mover, attract_rings, union


def counter_strategy(game: SymbolicGame) -> SymbolicStrategy:
    """The environment's strategy against the game's task and its covered states (module docstring).

    Raises
    ------
    CompileError
        Against GR(1) with several assumptions (``symbolic.strategy_infinite``).
    """
    m, task = game.manager, game.task
    states = game.reachable()
    env = Mover(game, "environment")
    stuck = states & ~(game.pre("agent", states) | game.pre("environment", states))
    rings: tuple[BDD, ...] = ()
    if task.kind == "reach":
        region = states & ~solve_game(game, states)[0]
        moves, ends = env.stay(region, region), region & stuck
    elif task.kind == "safety":
        region = states & ~safety(game, task.marks, states)
        rings = tuple(attract_rings(game, "environment", region & (task.marks | stuck), states))
        region = union(list(rings), m.false)
        moves, ends = env.descend(list(rings)), rings[0] | (region & stuck)
    elif task.kind == "cobuchi":
        region = states & ~solve_game(game, states)[0]
        rings = tuple(attract_rings(game, "environment", region & (~task.marks | task.lost | stuck), region))
        moves, ends = env.descend(list(rings)) | env.stay(rings[0], region), region & stuck
    else:
        split = infinite_split(game, states, "environment")
        region, moves = split.won["environment"], split.moves["environment"]
        ends = region & stuck
    lost = game.initial & region
    starts = (lost & ~game.turn) | game.post("agent", lost)
    return covering(game, "environment", region, rings, moves, ends, starts)
