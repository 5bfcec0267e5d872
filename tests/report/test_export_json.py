"""``gisynth-game`` v1 JSON: golden files, networkx node-link loading, the documented fields.

Goldens live beside their specs in tests/data/export/. After an intended change, regenerate
them with ``GISYNTH_UPDATE_GOLDEN=1 .venv/bin/python -m pytest tests/report`` and review the diff.
"""

import json
import os
from pathlib import Path

import networkx as nx
import numpy as np
import pytest
from conftest import DOOR_SPECS
from hypothesis import given, settings
from hypothesis import strategies as st

import gisynth
from gisynth.game.build import game_from_edges
from gisynth.report.game_json import FORMAT, VERSION, game_document, game_json, game_json_chunks

EXPORT = Path(__file__).parent.parent / "data" / "export"


def exported(name):
    spec = gisynth.load_spec(EXPORT / f"{name}.yaml")
    game = gisynth.compile_game(spec)
    return game, gisynth.solve_game(game), game_json(game, gisynth.solve_game(game), spec.name)


def check_golden(path, text):
    if os.environ.get("GISYNTH_UPDATE_GOLDEN"):
        path.write_text(text, encoding="utf-8")
    assert path.read_text(encoding="utf-8") == text, f"{path.name} differs: regenerate with GISYNTH_UPDATE_GOLDEN=1"


@pytest.mark.parametrize("name", ["corridor", "evil"])
def test_golden(name):
    _, _, text = exported(name)
    check_golden(EXPORT / f"{name}.game.json", text)


def test_networkx_node_link_loads_it():
    game, region, text = exported("corridor")
    graph = nx.node_link_graph(json.loads(text), edges="edges")
    assert isinstance(graph, nx.MultiDiGraph)
    assert graph.number_of_nodes() == game.n_states and graph.number_of_edges() == game.n_transitions
    assert graph.graph["name"] == "corridor"
    start = int(game.initial[1])
    assert graph.nodes[start] == {"label": "(1, b, 1, not reached)", "agent": "1", "environment": "b", "turn": 1,
                                  "task": "not reached", "owner": "agent", "winning": True, "rank": 3,
                                  "initial": True, "final": False}
    assert set(graph[start]) and all("2" in keys for keys in graph[start].values())


def test_fields_match_the_solution_on_the_door_game():
    spec = gisynth.load_spec(DOOR_SPECS / "opposite.yaml")
    game = gisynth.compile_game(spec)
    region = gisynth.solve_game(game)
    document = json.loads(game_json(game, region, spec.name))
    assert document["format"] == FORMAT == "gisynth-game" and document["version"] == VERSION == 1
    assert document == game_document(game, region, spec.name)  # the text is exactly the data
    ranks = [node["rank"] if node["rank"] is not None else -1 for node in document["nodes"]]
    assert ranks == region.rank.tolist()
    assert [n["id"] for n in document["nodes"] if n["initial"]] == game.initial.tolist()
    assert sum(n["final"] for n in document["nodes"]) == int(game.final.sum())
    optimal = [e for e in document["edges"] if e["optimal"]]
    assert optimal and all(ranks[e["target"]] == ranks[e["source"]] - 1 and e["player"] == "agent" for e in optimal)
    assert document["graph"]["max_rank"] == 7 and document["graph"]["attractor_states"] == int(region.winning.sum())


def test_byte_stable():
    assert exported("evil")[2] == exported("evil")[2]


def test_evil_names_round_trip_as_data():
    game, _, text = exported("evil")
    names = {node["agent"] for node in json.loads(text)["nodes"]}
    assert names == {'"]; evil [', "<b>bold</b>", "back\\slash", "new\nline"}
    assert np.array_equal(game.initial, [0])


def plain_game_json(game, region, name):
    """The layout written the plain way: ``json.dumps`` of the header's values and of each node
    and edge of ``game_document``, one per line."""
    document = game_document(game, region, name)
    dumps = lambda value: json.dumps(value, ensure_ascii=False, separators=(", ", ": "))  # noqa: E731
    lines = ["{"] + [f"  {json.dumps(key)}: {dumps(document[key])}," for key in ("format", "version", "directed", "multigraph")]
    lines += ['  "graph": {', ",\n".join(f"    {json.dumps(k)}: {dumps(v)}" for k, v in document["graph"].items()), "  },"]
    for key, end in (("nodes", ","), ("edges", "")):
        items = ",\n".join("    " + dumps(item) for item in document[key])
        lines.append(f'  "{key}": [\n{items}\n  ]{end}' if items else f'  "{key}": []{end}')
    return "\n".join(lines) + "\n}\n"


@st.composite
def games(draw):
    """Random games with dead ends of both players, self-loops and parallel edges."""
    n = draw(st.integers(1, 12))
    turn = draw(st.lists(st.integers(0, 1), min_size=n, max_size=n))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, 2), st.integers(0, n - 1)), max_size=30))
    final = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    initial = draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=n, unique=True))
    return game_from_edges(turn, [(s, t) for s, _, t in sorted(set(edges))], final, initial=initial)


@settings(max_examples=100, deadline=None)
@given(games(), st.sampled_from(["agent-wins", "agent-loses"]), st.sampled_from([None, "g", 'a "quoted"\nname']))
def test_random_games_are_written_as_the_plain_writer_writes_them(game, dead_ends, name):
    region = gisynth.solve_game(game, dead_ends=dead_ends)
    assert game_json(game, region, name) == plain_game_json(game, region, name)
    assert b"".join(game_json_chunks(game, region, name)).decode() == plain_game_json(game, region, name)


@pytest.mark.parametrize("name", ["corridor", "evil"])
def test_golden_is_the_plain_writers(name):
    game, region, text = exported(name)
    assert text == plain_game_json(game, region, gisynth.load_spec(EXPORT / f"{name}.yaml").name)
