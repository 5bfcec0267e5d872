"""Repairs: inclusion-minimal sets of environment actions whose removal makes a lost state won.

Stage: ``Solution`` + a lost state -> tuples of environment action names, each checked by
re-solving. Every try is a re-solve of the compiled game under an edge mask (the switching
mask a learner uses, eq. extendsw) with the chosen actions' edges switched off: no recompile.

The search is deletion-based (as QuickXplain's base case): start from every environment action
the game has; if forbidding all of them does not win the state, there is no repair of this kind.
Otherwise drop the actions one by one, in the spec's order, keeping each drop that still wins;
what is left is minimal when winning is monotone in the moves forbidden (the paper's dead-end
rule: a stuck environment loses), and each repair is checked again at the end, action by action,
so that under ``agent-loses`` (where forbidding every move of a state can lose) a set is kept
only if no set with one action fewer wins. Further repairs come from searching again with one
action of a found repair left out of the candidates, breadth first, up to the number asked: the
repairs found are distinct and each minimal, but not necessarily all of them.

Limits: actions are forbidden everywhere (not per state), agent moves and task relaxations are
not tried, and a rule's factors are not proposed; each try costs one solve.
"""

from __future__ import annotations

import numpy as np

from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import attractor
from gisynth.solve.objective import solve_objective
from gisynth.solve.solution import Solution


class Resolver:
    """Re-solves ``solution``'s game with some environment actions forbidden; counts the solves."""

    def __init__(self, solution: Solution):
        self.solution = solution
        game = solution.game
        self.environment_edge = game.turn[game.source] != AGENT
        self.solves = 0

    def wins(self, state: int, forbidden: frozenset[int]) -> bool:
        """Whether ``state`` is won once the environment's edges of ``forbidden`` actions are off."""
        game, solution = self.solution.game, self.solution
        mask = ~(self.environment_edge & np.isin(game.actions, list(forbidden)))
        self.solves += 1
        if solution.outcome is None:
            return bool(attractor(game, edge_mask=mask, dead_ends=solution.region.dead_ends).winning[state])
        outcome = solve_objective(game, solution.outcome.acceptance, mask, dead_ends=solution.region.dead_ends)
        return bool(outcome.winning[state])


def environment_actions(game: Game) -> list[int]:
    """The environment's action ids that label some edge, in the spec's order."""
    used = np.unique(game.actions[game.turn[game.source] != AGENT])
    return [int(a) for a in used]


def _shrink(resolver: Resolver, state: int, candidates: list[int]) -> frozenset[int] | None:
    kept = list(candidates)
    if not resolver.wins(state, frozenset(kept)):
        return None
    for a in list(kept):
        trial = frozenset(kept) - {a}
        if resolver.wins(state, trial):
            kept.remove(a)
    found = frozenset(kept)
    if any(resolver.wins(state, found - {a}) for a in found):  # non-monotone (agent-loses): not minimal
        return None
    return found


def repairs(solution: Solution, state: int, limit: int, resolver: Resolver | None = None) -> list[tuple[str, ...]]:
    """Up to ``limit`` inclusion-minimal sets of environment actions to forbid that make ``state``
    won (module docstring), as action names, in the order found."""
    resolver = resolver or Resolver(solution)
    game = solution.game
    everything = environment_actions(game)
    found: list[frozenset[int]] = []
    queue: list[frozenset[int]] = [frozenset()]  # actions left out of the candidates
    tried: set[frozenset[int]] = set()
    while queue and len(found) < limit:
        left_out = queue.pop(0)
        if left_out in tried:
            continue
        tried.add(left_out)
        repair = _shrink(resolver, state, [a for a in everything if a not in left_out])
        if repair is None:
            continue
        if repair not in found:
            found.append(repair)
        queue += [left_out | {a} for a in sorted(repair)]
    return [tuple(game.action_names[a] for a in sorted(r)) for r in found]
