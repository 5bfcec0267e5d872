"""Repairs: inclusion-minimal sets of changes that make a lost state won, each checked by re-solving.

Stage: ``Solution`` + a lost state -> ``Repair`` objects. The kinds of change and how a try is
re-solved (on a game compiled once, under an edge mask, never a recompile per try) are
``explain.repair_kinds``'s: environment actions to ``forbid``, ``visit_all`` targets to
``drop``, avoided states to ``allow``, agent moves through the world's doors to ``add``, the
environment's moves at one of its states to ``switch`` off (for the door game's SL-2 rule, its
2-factors). They are searched one kind at a time, in that order, until the number asked is found.

The search is QuickXplain's (Junker 2004) on the candidates of one kind, in reverse spec order so
that it finds the same set as deleting them one by one in the spec's order while the state stays
won: O(k log(n/k)) re-solves for a repair of k of n candidates, instead of n. First the state
must be won with every candidate applied (else there is no repair of that kind). QuickXplain's
result is minimal because winning is monotone in the changes (each only helps the agent) under
the paper's dead-end rule; under ``agent-loses``, where forbidding every move of a state can
lose it, the search is plain deletion (the changes dropped one by one in the spec's order while
the state stays won, n re-solves) and each repair is checked once more, change by change, and
kept only if no set with one change fewer wins. Further repairs come from searching again with
one change of a found repair left out, breadth first, up to the number asked: the repairs are
distinct and each minimal within its kind, but not necessarily all of them, and no repair mixes
kinds.

Limits: a change is everywhere or at one environment state, never after some history, so an
adversary rule's factors are proposed only where they are such pairs (SL-2 over actions named by
the states they enter); ``visit_in_order`` targets and infinite objectives' parts are
not relaxed.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from gisynth.explain.repair_kinds import BUILDERS, Kind, Resolver
from gisynth.solve.attractor import stuck_environment_won
from gisynth.solve.solution import Solution

KINDS = tuple(build.__name__ for build in BUILDERS)  # forbid, drop, allow, add, switch
_SENTENCES = {"forbid": "forbid the environment's {}", "drop": "drop the task's target{s} {}",
              "allow": "let the agent enter {} (drop {them} from avoid)",
              "add": "give the agent the world's door{s} {} (the moves through {them})",
              "switch": "switch off the environment's move{s} {}"}


@dataclass(frozen=True)
class Repair:
    """One repair: ``kind`` (``KINDS``) and the names of its changes (environment actions to
    forbid, targets to drop, avoided states to allow, doors to add)."""

    kind: str
    changes: tuple[str, ...]

    def sentence(self) -> str:
        """The repair in words, as ``solve --explain --repairs`` prints it."""
        many = len(self.changes) > 1
        return _SENTENCES[self.kind].format(", ".join(self.changes), s="s" if many else "",
                                            them="them" if many else "it")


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


def _search(kind: Kind, state: int, limit: int, monotone: bool) -> list[frozenset[int]]:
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
    """Up to ``limit`` inclusion-minimal repairs that make the lost ``state`` won (module
    docstring), kind by kind in ``KINDS`` order (``kinds``: which to search), in the order found."""
    resolver = resolver or Resolver(solution)
    monotone = stuck_environment_won(solution.region.dead_ends)
    out: list[Repair] = []
    for build in BUILDERS:
        kind = build(resolver, monotone) if build.__name__ in kinds and len(out) < limit else None
        if kind is None:
            continue
        for chosen in _search(kind, state, limit - len(out), monotone):
            out.append(Repair(kind.kind, tuple(kind.names[i] for i in sorted(chosen))))
    return out
