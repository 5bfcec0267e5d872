"""The agent states a task names, as boolean masks over the agent's states (one code path for
every task form that names agent states: reach, avoid, patrol, persist, visit_all, visit_in_order).

Stage: a task entry in the spec + the agent's ``Semiautomaton`` -> a boolean mask over its states.
An entry is a state's name; for a parametric agent also a valuation (``x=2,y=0``, the name a
report prints, in any order) or a condition on its variables (``x == 2``).
"""

from __future__ import annotations

import numpy as np

from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.errors import SpecError, did_you_mean
from gisynth.spec.expressions import BOOL, ExpressionError, evaluate, parse_expression
from gisynth.spec.models import Spec
from gisynth.spec.parametric import located_error, spec_constants


def states_where(spec: Spec, agent: Semiautomaton, text: str, loc: tuple[str | int, ...]) -> np.ndarray:
    """The agent states where the condition ``text`` (written at ``loc``) holds.

    Raises
    ------
    SpecError
        When the agent has no variables, or the condition is not a boolean over them.
    """
    if agent.variables is None:
        raise SpecError("a task written as a condition needs a parametric agent (vars)", spec.source.locate(loc),
                        "list the agent states instead")
    kinds = {v.name: v.kind for v in agent.variables.variables}
    try:
        expression = parse_expression(text, kinds, spec_constants(spec), BOOL)
        return evaluate(expression, agent.variables.values, agent.n_states)
    except ExpressionError as exc:
        raise located_error(spec.source, loc, exc) from None


def task_targets(spec: Spec, agent: Semiautomaton, key: str, who: str = "agent") -> list[tuple[str, np.ndarray]]:
    """(entry, the agent states it names) for each entry of ``task.<key>``; a whole condition
    (``reach: "x == 2"``) is one entry. ``who`` names the player whose states ``agent`` holds
    (``task.assume`` names the environment's).

    Raises
    ------
    SpecError
        At the entry that names no state (with the states it may have meant).
    """
    given = getattr(spec.task, key)
    if isinstance(given, str):
        return [(given, states_where(spec, agent, given, ("task", key)))]
    index = {q: i for i, q in enumerate(agent.states)}
    return [(entry, _entry_states(spec, agent, index, entry, ("task", key, i), who)) for i, entry in enumerate(given)]


def task_states(spec: Spec, agent: Semiautomaton, key: str) -> np.ndarray:
    """Every agent state ``task.<key>`` names (the union of its entries)."""
    named = np.zeros(agent.n_states, dtype=bool)
    for _, mask in task_targets(spec, agent, key):
        named |= mask
    return named


def _entry_states(spec: Spec, agent: Semiautomaton, index: dict[str, int], entry: str,
                  loc: tuple[str | int, ...], who: str) -> np.ndarray:
    mask = np.zeros(agent.n_states, dtype=bool)
    if entry in index:
        mask[index[entry]] = True
        return mask
    where = spec.source.locate(loc)
    if agent.variables is None:
        raise SpecError(f"unknown {who} state {entry!r}", where, did_you_mean(entry, agent.states))
    pairs = [part.partition("=") for part in entry.split(",")]
    if not all(sep and name.strip().isidentifier() and not value.startswith("=") for name, sep, value in pairs):
        return states_where(spec, agent, entry, loc)
    kinds = {v.name: v.kind for v in agent.variables.variables}
    values = {name.strip(): value.strip() for name, _, value in pairs}
    for name in values:
        if name not in kinds:
            raise SpecError(f"the valuation {entry!r} names {name!r}, no variable of the {who}", where,
                            did_you_mean(name, kinds))
    missing = [name for name in kinds if name not in values]
    if missing:
        raise SpecError(f"the valuation {entry!r} gives no value to {missing[0]!r}", where,
                        f"name every variable, or write a condition such as '{next(iter(values))} == ...'")
    mask[:] = True
    for name, value in values.items():
        mask &= _equals(agent.variables.values[name], kinds[name] == BOOL, value)
    if not mask.any():
        raise SpecError(f"no {who} state has the values {entry!r}", where,
                        "a state is a valuation inside the domains where 'where' holds")
    return mask


def _equals(column: np.ndarray, boolean: bool, value: str) -> np.ndarray:
    """Where a variable's ``column`` has the value written ``value`` (as a state's name writes it)."""
    target: bool | int
    if boolean:
        if value not in ("true", "false"):
            return np.zeros(len(column), dtype=bool)
        target = value == "true"
    else:
        try:
            target = int(value)
        except ValueError:
            return np.zeros(len(column), dtype=bool)
    equal: np.ndarray = column == target
    return equal
