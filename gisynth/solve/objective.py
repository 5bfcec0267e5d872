"""Solve a game for any objective: one entry point, the winning region, a strategy, a lasso.

Stage: ``Game`` + ``Acceptance`` (from the task automaton) + optional edge mask -> ``Outcome``.
``solve_objective(game, acceptance, edge_mask)`` is what a caller re-runs under a new mask (a
learner's switching function, eq. extendsw), whatever the objective.

Reachability is the attractor (``solve.attractor``). For the other objectives the acceptance is
lifted to game states through the task component (``automata.acceptance``), and:

* safety is ``solve.safety``;
* Büchi, co-Büchi and parity first settle the dead ends: an agent that cannot move loses, as in
  the attractor's reading of eq. (attractor), so Attr_env(agent dead ends) is lost; a stuck
  environment loses under the paper's rule (``dead_ends="agent-wins"``: Attr_agent(environment
  dead ends) is won) and wins under ``"agent-loses"`` (they join the lost seeds); the lost
  states (``Game.lost``: an avoided state was entered) are lost seeds under both, stuck or not.
  What is left is a total subgame, a trap for both players, on which ``solve.buchi``,
  ``solve.parity`` and ``solve.gr1`` run.

The strategy is memoryless on the product (its memory is the task state): ``strategy[q]`` is the
edge q's owner plays when it wins from q, -1 where it loses. A play of both strategies (the
environment, losing, taking its first move) from a winning state is a lasso: a prefix, then a
cycle repeated forever (or a prefix into an environment dead end).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth.arrays import readonly
from gisynth.automata.acceptance import Acceptance
from gisynth.errors import SolveError
from gisynth.game.compiled import AGENT, ENVIRONMENT, Game
from gisynth.solve.attractor import PAPERS_RULE, DeadEnds, Region, attractor, stuck_environment_won
from gisynth.solve.buchi import buchi, cobuchi
from gisynth.solve.gr1 import gr1
from gisynth.solve.parity import zielonka
from gisynth.solve.safety import safety
from gisynth.solve.strategy import Play, environment_replies, optimal_strategy
from gisynth.solve.subgame import Subgame


@dataclass(frozen=True, eq=False)
class Outcome:
    """The agent's winning states and both players' memoryless strategies (module docstring);
    ``region`` is the attractor with its ranks when the objective is reachability."""

    acceptance: Acceptance
    winning: np.ndarray
    strategy: np.ndarray
    edge_mask: np.ndarray | None
    region: Region | None = None
    iterations: int | None = None  # Büchi and co-Büchi: rounds of the nested-attractor loop


@dataclass(frozen=True)
class Lasso:
    """A play ``states[0] -edges[0]-> states[1] ...``; when ``cycle_start`` is set, the last
    state equals ``states[cycle_start]`` and the play repeats from there forever."""

    play: Play
    cycle_start: int | None


def reach_acceptance(game: Game) -> Acceptance:
    """The paper's objective, reach F, when a task carries no other."""
    return Acceptance("reach", np.asarray(game.final))


def on_states(game: Game, values: np.ndarray) -> np.ndarray:
    """A per-task-state array lifted to game states (the task component of each state)."""
    return game.components.lookup(values, 3)


def first_per_source(game: Game, mask: np.ndarray) -> np.ndarray:
    """The lowest edge of the edge mask ``mask`` from each state, -1 where none."""
    strategy = np.full(game.n_states, -1, dtype=np.int32)
    edges = np.flatnonzero(mask)
    src = game.source[edges]  # non-decreasing (CSR): a state's first edge is where src changes
    first = np.flatnonzero(np.concatenate(([True], src[1:] != src[:-1]))) if len(src) else edges
    strategy[src[first]] = edges[first]
    return strategy


def _reach(game: Game, acceptance: Acceptance, edge_mask: np.ndarray | None, backend: str | None,
           dead_ends: DeadEnds) -> Outcome:
    region = attractor(game, edge_mask=edge_mask, backend=backend, dead_ends=dead_ends)
    strategy = first_per_source(game, optimal_strategy(game, region) | environment_replies(game, region))
    strategy[np.where(game.turn == AGENT, ~region.winning, region.winning)] = -1
    return Outcome(acceptance, region.winning, readonly(strategy), region.edge_mask, region)


