"""Attractors on a ``SymbolicGame``: the reach rings, safety as their dual, and either player's
attractor inside a subgame (what the infinite objectives' fixpoints are made of).

Stage: ``SymbolicGame`` + target or unsafe states -> winning states (BDDs). The rings are the
layers V_i = W_i \\ W_{i-1} of eq. (attractor): W_0 = F, W_{i+1} adds the agent states with a move
into W_i and the environment states with every move into W_i; the rank of a state is its ring.
Dead ends follow docs/spec.md: an environment state with no move joins W_1 under the paper's
rule (``agent-wins``: "every move" holds vacuously) and never under ``agent-loses``, nor in a lost
state (``SymbolicTask.lost``: an avoided state was entered); an agent state with no move never
joins. Safety is the complement of the environment's attractor of the unsafe states and the
agent's dead ends (as ``solve.safety``).
"""

from __future__ import annotations

from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.game import SymbolicGame

PLAYERS = ("agent", "environment")


def attractor(game: SymbolicGame, target: BDD, states: BDD) -> list[BDD]:
    """The rings V_0 = target, V_1, ... of Attr(target) inside ``states`` (closed under moves)."""
    m = game.manager
    stuck_wins = game.dead_ends == "agent-wins"
    rings, won = [target & states], target & states
    while True:
        agent = game.pre("agent", won)
        env = ~game.turn & ~game.pre("environment", ~won)
        if not stuck_wins:
            env = env & game.pre("environment", won)
        elif game.task.lost != m.false:  # a stuck environment joins, unless the play is lost there
            env = env & (game.pre("environment", won) | ~game.task.lost)
        ring = (agent | env) & states & ~won
        if ring == m.false:
            return rings
        rings.append(ring)
        won = won | ring


def safety(game: SymbolicGame, unsafe: BDD, states: BDD) -> BDD:
    """The states of ``states`` from which the agent keeps the play out of ``unsafe`` forever."""
    m = game.manager
    moves = game.pre("agent", m.true) | game.pre("environment", m.true)
    stuck = states & ~moves
    seeds = (unsafe | (stuck & game.turn)) if game.dead_ends == "agent-wins" else (unsafe | stuck)
    lost = seeds & states
    while True:
        more = (game.pre("environment", lost) | (game.turn & ~game.pre("agent", ~lost))) & states
        grown = lost | more
        if grown == lost:
            return states & ~lost
        lost = grown


def attract(game: SymbolicGame, player: str, target: BDD, within: BDD) -> BDD:
    """Attr_player(target) inside the subgame ``within``, moves leaving it ignored: a state of
    ``player`` joins with a move into the set, one of the opponent with moves only into it (and at
    least one: a state without a move in the subgame never joins, as in ``solve.subgame``)."""
    other = PLAYERS[1 - PLAYERS.index(player)]
    won = target & within
    while True:
        forced = game.pre(other, won) & ~game.pre(other, within & ~won)
        grown = won | ((game.pre(player, won) | forced) & within)
        if grown == won:
            return won
        won = grown
