"""Plain reference attractors: slow, small, obviously correct oracles for tests and benchmarks.

Stage: ``Game`` -> ``Region``, like ``solve.attractor``, which must agree with both exactly.

* ``fixed_point_attractor``: eq. (attractor) iterated as written, W_{i+1} from W_i over a
  networkx graph until W_{i+1} = W_i; rho(q) is the first i with q in W_i. O(|T|) per
  iteration, so O(m |T|) in all.
* ``counter_attractor``: the textbook linear-time algorithm in pure Python (lists, a deque and a
  counter per environment state), O(|Q| + |T|).

Both take the dead-end rule of ``solve.attractor`` (``dead_ends``): under ``agent-wins`` (the
paper's) the "for all" over a stuck environment's no moves holds; under ``agent-loses`` it does
not, which the definition says as "for all, and there is at least one". A lost state
(``Game.lost``: an avoided state was entered) is in no W_i under either rule.

Each comes in two parts so a benchmark can time the algorithm apart from the conversion of the
arrays into its natural data structure: ``to_networkx`` / ``to_lists`` convert, then
``fixed_point`` / ``counter_ranks`` solve.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import networkx as nx
import numpy as np

from gisynth.arrays import readonly
from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import PAPERS_RULE, DeadEnds, Region


def _inputs(game: Game, target: np.ndarray | None, edge_mask: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    target = game.final if target is None else np.asarray(target, dtype=bool)
    mask = np.ones(game.n_transitions, dtype=bool) if edge_mask is None else np.asarray(edge_mask, dtype=bool)
    return target, mask


def _region(rank: list[int], edge_mask: np.ndarray | None, dead_ends: DeadEnds) -> Region:
    ranks = np.array(rank, dtype=np.int32)
    mask = None if edge_mask is None else readonly(np.array(edge_mask, dtype=bool))
    return Region(readonly(ranks >= 0), readonly(ranks), mask, dead_ends)


def to_networkx(game: Game, target: np.ndarray | None = None, edge_mask: np.ndarray | None = None) -> nx.MultiDiGraph[int]:
    """The enabled edges as a networkx multigraph; nodes carry ``agent``, ``target`` and ``lost`` (bools)."""
    target, mask = _inputs(game, target, edge_mask)
    graph: nx.MultiDiGraph[int] = nx.MultiDiGraph()
    turn = game.turn.tolist()
    goal = target.tolist()
    lost = _lost(game)
    graph.add_nodes_from((q, {"agent": turn[q] == AGENT, "target": goal[q], "lost": lost[q]})
                         for q in range(game.n_states))
    graph.add_edges_from(zip(game.source[mask].tolist(), game.targets[mask].tolist(), strict=True))
    return graph


def fixed_point(graph: nx.MultiDiGraph[int], dead_ends: DeadEnds = PAPERS_RULE) -> list[int]:
    """Ranks by iterating eq. (attractor) on a graph from ``to_networkx`` (-1 outside)."""
    stuck_wins = dead_ends == PAPERS_RULE
    rank = {q: 0 for q, data in graph.nodes(data=True) if data["target"]}
    i = 0
    while True:  # W_i grows or the loop stops: at most |Q| + 1 rounds
        joined = []
        for q, data in graph.nodes(data=True):
            if q in rank or data["lost"]:
                continue
            successors = [t for _, t in graph.out_edges(q)]
            if data["agent"]:
                if any(t in rank for t in successors):  # exists sigma: T(q, sigma) in W_i
                    joined.append(q)
            elif all(t in rank for t in successors) and (successors or stuck_wins):  # forall sigma
                joined.append(q)
        if not joined:
            break  # W_{i+1} = W_i
        i += 1
        for q in joined:  # added after the scan: W_{i+1} is computed from W_i alone
            rank[q] = i
    return [rank.get(q, -1) for q in range(graph.number_of_nodes())]


def fixed_point_attractor(game: Game, target: np.ndarray | None = None,
                          edge_mask: np.ndarray | None = None, *, dead_ends: DeadEnds = PAPERS_RULE) -> Region:
    """Attr(target) by the definition, iterated to its fixed point on a networkx graph.

    >>> from gisynth.game.build import game_from_edges
    >>> g = game_from_edges([1, 0, 1], [(0, 1), (1, 2), (2, 2)], [False, False, True])
    >>> fixed_point_attractor(g).rank.tolist()
    [2, 1, 0]
    """
    return _region(fixed_point(to_networkx(game, target, edge_mask), dead_ends), edge_mask, dead_ends)


@dataclass(frozen=True)
class Lists:
    """A game as Python lists: predecessors of each state (one entry per enabled edge)."""

    agent: list[bool]
    target: list[bool]
    out_degree: list[int]
    predecessors: list[list[int]]
    lost: list[bool]


def to_lists(game: Game, target: np.ndarray | None = None, edge_mask: np.ndarray | None = None) -> Lists:
    """The enabled edges as Python predecessor lists."""
    target, mask = _inputs(game, target, edge_mask)
    n = game.n_states
    predecessors: list[list[int]] = [[] for _ in range(n)]
    out_degree = [0] * n
    for s, t in zip(game.source[mask].tolist(), game.targets[mask].tolist(), strict=True):
        predecessors[t].append(s)
        out_degree[s] += 1
    return Lists([c == AGENT for c in game.turn.tolist()], target.tolist(), out_degree, predecessors, _lost(game))


def _lost(game: Game) -> list[bool]:
    return [False] * game.n_states if game.lost is None else game.lost.tolist()


def counter_ranks(lists: Lists, dead_ends: DeadEnds = PAPERS_RULE) -> list[int]:
    """Ranks by backward breadth-first propagation with counters (-1 outside)."""
    stuck_wins = dead_ends == PAPERS_RULE
    n = len(lists.agent)
    rank = [-1] * n
    counter = list(lists.out_degree)  # environment: enabled edges not yet into the attractor
    queue: deque[int] = deque()
    for q in range(n):
        if lists.target[q]:
            rank[q] = 0
            queue.append(q)
    for q in range(n):  # stuck environment states: "for all" over no move holds, rank 1
        if stuck_wins and rank[q] < 0 and not lists.agent[q] and counter[q] == 0 and not lists.lost[q]:
            rank[q] = 1
            queue.append(q)
    while queue:  # FIFO: states leave the queue in order of rank
        v = queue.popleft()
        for u in lists.predecessors[v]:
            if rank[u] >= 0:
                continue
            if not lists.agent[u]:
                counter[u] -= 1
                if counter[u] > 0:
                    continue
            rank[u] = rank[v] + 1  # agent: first successor in; environment: last one in
            queue.append(u)
    return rank


def counter_attractor(game: Game, target: np.ndarray | None = None,
                      edge_mask: np.ndarray | None = None, *, dead_ends: DeadEnds = PAPERS_RULE) -> Region:
    """Attr(target) by the linear-time counter algorithm in pure Python.

    >>> from gisynth.game.build import game_from_edges
    >>> g = game_from_edges([1, 0, 1], [(0, 1), (1, 2), (2, 2)], [False, False, True])
    >>> counter_attractor(g).rank.tolist()
    [2, 1, 0]
    """
    return _region(counter_ranks(to_lists(game, target, edge_mask), dead_ends), edge_mask, dead_ends)
