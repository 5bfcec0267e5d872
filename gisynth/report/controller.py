"""A winning strategy written out as a controller: ``gisynth export strategy --format json|python|mealy``.

Stage: ``StrategyTable`` -> text. Three forms of the same table (docs/control.md):

* ``json`` (format ``gisynth-strategy`` v1): the moves keyed by observable state, i.e. the agent's
  state, the environment's state and the task state (the agent's memory), and where each
  environment move leads.
* ``python``: a module that needs nothing but the standard library, with ``move(state)`` and a
  ``Controller`` that keeps the memory along a play.
* ``mealy``: a Mealy machine in a small line format: its states are the covered agent states,
  its inputs the environment's actions, its outputs the agent's moves.

Every form says the objective it guarantees and the states it covers. Rows come in state-id
order, so the same spec gives the same bytes.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from gisynth.arrays import csr_positions
from gisynth.control.strategy_table import StrategyTable
from gisynth.game.compiled import AGENT
from gisynth.report.columns import Choice, Const, Field, Ints, json_strings, text_rows

FORMAT = "gisynth-strategy"
VERSION = 1
GUARANTEE = ("from every start listed, every play in which the agent follows these moves reaches "
             "the task's final states within the start's rank in turns, whatever the environment does")
_FOREVER = "whatever the environment does; a play ends only when the environment cannot move"
GUARANTEES = {
    "reach": GUARANTEE,
    "safety": "from every start listed, every play in which the agent follows these moves never enters the "
              "task's unsafe states, " + _FOREVER,
    "buchi": "from every start listed, every play in which the agent follows these moves visits the task's "
             "accepting states infinitely often, " + _FOREVER,
    "gr1": "from every start listed, every play in which the agent follows these moves visits the task's "
           "accepting states infinitely often, or sees one of the environment's assumptions (task.assume) only "
           "finitely often, " + _FOREVER,
    "cobuchi": "from every start listed, every play in which the agent follows these moves eventually stays in "
               "the task's persist states forever, " + _FOREVER,
    "parity": "from every start listed, every play in which the agent follows these moves sees an even highest "
              "priority infinitely often, " + _FOREVER,
}
COUNTER_GUARANTEE = ("from every start listed (after the agent's first move from a lost initial state), every play "
                     "in which the environment follows these moves is lost by the agent for the task's {kind} "
                     "objective, whatever the agent does")


def guarantee(table: StrategyTable) -> str:
    """What every play the table's controller allows keeps: the agent's objective, or its loss."""
    if table.player != AGENT:
        return COUNTER_GUARANTEE.format(kind=table.objective)
    return GUARANTEES[table.objective]


@dataclass(frozen=True)
class _Rows:
    """The table as the arrays every form writes from (rows in state-id order, numpy only:
    a controller can cover millions of states).

    ``moves`` are the covered agent states with a move, ``replies`` the covered environment
    states; ``after[i]`` is the reply row move i leads to, ``starts`` index ``moves``. Each
    entry of a reply's ``next`` (its enabled moves, in edge order; none once the play is done)
    is one element of ``entry_reply`` (its reply row), ``entry_action`` and ``entry_move`` (the
    move row it leads to, -1 when it enters F: null)."""

    table: StrategyTable
    moves: np.ndarray
    replies: np.ndarray
    after: np.ndarray
    starts: np.ndarray
    entry_reply: np.ndarray
    entry_action: np.ndarray
    entry_move: np.ndarray


def _rows(table: StrategyTable) -> _Rows:
    game = table.game
    moves, replies = table.agent_states, table.environment_states
    move_row = np.full(game.n_states, -1, dtype=np.int64)
    move_row[moves] = np.arange(len(moves))
    reply_row = np.full(game.n_states, -1, dtype=np.int64)
    reply_row[replies] = np.arange(len(replies))
    after = reply_row[game.targets[table.move[moves]]]
    starts = move_row[table.starts]
    live = replies[~table.ends[replies]]
    edges = csr_positions(game.indptr, live)
    if table.region.edge_mask is not None:
        edges = edges[table.region.edge_mask[edges]]
    return _Rows(table, moves, replies, after, starts[starts >= 0], reply_row[game.source[edges]],
                 game.actions[edges].astype(np.int64), move_row[game.targets[edges]])


def _covers(rows: _Rows) -> dict[str, int]:
    mine, theirs = len(rows.moves), len(rows.replies)
    agent, environment = (mine, theirs) if rows.table.player == AGENT else (theirs, mine)
    return {"agent_states": agent, "environment_states": environment, "game_states": rows.table.game_states or rows.table.game.n_states}


def _name_columns(rows: _Rows, states: np.ndarray, quote: Callable[[Sequence[str]], list[bytes]],
                  between: bytes, labels: tuple[bytes, bytes, bytes] = (b"", b"", b""),
                  where: np.ndarray | None = None) -> list[Field]:
    """The (agent, environment, task) names of ``states``, quoted, each after its label and
    separated by ``between``."""
    game = rows.table.game
    c = game.components[states]
    columns: list[Field] = []
    for i, (column, names) in enumerate(zip((0, 1, 3), (game.agent_states, game.environment_states, game.task_states))):
        columns += [Const((between if i else b"") + labels[i], where), Choice(c[:, column], quote(names), where)]
    return columns


def _ends(n: int, last: bytes, other: bytes, where: np.ndarray | None = None) -> list[Field]:
    """``other`` after every row but the last (of those ``where`` marks), ``last`` after it."""
    marked = np.ones(n, dtype=bool) if where is None else np.asarray(where, dtype=bool)
    final = np.zeros(n, dtype=bool)
    if marked.any():
        final[np.flatnonzero(marked)[-1]] = True
    return [Const(other, marked & ~final), Const(last, final)]


def _reply_elements(rows: _Rows) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """One element per entry of every reply's ``next``, and one for a reply without entries:
    (reply row, entry index or -1, first of its reply, last of its reply), in reply order."""
    n = len(rows.replies)
    count = np.bincount(rows.entry_reply, minlength=n)
    placeholder = np.flatnonzero(count == 0)
    reply = np.concatenate([rows.entry_reply, placeholder])
    entry = np.concatenate([np.arange(len(rows.entry_reply)), np.full(len(placeholder), -1)])
    order = np.argsort(reply, kind="stable")  # entries are already in reply order, edge order within
    reply, entry = reply[order], entry[order]
    first = np.ones(len(reply), dtype=bool)
    first[1:] = reply[1:] != reply[:-1]
    last = np.ones(len(reply), dtype=bool)
    last[:-1] = first[1:]
    return reply, entry, first, last


def _at(values: np.ndarray, index: np.ndarray) -> np.ndarray:
    """``values[index]``, with any valid value where ``index`` is -1 (cells a ``where`` leaves out)."""
    if not len(values):
        return np.zeros(len(index), dtype=np.int64)
    picked: np.ndarray = values[np.maximum(index, 0)]
    return picked


def _quoted_json(names: Sequence[str]) -> list[bytes]:
    return json_strings(names)


def _action_json(rows: _Rows) -> list[bytes]:
    return json_strings(rows.table.game.action_names)


def _move_actions(rows: _Rows) -> np.ndarray:
    game = rows.table.game
    actions: np.ndarray = game.actions[rows.table.move[rows.moves]].astype(np.int64)
    return actions


def strategy_json(table: StrategyTable, spec_name: str | None = None) -> str:
    """The table as JSON: ``starts`` and ``after``/``next`` are indices into ``moves``/``replies``
    (a ``next`` of null: that reply enters F, and the play is won)."""
    rows = _rows(table)
    head = json.dumps({"format": FORMAT, "version": VERSION, "spec": spec_name,
                       "objective": {"kind": table.objective, "guarantee": guarantee(table)}, "covers": _covers(rows),
                       "starts": rows.starts.tolist()}, ensure_ascii=False)[:-1]
    rank = table.region.rank[rows.moves]
    n = len(rows.moves)
    moves = text_rows([
        Const(b"{"), *_name_columns(rows, rows.moves, _quoted_json, b", ", (b'"agent": ', b'"environment": ', b'"task": ')),
        Const(b', "rank": '), Ints(rank, rank >= 0), Const(b"null", rank < 0), Const(b', "move": '), Choice(_move_actions(rows), _action_json(rows)),
        Const(b', "after": '), Ints(rows.after), *_ends(n, b"}", b"},\n"),
    ], n)
    reply, entry, first, last = _reply_elements(rows)
    real = entry >= 0
    target = np.where(real, _at(rows.entry_move, entry), -1)
    states = rows.replies[reply]
    replies = text_rows([
        Const(b"{", first),
        *_name_columns(rows, states, _quoted_json, b", ", (b'"agent": ', b'"environment": ', b'"task": '), first),
        Const(b', "done": ', first), Choice(table.ends[states].astype(np.int64), [b"false", b"true"], first),
        Const(b', "next": {', first), Const(b", ", real & ~first),
        Choice(_at(rows.entry_action, entry), _action_json(rows), real), Const(b": ", real),
        Ints(target, real & (target >= 0)), Const(b"null", real & (target < 0)),
        *_ends(len(reply), b"}}", b"}},\n", last),
    ], len(reply))
    return (f'{head},\n"moves": [\n' + moves.decode() + '\n],\n"replies": [\n' + replies.decode() + "\n]}\n")


_PYTHON_RUNTIME = '''

def move(state):
    """The move at ``state`` = (agent, environment, task), or None where the strategy does not
    cover it (outside the winning region, or the play is over)."""
    row = _BY_STATE.get(tuple(state))
    return None if row is None else MOVES[row][4]


class Controller:
    """Plays one game: ``next_move()`` gives the agent's move, ``observe(action)`` takes the
    environment's reply; ``done`` is True once the task is done."""

    def __init__(self, agent, environment, task=None):
        rows = [s for s in STARTS if MOVES[s][:2] == (agent, environment) and task in (None, MOVES[s][2])]
        if not rows:
            raise ValueError(f"({agent}, {environment}) is not a winning start of this controller")
        self.row = rows[0]
        self.after = None
        self.done = False

    @property
    def state(self):
        """(agent, environment, task) where the agent moves next; None once the task is done."""
        return None if self.row is None else MOVES[self.row][:3]

    def next_move(self):
        if self.done or self.after is not None:
            raise RuntimeError("the play is over" if self.done else "observe the environment's reply first")
        self.after = MOVES[self.row][5]
        self.done = REPLIES[self.after][3]
        return MOVES[self.row][4]

    def observe(self, action):
        if self.after is None:
            raise RuntimeError("the agent moves first: call next_move()")
        following = REPLIES[self.after][4]
        if action not in following:
            raise ValueError(f"{action!r} is not a move the environment can make here")
        self.row, self.after = following[action], None
        self.done = self.row is None
