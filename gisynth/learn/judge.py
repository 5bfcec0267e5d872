"""How a game of a learning session ends, for every objective (docs/learning.md, "Objectives
other than reachability").

Stage: the true ``Game`` + its ``Outcome`` (None: reachability) + the agent's ``Planner`` ->
verdicts the session turns into outcomes. A reachability game is won when a final state is
entered, as in the paper. A safety game is lost as soon as the agent would have to enter an
avoided state: it resigns there, since such a state is outside its hypothesised winning region
whatever it has learned (``avoid`` reads the agent's own moves, so the task component of its
model is the true one), and it never enters one of its own accord. A play of an infinite
objective, and a safe play, never ends by itself, so when it is cut (at the turn cap, or at the
session's) it is judged by a certificate:

    won  <=>  from the state where the play was cut, the agent's strategy of that moment
              (frozen: it learns nothing more) wins against every move the true adversary can make.

This is exact on the finite graph of pairs (true state, the agent's state) that the frozen
strategy and the adversary's true moves reach from the cut: each agent pair has the strategy's
one move (none where the agent would resign, or its move is not allowed: it loses there), each
adversary pair all its true moves, and that one-player game is solved by ``solve_objective``
with the objective read off the true state. So a win is never reported for a play that the
objective would lose if continued as the strategies play, whatever the adversary's policy, and
the full-knowledge agent's memoryless winning strategy is certified exactly on its winning
region. Verdicts hold for every pair of the graph (the objectives are prefix-independent), so
they are kept until the planner re-solves.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from gisynth.arrays import narrowest_int
from gisynth.automata.acceptance import Acceptance
from gisynth.game.build import game_from_edges
from gisynth.game.compiled import AGENT, Game
from gisynth.game.packed import PackedStates
from gisynth.learn.planner import Planner
from gisynth.solve.objective import Outcome, on_states, solve_objective


class Judge:
    """The outcome rule of a session's games (module docstring)."""

    def __init__(self, game: Game, outcome: Outcome | None):
        self.game = game
        self.acceptance = None if outcome is None else outcome.acceptance
        self._verdicts: dict[tuple[int, int], bool] = {}
        self._version = -1

    def won_on_entering(self, q: int) -> bool:
        """Whether the game ends won on entering ``q``: a final state of a reachability task."""
        return self.acceptance is None and bool(self.game.final[q])

    def won_when_cut(self, q: int, p: int, planner: Planner, silent: int | None = None) -> bool:
        """Whether a play cut at true state ``q`` (the agent at ``p`` of ``planner.game``) is won:
        never for reach (the task is not done), else the certificate (module docstring).
        ``silent`` is the action the agent's model follows for every adversary move (the blind
        agent), None when it follows the move made."""
        if self.acceptance is None:
            return False
        planner.wins(p)  # solved now, so that its count says whether the strategy changed
        if planner.solves != self._version:  # a new strategy: the old verdicts say nothing of it
            self._verdicts.clear()
            self._version = planner.solves
        if (q, p) not in self._verdicts:
            pairs, won = _certify(self.game, self.acceptance, planner, (q, p), silent)
            self._verdicts.update(zip(pairs, won.tolist()))
        return self._verdicts[(q, p)]


def _certify(true: Game, acceptance: Acceptance, planner: Planner, root: tuple[int, int],
             silent: int | None) -> tuple[list[tuple[int, int]], np.ndarray]:
    """The pairs the frozen strategy reaches from ``root`` and, for each, whether it wins there."""

    plan = planner.game
    index = {root: 0}
    pairs = [root]
    turn: list[int] = []
    edges: list[tuple[int, int]] = []
    i = 0
    while i < len(pairs):
        q, p = pairs[i]
        turn.append(int(true.turn[q]))
        after: list[tuple[int, int]] = []
        if true.turn[q] == AGENT:
            e = planner.move(p) if planner.wins(p) else -1
            t = true.edge_labelled(q, int(plan.actions[e])) if e >= 0 else -1
            if t >= 0:  # else the agent resigns or is blocked: no move, it loses
                after.append((int(true.targets[t]), int(plan.targets[e])))
        else:
            for t in true.edges(q):
                b = int(true.actions[t]) if silent is None else silent
                after.append((int(true.targets[t]), int(plan.targets[plan.edge_labelled(p, b)])))
        for pair in after:
            if pair not in index:
                index[pair] = len(pairs)
                pairs.append(pair)
            edges.append((i, index[pair]))
        i += 1
    graph = game_from_edges(turn, edges, [False] * len(pairs))
    # Each pair is its own "task state", carrying the objective of its true state (and its loss).
    # (in a type that holds every pair's index: the built game's components are as narrow as its names)
    components = graph.components.astype(np.promote_types(graph.components.dtype, narrowest_int(len(pairs))))
    components[:, 3] = np.arange(len(pairs))
    states = np.array([q for q, _ in pairs])
    lost = None if true.lost is None else true.lost[states]
    graph = replace(graph, components=PackedStates.of(components), task_lost=lost)
    priority = None if acceptance.priority is None else on_states(true, acceptance.priority)[states]
    lifted = Acceptance(acceptance.kind, on_states(true, acceptance.marks)[states], priority)
    return pairs, solve_objective(graph, lifted, dead_ends=planner.dead_ends).winning
