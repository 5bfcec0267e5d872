"""A spec's page in one call, for every command that writes one (``view``, ``learn --html``)."""

from __future__ import annotations

from typing import Any

from gisynth.automata.model import build_model
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.pipeline import solve_spec
from gisynth.spec.models import Spec
from gisynth.view.data import page_data
from gisynth.view.html import page_html


def spec_page(spec: Spec, start: str | None = None, learning: dict[str, Any] | None = None,
              max_states: int = DEFAULT_MAX_STATES) -> str:
    """The HTML page of ``spec`` solved as ``gisynth solve`` solves it (``--from start``), with a
    learning section when ``learning`` (``view.learning``) is given."""
    model = build_model(spec)
    solution = solve_spec(model, start=start, max_states=max_states)
    return page_html(page_data(solution, model, start, learning))
