"""YAML text -> a light node graph: what the spec reader needs of each node and nothing more.

PyYAML's ``yaml.Node`` keeps two ``Mark`` objects per node, each with a dictionary of its own:
about 550 bytes a node, 22 MiB for the 41,000 nodes of a 10^7-transition grid spec, most of it
left resident (fragmented) after the nodes are freed. These nodes keep a tag, a value, a style
and the editor's line and column of the start: about 90 bytes. The graph is built from the event
stream without recursion, nesting limited to ``MAX_NESTING`` (PyYAML's composer recurses once
per level), and an alias is the anchored node itself, as in PyYAML.
"""

from __future__ import annotations

from collections.abc import Callable

import yaml
from yaml.resolver import Resolver

from gisynth import limits

# libyaml's parser when PyYAML was built with it (several times faster on large specs); it gives
# the same events with the same marks. A syntax error is parsed again in pure Python, so messages
# are the same on every machine.
FAST_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

Position = Callable[[yaml.Mark], tuple[int, int]]


class Node:
    """A composed value: its resolved tag, where it starts (1-based editor line and column)."""

    __slots__ = ("tag", "value", "line", "column")

    def __init__(self, tag: str, value: object, where: tuple[int, int]):
        self.tag = tag
        self.value = value
        self.line, self.column = where


class Scalar(Node):
    """A scalar: ``value`` is its text, ``style`` its quoting (``'``, ``"``, ``|``, ``>`` or None)."""

    __slots__ = ("style",)
    value: str

    def __init__(self, tag: str, value: str, where: tuple[int, int], style: str | None):
        super().__init__(tag, value, where)
        self.style = style


class Sequence(Node):
    """A sequence: ``value`` is the list of its items."""

    __slots__ = ()
    value: list[Node]


class Mapping(Node):
    """A mapping: ``value`` is the list of its (key, value) node pairs, in the text's order."""

    __slots__ = ()
    value: list[tuple[Node, Node]]


def compose(text: str, position: Position, loader: type | None = None) -> Node | None:
    """The node graph of the single document in ``text`` (None when it is empty); ``position``
    turns a mark into the editor's (line, column). Raises PyYAML's errors, with their marks."""
    resolve = Resolver().resolve
    resolved: dict[tuple[str, tuple[bool, bool]], str] = {}  # names repeat: resolve each once
    anchors: dict[str, Node] = {}
    stack: list[tuple[Node, list | None]] = []  # open collections; a mapping's pending key
    root: Node | None = None
    documents = 0
    for event in yaml.parse(text, Loader=loader or FAST_LOADER):
        kind = type(event)
        node: Node
        if kind is yaml.ScalarEvent:
            tag = event.tag
            if tag is None or tag == "!":
                key = (event.value, event.implicit)
                tag = resolved.get(key)
                if tag is None:
                    tag = resolved[key] = resolve(yaml.ScalarNode, event.value, event.implicit)
            node = Scalar(tag, event.value, position(event.start_mark), event.style)
        elif kind is yaml.SequenceStartEvent or kind is yaml.MappingStartEvent:
            if len(stack) >= limits.MAX_NESTING:
                raise yaml.composer.ComposerError(None, None, f"collections nested more than {limits.MAX_NESTING} deep",
                                                  event.start_mark)
            sequence = kind is yaml.SequenceStartEvent
            tag = event.tag
            if tag is None or tag == "!":
                tag = resolve(yaml.SequenceNode if sequence else yaml.MappingNode, None, True)
            node = (Sequence if sequence else Mapping)(tag, [], position(event.start_mark))
        elif kind is yaml.SequenceEndEvent or kind is yaml.MappingEndEvent:
            stack.pop()
            continue
        elif kind is yaml.AliasEvent:
            if event.anchor not in anchors:
                raise yaml.composer.ComposerError(None, None, f"found undefined alias {event.anchor!r}",
                                                  event.start_mark)
            node = anchors[event.anchor]
        else:
            if kind is yaml.DocumentStartEvent:
                documents += 1
                if documents > 1:
                    raise yaml.composer.ComposerError("expected a single document in the stream", None,
                                                      "but found another document", event.start_mark)
            continue
        if kind is not yaml.AliasEvent and event.anchor is not None:
            anchors[event.anchor] = node
        if not stack:
            root = node
        else:
            parent, key = stack[-1]
            if key is None:
                parent.value.append(node)  # type: ignore[attr-defined]
            elif key:
                parent.value.append((key.pop(), node))  # type: ignore[attr-defined]
            else:
                key.append(node)
        if kind is yaml.SequenceStartEvent:
            stack.append((node, None))
        elif kind is yaml.MappingStartEvent:
            stack.append((node, []))
    return root
