"""GR(1) with one guarantee on BDDs: the three-nested fixpoint of ``solve.gr1`` over sets.

Stage: a total subgame (``symbolic.solve`` removes the dead ends first) + the guarantee J (the
patrol counter's "round") and the assumptions A_i -> the agent's winning states:

    W = νZ. μY. ∨_i νX. (J ∧ cpre(Z)) ∨ cpre(Y) ∨ (¬A_i ∧ cpre(X))

(Piterman, Pnueli, Sa'ar 2006; omega's ``gr1.py`` computes the same with one Z per guarantee,
here the counter in the task makes the guarantees one). cpre(S) is the agent states with a move
into S and the environment states with moves only into S, inside the subgame.
"""

from __future__ import annotations

from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.game import SymbolicGame


def cpre(game: SymbolicGame, target: BDD, within: BDD) -> BDD:
    """The states of ``within`` whose player to move forces the next state into ``target``."""
    forced = game.pre("environment", target) & ~game.pre("environment", within & ~target)
    return within & (game.pre("agent", target) | forced)


def gr1(game: SymbolicGame, guarantee: BDD, assumptions: tuple[BDD, ...], within: BDD) -> BDD:
    """The states of ``within`` the agent wins (module docstring)."""
    m = game.manager
    z = within
    while True:
        start = guarantee & cpre(game, z, within)
        y = m.false
        while True:
            reach = start | cpre(game, y, within)
            grown = reach if not assumptions else m.false   # no assumption: Büchi
            for avoided in assumptions:
                x = within
                while True:
                    shrunk = reach | (~avoided & cpre(game, x, within))
                    if shrunk == x:
                        break
                    x = shrunk
                grown = grown | x
            if grown == y:
                break
            y = grown
        if y == z:
            return z
        z = y
