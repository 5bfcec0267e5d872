"""The game as a parity game in PGSolver format, so PGSolver or oink can check it on their own.

Stage: ``Game`` (+ the task's ``Acceptance``) -> text (``gisynth export pgsolver``). The agent
(player 1) is Even (owner 0), the environment Odd (owner 1); max-parity (docs/export.md,
"PGSolver"). Node ``q`` is game state ``q``.

* **Reach** (the paper's objective) with two priorities and absorbing targets: every state of F
  has priority 2 and, instead of its moves, a single self-loop (once F is reached the play
  stays there and Even wins); every other state has priority 1, so a play that never reaches F
  sees only 1 and Odd wins. With max- and min-parity alike Even's region is Attr(F).
* **Safety**: unsafe states have priority 1 and a self-loop, the others priority 0.
* **Büchi, co-Büchi, parity**: each state has its task state's priority
  (``Acceptance.priorities``: Büchi marks 2, others 1; co-Büchi persist states 0, others 1;
  parity as given) and its moves.
* A state without moves would end the play, which a parity game does not allow. As in the
  solvers (a player who cannot move loses), an agent dead end moves to the losing sink ``n``
  (priority 1, self-loop) and an environment dead end to the winning sink ``n + 1``
  (priority 0, or 2 for reach). Both sinks are always written.

Parallel edges (two actions to one state) are one successor. Names are the state labels with
``"`` replaced by ``'`` (PGSolver names cannot escape quotes); ``names=False`` leaves them out
(large games for benchmarks).
"""

from __future__ import annotations

import numpy as np

from gisynth.automata.acceptance import Acceptance
from gisynth.game.compiled import AGENT, Game

EVEN, ODD = 0, 1
LOSING, WINNING = 1, 2


def _name(text: str) -> str:
    clean = text.replace('"', "'").replace("\\", "/").replace("\n", " ").replace("\r", " ")
    return f'"{clean}"'


def node_priorities(game: Game, acceptance: Acceptance | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(priority per state, absorbing per state): the encoding of the module docstring."""
    kind = "reach" if acceptance is None else acceptance.kind
    if kind == "reach":
        return np.where(game.final, WINNING, LOSING).astype(np.int64), np.asarray(game.final)
    marks = np.asarray(acceptance.marks)[game.components[:, 3]]
    if kind == "safety":
        return np.where(marks, LOSING, 0).astype(np.int64), marks
    priority = np.asarray(acceptance.priorities(), dtype=np.int64)[game.components[:, 3]]
    return priority, np.zeros(game.n_states, dtype=bool)


def pgsolver_text(game: Game, acceptance: Acceptance | None = None, names: bool = True) -> str:
    """The parity game of ``game`` under ``acceptance`` (default: reach F; module docstring).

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
    priority, absorbing = node_priorities(game, acceptance)
    win_priority = WINNING if acceptance is None or acceptance.kind == "reach" else 0
    lines = [f"parity {win};"]
    degree = np.diff(game.indptr)
    targets = game.targets.tolist()
    indptr = game.indptr.tolist()
    owner = np.where(game.turn == AGENT, EVEN, ODD).tolist()
    priority_list = priority.tolist()
    for q in range(n):
        if absorbing[q]:
            successors = str(q)
        elif degree[q] == 0:
            successors = str(lose if owner[q] == EVEN else win)
        else:
            successors = ",".join(map(str, dict.fromkeys(targets[indptr[q]:indptr[q + 1]])))
        name = f" {_name(game.label(q))}" if names else ""
        lines.append(f"{q} {priority_list[q]} {owner[q]} {successors}{name};")
    lines.append(f"{lose} {LOSING} {ODD} {lose}" + (' "lose";' if names else ";"))
    lines.append(f"{win} {win_priority} {EVEN} {win}" + (' "win";' if names else ";"))
    return "\n".join(lines) + "\n"
