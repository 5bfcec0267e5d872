"""A task automaton given as a table, as bits: the forms whose automaton is built, not written.

Stage: ``automata.task.TaskAutomaton`` (``visit_all``, ``visit_in_order``, ``fsa``, ``ltlf``,
``hoa``, each with ``avoid``) + the symbolic agent -> the BDDs of ``symbolic.task``. The explicit
builder makes the automaton over the agent's states (the agent alone is listed, never the
product), so both backends play the same automaton: its state index is one field, its step
``next[qs, q1] = qs'`` the union over (qs, qs') of the agent states entered that take qs to qs',
each such set a BDD over the agent's next bits; -1 (a rejecting symbol) has no step, so the move
is not there, as in the explicit product.
"""

from __future__ import annotations

import numpy as np

from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.automata.task_automaton import TaskAutomaton
from gisynth.symbolic.bdd import BDD, Manager
from gisynth.symbolic.encoding import Field
from gisynth.symbolic.players import SymbolicPlayer



def table_field(n_states: int) -> Field:
    return Field("task#", 0, n_states - 1)


def state_codes(player: SymbolicPlayer, table: Semiautomaton) -> np.ndarray:
    """Each state's code in the player's ``table``: its fields' bits read as one number (the first
    field's most significant)."""
    if player.listed is not None:
        return np.arange(table.n_states, dtype=np.int64)
    assert table.variables is not None
    code = np.zeros(table.n_states, dtype=np.int64)
    for f in player.fields:
        code = (code << f.width) | (table.variables.values[f.name].astype(np.int64) - f.low)
    return code


def code_set(m: Manager, bits: list[str], codes: np.ndarray) -> BDD:
    """The BDD over ``bits`` (most significant first) of the numbers ``codes``, bit by bit."""
    if len(codes) == 0:
        return m.false
    if not bits:
        return m.true
    high = (codes >> (len(bits) - 1)) & 1 == 1
    low_bits = codes & ((1 << (len(bits) - 1)) - 1)
    var = m.var(bits[0])
    return (var & code_set(m, bits[1:], low_bits[high])) | (~var & code_set(m, bits[1:], low_bits[~high]))


def encode(m: Manager, field: Field, task: TaskAutomaton, agent: SymbolicPlayer,
           codes: np.ndarray) -> tuple[BDD, BDD]:
    """(initial over the agent's current bits and the task field, step over the agent's next bits
    and the task field's current and next bits)."""
    now_bits = [b for f in agent.fields for b in f.bits()]
    next_bits = [b for f in agent.fields for b in f.bits(True)]
    step = m.false
    for qs in range(task.n_states):
        row = task.next[qs]
        for target in np.unique(row[row >= 0]).tolist():
            entered = code_set(m, next_bits, np.unique(codes[row == target]))
            step = step | (field.equals(m, qs) & field.equals(m, target, nxt=True) & entered)
    initial = m.false
    for qs in range(task.n_states):
        starts = task.initial[:, qs]
        if starts.any():
            initial = initial | (field.equals(m, qs) & code_set(m, now_bits, np.unique(codes[starts])))
    return initial, step


def states_of(m: Manager, field: Field, mask: np.ndarray) -> BDD:
    """The task states of ``mask`` as a BDD over the task field."""
    out = m.false
    for qs in np.flatnonzero(mask).tolist():
        out = out | field.equals(m, qs)
    return out
