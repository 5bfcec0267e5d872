"""DOT drawings: goldens, parsing by pydot / networkx / Graphviz, names kept as text, limits.

Goldens live beside their specs in tests/data/export/; regenerate after an intended change with
``GISYNTH_UPDATE_GOLDEN=1 .venv/bin/python -m pytest tests/report`` and review the diff.
Graphviz tests are skipped when its ``dot`` program is not installed.
"""

import functools
import os
from pathlib import Path
import re
import shutil
import subprocess

import networkx as nx
import pydot
import pytest
from conftest import DATA, DOOR_SPECS
from networkx.drawing.nx_pydot import from_pydot

import gisynth
from gisynth.pipeline import spec_dot
from gisynth.report import graphviz
from gisynth.report.export_dot import (
    OUTSIDE_COLOUR,
    RANK_COLOURS,
    STRATEGY_COLOUR,
    WHATS,
    ExportError,
    rank_colour,
    strategy_states,
)
from gisynth.report.graphviz import render
from gisynth.solve.strategy import optimal_strategy

EXPORT = DATA / "export"
EVIL_NAMES = ['"]; evil [', "<b>bold</b>", "back\\slash", "new\nline"]
needs_graphviz = pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz's dot is not installed")


def unquote(value):
    """The text Graphviz shows for a quoted DOT string (the inverse of ``quote``)."""
    assert value.startswith('"') and value.endswith('"'), value
    return re.sub(r"\\(.)", lambda m: {"n": "\n"}.get(m.group(1), m.group(1)), value[1:-1])


def name(value):
    """A node id as written, without the quotes pydot keeps."""
    return value.strip('"')


def attribute(item, key):
    """A pydot node's or edge's attribute; pydot keeps the quotes of quoted attribute names."""
    attributes = item.get_attributes()
    return attributes.get(key, attributes.get(f'"{key}"'))


@functools.cache  # pydot's parse is slow (8 s of CPU for the door game's strategy); the tests only read it
def parsed(text):
    graphs = pydot.graph_from_dot_data(text)
    assert graphs is not None and len(graphs) == 1
    return graphs[0]


@pytest.mark.parametrize("name, what", [("corridor", "game"), ("corridor", "strategy"), ("evil", "game")])
def test_golden(name, what):
    text = spec_dot(EXPORT / f"{name}.yaml", what, 2000)
    golden = EXPORT / f"{name}.{what}.dot"
    if os.environ.get("GISYNTH_UPDATE_GOLDEN"):
        golden.write_text(text, encoding="utf-8")
    assert golden.read_text(encoding="utf-8") == text, f"{golden.name} differs: regenerate with GISYNTH_UPDATE_GOLDEN=1"


PARSED = [(spec, what) for spec in ("corridor", "evil") for what in WHATS] + \
    [("opposite", what) for what in WHATS if what != "game"]  # pydot needs ~10 s for the 327-state game


@pytest.mark.parametrize("spec, what", PARSED)
def test_drawings_parse_with_pydot_and_networkx(spec, what):
    path = DOOR_SPECS / "opposite.yaml" if spec == "opposite" else EXPORT / f"{spec}.yaml"
    graph = parsed(spec_dot(path, what, 2000))
    assert graph.get_type() == "digraph"
    # networkx's read_dot is pydot's parse then from_pydot: the parse above, once (it is most of the cost)
    loaded = from_pydot(graph)
    assert isinstance(loaded, nx.MultiDiGraph) and loaded.number_of_nodes() > 1


STATEMENT = re.compile(r'^  "(q\d+|start)"(?: -> "(q\d+)")?(?: \[(.*)\])?;$')
ATTRIBUTE = re.compile(r'"(\w+)"="((?:\\.|[^"\\])*)"')


def statements(text):
    """(tail, head or None, attributes) of every node and edge line (one statement per line)."""
    out = []
    for line in text.splitlines():
        match = STATEMENT.match(line)
        if match:
            attributes = {k: unquote(f'"{v}"') for k, v in ATTRIBUTE.findall(match.group(3) or "")}
            out.append((match.group(1), match.group(2), attributes))
    return out


def test_the_game_drawing_matches_the_game():
    spec = gisynth.load_spec(DOOR_SPECS / "opposite.yaml")
    model = gisynth.build_model(spec)
    game = gisynth.compile_game(spec)
    region = gisynth.solve_game(game)
    found = statements(spec_dot(DOOR_SPECS / "opposite.yaml", "game", 2000))
    nodes = {tail: a for tail, head, a in found if head is None and tail.startswith("q")}
    edges = [(tail, head, a) for tail, head, a in found if head is not None and not tail.startswith("legend_")]
    assert len(nodes) == game.n_states and len(edges) == game.n_transitions + len(game.initial)
    for q in range(game.n_states):
        node = nodes[f"q{q}"]
        rank = int(region.rank[q])
        assert node["fillcolor"] == (rank_colour(rank, region.max_rank) if rank >= 0 else OUTSIDE_COLOUR)
        assert node["shape"] == ("box" if game.turn[q] == 1 else "ellipse")
        blocked = sorted(model.environment.blocks[int(game.components[q, 1])])
        assert node["label"] == game.label(q) + (f"\nrank {rank}" if rank >= 0 else "") + f"\nblocks {', '.join(blocked)}"
        assert ("peripheries" in node) == bool(game.final[q])
    agent_moves = [(t, a["label"]) for t, h, a in edges if t != "start" and game.turn[int(t[1:])] == 1]
    assert all(re.fullmatch(r"[1-4] \[uses [a-f]\]", label) for _, label in agent_moves)  # each move uses its door
    strategy = [e for e in edges if e[2].get("color") == STRATEGY_COLOUR]
    assert len(strategy) == int(optimal_strategy(game, region).sum())
    assert sorted(head for tail, head, _ in edges if tail == "start") == sorted(f"q{q}" for q in game.initial)


