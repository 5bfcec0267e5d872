"""The task automaton as bits beside the players, every task form that reads agent states.

Stage: ``TaskSpec`` + the symbolic agent -> ``SymbolicTask``, the automata of ``automata.task``
and ``automata.objective_tasks`` as BDDs. ``reach``, ``avoid``, ``patrol`` and ``persist`` are
built here without a table, so a condition on a parametric agent is never enumerated:
``reached`` is set for good by entering a target; ``violated`` by entering an avoided state (it
wins over the others, which it resets, as the sink "violated" does); ``patrol``'s counter j
waits for target j (the last value, "round", is the Büchi mark and waits for target 0 again);
``persist``'s bit says whether the agent is inside; beside ``assume`` (GR(1)) the patrol's
assumptions are sets of environment states. The forms whose automaton is built over the
agent's states (``visit_all``, ``visit_in_order``, ``fsa``, ``ltlf``, ``hoa``) are that
automaton's table as bits (``symbolic.task_table``). The starting state counts as entered, and
the task reads the agent state entered, so its step is over the agent's next bits. A task over
actions is refused with a located error.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from gisynth.automata.conditions import task_targets
from gisynth.automata.model import build_player
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.automata.task_automaton import TaskAutomaton
from gisynth.automata.task import build_task as build_table_task
from gisynth.errors import CompileError, SpecError
from gisynth.spec.expressions import BOOL, ExpressionError, parse_expression
from gisynth.spec.models import Spec
from gisynth.spec.parametric import Located, located_error, spec_constants
from gisynth.symbolic.bdd import BDD, Manager
from gisynth.symbolic.encoding import Field, to_next
from gisynth.symbolic.players import SymbolicPlayer, compile_condition
from gisynth.symbolic.task_table import code_set, encode, state_codes, states_of, table_field

REACHED = Field("task#reached", 0, 1)
VIOLATED = Field("task#violated", 0, 1)
INSIDE = Field("task#inside", 0, 1)
TABLE_FORMS = ("visit_all", "visit_in_order", "fsa", "ltlf", "hoa")


@dataclass(frozen=True, eq=False)
class SymbolicTask:
    kind: str                  # the objective: reach, safety, buchi, cobuchi or parity
    fields: tuple[Field, ...]
    initial: BDD               # agent current bits x task bits
    step: BDD                  # agent next bits x task current and next bits
    final: BDD                 # reach: the final task states
    marks: BDD                 # safety: unsafe; buchi: accepting; cobuchi: where to stay
    lost: BDD                  # the task state "violated" (false without avoid)
    priorities: tuple[tuple[int, BDD], ...]   # parity: (priority, its task states)
    namer: Callable[[dict[str, int]], str]    # the task state's name, from its fields' values
    assume: tuple[BDD, ...] = ()              # gr1: per assumption, the environment states where it holds

    def name(self, assignment: Mapping[str, bool]) -> str:
        return self.namer({f.name: f.decode(dict(assignment)) for f in self.fields})


@dataclass(frozen=True, eq=False)
class TaskPlan:
    """What a task needs before the manager exists: its fields (declared between the players')
    and, for a form built as a table, that table over the agent's states."""

    fields: tuple[Field, ...]
    table: TaskAutomaton | None
    agent: Semiautomaton | None


def check_task(spec: Spec) -> None:
    """Refuse a task over actions, which the symbolic backend's partitioned step cannot read."""
    task = spec.task
    reads = task.fsa.reads if task.fsa is not None else None
    if task.ltlf is not None and not isinstance(task.ltlf, str):
        reads = task.ltlf.reads
    if reads == "actions":
        form = "fsa" if task.fsa is not None else "ltlf"
        raise CompileError(f"the symbolic backend does not support task.{form} over actions yet (it reads the agent "
                           f"states entered)", spec.source.locate(("task", form)), "use --backend explicit")


def plan_task(spec: Spec) -> TaskPlan:
    task = spec.task
    avoid = (VIOLATED,) if task.avoid is not None else ()
    if not any(getattr(task, form) is not None for form in TABLE_FORMS):
        own = ((REACHED,) if task.reach is not None else ()) + ((INSIDE,) if task.persist is not None else ())
        if task.patrol is not None:
            own = (Field("task#patrol", 0, len(task.patrol)),)
        return TaskPlan(own + avoid, None, None)
    agent = build_player(spec, "agent")
    # the environment is read only by a task over actions, which check_task refused
    table = build_table_task(spec, agent, agent)
    if table.reads != "states":
        raise CompileError("the symbolic backend does not support a HOA task over actions yet (it reads the agent "
                           "states entered)", spec.source.locate(("task", "hoa")), "use --backend explicit")
    return TaskPlan((table_field(table.n_states),), table, agent)


def build_task(m: Manager, spec: Spec, agent: SymbolicPlayer, environment: SymbolicPlayer, plan: TaskPlan) -> SymbolicTask:
    if plan.table is not None:
        assert plan.agent is not None
        return _from_table(m, agent, plan.fields[0], plan.table, state_codes(agent, plan.agent))
    task = spec.task
    bad = m.false if task.avoid is None else _states(m, spec, agent, "avoid")
    rename = to_next(agent.fields)
    v, v_next = m.false, m.false
    initial, step = m.true, m.true
    if task.avoid is not None:
        v, v_next = VIOLATED.equals(m, 1), VIOLATED.equals(m, 1, nxt=True)
        initial = _iff(v, bad)
        step = _iff(v_next, v | m.rename(bad, rename))

    def named(name: Callable[[dict[str, int]], str]) -> Callable[[dict[str, int]], str]:
        return lambda values: "violated" if values.get(VIOLATED.name) else name(values)

    fields, lost, final, marks = plan.fields, v, m.false, v
    if task.reach is not None:
        target = _states(m, spec, agent, "reach")
        r, r_next = REACHED.equals(m, 1), REACHED.equals(m, 1, nxt=True)
        initial &= _iff(r, target & ~bad)
        step &= _iff(r_next, (r | m.rename(target, rename)) & ~v_next)
        final = r & ~v
        return SymbolicTask("reach", fields, initial, step, final, marks, lost, (),
                            named(lambda values: "reached" if values[REACHED.name] else "not reached"))
    if task.persist is not None:
        inside = _states(m, spec, agent, "persist")
        i, i_next = INSIDE.equals(m, 1), INSIDE.equals(m, 1, nxt=True)
        initial &= _iff(i, inside & ~bad)
        step &= _iff(i_next, m.rename(inside, rename) & ~v_next)
        return SymbolicTask("cobuchi", fields, initial, step, final, i & ~v, lost, (),
                            named(lambda values: "inside" if values[INSIDE.name] else "outside"))
    if task.patrol is not None:
        counter = fields[0]
        targets = _targets(m, spec, agent, "patrol")
        now = [states for _, states in targets]
        entered = [m.rename(states, rename) for states in now]
        initial &= _counter(m, counter, now, 0, bad, nxt=False)
        for j in range(counter.high + 1):
            step &= ~counter.equals(m, j) | _counter(m, counter, entered, j, v_next, nxt=True)
        names = [f"next {name}" for name, _ in targets] + ["round"]
        assume = () if task.assume is None else tuple(s for _, s in _targets(m, spec, environment, "assume", "environment"))
        return SymbolicTask("gr1" if assume else "buchi", fields, initial, step, final, counter.equals(m, counter.high) & ~v,
                            lost, (), named(lambda values: names[values[counter.name]]), assume)
    return SymbolicTask("safety", fields, initial, step, final, marks, lost, (), named(lambda values: "safe"))


def _counter(m: Manager, counter: Field, targets: list[BDD], j: int, bad: BDD, nxt: bool) -> BDD:
    """patrol's counter (its current or next bits) after reading the state entered (``targets``
    and ``bad`` over the same bits) from value j: on to j + 1 when it enters the awaited target,
    0 while violated (``bad``: the play violated, now or before, as the explicit sink is one state)."""
    awaited = 0 if j == counter.high else j
    hit = targets[awaited]
    moved = counter.equals(m, awaited + 1, nxt) & hit
    kept = counter.equals(m, awaited, nxt) & ~hit
    return (bad & counter.equals(m, 0, nxt)) | (~bad & (moved | kept))


def _from_table(m: Manager, agent: SymbolicPlayer, field: Field, table: TaskAutomaton, codes: np.ndarray) -> SymbolicTask:
    initial, step = encode(m, field, table, agent, codes)
    condition = table.condition()
    lost = m.false if table.lost is None else states_of(m, field, table.lost)
    final = states_of(m, field, table.final)
    priorities: tuple[tuple[int, BDD], ...] = ()
    if condition.kind == "parity":
        levels = condition.priorities()
        priorities = tuple((int(d), states_of(m, field, levels == d)) for d in np.unique(levels).tolist())
    names = table.states
    return SymbolicTask(condition.kind, (field,), initial, step, final, states_of(m, field, np.asarray(condition.marks)),
                        lost, priorities, lambda values: names[values[field.name]])


def _iff(a: BDD, b: BDD) -> BDD:
    return (a & b) | (~a & ~b)


def _states(m: Manager, spec: Spec, agent: SymbolicPlayer, key: str) -> BDD:
    """Every agent state ``task.<key>`` names (the union of its entries)."""
    out = m.false
    for _, states in _targets(m, spec, agent, key):
        out = out | states
    return out


def _targets(m: Manager, spec: Spec, player: SymbolicPlayer, key: str, who: str = "agent") -> list[tuple[str, BDD]]:
    """(entry, the states it names) for each entry of ``task.<key>``: a condition on a parametric
    player is compiled over its bits; anything else (a name, a valuation ``x=2,y=0``) is read as
    the explicit backend reads it (``automata.conditions``), over the player's states, listed for a
    parametric player alone."""
    given = getattr(spec.task, key)
    if isinstance(given, str):
        if player.parametric is None:
            raise SpecError("a task written as a condition needs a parametric agent (vars)",
                            spec.source.locate(("task", key)), "list the agent states instead")
        return [(given, _condition(m, spec, player, given, ("task", key), strict=True))]
    if player.parametric is not None:
        compiled = [_condition(m, spec, player, entry, ("task", key, i), strict=False) for i, entry in enumerate(given)]
        if all(c is not None for c in compiled):
            return list(zip(given, compiled))
    table = player.listed if player.listed is not None else build_player(spec, player.section)
    codes = state_codes(player, table)
    bits = [b for f in player.fields for b in f.bits()]
    return [(name, code_set(m, bits, codes[mask])) for name, mask in task_targets(spec, table, key, who)]


def _condition(m: Manager, spec: Spec, player: SymbolicPlayer, text: str, loc: tuple[str | int, ...],
               strict: bool) -> BDD | None:
    """The player's states where ``text`` holds; None when it is no condition and not ``strict``."""
    assert player.parametric is not None
    try:
        expression = parse_expression(text, player.parametric.kinds(), spec_constants(spec), BOOL)
    except ExpressionError as exc:
        if not strict:
            return None
        raise located_error(spec.source, loc, exc) from None
    return player.states & compile_condition(m, spec, Located(expression, loc), player.where(False), player.states)
