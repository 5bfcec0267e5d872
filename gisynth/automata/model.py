"""The built automata of a spec: both players, their interaction and the task.

Stage: ``Spec`` -> ``Model`` (integer-indexed automata; determinism checked). A player is
built from listed states (``automata.semiautomaton``) or from variables (``automata.parametric``).
"""

from __future__ import annotations

from dataclasses import dataclass

from gisynth.automata.interaction import Interaction, build_interaction
from gisynth.automata.parametric import build_parametric
from gisynth.automata.semiautomaton import Semiautomaton, build_semiautomaton
from gisynth.automata.task import build_task
from gisynth.automata.task_automaton import TaskAutomaton
from gisynth.spec.models import Spec


def build_player(spec: Spec, section: str) -> Semiautomaton:
    """The semiautomaton of the player at ``section``: listed states, or parametric (``vars``)."""
    player = getattr(spec, section)
    if player.vars is not None:
        return build_parametric(spec, section)
    return build_semiautomaton(player, section, spec.source)


@dataclass(frozen=True, eq=False)
class Model:
    """The built automata of a spec: both players, their interaction and the task."""

    spec: Spec
    agent: Semiautomaton
    environment: Semiautomaton
    interaction: Interaction
    task: TaskAutomaton


def build_model(spec: Spec) -> Model:
    """Turn a validated spec into integer-indexed automata (checks determinism)."""
    agent = build_player(spec, "agent")
    environment = build_player(spec, "environment")
    return Model(spec, agent, environment, build_interaction(spec, agent, environment),
                 build_task(spec, agent, environment))
