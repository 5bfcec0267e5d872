"""Conditions on a parametric agent's variables as sets of its states (tasks written as conditions).

Stage: a condition in the spec + the agent's ``Semiautomaton`` -> a boolean mask over its states.
"""

from __future__ import annotations

import numpy as np

from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.errors import SpecError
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
