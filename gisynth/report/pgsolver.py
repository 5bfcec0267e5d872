"""The game as a parity game in PGSolver format, so PGSolver or oink can check Attr(F) on their own.

Stage: ``Game`` -> text (``gisynth export pgsolver``). Reachability is encoded with two
priorities and absorbing targets (docs/export.md, "PGSolver"):

* the agent (player 1) is Even (owner 0), the environment Odd (owner 1);
* every state of F has priority 2 and, instead of its moves, a single self-loop: once F is
  reached the play stays there and Even wins, whatever happens after (the game ends in F);
* every other state has priority 1, so a play that never reaches F sees only 1 and Odd wins;
* a state without moves would end the play, which a parity game does not allow. Following the
  attractor's literal reading of eq. (attractor), an agent dead end is lost for the agent (there
  is no move to exist) and moves to the losing sink ``n`` (priority 1, self-loop), and an
  environment dead end is won by the agent (the "for all" holds vacuously) and moves to the
  winning sink ``n + 1`` (priority 2, self-loop); under ``task.dead_ends: agent-loses`` it moves
  to the losing sink too. Both sinks are always written.

With max-parity (PGSolver's convention) and min-parity alike, the plays won by Even are exactly
those that reach F or a winning sink, so Even's winning region restricted to ``0 .. n-1`` is
Attr(F). Node ``q`` is game state ``q``; names are the state labels with ``"`` replaced by ``'``
(PGSolver names cannot escape quotes).

Lines are written from the game's arrays in a few numpy passes (``report.columns``): a game of
10^7 transitions is written in seconds, not minutes.
"""

from __future__ import annotations

import numpy as np

from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import PAPERS_RULE, DeadEnds
from gisynth.report.columns import Choice, Const, Ints, text_rows

EVEN, ODD = 0, 1
LOSING, WINNING = 1, 2


def _clean(text: str) -> bytes:
    return text.replace('"', "'").replace("\\", "/").replace("\n", " ").replace("\r", " ").replace("\0", " ").encode()


def first_successors(game: Game) -> np.ndarray:
    """Per edge, whether it is the first edge of its source to its target (parallel edges, two
    actions to one state, are one successor in a parity game)."""
    key = game.source.astype(np.int64) * max(game.n_states, 1) + game.targets
    order = np.argsort(key, kind="stable")
    ordered = key[order]
    first = np.ones(len(key), dtype=bool)
    first[order[1:]] = ordered[1:] != ordered[:-1]
    return first


def pgsolver_text(game: Game, *, dead_ends: DeadEnds = PAPERS_RULE) -> str:
    """The parity game encoding reachability of F on ``game`` (module docstring); under
    ``dead_ends="agent-loses"`` an environment dead end moves to the losing sink as well.

    >>> from gisynth.game.build import game_from_edges
    >>> print(pgsolver_text(game_from_edges([1, 0], [(0, 1)], [False, True])), end="")
    parity 3;
    0 1 0 1 "(0, 0, 1, 0)";
    1 2 1 1 "(1, 0, 0, 0)";
    2 1 1 2 "lose";
    3 2 0 3 "win";
    """
    n = game.n_states
    lose, win = n, n + 1
    agent = game.turn == AGENT
    degree = np.diff(game.indptr)
    moving = ~game.final & (degree > 0)
    kept = first_successors(game) & moving[game.source]
    # One entry (node, successor) per line element: the kept moves, F's self-loops, dead ends' sinks.
    special = np.flatnonzero(~moving)
    # A dead end goes to a sink: the losing one for the agent, for the environment as the rule says.
    special_target = np.where(game.final[special], special,
                              np.where(agent[special] | (dead_ends != PAPERS_RULE), lose, win))
    node = np.concatenate([game.source[kept], special]).astype(np.int64)
    order = np.argsort(node, kind="stable")
    node = node[order]
    target = np.concatenate([game.targets[kept], special_target]).astype(np.int64)[order]
    first = np.ones(len(node), dtype=bool)
    first[1:] = node[1:] != node[:-1]
    last = np.ones(len(node), dtype=bool)
    last[:-1] = first[1:]
    # " priority owner " of the node: one of four, picked per line
    kind = (game.final.astype(np.int64) * 2 + np.where(agent, EVEN, ODD))[node]
    kinds = [f" {p} {o} ".encode() for p in (LOSING, WINNING) for o in (EVEN, ODD)]
    components = game.components[node]
    rows = text_rows([
        Ints(node, first), Choice(kind, kinds, first), Ints(target), Const(b",", ~last),
        Const(b' "(', last), Choice(components[:, 0], [_clean(s) for s in game.agent_states], last),
        Const(b", ", last), Choice(components[:, 1], [_clean(s) for s in game.environment_states], last),
        Const(b", ", last), Ints(components[:, 2], last), Const(b", ", last),
        Choice(components[:, 3], [_clean(s) for s in game.task_states], last), Const(b')";\n', last),
    ], len(node))
    header = f"parity {win};\n".encode()
    sinks = f'{lose} {LOSING} {ODD} {lose} "lose";\n{win} {WINNING} {EVEN} {win} "win";\n'.encode()
    return (header + rows + sinks).decode()
