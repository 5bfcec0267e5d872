"""The objective a learning session plays for: the true game's solution and the optimal adversary.

Stage: true ``Game`` + the task's ``Acceptance`` -> ``Region`` (+ ``Outcome``) and the optimal
adversary's replies (an edge mask). Reachability, including the tasks that are reachability on
their automaton (reach-avoid, ``visit_*``, ``fsa``, LTLf, a HOA of finite words), is the
paper's: the attractor with ranks, and replies that delay inside it (``solve.strategy``). Every
other objective (safety, Büchi, co-Büchi, parity) is solved by ``solve_objective``; its
``Region`` carries the winning states and no ranks (-1: such an objective is won by a cycle,
not within a number of turns), and the optimal adversary plays its winning strategy where it
wins and any of its moves, at random, where it cannot win (it shows its rules there). The
counter adversary (``--adversary counter``) plays the counter-strategy of ``solve.counter`` (the
one ``export counterstrategy`` writes) where it wins, and the optimal adversary's moves where it
cannot.
"""

from __future__ import annotations

import numpy as np

from gisynth.automata.acceptance import Acceptance
from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import PAPERS_RULE, DeadEnds, Region, attractor
from gisynth.solve.counter import counter_strategy
from gisynth.solve.objective import Outcome, region_of, solve_objective
from gisynth.solve.strategy import environment_replies


def solve_truth(game: Game, acceptance: Acceptance, dead_ends: DeadEnds = PAPERS_RULE) -> tuple[Region, Outcome | None]:
    """The true game's winning region, and its ``Outcome`` for an objective other than reach
    (None for reach: the attractor under the spec's dead-end rule is all a session needs)."""
    if acceptance.kind == "reach":
        return attractor(game, dead_ends=dead_ends), None
    outcome = solve_objective(game, acceptance, dead_ends=dead_ends)
    return region_of(outcome, dead_ends), outcome


def optimal_replies(game: Game, region: Region, outcome: Outcome | None) -> np.ndarray:
    """The optimal adversary's moves as an edge mask (module docstring).

    >>> from gisynth.game.build import game_from_edges
    >>> g = game_from_edges([0, 1, 1], [(0, 1), (0, 2), (1, 1)], [False] * 3)  # 2: the agent is stuck
    >>> o = solve_objective(g, Acceptance("safety", np.array([False])))
    >>> optimal_replies(g, region_of(o), o).tolist()
    [False, True, False]
    """
    if outcome is None:
        return environment_replies(game, region)
    src = game.source
    replies: np.ndarray = game.turn[src] != AGENT
    # Where the environment wins, only its strategy's edge (it has one there unless stuck).
    strategy = outcome.strategy
    wins = (game.turn != AGENT) & ~outcome.winning & (strategy >= 0)
    replies &= ~wins[src]
    replies[strategy[wins]] = True
    return replies


def counter_replies(game: Game, region: Region, outcome: Outcome | None) -> np.ndarray:
    """The counter adversary's moves as an edge mask: in the environment's region only its
    counter-strategy's edge, elsewhere the optimal adversary's replies (module docstring)."""
    replies = optimal_replies(game, region, outcome).copy()
    counter = counter_strategy(game, region, outcome)
    wins = (game.turn != AGENT) & counter.winning & (counter.move >= 0)
    replies &= ~wins[game.source]
    replies[counter.move[wins]] = True
    return replies
