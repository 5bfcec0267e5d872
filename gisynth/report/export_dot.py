"""Drawings of the pipeline's automata as DOT: ``gisynth export dot --what ...``.

Stage: ``Model`` / ``Game`` + ``Region`` -> ``Drawing`` (what to draw, as plain values) -> DOT
text (written by the general ``gisynth.report.dot``) -> optionally SVG/PNG through Graphviz
(``report.graphviz``).
The conventions (docs/export.md, "DOT"):

* node ids are ``q0, q1, ...`` (state indices); names appear only in labels, which the DOT
  writer quotes, so a state named ``"]; evil [`` stays text;
* agent states (and game states where the agent moves, c = 1) are boxes, environment states
  (c = 0) ellipses; initial states get an arrow from a small start point; final states (F, and
  F_s of the task) a double border;
* the game is filled by attractor rank along ``RANK_COLOURS`` stretched over the game's own ranks
  (rank 0 = F green, the maximum rank red, every rank its own shade) and ``OUTSIDE_COLOUR``
  outside Attr(F); WS1* (eq. shortestws) is drawn bold in ``STRATEGY_COLOUR``; a framed legend
  says what ranks, shapes and edge styles mean;
* resources (the paper's interaction): an agent move that uses a resource says so in its label
  (``4 [uses e]``), and a state whose environment (or agent) state blocks resources says which
  (``blocks a, d``);
* ``gisynth export dot`` draws the strategy by default: the whole game is rarely readable (327
  states for the door game, about a minute in Graphviz);
* ``strategy`` is the part of Attr(F) a play can visit from the winning initial states when the
  agent follows WS1* and the environment does anything, up to F: WS1* moves and every
  environment move (all stay in the attractor), its delaying best replies solid, the others
  dashed (all of Attr(F) when no initial state is winning);
* ``product`` is P = A1 ∘ A2 restricted to what the game reaches: the game's states projected on
  (q1, q2, c), moves between them merged;
* parallel moves between two states are one edge labelled ``a, b``; the silent action, a
  self-loop at every environment state, is left out of the player drawings and said so.

Everything is iterated in index order, so the same spec gives the same bytes.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.automata.task_automaton import TaskAutomaton
from gisynth.control.strategy_table import StrategyTable
from gisynth.errors import GisynthError
from gisynth.game.compiled import AGENT, Game
from gisynth.report.dot import DotCluster, DotEdge, DotNode, render_dot
from gisynth.solve.attractor import Region
from gisynth.solve.objective import Outcome
from gisynth.solve.strategies import agent_edges, reply_edges

if TYPE_CHECKING:
    from gisynth.automata.model import Model

WHATS = ("agent", "environment", "task", "product", "game", "strategy")
RANK_COLOURS = ("#1a9850", "#66bd63", "#a6d96a", "#d9ef8b", "#fee08b", "#fdae61", "#f46d43", "#d73027")
OUTSIDE_COLOUR = "#d9d9d9"
STRATEGY_COLOUR = "#2166ac"

Attributes = tuple[tuple[str, str], ...]
Node = tuple[str, Attributes]  # (id, attributes)
Edge = tuple[str, str, Attributes]  # (tail, head, attributes)


class ExportError(GisynthError):
    """An export that cannot be made as asked: too large to draw, or Graphviz is missing."""


@dataclass(frozen=True)
class Drawing:
    """A directed graph to draw: graph attributes, nodes ``(id, attributes)`` and edges
    ``(tail, head, attributes)``, all in drawing order."""

    name: str
    attributes: Attributes
    nodes: tuple[tuple[str, Attributes], ...]
    edges: tuple[tuple[str, str, Attributes], ...]
    legend_nodes: tuple[tuple[str, Attributes], ...] = ()
    legend_edges: tuple[tuple[str, str, Attributes], ...] = ()


def _node_id(q: int) -> str:
    return f"q{q}"


def _merge(edges: Iterable[tuple[int, int, str]]) -> dict[tuple[int, int], list[str]]:
    """Parallel edges (same tail and head) merged into one list of labels, in first-seen order."""
    merged: dict[tuple[int, int], list[str]] = {}
    for tail, head, label in edges:
        merged.setdefault((tail, head), []).append(label)
    return merged


def _start_edges(initial: Iterable[int], labels: Iterable[str] | None = None) -> tuple[list[Node], list[Edge]]:
    """An invisible point with an arrow to each initial state (the usual automaton notation)."""
    nodes: list[Node] = [("start", (("shape", "point"), ("width", "0.08"), ("label", "")))]
    labels = list(labels) if labels is not None else None
    edges: list[Edge] = []
    for i, q in enumerate(initial):
        attributes: Attributes = (("label", labels[i]),) if labels else ()
        edges.append(("start", _node_id(int(q)), attributes))
    return nodes, edges


def _check_size(count: int, what: str, max_states: int) -> None:
    if count > max_states:
        raise ExportError(f"the {what} has {count:,} states, more than --max-states {max_states:,} to draw",
                          hint="raise --max-states, draw --what strategy, or export json instead"
                          if what == "game" else "raise --max-states, or export json instead")


def _uses(label: str, resources: frozenset[str]) -> str:
    """A move's label with the resources it uses: ``4 [uses e]``."""
    return f"{label} [uses {', '.join(sorted(resources))}]" if resources else label


