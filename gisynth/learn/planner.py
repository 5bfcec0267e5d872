"""The agent's model of the game: the game it plans on, its switching function and its attractor.

Stage: hypothesised ``Game`` + switching function -> ``Region``, re-solved when learning switches
adversary moves on (eq. updatesw, then eq. extendsw).

For reachability (``acceptance`` None or reach) the model is the attractor with ranks, re-solved
incrementally, and the agent plays WS1*. For any other objective (safety, Büchi, co-Büchi,
parity) each change of the switching function costs one ``solve_objective`` under the new mask,
the agent plays that outcome's memoryless winning strategy (one edge per state), and ``rank`` is
-1: such an objective is won by a cycle, not within a number of turns.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gisynth.automata.acceptance import Acceptance
from gisynth.game.compiled import Game
from gisynth.game.kernels import group_by
from gisynth.learn.switching import FactorSwitching
from gisynth.solve.attractor import PAPERS_RULE, DeadEnds, Region, attractor
from gisynth.solve.incremental import resolve_after_switch_on
from gisynth.solve.objective import Outcome, region_of, solve_objective
from gisynth.solve.strategy import best_moves


@dataclass
class Planner:
    """The agent's model: the game it plans on, the switching function and its attractor.

    After the first solve, switching adversary moves on re-solves incrementally
    (``resolve_after_switch_on``: cost in proportion to the states whose rank may change)
    unless ``incremental`` is off, when each change costs a full solve. With an ``acceptance``
    other than reach, ``outcome`` holds the last ``solve_objective`` (module docstring).
    """

    game: Game
    switching: np.ndarray | None
    learner: FactorSwitching | None
    region: Region | None = None
    incremental: bool = True
    dead_ends: DeadEnds = PAPERS_RULE
    solves: int = 0
    acceptance: Acceptance | None = None
    outcome: Outcome | None = None
    _pending: list[int] = field(default_factory=list)
    _by_pair: tuple[np.ndarray, np.ndarray] | None = None

    def solve(self) -> Region:
        if self.region is not None and not self._pending:
            return self.region
        self.solves += 1
        if not self.reach:
            self.outcome = solve_objective(self.game, self.acceptance, self._mask(), dead_ends=self.dead_ends)
            self.region = region_of(self.outcome, self.dead_ends)
        elif self.region is None or not self.incremental:
            self.region = attractor(self.game, edge_mask=self._mask(), dead_ends=self.dead_ends)
        else:
            self.region = resolve_after_switch_on(self.game, self.region, self._edges_of(self._pending))
        self._pending.clear()
        return self.region

    def _mask(self) -> np.ndarray | None:
        return None if self.switching is None else self.game.switch_mask(self.switching)

    @property
    def reach(self) -> bool:
        """Whether the objective is reachability (the attractor, ranks and WS1*)."""
        return self.acceptance is None or self.acceptance.kind == "reach"

    def wins(self, p: int) -> bool:
        """Whether ``p`` is in the hypothesised winning region (outside it the agent resigns)."""
        return bool(self.solve().winning[p])

    def rank(self, p: int) -> int:
        """Turns to the task's end from ``p`` under WS1* and the most delaying replies (-1 outside,
        and everywhere for an objective other than reach)."""
        return int(self.solve().rank[p])

    def choose(self, p: int, rng: np.random.Generator) -> int:
        """A move of WS1* at agent state ``p`` (an edge of ``game``), ties broken by ``rng``; for
        another objective, the winning strategy's edge (``rng`` unused)."""
        if not self.reach:
            return self.move(p)
        options = best_moves(self.game, self.solve(), p)
        return int(options[rng.integers(len(options))])

    def move(self, p: int) -> int:
        """The edge the memoryless winning strategy plays at agent state ``p`` for an objective
        other than reach (-1 where the agent does not win); reach has a set of moves, ``choose``."""
        if self.reach:
            raise ValueError("a reachability planner plays a move of WS1*: use choose")
        self.solve()
        assert self.outcome is not None  # set by solve
        return int(self.outcome.strategy[p])

    def _edges_of(self, pairs: list[int]) -> np.ndarray:
        """The game edges whose switch pair is one of ``pairs`` (eq. extendsw, inverted)."""
        if self._by_pair is None:
            assert self.switching is not None  # pairs switch only where the agent learns
            env = np.flatnonzero(self.game.switch >= 0)
            indptr, order = group_by(self.game.switch[env], self.switching.size)
            self._by_pair = (indptr, env[order])
        indptr, edges = self._by_pair
        return np.concatenate([edges[indptr[k]:indptr[k + 1]] for k in pairs])

    def observe(self, p: int, action: int) -> list[tuple[int, int]]:
        """eq. (updatesw): switch on (q2, action), the move just seen, if it was off, and every
        move whose factors are now all known; return them, the move seen first."""
        if self.learner is None:
            return []
        assert self.switching is not None  # a learner has a switching function
        u = int(self.game.components[p, 1])
        m = self.switching.shape[1]
        switched = self.learner.learn(u * m + action - self.game.n_agent_actions)
        self._pending.extend(switched)
        return [divmod(s, m) for s in switched]
