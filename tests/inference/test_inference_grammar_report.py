"""gisynth.report.grammar: names, JSON layout and determinism, DOT of hostile symbol names."""

from __future__ import annotations

import json
from pathlib import Path

import pydot
import pytest
from rich.console import Console

from gisynth.inference import infer_file
from gisynth.report.grammar import (
    factor_name,
    inference_dot,
    inference_json,
    render_inference,
    title,
)

DATA = Path(__file__).parent / "data"
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")  # pydot's pyparsing calls


def test_factor_names():
    assert factor_name(("⋊", "a", "a")) == "⋊aa"
    assert factor_name(("⋊", "door1", "a")) == "⋊ door1 a"
    assert factor_name(()) == "λ"


def test_titles():
    sl = infer_file(DATA / "paper_sl3.txt", "sl", 3)
    assert title(sl).endswith("paper_sl3.txt: 6 factors, 3 words") and title(sl).startswith("SL-3 grammar from")
    tsl = infer_file(DATA / "sibilants.txt", "tsl", 2, tier=["s", "S"], chars=True)
    assert title(tsl).startswith("TSL-2 grammar on tier {S, s} from")


def test_json_is_sorted_and_complete_without_a_test_file():
    text = inference_json(infer_file(DATA / "sibilants.txt", "sp", 1, chars=True))
    document = json.loads(text)
    assert list(document) == sorted(document)
    assert document == {"alphabet": ["S", "o", "s"], "class": "sp", "grammar": [[], ["S"], ["o"], ["s"]],
                        "k": 1, "membership": {}, "tier": None, "words": 3}
    assert text.endswith("}\n") and '"grammar": [\n    [],\n    ["S"],' in text


def test_render_prints_headings_and_rows():
    console = Console(width=120, record=True, file=open("/dev/null", "w"))  # noqa: SIM115
    render_inference(console, infer_file(DATA / "paper_sl3.txt", "sl", 3, test=DATA / "paper_sl3_test.txt"))
    text = console.export_text()
    assert "membership of" in text and "2 of 4 in L(G)" in text and "⋊ab" in text


def test_dot_keeps_hostile_state_names_as_text(tmp_path):
    words = tmp_path / "evil.txt"
    words.write_text('"]; evil [\n', encoding="utf-8")  # three symbols: "];  evil  [
    result = infer_file(words, "sl", 4)
    text = inference_dot(result)
    (graph,) = pydot.graph_from_dot_data(text)
    nodes = [n for n in graph.get_nodes() if n.get_name() not in ("graph", "node", "edge")]
    labels = sorted(n.get_attributes().get('"label"', "") for n in nodes)
    assert '"\\"]; evil ["' in labels  # the state after reading all three symbols
    assert len(nodes) == result.automaton().n_states + 1  # + the start point
    assert len(graph.get_edges()) == 1 + 3