def _blocks(resources: frozenset[str]) -> str:
    return f"\nblocks {', '.join(sorted(resources))}" if resources else ""


def player_drawing(player: Semiautomaton, role: str, max_states: int) -> Drawing:
    """A player's semiautomaton: states (with the resources they block), moves (with the
    resources they use; the silent one left out), legitimate initial states."""
    _check_size(player.n_states, f"{role}'s semiautomaton", max_states)
    shape = "box" if role == "agent" else "ellipse"
    nodes, edges = _start_edges(player.initial)
    nodes += [(_node_id(q), (("label", name + _blocks(player.blocks[q])), ("shape", shape)))
              for q, name in enumerate(player.states)]
    moves = ((q, int(player.next[q, a]), _uses(player.actions[a], player.uses.get((q, a), frozenset())))
             for q in range(player.n_states)
             for a in range(len(player.actions)) if player.next[q, a] >= 0 and a != player.silent)
    edges += [(_node_id(t), _node_id(h), (("label", ", ".join(labels)),)) for (t, h), labels in _merge(moves).items()]
    title = f"{role}: {player.n_states:,} states"
    if player.silent is not None:
        title += f"; silent action {player.actions[player.silent]!r} (a self-loop at every state) not drawn"
    return Drawing(role, (("label", title), ("rankdir", "LR")), tuple(nodes), tuple(edges))


def task_drawing(task: TaskAutomaton, agent: Semiautomaton, max_states: int) -> Drawing:
    """The task automaton A_s; when its start depends on the agent's initial state (I_s), each
    start arrow is labelled with that agent state."""
    _check_size(task.n_states, "task automaton", max_states)
    rows = task.initial[agent.initial]
    same = all(np.array_equal(row, rows[0]) for row in rows)
    if same:
        nodes, edges = _start_edges(np.flatnonzero(rows[0]) if len(rows) else [])
    else:
        pairs = [(int(s), agent.states[int(q1)]) for q1, row in zip(agent.initial, rows, strict=True)
                 for s in np.flatnonzero(row)]
        nodes, edges = _start_edges([s for s, _ in pairs], [f"from {q1}" for _, q1 in pairs])
    for q, name in enumerate(task.states):
        attributes: Attributes = (("label", name), ("shape", "circle"))
        if task.final[q]:
            attributes += (("peripheries", "2"),)
        nodes.append((_node_id(q), attributes))
    moves = ((q, int(task.next[q, a]), task.symbols[a]) for q in range(task.n_states)
             for a in range(len(task.symbols)) if task.next[q, a] >= 0)
    edges += [(_node_id(t), _node_id(h), (("label", ", ".join(labels)),)) for (t, h), labels in _merge(moves).items()]
    reads = "agent states entered" if task.reads == "states" else "actions"
    title = f"task: {task.n_states:,} states, reads {reads}"
    return Drawing("task", (("label", title), ("rankdir", "LR")), tuple(nodes), tuple(edges))


