"""A plain one-player reference: once one player's strategy is fixed, can the other player,
choosing every move, win some play? Graph search on Python lists, no attractor code.

Plays end at a terminal state or go on forever. Terminal: a lost state (``Game.lost``: an
avoided state entered, lost by the agent whatever follows), F (reach: the agent has won), an
unsafe state (safety: the agent has lost), and a dead end (the player to move cannot move: a
stuck agent loses, a stuck environment is the agent's win under the paper's rule only, as in
``solve.attractor``). An infinite play is judged
by its cycle: reach lost by the agent, safety won, the others by the max priority of the cycle
(``Acceptance.priorities``: Büchi, co-Büchi, parity).
"""

from __future__ import annotations

import numpy as np

from gisynth.game.compiled import AGENT, Game
from gisynth.solve.objective import on_states


def fixed(game: Game, mask: np.ndarray | None, move: np.ndarray, player: int) -> list[list[int]]:
    """Successor lists with ``player``'s states that have a ``move`` held to that one edge."""
    succ: list[list[int]] = [[] for _ in range(game.n_states)]
    for e in range(game.n_transitions):
        q = int(game.source[e])
        if mask is not None and not mask[e]:
            continue
        if int(game.turn[q]) == player and move[q] >= 0 and move[q] != e:
            continue
        succ[q].append(int(game.targets[e]))
    return succ


def _terminal_winner(game: Game, succ: list[list[int]], q: int, kind: str, marks: np.ndarray,
                     stuck_wins: bool) -> int | None:
    """Who has won when the play is at q, or None if it goes on."""
    if game.lost is not None and game.lost[q]:  # an avoided state entered: lost whatever follows
        return 1 - AGENT
    if kind == "reach" and game.final[q]:
        return AGENT
    if kind == "safety" and marks[q]:
        return 1 - AGENT
    if not succ[q]:
        return AGENT if int(game.turn[q]) != AGENT and stuck_wins else 1 - AGENT
    return None


def can_win(game: Game, succ: list[list[int]], start: int, acceptance, who: int, stuck_wins: bool) -> bool:
    """Whether ``who``, choosing every move of ``succ``, wins some play from ``start``."""
    kind = acceptance.kind
    marks = on_states(game, acceptance.marks)
    if kind == "reach":
        priority = np.ones(game.n_states, dtype=int)
    elif kind == "safety":
        priority = np.zeros(game.n_states, dtype=int)
    else:
        priority = on_states(game, acceptance.priorities())
    winner = [_terminal_winner(game, succ, q, kind, marks, stuck_wins) for q in range(game.n_states)]
    seen, stack = {start}, [start]
    while stack:
        q = stack.pop()
        if winner[q] is not None:
            continue
        for t in succ[q]:
            if t not in seen:
                seen.add(t)
                stack.append(t)
    if any(winner[q] == who for q in seen):
        return True
    parity = 0 if who == AGENT else 1
    for d in sorted({int(priority[q]) for q in seen}):
        if d % 2 != parity:
            continue
        allowed = {q for q in seen if winner[q] is None and priority[q] <= d}
        for s in (q for q in allowed if priority[q] == d):
            todo, back = list(succ[s]), set()
            while todo:  # does s reach itself through allowed states?
                t = todo.pop()
                if t == s:
                    return True
                if t in allowed and t not in back:
                    back.add(t)
                    todo.extend(succ[t])
    return False
