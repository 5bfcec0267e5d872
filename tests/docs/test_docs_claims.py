"""What a page says a spec of its own does is what gisynth prints for it (a newcomer copies it)."""

from __future__ import annotations

import re

import gisynth
from conftest import ROOT
from gisynth.spec.load import loads_spec


def _corridor() -> tuple[str, str]:
    page = (ROOT / "docs" / "getting-started.md").read_text(encoding="utf-8")
    section = page[page.index("## A first spec of your own"):]
    spec = re.search(r"```yaml\n(.*?)```", section, re.S).group(1)
    return spec, section[:section.index("\n## ", 3)]


def test_the_corridor_example_wins_what_getting_started_says():
    spec, text = _corridor()
    assert "`winning initial states: 2 of 3 (67%)`" in text and "still 2\nof 3" in text
    for variant in (spec, spec.replace("  initial: [open]\n", "  initial: [open]\n  silent: null\n")):
        solution = gisynth.solve_spec(loads_spec(variant))
        rows = {(row.agent, row.environment): (row.winning, row.rank) for row in solution.initial_states}
        assert rows == {("1", "open"): (False, None), ("2", "open"): (True, 1), ("3", "open"): (True, 1)}, variant
