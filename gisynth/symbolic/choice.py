"""Which backend solves a spec: ``--backend explicit|symbolic|auto``.

Stage: ``Spec`` + the option -> ``Choice`` (the backend and the sentence a report prints).
``auto`` estimates the explicit product's transitions from the spec alone (its states: listed
states, or the product of a parametric player's domains, two turns, the task's states; times
the mean of the players' moves per state) without building anything, since the explicit cost
is per transition and the symbolic one is not; it takes the symbolic backend past
``AUTO_TRANSITIONS`` (``AUTO_TRANSITIONS_GR1`` for a GR(1) task, where the explicit solver's nested fixpoint
costs many passes over the game, so the symbolic one pays off earlier) when it supports the spec and oxidd is installed; otherwise,
and below it, the explicit one, saying why. ``symbolic`` on a spec it cannot
handle is the backend's one-line error, never a silent switch.
"""

from __future__ import annotations

from dataclasses import dataclass

from gisynth.errors import CompileError
from gisynth.spec.models import PlayerSpec, Spec
from gisynth.spec.parametric import parse_player
from gisynth.symbolic.bdd import INSTALL_HINT, available
from gisynth.symbolic.game import check_supported

BACKENDS = ("auto", "explicit", "symbolic")
AUTO_TRANSITIONS = 200_000   # where the obstacle family's backends cross over (docs/symbolic.md)
AUTO_TRANSITIONS_GR1 = 50_000   # the same on its GR(1) task (patrol under an assumption), after the symbolic speed work


@dataclass(frozen=True)
class Choice:
    backend: str    # "explicit" or "symbolic"
    reason: str


def estimated_states(spec: Spec) -> int:
    """An estimate of the explicit game's states, not a bound: |Q1| x |Q2| x 2 turns x |Q_s| (reach and
    avoid tasks; 2 for any other form, the least task a product has)."""
    task = 1 + (spec.task.reach is not None) + (spec.task.avoid is not None)
    return _player_states(spec, "agent") * _player_states(spec, "environment") * 2 * max(task, 2)


def estimated_transitions(spec: Spec) -> int:
    """An estimate of the explicit game's transitions: its states x the mean of the two players'
    moves per state (half the states are each player's turn)."""
    return estimated_states(spec) * (_moves_per_state(spec.agent) + _moves_per_state(spec.environment)) // 2


def _moves_per_state(player: PlayerSpec) -> int:
    """The most moves a state has (guarded moves, a rule) or the mean (listed moves); the silent one counted."""
    silent = player.silent is not None
    if isinstance(player.moves, dict):
        return len(player.moves) + silent
    n = max(len(player.states), 1)
    if player.moves is not None:   # 'complete' and 'swap-one': at most every other state
        return n - 1 + silent
    listed = len(player.transitions) + 2 * len(player.links) + sum(len(r) for r in player.adjacency.values())
    return max(-(-listed // n) + silent, 1)


def _player_states(spec: Spec, section: str) -> int:
    player: PlayerSpec = getattr(spec, section)
    if player.vars is None:
        return len(player.states)
    size = 1
    for v in parse_player(spec, section).variables:
        size *= v.size
    return size


def unsupported(spec: Spec) -> str | None:
    """Why the symbolic backend cannot solve ``spec`` (None: it can), without compiling it."""
    try:
        check_supported(spec)
    except CompileError as exc:
        return exc.message
    return None


def choose_backend(spec: Spec, backend: str) -> Choice:
    """The backend that solves ``spec`` under ``--backend`` (module docstring)."""
    if backend != "auto":
        return Choice(backend, f"backend: {backend} (as asked)")
    estimate = estimated_transitions(spec)
    threshold = AUTO_TRANSITIONS_GR1 if spec.task.assume is not None else AUTO_TRANSITIONS
    if estimate <= threshold:
        return Choice("explicit", f"backend: explicit (auto: an estimated {estimate:,} transitions, not past {threshold:,})")
    why = unsupported(spec) or (None if available() else f"oxidd is not installed ({INSTALL_HINT})")
    if why is not None:
        return Choice("explicit", f"backend: explicit (auto: an estimated {estimate:,} transitions, but {why})")
    return Choice("symbolic", f"backend: symbolic (auto: an estimated {estimate:,} transitions, past {threshold:,})")
