"""Parity games on BDDs by Zielonka's recursive algorithm, as ``solve.parity`` does on arrays.

Stage: a total subgame (``symbolic.solve`` removes the dead ends first) + the states of each
priority -> the agent's winning states. Max-parity, the agent Even (PGSolver's and oink's
convention): with d the top priority present and p its player, A = Attr_p(d); solve the rest;
if the opponent o wins nothing there, p wins everything; otherwise o wins B = Attr_o(W_o) in the
whole subgame too, and the recursion goes on without B. The depth is at most the number of
priorities.
"""

from __future__ import annotations

from gisynth.symbolic.attractor import attract
from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.game import SymbolicGame


def zielonka(game: SymbolicGame, priorities: tuple[tuple[int, BDD], ...], within: BDD) -> BDD:
    """The states of ``within`` the agent wins (``priorities``: (priority, its states), any order)."""
    return _solve(game, tuple(sorted(priorities, key=lambda p: -p[0])), within)[0]


def _solve(game: SymbolicGame, priorities: tuple[tuple[int, BDD], ...], within: BDD) -> tuple[BDD, BDD]:
    """(the agent's, the environment's) winning states in ``within``."""
    m = game.manager
    top = next(((d, states & within) for d, states in priorities if (states & within) != m.false), None)
    if top is None:
        return m.false, m.false
    d, states = top
    player, other = ("agent", "environment") if d % 2 == 0 else ("environment", "agent")
    rest = within & ~attract(game, player, states, within)
    inner = _solve(game, priorities, rest)
    lost = inner[1] if player == "agent" else inner[0]
    if lost == m.false:
        return (within, m.false) if player == "agent" else (m.false, within)
    escaped = attract(game, other, lost, within)
    agent, env = _solve(game, priorities, within & ~escaped)
    return (agent | escaped, env) if other == "agent" else (agent, env | escaped)