def product_drawing(game: Game, max_states: int) -> Drawing:
    """P = A1 ∘ A2 restricted to the game's reachable part: states (q1, q2, c), task dropped."""
    triples = game.components[:, :3]
    keys, first, of_state = np.unique(triples, axis=0, return_index=True, return_inverse=True)
    of_state = of_state.reshape(-1)
    order = np.argsort(first, kind="stable")           # number product states by first appearance
    renumber = np.empty(len(keys), dtype=np.int64)
    renumber[order] = np.arange(len(keys))
    product_of = renumber[of_state]
    _check_size(len(keys), "product P", max_states)
    initial = list(dict.fromkeys(int(product_of[q]) for q in game.initial))
    nodes, edges = _start_edges(initial)
    for p in order:
        q1, q2, c = (int(x) for x in keys[p])
        label = f"({game.agent_states[q1]}, {game.environment_states[q2]}, {c})"
        nodes.append((_node_id(int(renumber[p])), (("label", label), ("shape", "box" if c == AGENT else "ellipse"))))
    src = game.source
    moves = ((int(product_of[src[e]]), int(product_of[game.targets[e]]), game.action_names[game.actions[e]])
             for e in range(game.n_transitions))
    seen: dict[tuple[int, int], list[str]] = {}
    for (t, h), labels in _merge(moves).items():
        seen[(t, h)] = list(dict.fromkeys(labels))  # one product move can appear with many task states
    edges += [(_node_id(t), _node_id(h), (("label", ", ".join(labels)),)) for (t, h), labels in seen.items()]
    title = f"product P = A1 ∘ A2 (reachable part): {len(keys):,} states"
    return Drawing("product", (("label", title), ("rankdir", "LR")), tuple(nodes), tuple(edges))


def rank_colour(rank: int, max_rank: int = len(RANK_COLOURS) - 1) -> str:
    """The fill colour of a state of rank ``rank`` (-1: outside the attractor): the palette
    stretched over ranks 0 .. ``max_rank``, so that every rank of the game gets its own shade.

    >>> rank_colour(0, 20), rank_colour(20, 20), rank_colour(-1, 20)
    ('#1a9850', '#d73027', '#d9d9d9')
    >>> len({rank_colour(r, 20) for r in range(21)})
    21
    """
    if rank < 0:
        return OUTSIDE_COLOUR
    position = min(rank / max(max_rank, 1), 1.0) * (len(RANK_COLOURS) - 1)
    low = int(position)
    high = min(low + 1, len(RANK_COLOURS) - 1)
    weight = position - low
    mixed = [round((1 - weight) * int(RANK_COLOURS[low][i:i + 2], 16) + weight * int(RANK_COLOURS[high][i:i + 2], 16))
             for i in (1, 3, 5)]
    return "#" + "".join(f"{c:02x}" for c in mixed)


def _game_node(game: Game, region: Region, q: int, model: Model | None) -> tuple[str, Attributes]:
    rank = int(region.rank[q])
    label = game.label(q) + (f"\nrank {rank}" if rank >= 0 else "")
    colour = rank_colour(0 if region.winning[q] and rank < 0 else rank, region.max_rank)  # won by a cycle: green
    if model is not None:
        a, e = int(game.components[q, 0]), int(game.components[q, 1])
        label += _blocks(model.environment.blocks[e] | model.agent.blocks[a])
    attributes: Attributes = (("label", label), ("shape", "box" if game.turn[q] == AGENT else "ellipse"),
                              ("style", "filled"), ("fillcolor", colour))
    if game.final[q]:
        attributes += (("peripheries", "2"),)
    return _node_id(q), attributes


def strategy_states(game: Game, region: Region, optimal: np.ndarray) -> np.ndarray:
    """The states a play can visit from the winning initial states while the agent follows WS1*
    and the environment does anything, up to F (or all of Attr(F) if no initial state wins).

    Every such play stays in Attr(F) and its rank falls at each move (Lemma Vprop), so this is
    the part of the attractor that the strategy actually uses.
    """
    roots = [int(q) for q in game.initial if region.winning[q]] or np.flatnonzero(region.winning).tolist()
    seen = np.zeros(game.n_states, dtype=bool)
    seen[roots] = True
    stack = list(roots)
    while stack:  # each state is pushed once
        q = stack.pop()
        if region.rank[q] == 0:
            continue  # F: the play is won here
        for e in game.edges(q):
            head = int(game.targets[e])
            follows = optimal[e] if game.turn[q] == AGENT else region.winning[head]
            if follows and not seen[head]:
                seen[head] = True
                stack.append(head)
    return seen


