"""Solve a ``SymbolicGame`` for its task's objective: the one entry point over the solvers.

Stage: ``SymbolicGame`` + its reachable states -> the agent's winning states, and the attractor's
rings when the objective is reach (ranks; the infinite objectives have none). Reach is the
attractor and safety its dual (``symbolic.attractor``). Büchi, co-Büchi and parity first settle
the dead ends as ``solve.objective`` does: under the paper's rule the agent wins what it forces
into a stuck environment (not in a lost state, ``SymbolicTask.lost``); then the environment wins
what it forces into a stuck agent, into a stuck environment under ``agent-loses``, and into a
lost state, stuck or not. What is left is a total subgame, a trap for both players, on which
``symbolic.buchi``, ``symbolic.parity`` and ``symbolic.gr1`` run.
"""

from __future__ import annotations

from gisynth.symbolic.attractor import attract, attractor, safety
from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.buchi import buchi, cobuchi
from gisynth.symbolic.game import SymbolicGame
from gisynth.symbolic.gr1 import gr1
from gisynth.symbolic.parity import zielonka


def solve_game(game: SymbolicGame, states: BDD) -> tuple[BDD, list[BDD]]:
    """(the winning states among ``states``, the reach rings or [])."""
    m, task = game.manager, game.task
    if task.kind == "reach":
        rings = attractor(game, states & ~game.turn & task.final, states)
        won = m.false
        for ring in rings:
            won = won | ring
        return won, rings
    if task.kind == "safety":
        return safety(game, task.marks, states), []
    won, rest = settle_dead_ends(game, states)
    if task.kind == "buchi":
        return won | buchi(game, "agent", task.marks, rest), []
    if task.kind == "cobuchi":
        return won | cobuchi(game, "agent", task.marks, rest), []
    if task.kind == "gr1":
        return won | gr1(game, task.marks, task.assume, rest), []
    return won | zielonka(game, task.priorities, rest), []


def settle_dead_ends(game: SymbolicGame, states: BDD) -> tuple[BDD, BDD]:
    """(the states the agent wins by the dead-end rule, the total subgame left); module docstring."""
    m = game.manager
    stuck = states & ~(game.pre("agent", states) | game.pre("environment", states))
    lost = states & game.task.lost
    environment_stuck = stuck & ~game.turn & ~lost
    won = m.false
    seeds = (stuck & game.turn) | lost
    if game.dead_ends == "agent-wins":
        won = attract(game, "agent", environment_stuck, states)
        states = states & ~won
    else:
        seeds = seeds | environment_stuck
    return won, states & ~attract(game, "environment", seeds, states)
