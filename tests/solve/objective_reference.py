"""Plain reference solvers for the infinite objectives: fixed points of the controllable
predecessor on Python sets, written from the mu-calculus formulas, with no attractor code.

CPre(X): agent states with some successor in X, environment states with all successors in X
(so an environment dead end is in every CPre, an agent dead end in none: a player who cannot
move loses, the convention of eq. (attractor)). With ``stuck_wins=False`` (``task.dead_ends:
agent-loses``) an environment dead end is in no CPre either, and a lost state (``Game.lost``) is
in none under either rule.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np

from gisynth.game.compiled import AGENT, Game
from gisynth.game.packed import PackedStates


def with_lost(game: Game, seeds: list[int]) -> Game:
    """``game`` with task state q at state q, and lost (``Game.task_lost``) the states ``seeds``
    lead to from which no final state can be reached: closed under the moves, as avoid's
    "violated" is."""
    succ = successors(game)
    closure, stack = set(), list(seeds)
    while stack:
        q = stack.pop()
        if q not in closure:
            closure.add(q)
            stack.extend(succ[q])
    hopeful = {int(q) for q in np.flatnonzero(game.final)}
    while grown := {q for q in range(game.n_states) if q not in hopeful and any(t in hopeful for t in succ[q])}:
        hopeful |= grown
    lost = np.zeros(game.n_states, dtype=bool)
    lost[[q for q in closure if q not in hopeful]] = True
    components = game.components.astype(np.int64)  # room for a column of state ids
    components[:, 3] = np.arange(game.n_states)
    return replace(game, components=PackedStates.of(components), task_states=tuple(str(q) for q in range(game.n_states)),
                   task_lost=lost)


def successors(game: Game, mask: np.ndarray | None = None) -> list[list[int]]:
    out: list[list[int]] = [[] for _ in range(game.n_states)]
    for e in range(game.n_transitions):
        if mask is None or mask[e]:
            out[int(game.source[e])].append(int(game.targets[e]))
    return out


def cpre(game: Game, succ: list[list[int]], region: set[int], stuck_wins: bool = True) -> set[int]:
    out = set()
    for q in range(game.n_states):
        if game.lost is not None and game.lost[q]:
            continue
        mine = int(game.turn[q]) == AGENT
        if (mine and any(t in region for t in succ[q])) or \
           (not mine and (stuck_wins or succ[q]) and all(t in region for t in succ[q])):
            out.add(q)
    return out


def _fixpoint(step: Callable[[set[int]], set[int]], start: set[int]) -> set[int]:
    """Apply ``step`` from ``start`` until nothing changes: the least fixed point from the empty
    set, the greatest from all states (the step is monotone, so either ends)."""
    x = start
    while (new := step(x)) != x:
        x = new
    return x


def safety_reference(game: Game, unsafe: np.ndarray, mask: np.ndarray | None = None, stuck_wins: bool = True) -> np.ndarray:
    """nu Z. safe ∩ CPre(Z)."""
    succ = successors(game, mask)
    safe = {q for q in range(game.n_states) if not unsafe[q]}
    return _mask(game, _fixpoint(lambda z: safe & cpre(game, succ, z, stuck_wins), set(range(game.n_states))))


def buchi_reference(game: Game, accepting: np.ndarray, mask: np.ndarray | None = None, stuck_wins: bool = True) -> np.ndarray:
    """nu Z. mu Y. (B ∩ CPre(Z)) ∪ CPre(Y)."""
    succ = successors(game, mask)
    b = {q for q in range(game.n_states) if accepting[q]}

    def mu_y(z: set[int]) -> set[int]:
        target = b & cpre(game, succ, z, stuck_wins)
        return _fixpoint(lambda y: target | cpre(game, succ, y, stuck_wins), set())

    return _mask(game, _fixpoint(mu_y, set(range(game.n_states))))


def cobuchi_reference(game: Game, stay: np.ndarray, mask: np.ndarray | None = None, stuck_wins: bool = True) -> np.ndarray:
    """mu Z. nu Y. CPre(Z) ∪ (P ∩ CPre(Y))."""
    succ = successors(game, mask)
    p = {q for q in range(game.n_states) if stay[q]}

    def nu_y(z: set[int]) -> set[int]:
        reach = cpre(game, succ, z, stuck_wins)
        return _fixpoint(lambda y: reach | (p & cpre(game, succ, y, stuck_wins)), set(range(game.n_states)))

    return _mask(game, _fixpoint(nu_y, set()))


def parity_reference(game: Game, priority: np.ndarray, mask: np.ndarray | None = None, stuck_wins: bool = True) -> np.ndarray:
    """Max-parity by the plain recursive Zielonka on sets, after the dead ends are settled
    with the same CPre convention (a stuck player loses)."""
    succ = successors(game, mask)
    owner = [int(game.turn[q]) for q in range(game.n_states)]
    nodes = set(range(game.n_states))

    def attract(target: set[int], player: int, inside: set[int]) -> set[int]:
        region = set(target) & inside
        changed = True
        while changed:
            changed = False
            for v in inside - region:
                moves = [t for t in succ[v] if t in inside]
                if (owner[v] == player and any(t in region for t in moves)) or \
                   (owner[v] != player and moves and all(t in region for t in moves)):
                    region.add(v)
                    changed = True
        return region

    stuck_env = {q for q in nodes if not succ[q] and owner[q] != AGENT}
    stuck_agent = {q for q in nodes if not succ[q] and owner[q] == AGENT}
    if not stuck_wins:
        stuck_agent, stuck_env = stuck_agent | stuck_env, set()
    if game.lost is not None:  # lost whatever follows: seeds of the environment's
        lost_states = set(np.flatnonzero(game.lost).tolist())
        stuck_agent, stuck_env = stuck_agent | lost_states, stuck_env - lost_states
    won = attract(stuck_env, AGENT, nodes) | stuck_env
    lost = attract(stuck_agent, 1 - AGENT, nodes) | stuck_agent
    rest = nodes - won - lost

    def solve(g: set[int]) -> tuple[set[int], set[int]]:  # (agent's, environment's)
        if not g:
            return set(), set()
        d = max(int(priority[v]) for v in g)
        p = AGENT if d % 2 == 0 else 1 - AGENT
        a = attract({v for v in g if priority[v] == d}, p, g)
        w = solve(g - a)
        w_p, w_o = (w[0], w[1]) if p == AGENT else (w[1], w[0])
        if not w_o:
            return (g, set()) if p == AGENT else (set(), g)
        b = attract(w_o, 1 - p, g)
        w2 = solve(g - b)
        if p == AGENT:
            return w2[0], w2[1] | b
        return w2[0] | b, w2[1]

    return _mask(game, won | solve(rest)[0])


def _mask(game: Game, states: set[int]) -> np.ndarray:
    out = np.zeros(game.n_states, dtype=bool)
    out[list(states)] = True
    return out


def gr1_reference(game: Game, guarantee: np.ndarray, assumptions: list[np.ndarray], mask: np.ndarray | None = None,
                  stuck_wins: bool = True) -> np.ndarray:
    """GR(1) (J infinitely often, or some A_i finitely often) reduced to parity: beside each state
    a counter c waits for A_c and marks a round of all of them (c = m); priority 2 at J, else 1 at a
    round, else 0, so the agent wins exactly when J recurs or the rounds stop. The objective
    ignores prefixes, so a state wins as (state, c = 0) does."""
    from gisynth.game.build import game_from_edges

    m, n = len(assumptions), game.n_states
    succ = successors(game, mask)

    def after(c: int, t: int) -> int:
        awaited = 0 if c == m else c
        return awaited + 1 if m and assumptions[awaited][t] else awaited

    edges = [(q * (m + 1) + c, t * (m + 1) + after(c, t)) for q in range(n) for c in range(m + 1) for t in succ[q]]
    product = game_from_edges(np.repeat(np.asarray(game.turn), m + 1), edges, [False] * (n * (m + 1)))
    components = product.components.astype(np.int64)  # room for a column of state ids
    components[:, 3] = np.arange(product.n_states)
    lost = None if game.lost is None else np.repeat(np.asarray(game.lost), m + 1)
    product = replace(product, components=PackedStates.of(components), task_states=tuple(map(str, range(product.n_states))),
                      task_lost=lost)
    priority = np.array([2 if guarantee[q] else int(c == m) for q in range(n) for c in range(m + 1)])
    return parity_reference(product, priority, None, stuck_wins).reshape(n, m + 1)[:, 0]
