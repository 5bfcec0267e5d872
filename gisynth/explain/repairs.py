"""Repairs: inclusion-minimal sets of changes that make a lost state won, each checked by re-solving.

Stage: ``Solution`` + a lost state -> ``Repair`` objects. Every try is a re-solve of the compiled
game, never a recompile: with an edge mask (the switching mask a learner uses, eq. extendsw)
or with a relaxed target. Two kinds of change are searched:

* ``forbid``: environment actions whose edges are switched off everywhere;
* ``relax``: targets dropped from a ``visit_all`` task, the agent then winning once its task
  state holds the targets left (F relaxed, the game unchanged). ``visit_in_order`` is not
  relaxed: its task state counts the targets visited in order, so dropping an inner one
  changes the automaton (a recompile), and dropping only suffixes would call a repair minimal
  that is not.

The search is QuickXplain's (Junker 2004) on the candidates of one kind, in reverse spec order so
that it finds the same set as deleting them one by one in the spec's order while the state stays
won: O(k log(n/k)) re-solves for a repair of k of n candidates, instead of n. First the state
must be won with every candidate applied (else there is no repair of that kind) and lost with
none. QuickXplain's result is minimal because winning is monotone in the changes (forbidding
environment moves or relaxing the target only helps the agent) under the paper's dead-end rule;
under ``agent-loses``, where forbidding every move of a state can lose it, the search is plain
deletion (the changes dropped one by one in the spec's order while the state stays won, n
re-solves) and each repair is checked once more, change by change, and kept only if no set
with one change fewer wins. Further repairs
come from searching again with one change of a found repair left out, breadth first, up to the
number asked: the repairs are distinct and each minimal, but not necessarily all of them.

Limits: actions are forbidden everywhere (not per state or after some history), agent moves the
physical model would allow are not proposed, nor an adversary rule's factors, nor relaxations of
``avoid`` sets and of infinite objectives' parts.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from gisynth.automata.model import build_model
from gisynth.game.compiled import AGENT, ENVIRONMENT, Game
from gisynth.solve.attractor import attractor, stuck_environment_won
from gisynth.solve.objective import on_states, solve_objective
from gisynth.solve.solution import Solution

KINDS = ("forbid", "relax")


@dataclass(frozen=True)
class Repair:
    """One repair: ``kind`` (``KINDS``) and the names of its changes (environment actions to
    forbid, or targets to drop)."""

    kind: str
    changes: tuple[str, ...]

    def sentence(self) -> str:
        """The repair in words, as ``solve --explain --repairs`` prints it."""
        what = ", ".join(self.changes)
        if self.kind == "forbid":
            return f"forbid the environment's {what}"
        return f"drop the task's target{'s' if len(self.changes) > 1 else ''} {what}"


class Resolver:
    """Re-solves ``solution``'s game (under its own edge mask, if it has one) with some changes
    made; counts the solves."""

    def __init__(self, solution: Solution):
        self.solution = solution
        game = solution.game
        self.environment_edge = game.turn[game.source] != AGENT
        self.mask = solution.region.edge_mask if solution.outcome is None else solution.outcome.edge_mask
        self.solves = 0

    def won(self, state: int, edge_mask: np.ndarray | None = None, target: np.ndarray | None = None) -> bool:
        """Whether ``state`` is won with only ``edge_mask``'s edges and, for reach, ``target`` as F."""
        game, solution = self.solution.game, self.solution
        self.solves += 1
        if self.mask is not None:
            edge_mask = self.mask if edge_mask is None else edge_mask & self.mask
        if solution.outcome is None:
            region = attractor(game, target, edge_mask=edge_mask, dead_ends=solution.region.dead_ends)
            return bool(region.winning[state])
        assert target is None
        outcome = solve_objective(game, solution.outcome.acceptance, edge_mask, dead_ends=solution.region.dead_ends)
        return bool(outcome.winning[state])

    def wins(self, state: int, forbidden: frozenset[int]) -> bool:
        """Whether ``state`` is won once the environment's edges of ``forbidden`` actions are off."""
        game = self.solution.game
        return self.won(state, ~(self.environment_edge & np.isin(game.actions, list(forbidden))))


@dataclass(frozen=True)
class _Kind:
    """The candidates of one kind of change, by name, and whether a set of them wins a state."""

    kind: str
    names: tuple[str, ...]
    wins: Callable[[int, frozenset[int]], bool]


def environment_actions(game: Game) -> list[int]:
    """The environment's action ids that label some edge, in the spec's order."""
    used = np.unique(game.actions[game.turn[game.source] != AGENT])
    return [int(a) for a in used]


