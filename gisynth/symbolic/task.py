"""The task automaton as one or two bits beside the players: reach, avoid, reach-avoid.

Stage: ``TaskSpec`` + the symbolic agent -> ``SymbolicTask``, the same automata as
``automata.task._reach`` and ``automata.objective_tasks.with_avoid`` without their tables:
``reached`` is set for good by entering a target, ``violated`` by entering an avoided state
(and then wins over ``reached``, as the sink "violated" does); the starting state counts as
entered. The task reads the agent state entered, so its step is over the agent's next bits.
Other task forms are refused with a located error naming them.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from gisynth.errors import CompileError, SpecError
from gisynth.spec.expressions import BOOL, ExpressionError, parse_expression
from gisynth.spec.models import Spec
from gisynth.spec.parametric import Located, located_error, spec_constants
from gisynth.symbolic.bdd import BDD, Manager
from gisynth.symbolic.encoding import Field, to_next
from gisynth.symbolic.players import SymbolicPlayer, compile_condition

REACHED = Field("task#reached", 0, 1)
VIOLATED = Field("task#violated", 0, 1)
SUPPORTED = ("reach", "avoid")
FORMS = ("visit_all", "visit_in_order", "fsa", "hoa", "patrol", "persist", "ltlf")


@dataclass(frozen=True, eq=False)
class SymbolicTask:
    kind: str                  # "reach" or "safety" (avoid alone)
    fields: tuple[Field, ...]
    initial: BDD               # agent current bits x task bits
    step: BDD                  # agent next bits x task current and next bits
    final: BDD                 # reach: the final task states
    unsafe: BDD                # the task state "violated" (false without avoid)

    def name(self, assignment: Mapping[str, bool]) -> str:
        values = {f.name: f.decode(dict(assignment)) for f in self.fields}
        if values.get(VIOLATED.name):
            return "violated"
        if self.kind == "safety":
            return "safe"
        return "reached" if values[REACHED.name] else "not reached"


def task_fields(spec: Spec) -> tuple[Field, ...]:
    """The task's fields (checks that the symbolic backend supports the task form)."""
    task = spec.task
    for form in FORMS:
        if getattr(task, form) is not None:
            raise CompileError(f"the symbolic backend does not support task.{form} yet (it solves reach, avoid and reach-avoid)",
                               spec.source.locate(("task", form)), "use --backend explicit")
    return ((REACHED,) if task.reach is not None else ()) + ((VIOLATED,) if task.avoid is not None else ())


def build_task(m: Manager, spec: Spec, agent: SymbolicPlayer, fields: tuple[Field, ...]) -> SymbolicTask:
    task = spec.task
    bad = m.false if task.avoid is None else _states(m, spec, agent, task.avoid, "avoid")
    initial, step = m.true, m.true
    rename = to_next(agent.fields)
    bad_next = m.rename(bad, rename)
    if task.avoid is not None:
        v, v_next = VIOLATED.equals(m, 1), VIOLATED.equals(m, 1, nxt=True)
        initial = initial & _iff(v, bad)
        step = step & _iff(v_next, v | bad_next)
    else:
        v_next = m.false
    final = m.false
    if task.reach is not None:
        target = _states(m, spec, agent, task.reach, "reach")
        r, r_next = REACHED.equals(m, 1), REACHED.equals(m, 1, nxt=True)
        initial = initial & _iff(r, target & ~bad)
        step = step & _iff(r_next, (r | m.rename(target, rename)) & ~v_next)
        final = r & (~VIOLATED.equals(m, 1) if task.avoid is not None else m.true)
    unsafe = VIOLATED.equals(m, 1) if task.avoid is not None else m.false
    return SymbolicTask("reach" if task.reach is not None else "safety", fields, initial, step, final, unsafe)


def _iff(a: BDD, b: BDD) -> BDD:
    return (a & b) | (~a & ~b)


def _states(m: Manager, spec: Spec, agent: SymbolicPlayer, given: tuple[str, ...] | str, key: str) -> BDD:
    """The agent states a task entry names: a list of listed states, or a condition on variables."""
    if isinstance(given, str):
        if agent.parametric is None:
            raise SpecError("a task written as a condition needs a parametric agent (vars)",
                            spec.source.locate(("task", key)), "list the agent states instead")
        try:
            expression = parse_expression(given, agent.parametric.kinds(), spec_constants(spec), BOOL)
        except ExpressionError as exc:
            raise located_error(spec.source, ("task", key), exc) from None
        located = Located(expression, ("task", key))
        return agent.states & compile_condition(m, spec, located, agent.where(False), agent.states)
    if agent.listed is None:
        raise CompileError(f"task.{key} names states of a parametric agent, which the symbolic backend does not read yet",
                           spec.source.locate(("task", key)), "write a condition, or use --backend explicit")
    index = {q: i for i, q in enumerate(agent.listed.states)}
    out = m.false
    for q in given:
        out = out | agent.fields[0].equals(m, index[q])
    return out