def test_the_palette_spans_the_game_ranks_and_the_legend_lists_them():
    text = spec_dot(DOOR_SPECS / "opposite.yaml", "game", 2000)
    colours = {a["fillcolor"] for tail, head, a in statements(text) if head is None and tail.startswith("q")}
    assert len(colours) == 7 + 1 + 1  # ranks 0..7 each its own shade, and the grey outside Attr(F)
    legend = set(re.findall(r'^    "(legend_\w+)" \[', text, flags=re.M))  # inside the legend's cluster
    assert {"legend_rank_0", "legend_rank_7", "legend_outside", "legend_agent", "legend_environment"} <= legend
    assert rank_colour(7, 7) == RANK_COLOURS[-1] and rank_colour(0, 7) == RANK_COLOURS[0]
    assert rank_colour(30, 40) != rank_colour(31, 40)  # past the palette's 8 stops, ranks still differ


def test_strategy_drawing_stays_in_the_attractor_and_lowers_the_rank():
    game = gisynth.compile_game(gisynth.load_spec(DOOR_SPECS / "opposite.yaml"))
    region = gisynth.solve_game(game)
    keep = strategy_states(game, region, optimal_strategy(game, region))
    assert keep.any() and region.winning[keep].all()
    graph = parsed(spec_dot(DOOR_SPECS / "opposite.yaml", "strategy", 2000))
    for edge in graph.get_edges():
        if name(edge.get_source()) != "start":
            tail, head = (int(name(x)[1:]) for x in (edge.get_source(), edge.get_destination()))
            assert region.rank[head] < region.rank[tail]  # Lemma Vprop: every move gets closer to F


def test_evil_names_stay_text():
    graph = parsed(spec_dot(EXPORT / "evil.yaml", "agent", 2000))
    labels = [unquote(attribute(n, "label")) for n in graph.get_nodes() if name(n.get_name()).startswith("q")]
    assert labels == EVIL_NAMES
    edge_labels = sorted(unquote(attribute(e, "label")) for e in graph.get_edges() if attribute(e, "label"))
    assert edge_labels == sorted(["<b>bold</b>", "back\\slash", "new\nline"])
    declared = [name(n.get_name()) for n in graph.get_nodes() if name(n.get_name()) not in ("graph", "node", "edge")]
    assert declared == ["start", "q0", "q1", "q2", "q3"]  # no node was smuggled in by a name


@needs_graphviz
@pytest.mark.parametrize("what", WHATS)
def test_graphviz_parses_every_drawing(what):
    text = spec_dot(EXPORT / "evil.yaml", what, 2000)
    done = subprocess.run(["dot", "-Tcanon"], input=text.encode(), capture_output=True, check=False)
    assert done.returncode == 0, done.stderr.decode()


@needs_graphviz
def test_svg_shows_the_evil_names_as_text():
    svg = render(spec_dot(EXPORT / "evil.yaml", "agent", 2000), "svg").decode()
    assert svg.startswith("<?xml") and "&quot;]; evil [" in svg and "&lt;b&gt;bold&lt;/b&gt;" in svg
    assert "back\\slash" in svg


@needs_graphviz
def test_png_is_a_png():
    assert render(spec_dot(EXPORT / "corridor.yaml", "game", 2000), "png").startswith(b"\x89PNG")


def test_missing_graphviz_is_one_clear_error(monkeypatch):
    monkeypatch.setattr(graphviz.shutil, "which", lambda name: None)
    with pytest.raises(ExportError, match=r"--format svg needs Graphviz's 'dot' program, which is not installed"):
        render("digraph {}", "svg")


def test_large_drawings_are_refused():
    with pytest.raises(ExportError, match=r"the game has 327 states, more than --max-states 100 to draw"):
        spec_dot(DOOR_SPECS / "opposite.yaml", "game", 100)
    assert spec_dot(DOOR_SPECS / "opposite.yaml", "strategy", 100)  # 99 states: drawn


def test_task_start_arrows_name_the_agent_start_when_I_s_depends_on_it():
    graph = parsed(spec_dot(DOOR_SPECS / "opposite.yaml", "task", 2000))
    starts = sorted(unquote(attribute(e, "label")) for e in graph.get_edges() if name(e.get_source()) == "start")
    assert starts == ["from 1", "from 2", "from 3", "from 4"]


def test_byte_stable():
    assert spec_dot(DOOR_SPECS / "opposite.yaml", "game", 2000) == spec_dot(DOOR_SPECS / "opposite.yaml", "game", 2000)


@pytest.mark.parametrize("what", ["game", "strategy"])
def test_a_game_under_an_adversary_rule_names_the_physical_blocks(what):
    # The game's environment states are (physical state, history) pairs of the true adversary:
    # the drawing reads each pair's blocks (it indexed the physical player and failed before).
    path = Path(gisynth.__file__).parent.parent / "specs" / "learning" / "keeper_parity.yaml"
    spec = gisynth.load_spec(path)
    assert spec.adversary is not None and (spec.adversary.permitted or spec.adversary.forbidden)
    found = statements(spec_dot(path, what, 2000))
    labels = [a["label"] for tail, head, a in found if head is None and tail.startswith("q")]
    assert labels and any("\nblocks " in label for label in labels)
