"""The DOT writer: quoting that survives hostile names, stable order, automata from tables."""

from __future__ import annotations

import html
import re
import shutil
import subprocess

import numpy as np
import pydot
import pytest

from gisynth.report.dot import DotEdge, DotNode, automaton_dot, quote, render_dot

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")  # pydot's pyparsing calls

HOSTILE = ['"]; evil [', "back\\slash", 'say "hi"', "two\nlines", "\\\"", "x -> y", "{}", "<b>html</b>"]


def unquote(token: str) -> str:
    """Read a DOT double-quoted string back (inverse of ``quote`` for our escapes)."""
    assert token[0] == token[-1] == '"', token
    out, i, body = [], 0, token[1:-1]
    while i < len(body):
        if body[i] == "\\" and i + 1 < len(body):
            out.append({"n": "\n"}.get(body[i + 1], body[i + 1]))
            i += 2
        else:
            out.append(body[i])
            i += 1
    return "".join(out)


def test_quote_escapes_backslash_quote_and_newlines():
    assert quote("plain") == '"plain"'
    assert quote('a"b') == '"a\\"b"'
    assert quote("a\\b") == '"a\\\\b"'
    assert quote("a\nb") == '"a\\nb"'
    assert quote("a\r\nb") == '"a\\nb"'
    assert quote(3) == '"3"'


@pytest.mark.parametrize("name", HOSTILE)
def test_hostile_names_stay_one_node_with_the_same_label(name):
    text = render_dot(name, [DotNode(name, {"label": name}), DotNode("other")],
                      [DotEdge(name, "other", {"label": name})])
    (graph,) = pydot.graph_from_dot_data(text)
    nodes = [n for n in graph.get_nodes() if n.get_name() not in ("node", "edge", "graph")]
    assert [unquote(n.get_name()) for n in nodes] == [name, "other"]
    assert unquote(nodes[0].get_attributes()['"label"']) == name
    (edge,) = graph.get_edges()
    assert unquote(edge.get_source()) == name and unquote(edge.get_attributes()['"label"']) == name


@pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz is not installed")
def test_graphviz_draws_the_hostile_label_as_text():
    name = '"]; evil [ \\ x'
    text = render_dot("g", [DotNode("a", {"label": name})], [])
    svg = subprocess.run(["dot", "-Tsvg"], input=text, capture_output=True, text=True, check=True).stdout
    labels = [html.unescape(t) for t in re.findall(r"<text[^>]*>(.*?)</text>", svg)]
    assert labels == [name]


def test_order_is_the_given_order_and_attributes_are_sorted():
    text = render_dot("g", [DotNode("b", {"z": "1", "a": "2"}), DotNode("a")], [DotEdge("b", "a")],
                      graph={"rankdir": "LR"}, node_defaults={"shape": "box"})
    assert text.splitlines() == [
        'digraph "g" {',
        '  graph ["rankdir"="LR"];',
        '  node ["shape"="box"];',
        '  "b" ["a"="2", "z"="1"];',
        '  "a";',
        '  "b" -> "a";',
        "}",
    ]
    assert render_dot("u", [], [DotEdge("x", "y")], directed=False).splitlines()[1] == '  "x" -- "y";'


def test_automaton_dot_merges_parallel_moves_and_marks_initial_and_final():
    table = np.array([[1, 1, -1], [-1, -1, 1]])
    text = automaton_dot("A", ["λ", '"]; evil ['], ("a", "b", "c"), table, [0], [False, True])
    assert text == (
        'digraph "A" {\n'
        '  graph ["rankdir"="LR"];\n'
        '  "__start" ["shape"="point", "style"="invis"];\n'
        '  "q0" ["label"="λ", "shape"="circle"];\n'
        '  "q1" ["label"="\\"]; evil [", "shape"="doublecircle"];\n'
        '  "__start" -> "q0";\n'
        '  "q0" -> "q1" ["label"="a, b"];\n'
        '  "q1" -> "q1" ["label"="c"];\n'
        "}\n"
    )
    assert text == automaton_dot("A", ["λ", '"]; evil ['], ("a", "b", "c"), table, [0], [False, True])