def _forbid(resolver: Resolver, monotone: bool) -> _Kind:
    """Environment actions to forbid; when winning is monotone, only those the environment has
    at a state the agent loses: forbidding a move where the agent wins already cannot help."""
    solution = resolver.solution
    game = solution.game
    ids = environment_actions(game)
    if monotone:
        winning = solution.region.winning if solution.outcome is None else solution.outcome.winning
        lost_edge = resolver.environment_edge & ~np.asarray(winning, dtype=bool)[game.source]
        ids = [int(a) for a in np.unique(game.actions[lost_edge])]
    return _Kind("forbid", tuple(game.action_names[a] for a in ids),
                 lambda q, chosen: resolver.wins(q, frozenset(ids[i] for i in chosen)))


def _relax(resolver: Resolver, monotone: bool) -> _Kind | None:
    """Dropping targets of a visit_all task, as a relaxed F (module docstring)."""
    solution = resolver.solution
    if solution.outcome is not None or solution.spec.task.fsa is not None:
        return None
    task = build_model(solution.spec).task
    if task.visited is None or not task.parts:
        return None
    game = solution.game
    visited = on_states(game, task.visited)
    alive = game.turn == ENVIRONMENT
    if task.lost is not None:
        alive &= ~on_states(game, task.lost)
    full = (1 << len(task.parts)) - 1

    def wins(q: int, chosen: frozenset[int]) -> bool:
        required = full & ~sum(1 << i for i in chosen)
        return resolver.won(q, target=alive & ((visited & required) == required))

    return _Kind("relax", task.parts, wins)


def _quickxplain(wins: Callable[[frozenset[int]], bool], background: frozenset[int], added: bool,
                 candidates: list[int]) -> frozenset[int]:
    """A minimal subset D of ``candidates`` with ``background`` | D winning (Junker's QuickXplain:
    the earlier candidates are preferred)."""
    if added and wins(background):
        return frozenset()
    if len(candidates) == 1:
        return frozenset(candidates)
    half = len(candidates) // 2
    first, second = candidates[:half], candidates[half:]
    d2 = _quickxplain(wins, background | frozenset(first), True, second)
    d1 = _quickxplain(wins, background | d2, bool(d2), first)
    return d1 | d2


def _shrink(wins: Callable[[frozenset[int]], bool], candidates: list[int], monotone: bool) -> frozenset[int] | None:
    if not candidates or not wins(frozenset(candidates)):
        return None
    if monotone:
        return _quickxplain(wins, frozenset(), False, candidates[::-1])
    kept = set(candidates)  # agent-loses: deletion, a winning set at every step
    for a in candidates:
        if wins(frozenset(kept - {a})):
            kept.remove(a)
    found = frozenset(kept)
    return None if any(wins(found - {a}) for a in found) else found  # not minimal


def _search(kind: _Kind, state: int, limit: int, monotone: bool) -> list[frozenset[int]]:
    known: dict[frozenset[int], bool] = {}  # the searches ask some sets again: one re-solve each

    def wins(chosen: frozenset[int]) -> bool:
        if chosen not in known:
            known[chosen] = kind.wins(state, chosen)
        return known[chosen]

    found: list[frozenset[int]] = []
    queue: list[frozenset[int]] = [frozenset()]  # candidates left out
    tried: set[frozenset[int]] = set()
    while queue and len(found) < limit:
        left_out = queue.pop(0)
        if left_out in tried:
            continue
        tried.add(left_out)
        repair = _shrink(wins, [i for i in range(len(kind.names)) if i not in left_out], monotone)
        if repair is None:
            continue
        if repair not in found:
            found.append(repair)
        queue += [left_out | {i} for i in sorted(repair)]
    return found


def repairs(solution: Solution, state: int, limit: int, resolver: Resolver | None = None,
            kinds: tuple[str, ...] = KINDS) -> list[Repair]:
    """Up to ``limit`` inclusion-minimal repairs that make the lost ``state`` won (module docstring): the
    environment actions to forbid first, then the task's targets to drop, in the order found
    (``kinds``: which of them to search)."""
    resolver = resolver or Resolver(solution)
    monotone = stuck_environment_won(solution.region.dead_ends)
    out: list[Repair] = []
    builders: tuple[tuple[str, Callable[[Resolver, bool], _Kind | None]], ...] = (("forbid", _forbid), ("relax", _relax))
    for name, build in builders:
        kind = build(resolver, monotone) if name in kinds and len(out) < limit else None
        if kind is None:
            continue
        for chosen in _search(kind, state, limit - len(out), monotone):
            out.append(Repair(kind.kind, tuple(kind.names[i] for i in sorted(chosen))))
    return out
