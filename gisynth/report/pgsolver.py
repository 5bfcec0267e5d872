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
* **GR(1)** (patrol beside ``task.assume``) is no parity condition on these states (the
  assumptions need a counter of their own): a ``CompileError`` says so.
* A state without moves would end the play, which a parity game does not allow. As in the
  solvers (a player who cannot move loses), an agent dead end moves to the losing sink ``n``
  (priority 1, self-loop) and an environment dead end to the winning sink ``n + 1``
  (priority 0, or 2 for reach), or to the losing one under ``task.dead_ends: agent-loses`` and
  where the play is lost already (``Game.lost``: an avoided state was entered).
  Both sinks are always written.

Parallel edges (two actions to one state) are one successor. Names are the state labels with
``"`` replaced by ``'`` (PGSolver names cannot escape quotes); ``names=False`` leaves them out
(large games for benchmarks).

Lines are written from the game's arrays in a few numpy passes (``report.columns``): a game of
10^7 transitions is written in seconds, not minutes.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from gisynth.automata.acceptance import Acceptance
from gisynth.errors import CompileError
from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import PAPERS_RULE, DeadEnds
from gisynth.report.columns import Choice, Const, Ints, text_chunks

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


def node_priorities(game: Game, acceptance: Acceptance | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(priority per state, absorbing per state): the encoding of the module docstring."""
    kind = "reach" if acceptance is None else acceptance.kind
    if kind == "reach":
        return np.where(game.final, WINNING, LOSING).astype(np.int64), np.asarray(game.final)
    assert acceptance is not None
    marks = np.asarray(acceptance.marks)[game.components[:, 3]]
    if kind == "safety":
        return np.where(marks, LOSING, 0).astype(np.int64), marks
    if kind == "gr1":
        raise CompileError("a GR(1) task (task.assume) is no parity condition on the game's states: the "
                           "assumptions need a counter of their own, which export pgsolver does not add",
                           hint="drop task.assume to export the patrol as Büchi")
    priority = np.asarray(acceptance.priorities(), dtype=np.int64)[game.components[:, 3]]
    return priority, np.zeros(game.n_states, dtype=bool)


def pgsolver_text(game: Game, acceptance: Acceptance | None = None, names: bool = True, *,
                  dead_ends: DeadEnds = PAPERS_RULE) -> str:
    """The parity game of ``game`` under ``acceptance`` (default: reach F; module docstring);
    under ``dead_ends="agent-loses"`` an environment dead end moves to the losing sink as well.
    ``pgsolver_chunks``, joined.

    >>> from gisynth.game.build import game_from_edges
    >>> print(pgsolver_text(game_from_edges([1, 0], [(0, 1)], [False, True])), end="")
    parity 3;
    0 1 0 1 "(0, 0, 1, 0)";
    1 2 1 1 "(1, 0, 0, 0)";
    2 1 1 2 "lose";
    3 2 0 3 "win";
    """
    return b"".join(pgsolver_chunks(game, acceptance, names, dead_ends=dead_ends)).decode()


def pgsolver_chunks(game: Game, acceptance: Acceptance | None = None, names: bool = True, *,
                    dead_ends: DeadEnds = PAPERS_RULE) -> Iterator[bytes | bytearray]:
    """``pgsolver_text`` as UTF-8 chunks, streamed from the arrays (a file of 10^7 edges is
    never held whole); a condition with no parity form fails here, before the first chunk."""
    columns, n_lines = _columns(game, acceptance, names, dead_ends)
    return _chunks(game, acceptance, columns, n_lines, names)


def _columns(game: Game, acceptance: Acceptance | None, names: bool,
             dead_ends: DeadEnds) -> tuple[list[Const | Ints | Choice], int]:
    """The line elements of the nodes' lines (``report.columns``) and how many there are."""
    n = game.n_states
    lose, win = n, n + 1
    agent = game.turn == AGENT
    degree = np.diff(game.indptr)
    priority, absorbing = node_priorities(game, acceptance)
    moving = ~absorbing & (degree > 0)
    kept = first_successors(game) & moving[game.source]
    # One entry (node, successor) per line element: the kept moves, absorbing self-loops, dead ends' sinks.
    special = np.flatnonzero(~moving)
    # A dead end goes to a sink: the losing one for the agent and in a lost state (``Game.lost``),
    # for the environment as the rule says.
    doomed = agent[special] | (dead_ends != PAPERS_RULE)
    if game.lost is not None:
        doomed |= game.lost[special]
    special_target = np.where(absorbing[special], special, np.where(doomed, lose, win))
    node = np.concatenate([game.source[kept], special]).astype(np.int64)
    order = np.argsort(node, kind="stable")
    node = node[order]
    target = np.concatenate([game.targets[kept], special_target]).astype(np.int64)[order]
    first = np.ones(len(node), dtype=bool)
    first[1:] = node[1:] != node[:-1]
    last = np.ones(len(node), dtype=bool)
    last[:-1] = first[1:]
    owner = np.where(agent, EVEN, ODD)[node]
    columns: list[Const | Ints | Choice] = [Ints(node, first), Const(b" ", first), Ints(priority[node], first), Const(b" ", first),
               Ints(owner, first), Const(b" ", first), Ints(target), Const(b",", ~last)]
    if names:
        components = game.components[node]
        columns += [
            Const(b' "(', last), Choice(components[:, 0], [_clean(s) for s in game.agent_states], last),
            Const(b", ", last), Choice(components[:, 1], [_clean(s) for s in game.environment_states], last),
            Const(b", ", last), Ints(components[:, 2], last), Const(b", ", last),
            Choice(components[:, 3], [_clean(s) for s in game.task_states], last), Const(b')";\n', last)]
    else:
        columns.append(Const(b";\n", last))
    return columns, len(node)


def _chunks(game: Game, acceptance: Acceptance | None, columns: list[Const | Ints | Choice], n_lines: int,
            names: bool) -> Iterator[bytes | bytearray]:
    lose, win = game.n_states, game.n_states + 1
    win_priority = WINNING if acceptance is None or acceptance.kind == "reach" else 0
    yield f"parity {win};\n".encode()
    yield from text_chunks(columns, n_lines)
    yield (f"{lose} {LOSING} {ODD} {lose}" + (' "lose";\n' if names else ";\n")
           + f"{win} {win_priority} {EVEN} {win}" + (' "win";\n' if names else ";\n")).encode()
