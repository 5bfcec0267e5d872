"""Parity games on BDDs by Zielonka's recursive algorithm, as ``solve.parity`` does on arrays.

Stage: a total subgame (``symbolic.solve`` removes the dead ends first) + the states of each
priority -> the agent's winning states (``zielonka``), or both players' regions and strategies
(``zielonka_split``). Max-parity, the agent Even (PGSolver's and oink's convention): with d the
top priority present and p its player, A = Attr_p(d); solve the rest; if the opponent o wins
nothing there, p wins everything (it attracts to d, moves from d anywhere in the subgame, and
plays the rest's strategy elsewhere); otherwise o wins B = Attr_o(W_o) in the whole subgame too
(attracting to W_o, and its strategy of the rest inside it), and the recursion goes on without B.
The depth is at most the number of priorities.
"""

from __future__ import annotations

from dataclasses import dataclass

from gisynth.symbolic.attractor import PLAYERS, attract
from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.game import SymbolicGame
from gisynth.symbolic.strategy_moves import Mover, attract_rings, union


@dataclass(frozen=True, eq=False)
class Split:
    """Each player's winning states and its moves there (``symbolic.strategy_moves``), by player
    name; without movers the moves are all false."""

    won: dict[str, BDD]
    moves: dict[str, BDD]


def zielonka(game: SymbolicGame, priorities: tuple[tuple[int, BDD], ...], within: BDD) -> BDD:
    """The states of ``within`` the agent wins (``priorities``: (priority, its states), any order)."""
    return zielonka_split(game, priorities, within, strategies=False).won["agent"]


def zielonka_split(game: SymbolicGame, priorities: tuple[tuple[int, BDD], ...], within: BDD,
                   strategies: bool = True) -> Split:
    """Both players' regions in ``within``, with their winning strategies when ``strategies``."""
    movers = {p: Mover(game, p) for p in PLAYERS} if strategies else None
    return _solve(game, tuple(sorted(priorities, key=lambda p: -p[0])), within, movers)


def _attract(game: SymbolicGame, player: str, target: BDD, within: BDD,
             movers: dict[str, Mover] | None) -> tuple[BDD, BDD]:
    """(Attr_player(target) in ``within``, the player's attractor moves there, false without movers)."""
    if movers is None:
        return attract(game, player, target, within), game.manager.false
    rings = attract_rings(game, player, target, within)
    return union(rings, game.manager.false), movers[player].descend(rings)


def _solve(game: SymbolicGame, priorities: tuple[tuple[int, BDD], ...], within: BDD,
           movers: dict[str, Mover] | None) -> Split:
    m = game.manager
    top = next(((d, states & within) for d, states in priorities if (states & within) != m.false), None)
    if top is None:
        return Split({p: m.false for p in PLAYERS}, {p: m.false for p in PLAYERS})
    d, states = top
    player, other = ("agent", "environment") if d % 2 == 0 else ("environment", "agent")
    attracted, attracting = _attract(game, player, states, within, movers)
    inner = _solve(game, priorities, within & ~attracted, movers)
    lost = inner.won[other]
    if lost == m.false:
        onward = m.false if movers is None else movers[player].stay(states, within)
        return Split({player: within, other: m.false}, {player: inner.moves[player] | attracting | onward, other: m.false})
    escaped, escaping = _attract(game, other, lost, within, movers)
    after = _solve(game, priorities, within & ~escaped, movers)
    return Split({player: after.won[player], other: after.won[other] | escaped},
                 {player: after.moves[player], other: after.moves[other] | inner.moves[other] | escaping})
