"""Parity games by Zielonka's recursive algorithm, on attractors of shrinking subgames.

Stage: ``Subgame`` (total; ``solve.objective`` removes dead ends first) + priorities per state
-> the agent's winning states, strategies for both players in ``Subgame.strategy``.
Max-parity: a play is won by the agent (Even) when the highest priority it sees infinitely
often is even, by the environment (Odd) otherwise, as in PGSolver and oink.

Zielonka, "Infinite games on finitely coloured graphs with applications to automata on
infinite trees", TCS 200 (1998); the formulation with the second recursive call as a loop is
the one of oink's ``--zlk`` (van Dijk, "Oink: an implementation and evaluation of modern
parity game solvers", TACAS 2018). With d the top priority and p its player: A = Attr_p(d);
solve G \\ A; if the opponent o wins nothing there, p wins all of G (attract to d, then to any
alive successor from d; play the subgame's strategy elsewhere); otherwise o wins B =
Attr_o(W_o(G \\ A)) in G as well, which is removed, and the loop goes on in G \\ B. Recursion
depth is at most the number of distinct priorities. Attractors cost the subgame's edges only
(``solve.subgame``).

Before the recursion, self-loops are settled as oink's preprocessing does (``solveSelfloops``): a
state whose owner likes its own priority and can loop on it is won by that owner (it loops
forever), a state whose only move is a loop on a priority its owner dislikes is lost by it. Each
is a dominion, and so is its attractor; removing those leaves a total subgame whose solution,
with them, is the whole game's. On random games this settles most states with two attractors.
"""

from __future__ import annotations

import numpy as np

from gisynth.arrays import csr_positions
from gisynth.game.compiled import AGENT, ENVIRONMENT
from gisynth.solve.subgame import Subgame, opponent


def _owner_of(priority: int) -> int:
    return AGENT if priority % 2 == 0 else ENVIRONMENT


def _solve(sub: Subgame, priority: np.ndarray, states: np.ndarray, won: dict[int, list[np.ndarray]]) -> None:
    # On entry and on return ``sub.alive`` holds exactly ``states`` (of the subgames seen from here).
    removed = []
    while len(states):
        levels = priority[states]
        top = int(levels.max())
        p = _owner_of(top)
        o = opponent(p)
        attracted = sub.attract(p, states[levels == top])
        sub.remove(attracted)
        inner: dict[int, list[np.ndarray]] = {AGENT: [], ENVIRONMENT: []}
        _solve(sub, priority, states[sub.alive[states]], inner)
        sub.restore(attracted)
        lost = [s for s in inner[o] if len(s)]
        if not lost:
            tops = states[(levels == top) & (sub.turn[states] == p)]
            sub.keep_inside(tops, sub.alive)
            won[p].append(states)
            break
        escaped = sub.attract(o, np.concatenate(lost))
        won[o].append(escaped)
        sub.remove(escaped)
        removed.append(escaped)
        states = states[sub.alive[states]]
    for escaped in removed:
        sub.restore(escaped)


def _settle_self_loops(sub: Subgame, priority: np.ndarray, won: dict[int, list[np.ndarray]]) -> list[np.ndarray]:
    """Remove the attractors of the self-loop dominions (module docstring); return what was removed."""
    game = sub.game
    src = game.source
    loops = np.flatnonzero(game.targets == src)
    loops = loops[sub.enabled[loops] & sub.alive[src[loops]]]
    q = src[loops]
    owner = sub.turn[q]
    likes = (priority[q] % 2 == 0) == (owner == AGENT)
    alone = np.zeros(game.n_states, dtype=bool)
    disliked = q[~likes]
    if len(disliked):  # a disliked loop decides only when it is the owner's one move
        positions = csr_positions(game.indptr, disliked)
        live = sub.enabled[positions] & sub.alive[game.targets[positions]]
        degree = np.bincount(src[positions[live]], minlength=game.n_states)
        alone[disliked] = degree[disliked] == 1
    sub.strategy[q[likes]] = loops[likes]
    removed = []
    for player in (AGENT, ENVIRONMENT):
        seeds = q[(likes & (owner == player)) | (~likes & alone[q] & (owner != player))]
        seeds = seeds[sub.alive[seeds]]
        if len(seeds):
            attracted = sub.attract(player, seeds)
            won[player].append(attracted)
            sub.remove(attracted)
            removed.append(attracted)
    return removed


def zielonka(sub: Subgame, priority: np.ndarray) -> np.ndarray:
    """The alive states won by the agent (Even) in the max-parity game with ``priority``.

    >>> from gisynth.game.build import game_from_edges
    >>> g = game_from_edges([1, 0], [(0, 0), (0, 1), (1, 1), (1, 0)], [False] * 2)
    >>> zielonka(Subgame(g), np.array([1, 2])).tolist()
    [True, True]
    """
    won: dict[int, list[np.ndarray]] = {AGENT: [], ENVIRONMENT: []}
    priority = np.asarray(priority)
    removed = _settle_self_loops(sub, priority, won)
    _solve(sub, priority, sub.states(), won)
    for states in removed:
        sub.restore(states)
    winning = np.zeros(sub.game.n_states, dtype=bool)
    for states in won[AGENT]:
        winning[states] = True
    return winning