def legend(max_rank: int, strategy_only: bool, objective: str = "reach") -> tuple[tuple[Node, ...], tuple[Edge, ...]]:
    """Legend nodes and edges: the rank colours (the winning region, for an objective won by a
    cycle), the shapes of the two players, the edge styles."""
    ranked = objective == "reach"
    ranks = sorted({0, max_rank, *range(0, max_rank + 1, max(1, max_rank // 6))}) if ranked else [0]
    nodes: list[tuple[str, Attributes]] = [
        (f"legend_rank_{r}", (("label", ("rank 0 (F)" if r == 0 else f"rank {r}") if ranked else "winning region"),
                              ("shape", "box"), ("style", "filled"), ("fillcolor", rank_colour(r, max_rank)))) for r in ranks]
    nodes += [("legend_outside", (("label", "outside Attr(F)" if ranked else "lost"), ("shape", "box"), ("style", "filled"),
                                  ("fillcolor", OUTSIDE_COLOUR))),
              ("legend_agent", (("label", "agent moves"), ("shape", "box"))),
              ("legend_environment", (("label", "environment moves"), ("shape", "ellipse"))),
              ("legend_final", (("label", "final (F)"), ("shape", "box"), ("peripheries", "2")))]
    edges: list[tuple[str, str, Attributes]] = [
        ("legend_agent", "legend_environment", (("label", "WS1* (fastest win)" if ranked else f"{objective} strategy"),
                                                ("color", STRATEGY_COLOUR),
                                                ("penwidth", "2.5"), ("fontcolor", STRATEGY_COLOUR)))]
    if strategy_only:
        edges += [("legend_environment", "legend_final", (("label", "best reply (delays most)" if ranked
                                                             else "environment move"),)),
                  ("legend_environment", "legend_agent", (("label", "other reply"), ("style", "dashed"),
                                                          ("color", "#737373")))]
    else:
        edges += [("legend_environment", "legend_final", (("label", "other move"),))]
    return tuple(nodes), tuple(edges)


def game_drawing(game: Game, region: Region, max_states: int, strategy_only: bool = False,
                 model: Model | None = None, outcome: Outcome | None = None) -> Drawing:
    """The game automaton coloured by rank with WS1* highlighted; with ``strategy_only``, only
    ``strategy_states`` with WS1* and the environment's moves (module docstring). With the
    ``model`` it came from, moves and states name the resources they use and block; with the
    ``outcome`` of an objective other than reach, its winning region and strategy are drawn."""
    objective = "reach" if outcome is None else outcome.acceptance.kind
    optimal = agent_edges(game, region, outcome)
    replies = reply_edges(game, region, outcome)
    keep = strategy_states(game, region, optimal) if strategy_only else np.ones(game.n_states, dtype=bool)
    inside = "WS1* inside Attr(F)" if objective == "reach" else f"the {objective} strategy in the winning region"
    what = f"strategy ({inside})" if strategy_only else "game"
    _check_size(int(keep.sum()), what, max_states)
    nodes, edges = _start_edges([q for q in game.initial if keep[q]])
    nodes += [_game_node(game, region, q, model) for q in range(game.n_states) if keep[q]]
    src = game.source
    for e in range(game.n_transitions):
        tail, head = int(src[e]), int(game.targets[e])
        if not (keep[tail] and keep[head]) or (strategy_only and region.rank[tail] == 0):
            continue
        agent_move = game.turn[tail] == AGENT
        attributes: Attributes = (("label", _move_label(game, model, e, agent_move)),)
        if optimal[e]:
            attributes += (("color", STRATEGY_COLOUR), ("penwidth", "2.5"), ("fontcolor", STRATEGY_COLOUR))
        elif strategy_only and agent_move:
            continue  # the strategy drawing shows WS1* only among the agent's moves
        elif strategy_only and not replies[e]:
            attributes += (("style", "dashed"), ("color", "#737373"))
        edges.append((_node_id(tail), _node_id(head), attributes))
    won = int(region.winning[game.initial].sum())
    size = (f"attractor {int(region.winning.sum()):,}, max rank {region.max_rank:,}" if objective == "reach"
            else f"{objective} objective, winning region {int(region.winning.sum()):,}")
    title = (f"{what}: {int(keep.sum()):,} states, {size}, "
             f"{won:,} of {len(game.initial):,} initial states winning; boxes: agent moves, ellipses: environment")
    legend_nodes, legend_edges = legend(region.max_rank, strategy_only, objective)
    return Drawing("strategy" if strategy_only else "game", (("label", title), ("rankdir", "LR")),
                   tuple(nodes), tuple(edges), legend_nodes, legend_edges)


def _move_label(game: Game, model: Model | None, e: int, agent_move: bool) -> str:
    """The action's name, with the resources the move uses when the model is known."""
    action = int(game.actions[e])
    label = game.action_names[action]
    if model is None:
        return label
    q = int(game.source[e])
    player, local = ((model.agent, action) if agent_move else (model.environment, action - game.n_agent_actions))
    state = int(game.components[q, 0 if agent_move else 1])
    return _uses(label, player.uses.get((state, local), frozenset()))


def table_dot(table: StrategyTable, spec_name: str | None = None) -> str:
    """A controller's covered states as DOT (``export counterstrategy --format dot``): its
    player's moves bold in ``STRATEGY_COLOUR``, every move of the other player plain, the
    states where the play is over with a double border."""
    game = table.game
    enabled = np.ones(game.n_transitions, dtype=bool) if table.region.edge_mask is None else table.region.edge_mask
    nodes, edges = _start_edges(table.starts)
    for q in np.flatnonzero(table.covered):
        attributes: Attributes = (("label", game.label(int(q))), ("shape", "box" if game.turn[q] == AGENT else "ellipse"))
        nodes.append((_node_id(int(q)), attributes + ((("peripheries", "2"),) if table.ends[q] else ())))
    for q in np.flatnonzero(table.covered & ~table.ends):
        mine = game.turn[q] == table.player
        for e in ([int(table.move[q])] if mine else [f for f in game.edges(int(q)) if enabled[f]]):
            label: Attributes = (("label", game.action_names[game.actions[e]]),)
            style = (("color", STRATEGY_COLOUR), ("penwidth", "2.5"), ("fontcolor", STRATEGY_COLOUR)) if mine else ()
            edges.append((_node_id(int(q)), _node_id(int(game.targets[e])), label + style))
    who = "agent" if table.player == AGENT else "environment"
    title = (f"{spec_name or 'game'}: the {who}'s winning strategy ({table.objective} task), "
             f"{int(table.covered.sum()):,} states; bold: its moves")
    return drawing_dot(Drawing("controller", (("label", title), ("rankdir", "LR")), tuple(nodes), tuple(edges)))


def drawing_dot(drawing: Drawing) -> str:
    """The DOT text of a drawing, written by ``gisynth.report.dot`` (every ID and value quoted)."""
    nodes = [DotNode(node, dict(attributes)) for node, attributes in drawing.nodes]
    edges = [DotEdge(tail, head, dict(attributes)) for tail, head, attributes in drawing.edges]
    clusters = [DotCluster("legend", [DotNode(n, dict(a)) for n, a in drawing.legend_nodes],
                           [DotEdge(t, h, dict(a)) for t, h, a in drawing.legend_edges],
                           {"label": "legend", "style": "rounded", "color": "#bdbdbd"})] if drawing.legend_nodes else []
    return render_dot(drawing.name, nodes, edges, graph={"fontname": "Helvetica", **dict(drawing.attributes)},
                      node_defaults={"fontname": "Helvetica", "fontsize": "11"},
                      edge_defaults={"fontname": "Helvetica", "fontsize": "10"}, clusters=clusters)
