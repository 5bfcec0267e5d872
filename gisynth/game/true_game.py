"""The game a spec means: its players' product with the task, against the true adversary.

Stage: ``Spec`` or ``Model`` -> ``Game``. When the spec writes the adversary's rule, the
environment compiled is the one the rule allows (``automata.adversary``), so that solve,
check and learn play the same game.
"""

from __future__ import annotations

from gisynth.automata.adversary import true_environment
from gisynth.automata.model import Model, build_model
from gisynth.errors import in_file
from gisynth.game.compiled import Game
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.game.product import compile_game as _compile
from gisynth.spec.models import Spec


def compile_game(spec: Spec | Model, max_states: int = DEFAULT_MAX_STATES) -> Game:
    """The reachable game automaton G = (A1 ∘ A2) x A_s of a spec.

    When the spec writes the adversary's rule (``adversary.permitted`` / ``forbidden``), A2 is
    the true adversary: the environment's moves the rule allows (``automata.adversary``).
    """
    model = spec if isinstance(spec, Model) else build_model(spec)
    truth = true_environment(model.spec, model.environment)
    with in_file(model.spec.source.file):
        if truth is not None:
            return _compile(model.agent, truth.environment, model.interaction, model.task, max_states,
                            environment_projection=truth.projection)
        return _compile(model.agent, model.environment, model.interaction, model.task, max_states)
