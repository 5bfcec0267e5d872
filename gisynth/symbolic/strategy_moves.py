"""A player's moves as a BDD relation, and the attractor moves every strategy is built from.

Stage: ``SymbolicGame`` + a player -> ``Mover``, whose relations are over the current bits and
the player's next bits (the agent's and the task's, or the environment's): ``into(S)`` is every
move of the player into S, ``descend(rings)`` the moves that take an attractor's ring i into a
lower ring (the attractor strategy: the rank falls at every move of the player, and the
opponent cannot raise it), ``stay`` the moves that stay in a region. The step is the conjunction
of the player's partitioned relations (``symbolic.partition``), built once per ``Mover``: a
strategy relates states to the moves chosen, which the partitioned pre-image never names.

``attract_rings`` is ``symbolic.attractor.attract`` layer by layer (that module keeps the set
only, for the solvers' speed); the rings are what ``descend`` needs.
"""

from __future__ import annotations

from functools import cached_property

from gisynth.symbolic.attractor import PLAYERS
from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.encoding import current, to_current, to_next
from gisynth.symbolic.game import TURN, SymbolicGame


class Mover:
    """One player's moves as relations (module docstring)."""

    def __init__(self, game: SymbolicGame, player: str):
        self.game, self.player = game, player
        self.agent = player == "agent"
        self.moved = game.agent.fields + game.task.fields if self.agent else game.environment.fields

    @cached_property
    def step(self) -> BDD:
        """Every move of the player: current bits x its next bits."""
        game = self.game
        step = (game.turn if self.agent else ~game.turn) & game.agent.states & game.environment.states
        for relation in (game.agent_steps if self.agent else game.environment_steps).relations:
            step = step & relation
        return step

    @property
    def other(self) -> str:
        return PLAYERS[1 - PLAYERS.index(self.player)]

    def into(self, target: BDD) -> BDD:
        """Every move of the player into ``target``."""
        m = self.game.manager
        return self.step & m.rename(m.restrict(target, {TURN.bits()[0]: not self.agent}), to_next(self.moved))

    def stay(self, states: BDD, region: BDD) -> BDD:
        """The moves from the player's states in ``states`` into ``region``."""
        return states & self.into(region)

    def descend(self, rings: list[BDD]) -> BDD:
        """The moves from each ring (above the first) into the rings below it."""
        moves, below = self.game.manager.false, rings[0]
        for ring in rings[1:]:
            moves = moves | (ring & self.into(below))
            below = below | ring
        return moves

    def entered(self, moves: BDD, source: BDD, via: BDD | None = None) -> BDD:
        """The states the moves ``moves`` (this player's relation) enter from ``source``, by the
        action whose relation is ``via`` (``SymbolicPlayer.moves``) or by any."""
        m, turn = self.game.manager, {TURN.bits()[0]: self.agent}
        chosen = m.restrict(moves, turn) if via is None else m.restrict(moves, turn) & via
        after = m.and_exists(m.restrict(source, turn), chosen, current(self.moved))
        return m.rename(after, to_current(self.moved)) & (~self.game.turn if self.agent else self.game.turn)


def attract_rings(game: SymbolicGame, player: str, target: BDD, within: BDD) -> list[BDD]:
    """Attr_player(target) inside ``within`` as its rings: ``target & within``, then each layer the
    player forces one step closer (the semantics of ``symbolic.attractor.attract``)."""
    m = game.manager
    other = PLAYERS[1 - PLAYERS.index(player)]
    won = target & within
    rings = [won]
    while True:
        forced = game.pre(other, won) & ~game.pre(other, within & ~won)
        ring = (game.pre(player, won) | forced) & within & ~won
        if ring == m.false:
            return rings
        rings.append(ring)
        won = won | ring


def union(sets: list[BDD], empty: BDD) -> BDD:
    out = empty
    for s in sets:
        out = out | s
    return out