'''


def _python_strings(names: Sequence[str]) -> list[bytes]:
    return [repr(name).encode() for name in names]


def _python_bools(values: np.ndarray) -> Choice:
    return Choice(values.astype(np.int64), [b"False", b"True"])


def strategy_python(table: StrategyTable, spec_name: str | None = None) -> str:
    """A dependency-free Python module playing the strategy (``move(state)``, ``Controller``)."""
    rows = _rows(table)
    covers = _covers(rows)
    lines = [f'"""Controller for {spec_name or "a gisynth game"}, generated by gisynth export strategy.',
             "",
             f"Objective: {table.objective}. Guarantee: {guarantee(table)}.",
             f"Covers {covers['agent_states']} agent states and "
             f"{covers['environment_states']} environment states of a game of "
             f"{covers['game_states']}. Needs only the standard library.",
             '"""', "",
             f"FORMAT = {FORMAT!r}", f"VERSION = {VERSION}", f"OBJECTIVE = {json.dumps(table.objective)}",
             f"GUARANTEE = {guarantee(table)!r}",
             "",
             "# (agent, environment, task, rank, move, index into REPLIES of the state the move leads to)",
             "MOVES = ["]
    actions = _python_strings(table.game.action_names)
    rank = table.region.rank[rows.moves]  # -1: an objective won by a cycle has no rank (None)
    moves = text_rows([
        Const(b"    ("), *_name_columns(rows, rows.moves, _python_strings, b", "), Const(b", "),
        Ints(rank, rank >= 0), Const(b"None", rank < 0), Const(b", "), Choice(_move_actions(rows), actions), Const(b", "),
        Ints(rows.after), Const(b"),\n"),
    ], len(rows.moves))
    reply, entry, first, last = _reply_elements(rows)
    real = entry >= 0
    target = np.where(real, _at(rows.entry_move, entry), -1)
    states = rows.replies[reply]
    done = _python_bools(table.ends[states])
    replies = text_rows([
        Const(b"    (", first), *_name_columns(rows, states, _python_strings, b", ", where=first), Const(b", ", first),
        Choice(done.codes, done.table, first), Const(b", {", first), Const(b", ", real & ~first),
        Choice(_at(rows.entry_action, entry), actions, real), Const(b": ", real),
        Ints(target, real & (target >= 0)), Const(b"None", real & (target < 0)), Const(b"}),\n", last),
    ], len(reply))
    tail = ["]", "# the winning initial states, as indices into MOVES", f"STARTS = {rows.starts.tolist()!r}",
            "_BY_STATE = {row[:3]: i for i, row in enumerate(MOVES)}"]
    return ("\n".join(lines) + "\n" + moves.decode()
            + "\n".join(["]", "# (agent, environment, task, done, {environment action: index into MOVES, None: task done})",
                         "REPLIES = ["]) + "\n" + replies.decode() + "\n".join(tail) + _PYTHON_RUNTIME)


def strategy_mealy(table: StrategyTable, spec_name: str | None = None) -> str:
    """The strategy as a Mealy machine, one line per item (grammar in docs/control.md)::

        state S AGENT ENVIRONMENT TASK     a machine state: a covered agent state
        start S OUTPUT                     a winning start and the agent's first move there
        edge S INPUT OUTPUT S'             after S's move the environment plays INPUT; the machine
                                           outputs the agent's move OUTPUT and goes to S'
        edge S INPUT done                  after S's move the environment plays INPUT: task done
        done S                             the move made at S ends the play (task done)

    Names are JSON strings, so any name is one token.
    """
    rows = _rows(table)
    q = json.dumps

    def ascii_names(names: Sequence[str]) -> list[bytes]:
        return [q(name).encode() for name in names]  # json.dumps: ASCII escapes

    actions = ascii_names(table.game.action_names)
    head = [f"gisynth-mealy {VERSION}", f"spec {q(spec_name)}", f"objective {table.objective}",
            f"guarantee {q(guarantee(table))}",
            *(("inputs environment-actions", "outputs agent-actions") if table.player == AGENT
              else ("inputs agent-actions", "outputs environment-actions")), f"states {len(rows.moves)}"]
    n = len(rows.moves)
    states = text_rows([Const(b"state "), Ints(np.arange(n)), Const(b" "),
                        *_name_columns(rows, rows.moves, ascii_names, b" "), Const(b"\n")], n)
    move_action = _move_actions(rows)
    starts = text_rows([Const(b"start "), Ints(rows.starts), Const(b" "), Choice(move_action[rows.starts], actions),
                        Const(b"\n")], len(rows.starts))
    # Per move i: "done i" when its reply ends the play, else one edge line per entry of that reply's next.
    count = np.bincount(rows.entry_reply, minlength=len(rows.replies))
    done = table.ends[rows.replies[rows.after]] if n else np.zeros(0, dtype=bool)
    lines = np.where(done, 1, count[rows.after])
    move = np.repeat(np.arange(n), lines)
    entry = csr_positions(np.concatenate([[0], np.cumsum(count)]), rows.after[~done]) if n else np.zeros(0, dtype=np.int64)
    is_done = done[move]
    entry_of = np.full(len(move), -1, dtype=np.int64)
    entry_of[~is_done] = entry
    target = np.where(entry_of >= 0, _at(rows.entry_move, entry_of), -1)
    has_target = ~is_done & (target >= 0)
    edges = text_rows([
        Const(b"done ", is_done), Const(b"edge ", ~is_done), Ints(move), Const(b" ", ~is_done),
        Choice(_at(rows.entry_action, entry_of), actions, ~is_done), Const(b" done", ~is_done & (target < 0)),
        Const(b" ", has_target), Choice(_at(move_action, target), actions, has_target), Const(b" ", has_target),
        Ints(target, has_target), Const(b"\n"),
    ], len(move))
    return "\n".join(head) + "\n" + (states + starts + edges).decode()
