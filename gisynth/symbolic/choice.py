"""Which backend solves a spec: ``--backend explicit|symbolic|auto``.

Stage: ``Spec`` + the option -> ``Choice`` (the backend and the sentence a report prints).
``auto`` estimates the explicit product from the spec alone (listed states, or the product of a
parametric player's domains; two turns; the task's states) without building anything, and takes
the symbolic backend past ``AUTO_STATES`` when it supports the spec and dd.cudd is installed;
otherwise, and below it, the explicit one, saying why. ``symbolic`` on a spec it cannot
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
AUTO_STATES = 2_000_000   # explicit solves about 1 M states a second on the family (docs/symbolic.md)


@dataclass(frozen=True)
class Choice:
    backend: str    # "explicit" or "symbolic"
    reason: str


def estimated_states(spec: Spec) -> int:
    """An estimate of the explicit game's states, not a bound: |Q1| x |Q2| x 2 turns x |Q_s| (reach and
    avoid tasks; 2 for any other form, the least task a product has)."""
    task = 1 + (spec.task.reach is not None) + (spec.task.avoid is not None)
    return _player_states(spec, "agent") * _player_states(spec, "environment") * 2 * max(task, 2)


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
    estimate = estimated_states(spec)
    if estimate <= AUTO_STATES:
        return Choice("explicit", f"backend: explicit (auto: an estimated {estimate:,} states, not past {AUTO_STATES:,})")
    why = unsupported(spec) or (None if available() else f"oxidd is not installed ({INSTALL_HINT})")
    if why is not None:
        return Choice("explicit", f"backend: explicit (auto: an estimated {estimate:,} states, but {why})")
    return Choice("symbolic", f"backend: symbolic (auto: an estimated {estimate:,} states, past {AUTO_STATES:,})")
