"""A sweep as a page: the wins of every session by agent and seed, drawn as dots with the median
and the quartiles, and the medians table ``gisynth sweep`` prints, per agent and per axis value.

Stage: sweep result rows (``sweep.results``) -> HTML text. Drawn here as HTML and inline SVG, so
the page needs no script; it shares the spec page's style (``view.html``) and is as
deterministic: rows in cell order, no clock.
"""

from __future__ import annotations

import html
import statistics
from collections.abc import Sequence

from gisynth.sweep.results import Row
from gisynth.sweep.summary import quartiles, summary_groups
from gisynth.view.html import asset

WIDTH, HEIGHT, PAD = 640, 300, 48
COLOURS = {"learning": "#1565c0", "no-learning": "#ef6c00", "full-knowledge": "#2e7d32"}


def _chart(rows: Sequence[Row]) -> str:
    """Dots: one per session (agent by column, seed as the tooltip); a bar from the lower to the
    upper quartile and a tick at the median."""
    agents = list(dict.fromkeys(row["agent"] for row in rows))
    top = max([1] + [row["wins"] for row in rows])
    step = (WIDTH - 2 * PAD) / max(1, len(agents))

    def y(w: float) -> float:
        return HEIGHT - PAD - (HEIGHT - 2 * PAD) * w / top

    parts = [f'<line x1="{PAD}" y1="{HEIGHT - PAD}" x2="{WIDTH - PAD}" y2="{HEIGHT - PAD}" stroke="#000"/>',
             f'<line x1="{PAD}" y1="{PAD}" x2="{PAD}" y2="{HEIGHT - PAD}" stroke="#000"/>',
             f'<text x="{PAD - 6}" y="{PAD + 4}" text-anchor="end" font-size="11">{top:,}</text>',
             f'<text x="{PAD - 6}" y="{HEIGHT - PAD + 4}" text-anchor="end" font-size="11">0</text>',
             f'<text x="8" y="{PAD - 14}" font-size="12">wins per session</text>']
    for i, agent in enumerate(agents):
        x = PAD + step * (i + 0.5)
        colour = COLOURS.get(agent, "#000")
        mine = [row for row in rows if row["agent"] == agent]
        low, middle, high = quartiles([row["wins"] for row in mine])
        parts.append(f'<text x="{x:.1f}" y="{HEIGHT - PAD + 18}" text-anchor="middle" font-size="12">'
                     f'{html.escape(agent)}</text>')
        parts.append(f'<rect x="{x - 14:.1f}" y="{y(high):.1f}" width="28" height="{max(1.0, y(low) - y(high)):.1f}" '
                     f'fill="{colour}" fill-opacity="0.2" class="quartiles"/>')
        parts.append(f'<line x1="{x - 18:.1f}" x2="{x + 18:.1f}" y1="{y(middle):.1f}" y2="{y(middle):.1f}" '
                     f'stroke="{colour}" stroke-width="3" class="median"/>')
        for j, row in enumerate(mine):
            dx = ((j % 7) - 3) * 3
            parts.append(f'<circle cx="{x + dx:.1f}" cy="{y(row["wins"]):.1f}" r="3" fill="{colour}" class="session">'
                         f'<title>{html.escape(agent)}, seed {row["seed"]}, {html.escape(str(row["spec"]))}: '
                         f'{row["wins"]:,} wins</title></circle>')
    return (f'<svg id="wins-svg" role="img" aria-label="Wins per session by agent" viewBox="0 0 {WIDTH} {HEIGHT}" '
            f'width="{WIDTH}">' + "".join(parts) + "</svg>")


def _cell(value: object) -> str:
    if value is None:
        return "never"
    return f"{value:,g}" if isinstance(value, float) else f"{value:,}" if isinstance(value, int) else html.escape(str(value))


def _table(rows: Sequence[Row]) -> str:
    lines = ['<table id="medians-table"><thead><tr><th scope="col">group</th><th scope="col">agent</th>'
             '<th scope="col">sessions</th><th scope="col">median wins</th><th scope="col">quartiles</th>'
             '<th scope="col">min to max</th><th scope="col">median id. turn</th></tr></thead><tbody>']
    for axis, value, agent, group in summary_groups(rows):
        wins = [row["wins"] for row in group]
        if not wins:
            continue
        low, middle, high = quartiles(wins)
        turns = [row["identified_at_turn"] for row in group]
        turn = None if any(t is None for t in turns) else statistics.median(turns)
        name = "all" if axis is None else f"{axis} = {value}"
        lines.append(f'<tr><td>{html.escape(name)}</td><td>{html.escape(agent)}</td><td class="num">{len(group):,}</td>'
                     f'<td class="num">{_cell(middle)}</td><td class="num">{low:,g} to {high:,g}</td>'
                     f'<td class="num">{min(wins):,} to {max(wins):,}</td><td class="num">{_cell(turn)}</td></tr>')
    return "\n".join(lines) + "</tbody></table>"


def sweep_page(rows: Sequence[Row], title: str) -> str:
    """The page of a sweep's finished rows (failed cells are counted, not drawn)."""
    good = [row for row in rows if not row["error"]]
    failed = len(rows) - len(good)
    seeds = len({row["seed"] for row in good})
    note = f" {failed:,} failed and are left out." if failed else ""
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{html.escape(title)} · gisynth sweep</title>
<style>
{asset("page.css")}</style>
</head>
<body>
<header>
<h1>{html.escape(title)}</h1>
<p class="description">{len(good):,} sessions over {seeds:,} seeds.{note}</p>
</header>
<main>
<section aria-labelledby="wins-heading">
<h2 id="wins-heading">Wins</h2>
{_chart(good)}
<p class="note">A dot per session; the band spans the quartiles and the bar marks the median.</p>
</section>
<section aria-labelledby="medians-heading">
<h2 id="medians-heading">Medians</h2>
<div class="scroll">
{_table(good)}
</div>
</section>
</main>
</body>
</html>
"""
