"""Graphviz DOT text for any graph of the pipeline, with every ID and label quoted and escaped.

Stage: report. Consumes plain nodes, edges and attributes (or an automaton's tables through
``automaton_dot``); produces DOT source text. Nothing here knows about games or grammars.

Every ID, attribute name and attribute value is written as a double-quoted DOT string in which
backslash, double quote and line breaks are escaped, so a name such as ``"]; evil [`` stays text.
Output order is the order of the arguments; attributes are sorted by name. Equal inputs give
byte-identical output.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

Attributes = Mapping[str, str]


def quote(text: object) -> str:
    """``text`` as a double-quoted DOT string.

    A backslash becomes ``\\\\`` (Graphviz shows one backslash), a double quote ``\\"``, a line
    break the DOT escape ``\\n``; nothing else can end the string early.

    >>> print(quote('a "b"\\\\c'))
    "a \\"b\\"\\\\c"
    """
    escaped = str(text).replace("\\", "\\\\").replace('"', '\\"')
    escaped = escaped.replace("\r\n", "\\n").replace("\n", "\\n").replace("\r", "\\n")
    return f'"{escaped}"'


def _attributes(attributes: Attributes | None) -> str:
    if not attributes:
        return ""
    body = ", ".join(f"{quote(key)}={quote(value)}" for key, value in sorted(attributes.items()))
    return f" [{body}]"


@dataclass(frozen=True)
class DotNode:
    """A node: its ID and attributes (``label``, ``shape``, ...)."""

    id: str
    attributes: Attributes = field(default_factory=dict)


@dataclass(frozen=True)
class DotEdge:
    """An edge from ``source`` to ``target`` (node IDs) with its attributes."""

    source: str
    target: str
    attributes: Attributes = field(default_factory=dict)


@dataclass(frozen=True)
class DotCluster:
    """A boxed subgraph (Graphviz draws ``cluster_*`` subgraphs together, framed): a legend."""

    name: str
    nodes: Sequence[DotNode]
    edges: Sequence[DotEdge] = ()
    attributes: Attributes = field(default_factory=dict)


def render_dot(name: str, nodes: Iterable[DotNode], edges: Iterable[DotEdge], *,
               directed: bool = True, graph: Attributes | None = None,
               node_defaults: Attributes | None = None, edge_defaults: Attributes | None = None,
               clusters: Sequence[DotCluster] = ()) -> str:
    """DOT source for one graph; statements appear in the order given.

    >>> print(render_dot("g", [DotNode("x", {"label": "x"})], [DotEdge("x", "x")]), end="")
    digraph "g" {
      "x" ["label"="x"];
      "x" -> "x";
    }
    """
    arrow = "->" if directed else "--"
    lines = [f"{'digraph' if directed else 'graph'} {quote(name)} {{"]
    for keyword, attributes in (("graph", graph), ("node", node_defaults), ("edge", edge_defaults)):
        if attributes:
            lines.append(f"  {keyword}{_attributes(attributes)};")
    lines.extend(f"  {quote(node.id)}{_attributes(node.attributes)};" for node in nodes)
    lines.extend(f"  {quote(e.source)} {arrow} {quote(e.target)}{_attributes(e.attributes)};" for e in edges)
    for cluster in clusters:
        lines.append(f"  subgraph {quote('cluster_' + cluster.name)} {{")
        if cluster.attributes:
            lines.append(f"    graph{_attributes(cluster.attributes)};")
        lines.extend(f"    {quote(node.id)}{_attributes(node.attributes)};" for node in cluster.nodes)
        lines.extend(f"    {quote(e.source)} {arrow} {quote(e.target)}{_attributes(e.attributes)};" for e in cluster.edges)
        lines.append("  }")
    lines.append("}")
    return "\n".join(lines) + "\n"


def automaton_dot(name: str, state_names: Sequence[str], alphabet: Sequence[str], next_table: np.ndarray,
                  initial: Iterable[int], final: Sequence[bool] | np.ndarray, separator: str = ", ") -> str:
    """DOT for an automaton given as tables: ``next_table[q, a]`` is a state or -1.

    Node IDs are the state numbers (``q0``, ``q1``, ...), labels are the names, so two states
    with the same display name stay apart. Final states get a double circle; each initial state
    an arrow from an invisible point. Moves between the same two states share one edge whose
    label lists the symbols in alphabet order.
    """
    table = np.asarray(next_table)
    final = np.asarray(final, dtype=bool)
    nodes = [DotNode("__start", {"shape": "point", "style": "invis"})]
    nodes += [DotNode(f"q{q}", {"label": label, "shape": "doublecircle" if final[q] else "circle"})
              for q, label in enumerate(state_names)]
    edges = [DotEdge("__start", f"q{int(q)}") for q in sorted(set(int(q) for q in initial))]
    for q in range(table.shape[0]):
        labels: dict[int, list[str]] = {}
        for a, r in enumerate(table[q]):
            if r >= 0:
                labels.setdefault(int(r), []).append(str(alphabet[a]))
        edges += [DotEdge(f"q{q}", f"q{r}", {"label": separator.join(symbols)})
                  for r, symbols in sorted(labels.items())]
    return render_dot(name, nodes, edges, graph={"rankdir": "LR"})
