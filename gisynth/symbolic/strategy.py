"""A player's winning strategy as a BDD, and the states a play reaches under it.

Stage: ``SymbolicGame`` -> ``SymbolicStrategy``. ``moves`` relates each winning state of the
player to the states its winning moves enter (``symbolic.strategy_moves``: current bits x the
mover's next bits). The agent's (``winning_strategy``): for reach a move from ring i into W_{i-1}
(WS1*, eq. shortestws), for safety a move that stays in the winning region, for Büchi,
co-Büchi, parity and GR(1) the strategies of ``symbolic.strategy_infinite``, memoryless on the
product. The environment's (``symbolic.counter``) is the same object with ``player``
"environment". ``covered`` are the states a play reaches from ``starts`` when the player moves
so and the other any way, up to where the play is over (``ends``: the target, a stuck player),
as ``control.strategy_table`` covers the explicit strategy. Nothing is enumerated;
``control.symbolic_table`` lists ``covered`` when a table is asked for.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from gisynth.symbolic.attractor import PLAYERS, attractor, safety
from gisynth.symbolic.bdd import BDD, full_table_is_an_error
from gisynth.symbolic.game import SymbolicGame
from gisynth.symbolic.strategy_infinite import infinite_split
from gisynth.symbolic.strategy_moves import Mover, union


@dataclass(frozen=True, eq=False)
class SymbolicStrategy:
    game: SymbolicGame
    player: str                 # "agent", or "environment" for a counter-strategy
    winning: BDD                # the player's winning states (reachable ones)
    rings: tuple[BDD, ...]      # its ranks where the objective has them (reach; safety's counter)
    moves: BDD                  # the player's states, current bits x the mover's next bits
    ends: BDD                   # winning states where the play is over
    starts: BDD                 # where its controller starts (the agent: the winning initial states)
    covered: BDD

    def entered(self, source: BDD, via: BDD | None = None) -> BDD:
        """The states the strategy's moves from ``source`` (the player's states) enter, by the
        action whose relation is ``via`` (``SymbolicPlayer.moves``) or by any."""
        return Mover(self.game, self.player).entered(self.moves, source, via)


def covering(game: SymbolicGame, player: str, winning: BDD, rings: tuple[BDD, ...], moves: BDD, ends: BDD,
             starts: BDD) -> SymbolicStrategy:
    """The strategy with its covered states: from ``starts``, the player's moves and every move of
    the other player, layer by layer, up to ``ends``."""
    m = game.manager
    other = PLAYERS[1 - PLAYERS.index(player)]
    strategy = SymbolicStrategy(game, player, winning, rings, moves, ends, starts, m.false)
    covered = frontier = starts
    while frontier != m.false:
        live = frontier & ~ends
        frontier = (strategy.entered(live) | game.post(other, live)) & ~covered
        covered = covered | frontier
    return SymbolicStrategy(game, player, winning, rings, moves, ends, starts, covered)


def winning_strategy(game: SymbolicGame) -> SymbolicStrategy:
    """The agent's strategy for the game's task and its covered states (module docstring)."""
    m, task = game.manager, game.task
    states = game.reachable()
    agent = Mover(game, "agent")
    stuck = ~game.turn & ~game.pre("environment", m.true)
    rings: tuple[BDD, ...] = ()
    if task.kind == "reach":
        rings = tuple(attractor(game, states & ~game.turn & task.final, states))
        won, moves = union(list(rings), m.false), agent.descend(list(rings))
        ends = rings[0] | (won & stuck)
    elif task.kind == "safety":
        won = safety(game, task.marks, states)
        moves, ends = agent.stay(won, won), won & stuck
    else:
        split = infinite_split(game, states, "agent")
        won, moves = split.won["agent"], split.moves["agent"]
        ends = won & stuck
    return covering(game, "agent", won, rings, moves, ends, game.initial & won)


def bounded(build: Callable[[SymbolicGame], SymbolicStrategy], game: SymbolicGame) -> SymbolicStrategy:
    """``build(game)`` (``winning_strategy``, ``symbolic.counter.counter_strategy``), a full node
    table as the one-line error ``symbolic.solution.solve_symbolic`` gives.

    Raises
    ------
    SolveError
        When the BDDs outgrow the manager's node table.
    """
    with full_table_is_an_error():
        return build(game)