def settle_dead_ends(sub: Subgame, dead_ends: DeadEnds) -> np.ndarray:
    """Remove the dead ends' attractors from ``sub``, and the lost states' (``Game.lost``, stuck or
    not); return the agent's wins among them."""
    stuck = sub.stuck()
    environment_stuck = sub.turn[stuck] == ENVIRONMENT
    doomed = sub.game.lost
    if doomed is not None:  # lost, stuck or not: seeds of the environment's
        environment_stuck &= ~doomed[stuck]
        doomed = np.flatnonzero(doomed & sub.alive).astype(np.int32)
    if stuck_environment_won(dead_ends):
        won = sub.attract(AGENT, stuck[environment_stuck])
        environment_stuck[:] = False
    else:
        won = np.zeros(0, dtype=np.int32)
    sub.remove(won)
    seeds = stuck[(sub.turn[stuck] == AGENT) | environment_stuck]
    lost = sub.attract(ENVIRONMENT, seeds if doomed is None else np.concatenate([seeds, doomed]))
    sub.remove(lost)
    winning = np.zeros(sub.game.n_states, dtype=bool)
    winning[won] = True
    return winning


def solve_objective(game: Game, acceptance: Acceptance | None = None, edge_mask: np.ndarray | None = None,
                    *, backend: str | None = None, dead_ends: DeadEnds = PAPERS_RULE) -> Outcome:
    """The agent's winning region and strategies for ``acceptance`` (default: reach F), with a
    stuck environment won or lost as ``dead_ends`` says (``task.dead_ends``).

    >>> from gisynth.game.build import game_from_edges
    >>> g = game_from_edges([1, 0], [(0, 1), (1, 0), (1, 1)], [False, True])
    >>> solve_objective(g, Acceptance("buchi", np.array([True]))).winning.tolist()
    [True, True]
    """
    acceptance = acceptance or reach_acceptance(game)
    if acceptance.kind == "reach":
        return _reach(game, acceptance, edge_mask, backend, dead_ends)
    sub = Subgame(game, edge_mask, backend, track_degrees=acceptance.kind != "parity")
    marks = on_states(game, acceptance.marks)
    iterations = None
    if acceptance.kind == "safety":
        winning = safety(sub, marks, stuck_environment_won(dead_ends))
    else:
        winning = settle_dead_ends(sub, dead_ends)
        if acceptance.kind == "buchi":
            result = buchi(sub, AGENT, marks)
            winning |= result.winning
            iterations = result.iterations
        elif acceptance.kind == "cobuchi":
            result = cobuchi(sub, AGENT, marks)
            winning |= result.winning
            iterations = result.iterations
        elif acceptance.kind == "gr1":
            winning |= gr1(sub, marks, assumptions_on_states(game, acceptance))
        else:
            winning |= zielonka(sub, on_states(game, acceptance.priorities()))
    strategy = sub.strategy
    owner_wins = np.where(game.turn == AGENT, winning, ~winning)
    strategy[~owner_wins] = -1
    mask = None if edge_mask is None else readonly(sub.enabled.copy())
    return Outcome(acceptance, readonly(winning), readonly(strategy), mask, iterations=iterations)


def assumptions_on_states(game: Game, acceptance: Acceptance) -> list[np.ndarray]:
    """GR(1)'s assumptions (over the spec's environment states) lifted to game states.

    Raises
    ------
    SolveError
        If the game's environment is another one (a learner's hypothesis over its own states).
    """
    if any(len(a) != len(game.environment_states) for a in acceptance.assume):
        raise SolveError("GR(1) (task.assume) is solved on the spec's own environment only: learning on a GR(1) "
                         "task is not supported yet")
    return [game.components.lookup(a, 1) for a in acceptance.assume]


def region_of(outcome: Outcome, dead_ends: DeadEnds = PAPERS_RULE) -> Region:
    """An ``Outcome``'s winning states as a ``Region`` without ranks (-1: an infinite objective
    is won by a cycle, not within a number of turns)."""
    ranks = readonly(np.full(len(outcome.winning), -1, dtype=np.int32))
    return Region(outcome.winning, ranks, outcome.edge_mask, dead_ends)


def lasso(game: Game, outcome: Outcome, start: int) -> Lasso:
    """The play of both strategies from ``start``: the agent's winning moves, the environment's
    first enabled move, until a state repeats (the cycle) or the environment is stuck.

    Raises
    ------
    SolveError
        If ``start`` is not winning for the agent.
    """
    if not outcome.winning[start]:
        raise SolveError(f"state {game.label(start)} is not winning for the agent: no winning play")
    enabled = outcome.edge_mask
    seen: dict[int, int] = {}
    states: list[int] = [start]
    edges: list[int] = []
    q = start
    while q not in seen:
        seen[q] = len(states) - 1
        e = int(outcome.strategy[q])
        if e < 0:
            options = [f for f in game.edges(q) if enabled is None or enabled[f]]
            if not options:
                return Lasso(Play(tuple(states), tuple(edges)), None)
            e = options[0]
        edges.append(e)
        q = int(game.targets[e])
        states.append(q)
    return Lasso(Play(tuple(states), tuple(edges)), seen[q])
