"""The cross-check both backends must pass: the same reachable states, winning initial states
and ranks (ranks for reachability; safety has none)."""

from __future__ import annotations

from gisynth import pipeline
from gisynth.spec.models import Spec
from gisynth.symbolic.solution import solve_symbolic


def verdicts(spec: Spec) -> tuple[dict[tuple[str, str, str], tuple[bool, int | None]], dict[tuple[str, str, str], tuple[bool, int | None]]]:
    """(explicit, symbolic): initial state -> (winning, rank), after checking the state counts."""
    symbolic = solve_symbolic(spec)
    explicit = pipeline.solve_spec(spec)
    assert symbolic.states == explicit.game.n_states
    ranked = symbolic.objective == "reach"
    left = {(r.agent, r.environment, r.task): (r.winning, r.rank if ranked else None) for r in explicit.initial_states}
    right = {(r.agent, r.environment, r.task): (r.winning, r.rank) for r in symbolic.initial}
    return left, right
