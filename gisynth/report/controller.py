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
from typing import Any

from gisynth.control.strategy_table import StrategyTable

FORMAT = "gisynth-strategy"
VERSION = 1
GUARANTEE = ("from every start listed, every play in which the agent follows these moves reaches "
             "the task's final states within the start's rank in turns, whatever the environment does")


def _names(table: StrategyTable, q: int) -> tuple[str, str, str]:
    d = table.game.describe(q)
    return str(d["agent"]), str(d["environment"]), str(d["task"])


def _action(table: StrategyTable, edge: int) -> str:
    return table.game.action_names[int(table.game.actions[edge])]


def _replies(table: StrategyTable, q: int) -> list[tuple[str, int]]:
    """(environment action, next agent state) of each enabled move of covered environment state q."""
    game, mask = table.game, table.region.edge_mask
    return [(_action(table, e), int(game.targets[e])) for e in game.edges(q) if mask is None or mask[e]]


def _content(table: StrategyTable, spec_name: str | None) -> dict[str, Any]:
    game = table.game
    agent_rows = [int(q) for q in table.agent_states]
    env_rows = [int(q) for q in table.environment_states]
    move_index = {q: i for i, q in enumerate(agent_rows)}
    reply_index = {q: i for i, q in enumerate(env_rows)}
    rank = table.region.rank
    return {
        "format": FORMAT,
        "version": VERSION,
        "spec": spec_name,
        "objective": {"kind": "reach", "guarantee": GUARANTEE},
        "covers": {"agent_states": len(agent_rows), "environment_states": len(env_rows),
                   "game_states": game.n_states},
        "starts": [move_index[int(q)] for q in table.starts if int(q) in move_index],
        "moves": [dict(zip(("agent", "environment", "task"), _names(table, q)),
                       rank=int(rank[q]), move=_action(table, int(table.move[q])),
                       after=reply_index[int(game.targets[table.move[q]])]) for q in agent_rows],
        "replies": [dict(zip(("agent", "environment", "task"), _names(table, q)),
                         done=bool(table.ends[q]),
                         next={} if table.ends[q] else {a: move_index.get(t) for a, t in _replies(table, q)})
                    for q in env_rows],
    }


def strategy_json(table: StrategyTable, spec_name: str | None = None) -> str:
    """The table as JSON: ``starts`` and ``after``/``next`` are indices into ``moves``/``replies``
    (a ``next`` of null: that reply enters F, and the play is won)."""
    content = _content(table, spec_name)
    rows = {key: content.pop(key) for key in ("moves", "replies")}
    head = json.dumps(content, ensure_ascii=False)[:-1]
    body = ",\n".join(f'"{key}": [\n' + ",\n".join(json.dumps(r, ensure_ascii=False) for r in value) + "\n]"
                      for key, value in rows.items())
    return f"{head},\n{body}}}\n"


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


def strategy_python(table: StrategyTable, spec_name: str | None = None) -> str:
    """A dependency-free Python module playing the strategy (``move(state)``, ``Controller``)."""
    content = _content(table, spec_name)
    lines = [f'"""Controller for {spec_name or "a gisynth game"}, generated by gisynth export strategy.',
             "",
             f"Objective: reach. Guarantee: {GUARANTEE}.",
             f"Covers {content['covers']['agent_states']} agent states and "
             f"{content['covers']['environment_states']} environment states of a game of "
             f"{content['covers']['game_states']}. Needs only the standard library.",
             '"""', "",
             f"FORMAT = {FORMAT!r}", f"VERSION = {VERSION}", 'OBJECTIVE = "reach"', f"GUARANTEE = {GUARANTEE!r}",
             "",
             "# (agent, environment, task, rank, move, index into REPLIES of the state the move leads to)",
             "MOVES = ["]
    lines += [f"    {(m['agent'], m['environment'], m['task'], m['rank'], m['move'], m['after'])!r}," for m in content["moves"]]
    lines += ["]", "# (agent, environment, task, done, {environment action: index into MOVES, None: task done})",
              "REPLIES = ["]
    lines += [f"    {(r['agent'], r['environment'], r['task'], r['done'], r['next'])!r}," for r in content["replies"]]
    lines += ["]", "# the winning initial states, as indices into MOVES", f"STARTS = {content['starts']!r}",
              "_BY_STATE = {row[:3]: i for i, row in enumerate(MOVES)}"]
    return "\n".join(lines) + _PYTHON_RUNTIME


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
    content = _content(table, spec_name)
    q = json.dumps
    moves, replies = content["moves"], content["replies"]
    lines = [f"gisynth-mealy {VERSION}", f"spec {q(spec_name)}", "objective reach", f"guarantee {q(GUARANTEE)}",
             "inputs environment-actions", "outputs agent-actions", f"states {len(moves)}"]
    lines += [f"state {i} {q(m['agent'])} {q(m['environment'])} {q(m['task'])}" for i, m in enumerate(moves)]
    lines += [f"start {s} {q(moves[s]['move'])}" for s in content["starts"]]
    for i, m in enumerate(moves):
        reply = replies[m["after"]]
        if reply["done"]:
            lines.append(f"done {i}")
        for action, j in reply["next"].items():
            lines.append(f"edge {i} {q(action)} done" if j is None else f"edge {i} {q(action)} {q(moves[j]['move'])} {j}")
    return "\n".join(lines) + "\n"
