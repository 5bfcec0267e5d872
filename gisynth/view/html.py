"""The page itself: one HTML file with its style, script and data inlined, so it opens offline
and can be mailed or attached to a ticket as it is.

Stage: ``view.data`` dict -> HTML text. The summary is written as HTML (it reads without
scripts); the map, heat map, plays, strategy and learning chart are drawn by the inlined script
from the embedded JSON. No clock, no random ids: the same data gives the same bytes.
"""

from __future__ import annotations

import html
import json
from importlib import resources
from typing import Any

from gisynth import __version__
from gisynth.spec.models import Spec


def page_name(spec: Spec) -> str:
    """What the page is called: the spec's ``name``, else its file's stem, else ``gisynth-view``."""
    file = spec.source.file
    return spec.name or (file.stem if file is not None and file.stem != "<stdin>" else "gisynth-view")


def asset(name: str) -> str:
    return (resources.files("gisynth.view") / "assets" / name).read_text(encoding="utf-8")


def _script_json(data: dict[str, Any]) -> str:
    """JSON that cannot end its ``<script>`` element early (every ``<`` escaped)."""
    return json.dumps(data, ensure_ascii=False, separators=(",", ":")).replace("<", "\\u003c")


def _facts(summary: dict[str, Any]) -> str:
    won, total = summary["winning"], summary["initial"]
    share = f" ({100 * won / total:.0f}%)" if total else ""
    facts = [("objective", summary["objective"]), ("states", f"{summary['states']:,}"),
             ("transitions", f"{summary['transitions']:,}"),
             ("winning initial states", f"{won:,} of {total:,}{share}"),
             ("winning region", f"{summary['region']:,} states")]
    if summary["max_rank"] is not None:
        facts.append(("max rank", f"{summary['max_rank']:,}"))
    facts.append(("dead ends", summary["dead_ends"]))
    return "\n".join(f'<li>{html.escape(k)}: <strong id="fact-{k.replace(" ", "-")}">{html.escape(str(v))}</strong></li>'
                     for k, v in facts)


def page_html(data: dict[str, Any]) -> str:
    """The whole page (module docstring)."""
    summary = data["summary"]
    name = html.escape(summary["name"])
    limits = data["limits"]
    shown = len(data["initial_states"])
    cut = (f'<p class="note">The page lists the first {shown:,} of {data["initial_total"]:,} initial states '
           f'(at most {limits["initial"]:,}).</p>' if shown < data["initial_total"] else "")
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="generator" content="gisynth {html.escape(__version__)}">
<title>{name} · gisynth view</title>
<style>
{asset("page.css")}</style>
</head>
<body>
<header>
<h1>{name}</h1>
<p class="description">{html.escape(summary["description"])}</p>
<ul class="facts">
{_facts(summary)}
</ul>
</header>
<main>
<section aria-labelledby="world-heading">
<h2 id="world-heading">The world</h2>
<svg id="world-svg" role="img" aria-label="The world at the current step of the play"></svg>
<p id="world-note" class="note"></p>
<ul class="legend">
<li><span class="swatch" style="background:var(--agent)"></span>agent</li>
<li><span class="swatch" style="background:var(--env)"></span>environment (cells it holds)</li>
<li><span class="swatch" style="border:3px solid var(--goal)"></span>goal</li>
<li><span class="swatch" style="border:3px solid var(--avoid)"></span>avoided</li>
</ul>
</section>
<section aria-labelledby="plays-heading">
<h2 id="plays-heading">Plays</h2>
<div class="controls">
<label for="play-select">Initial state</label>
<select id="play-select"></select>
<button id="prev" type="button" aria-keyshortcuts="ArrowLeft">◀ previous move</button>
<button id="next" type="button" aria-keyshortcuts="ArrowRight">next move ▶</button>
<span id="step-count" aria-live="polite"></span>
</div>
<p class="note">Keys: → or n for the next move, ← or p for the previous one. The first {limits["plays"]:,} initial states are listed, winning ones first.</p>
<ol id="steps" class="steps" start="0"></ol>
<p id="play-end"></p>
</section>
<section aria-labelledby="regions-heading">
<h2 id="regions-heading">Regions</h2>
<div class="controls">
<label for="env-select">Environment state</label>
<select id="env-select"></select>
<label for="task-select">Task state</label>
<select id="task-select"></select>
</div>
<p><span id="region-count" aria-live="polite"></span><br><span id="position-count" aria-live="polite"></span></p>
{cut}<div class="panel">
<div>
<svg id="heatmap-svg" role="img" aria-label="Which agent positions win, with their ranks"></svg>
<ul class="legend">
<li><span class="swatch" style="background:hsl(125, 45%, 35%)"></span>won in few turns</li>
<li><span class="swatch" style="background:hsl(125, 45%, 80%)"></span>won in many (the number: its rank)</li>
<li><span class="swatch" style="background:#ef9a9a"></span>lost</li>
</ul>
</div>
<div class="scroll">
<table id="region-table">
<caption class="note">Initial states with the chosen environment state</caption>
<thead><tr><th scope="col">agent</th><th scope="col">environment</th><th scope="col">task</th><th scope="col">verdict</th><th scope="col">rank</th></tr></thead>
<tbody></tbody>
</table>
</div>
</div>
</section>
<section aria-labelledby="strategy-heading">
<h2 id="strategy-heading">Strategy</h2>
<div class="controls">
<label for="strategy-filter">Filter (words of a row)</label>
<input id="strategy-filter" type="search">
<span id="strategy-count" aria-live="polite"></span>
</div>
<div class="scroll">
<table id="strategy-table">
<thead><tr><th scope="col">agent</th><th scope="col">environment</th><th scope="col">task</th><th scope="col">move</th><th scope="col">agent after</th><th scope="col">rank</th></tr></thead>
<tbody></tbody>
</table>
</div>
</section>
<section id="learning" aria-labelledby="learning-heading" hidden>
<h2 id="learning-heading">Learning</h2>
<svg id="wins-svg" role="img" aria-label="Wins per game of each agent"></svg>
<ul id="wins-legend" class="legend"></ul>
<div class="scroll">
<table id="factors-table">
<caption id="factors-caption" class="note">The adversary's moves the learner switched on, in the order it saw them</caption>
<thead><tr><th scope="col">turn</th><th scope="col">learned (state · move)</th><th scope="col">switched on with it</th></tr></thead>
<tbody></tbody>
</table>
</div>
</section>
</main>
<script type="application/json" id="gisynth-data">{_script_json(data)}</script>
<script>
{asset("page.js")}</script>
</body>
</html>
"""
