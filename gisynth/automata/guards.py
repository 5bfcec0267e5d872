"""Interaction written as conditions: a parametric player's ``blocked_when`` as a vectorised test.

Stage: spec + both ``Semiautomaton``s -> ``BlockedWhen`` (or None), called by the interaction
with arrays of (own state, other state, action) indices. The condition reads the mover's
variables at the state the move enters and the other player's at its current state, so
``blocked_when: "x == ox and y == oy"`` keeps a player from entering the other's cell. A
player-level condition applies to every move; a move's own ``blocked_when`` is or-ed with it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.automata.valuations import Valuations
from gisynth.errors import CompileError, SpecError
from gisynth.spec.expressions import ExpressionError, evaluate
from gisynth.spec.models import Spec
from gisynth.spec.parametric import Located, located_error, parse_player, spec_constants


@dataclass(frozen=True, eq=False)
class BlockedWhen:
    """``self(q, p, a)``: is move ``a`` of own state ``q`` blocked at the other's state ``p``?"""

    spec: Spec
    next: np.ndarray
    own: Valuations
    other: Valuations | None
    common: Located | None
    per_action: tuple[tuple[int, Located], ...]
    other_names: tuple[str, ...]

    def __call__(self, q: np.ndarray, p: np.ndarray, a: int | np.ndarray) -> np.ndarray:
        action = np.broadcast_to(np.asarray(a, dtype=np.int64), q.shape)
        target = self.next[q, action].astype(np.int64)
        defined = target >= 0
        target = np.where(defined, target, 0)
        hit = np.zeros(len(q), dtype=bool)
        if self.common is not None:
            hit |= self._holds(self.common, target, p, q, action)
        for b, located in self.per_action:
            rows = np.flatnonzero(action == b)
            if len(rows):
                hit[rows] |= self._holds(located, target[rows], p[rows], q[rows], action[rows])
        holds: np.ndarray = hit & defined
        return holds

    def _holds(self, located: Located, target: np.ndarray, p: np.ndarray, q: np.ndarray, action: np.ndarray) -> np.ndarray:
        names = located.expression.names
        env = self.own.env(target, names)
        if self.other is not None:
            env.update(self.other.env(p, names))
        try:
            return evaluate(located.expression, env, len(target))
        except ExpressionError as exc:
            i = exc.index or 0
            where = f" at {self.own.name(int(q[i]))} with the other player at {self.other_names[int(p[i])]}"
            raise located_error(self.spec.source, located.loc, exc, exc.message + where) from None


def blocked_when(spec: Spec, section: str, mover: Semiautomaton, other: Semiautomaton) -> BlockedWhen | None:
    """The ``blocked_when`` conditions of the player at ``section`` (None when it has none)."""
    player = getattr(spec, section)
    if player.vars is None:
        return None
    parsed = parse_player(spec, section, spec_constants(spec))
    action_index = {name: i for i, name in enumerate(mover.actions)}
    per_action = tuple((action_index[m.name], m.blocked_when) for m in parsed.moves if m.blocked_when is not None)
    if parsed.blocked_when is None and not per_action:
        return None
    reads_other = any(located.expression.names - {v.name for v in parsed.variables}
                      for located in [parsed.blocked_when, *(x for _, x in per_action)] if located is not None)
    if reads_other and other.variables is None:
        raise SpecError("blocked_when reads the other player's variables, but its states are not given by values",
                        spec.source.locate((section, "blocked_when")))
    if mover.variables is None:  # a learner's hypothesis standing for this player's states
        raise CompileError(f"the {section}'s blocked_when needs its states as values, which this automaton "
                           "(a hypothesis standing for them) does not carry", spec.source.locate((section, "blocked_when")))
    return BlockedWhen(spec, mover.next, mover.variables, other.variables, parsed.blocked_when, per_action, other.states)
