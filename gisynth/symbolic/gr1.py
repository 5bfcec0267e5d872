"""GR(1) with one guarantee on BDDs: the three-nested fixpoint of ``solve.gr1`` over sets.

Stage: a total subgame (``symbolic.solve`` removes the dead ends first) + the guarantee J (the
patrol counter's "round") and the assumptions A_i -> the agent's winning states:

    W = νZ. μY. ∨_i νX. (J ∧ cpre(Z)) ∨ cpre(Y) ∨ (¬A_i ∧ cpre(X))

(Piterman, Pnueli, Sa'ar 2006; omega's ``gr1.py`` computes the same with one Z per guarantee,
here the counter in the task makes the guarantees one). cpre(S) is the agent states with a move
into S and the environment states with moves only into S, inside the subgame. ``gr1_rings`` keeps
the last μY's rings, each ring's start and its X_i, from which ``symbolic.strategy_infinite``
builds the agent's strategy as omega and slugs extract it.
"""

from __future__ import annotations

from dataclasses import dataclass

from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.game import SymbolicGame


def cpre(game: SymbolicGame, target: BDD, within: BDD) -> BDD:
    """The states of ``within`` whose player to move forces the next state into ``target``."""
    forced = game.pre("environment", target) & ~game.pre("environment", within & ~target)
    return within & (game.pre("agent", target) | forced)


@dataclass(frozen=True, eq=False)
class Rings:
    """μY under the fixpoint Z = ``ys[-1]``: Y_0 = ∅ ⊆ Y_1 ⊆ ..., and for ring r >= 1 its start
    ``starts[r - 1]`` ((J ∧ cpre(Z)) ∨ cpre(Y_{r-1})) and its X_i (``xs[r - 1]``; the start alone
    when there is no assumption: Büchi)."""

    ys: list[BDD]
    starts: list[BDD]
    xs: list[list[BDD]]


def _mu_y(game: SymbolicGame, z: BDD, guarantee: BDD, assumptions: tuple[BDD, ...], within: BDD, keep: bool) -> Rings:
    """μY under ``z``; without ``keep`` only the last Y (the solver's need: fewer live nodes)."""
    m = game.manager
    start = guarantee & cpre(game, z, within)
    rings = Rings([m.false], [], [])
    while True:
        reach = start | cpre(game, rings.ys[-1], within)
        level = [] if assumptions else [reach]
        for avoided in assumptions:
            x = within
            while True:
                shrunk = reach | (~avoided & cpre(game, x, within))
                if shrunk == x:
                    break
                x = shrunk
            level.append(x)
        grown = m.false
        for x in level:
            grown = grown | x
        if grown == rings.ys[-1]:
            return rings
        if not keep:
            rings.ys.clear()
        else:
            rings.starts.append(reach)
            rings.xs.append(level)
        rings.ys.append(grown)


def gr1_rings(game: SymbolicGame, guarantee: BDD, assumptions: tuple[BDD, ...], within: BDD,
              keep: bool = True) -> Rings:
    """The rings of the greatest fixpoint Z, the agent's winning states ``ys[-1]`` (module docstring)."""
    z = within
    while True:
        rings = _mu_y(game, z, guarantee, assumptions, within, keep)
        if rings.ys[-1] == z:
            return rings
        z = rings.ys[-1]


def gr1(game: SymbolicGame, guarantee: BDD, assumptions: tuple[BDD, ...], within: BDD) -> BDD:
    """The states of ``within`` the agent wins (module docstring)."""
    return gr1_rings(game, guarantee, assumptions, within, keep=False).ys[-1]
