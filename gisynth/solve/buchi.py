"""Büchi and co-Büchi objectives by nested attractors, linear per iteration.

Stage: ``Subgame`` (total: every alive state has an alive enabled move; ``solve.objective``
removes dead ends first) + marks -> a player's winning states, strategies in
``Subgame.strategy``. The classic algorithm (Thomas 1995; Grädel, Thomas, Wilke, *Automata,
Logics, and Infinite Games*, ch. 2): in the current subgame let A = Attr_p(B). Its complement
T is a trap for p in which p can never reach B again, so the opponent wins T and everything
it can force into T: remove Attr_o(T) and repeat. When T is empty, p can reach B from every
state and, the subgame being a trap for the opponent, reach it again after every visit.
Each iteration is two attractors over the remaining subgame; there are at most |B| + 1.

Co-Büchi ("eventually stay in P forever") is the opponent's Büchi objective on the complement
of P, so one function serves both with the player as a parameter. Both strategies are
memoryless: p plays the last A's attractor edges and, from B, any move that stays in its
region; the opponent stays in each trap T and attracts to it from the rest of what it removed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth.solve.subgame import Subgame, opponent


@dataclass(frozen=True)
class BuchiResult:
    """Player ``player``'s winning states and the number of iterations the loop ran."""

    winning: np.ndarray
    iterations: int


def buchi(sub: Subgame, player: int, accepting: np.ndarray) -> BuchiResult:
    """Where ``player`` visits ``accepting`` infinitely often, inside the alive states.

    >>> from gisynth.game.build import game_from_edges
    >>> from gisynth.game.compiled import AGENT
    >>> g = game_from_edges([1, 0, 1], [(0, 1), (1, 0), (1, 2), (2, 2)], [False] * 3)
    >>> buchi(Subgame(g), AGENT, np.array([True, False, False])).winning.tolist()
    [False, False, False]
    """
    other = opponent(player)
    removed = []
    iterations = 0
    while True:
        iterations += 1
        inside = sub.alive.copy()  # becomes T: the alive states Attr_p(B) misses
        inside[sub.attract(player, np.flatnonzero(inside & accepting))] = False
        trap = np.flatnonzero(inside).astype(np.int32)
        if len(trap) == 0:
            break
        sub.keep_inside(trap[sub.turn[trap] == other], inside)
        lost = sub.attract(other, trap)
        sub.remove(lost)
        removed.append(lost)
    winning = sub.alive.copy()
    sub.keep_inside(np.flatnonzero(winning & accepting & (sub.turn == player)), winning)
    for states in removed:
        sub.restore(states)
    return BuchiResult(winning, iterations)


def cobuchi(sub: Subgame, player: int, stay: np.ndarray) -> BuchiResult:
    """Where ``player`` eventually stays inside ``stay`` forever: the complement, in the alive
    states, of the opponent's Büchi region for the states outside ``stay``."""
    result = buchi(sub, opponent(player), ~stay)
    return BuchiResult(sub.alive & ~result.winning, result.iterations)
