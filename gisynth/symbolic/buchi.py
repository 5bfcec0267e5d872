"""Büchi and co-Büchi objectives on BDDs by nested attractors, as ``solve.buchi`` does on arrays.

Stage: a total subgame (a set of states every one of which has a move inside it;
``symbolic.solve`` removes the dead ends first) + marks -> a player's winning states. In the
subgame let A = Attr_p(B); its complement T is a trap in which p never reaches B again, so the
opponent wins T and what it forces into T: remove Attr_o(T) and repeat until T is empty (Thomas
1995). Co-Büchi ("eventually stay in P") is the opponent's Büchi objective on the complement of P.
``buchi_rounds`` keeps each round's trap and subgame, from which ``symbolic.strategy_infinite``
builds both players' strategies.
"""

from __future__ import annotations

from gisynth.symbolic.attractor import PLAYERS, attract
from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.game import SymbolicGame


def buchi_rounds(game: SymbolicGame, player: str, accepting: BDD, within: BDD) -> tuple[BDD, list[tuple[BDD, BDD]]]:
    """(the states of ``within`` from which ``player`` visits ``accepting`` infinitely often,
    each round's (trap T, the subgame it is a trap of))."""
    m = game.manager
    other = PLAYERS[1 - PLAYERS.index(player)]
    rounds: list[tuple[BDD, BDD]] = []
    while True:
        trap = within & ~attract(game, player, accepting & within, within)
        if trap == m.false:
            return within, rounds
        rounds.append((trap, within))
        within = within & ~attract(game, other, trap, within)


def buchi(game: SymbolicGame, player: str, accepting: BDD, within: BDD) -> BDD:
    """The states of ``within`` from which ``player`` visits ``accepting`` infinitely often."""
    return buchi_rounds(game, player, accepting, within)[0]


def cobuchi(game: SymbolicGame, player: str, stay: BDD, within: BDD) -> BDD:
    """The states of ``within`` from which ``player`` eventually stays inside ``stay`` forever."""
    other = PLAYERS[1 - PLAYERS.index(player)]
    return within & ~buchi(game, other, ~stay, within)
