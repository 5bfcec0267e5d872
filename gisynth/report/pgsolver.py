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
"""

from __future__ import annotations

import numpy as np

from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import PAPERS_RULE, DeadEnds

EVEN, ODD = 0, 1
LOSING, WINNING = 1, 2


def _name(text: str) -> str:
    clean = text.replace('"', "'").replace("\\", "/").replace("\n", " ").replace("\r", " ")
    return f'"{clean}"'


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
    lines = [f"parity {win};"]
    degree = np.diff(game.indptr)
    for q in range(n):
        agent = game.turn[q] == AGENT
        if game.final[q]:
            priority, successors = WINNING, [q]
        elif degree[q] == 0:
            priority, successors = LOSING, [lose if agent or dead_ends != PAPERS_RULE else win]
        else:
            priority = LOSING
            # Parallel edges (two actions to one state) are one successor in a parity game.
            successors = list(dict.fromkeys(int(t) for t in game.targets[game.indptr[q]:game.indptr[q + 1]]))
        owner = EVEN if agent else ODD
        lines.append(f"{q} {priority} {owner} {','.join(map(str, successors))} {_name(game.label(q))};")
    lines.append(f"{lose} {LOSING} {ODD} {lose} \"lose\";")
    lines.append(f"{win} {WINNING} {EVEN} {win} \"win\";")
    return "\n".join(lines) + "\n"
