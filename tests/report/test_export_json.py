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

import gisynth
from gisynth.report.game_json import FORMAT, VERSION, game_document, game_json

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
