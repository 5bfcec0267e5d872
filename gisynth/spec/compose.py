"""YAML text -> a light node graph: what the spec reader needs of each node and nothing more.

PyYAML's ``yaml.Node`` keeps two ``Mark`` objects per node, each with a dictionary of its own:
about 550 bytes a node, 22 MiB for the 41,000 nodes of a 10^7-transition grid spec, most of it
left resident (fragmented) after the nodes are freed. These nodes are tuples of a tag, a value,
a style and the editor's line and column of the start: about 100 bytes. The graph is built from
the event stream without recursion, nesting limited to ``MAX_NESTING`` (PyYAML's composer
recurses once per level), and an alias is the anchored node itself, as in PyYAML.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol, TypeAlias

import yaml
from yaml.resolver import Resolver

from gisynth import limits

# libyaml's parser when PyYAML was built with it (several times faster on large specs); it gives
# the same events with the same marks. A syntax error is parsed again in pure Python, so messages
# are the same on every machine.
FAST_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

# A node is a tuple (no object, no __init__ call per node):
#   (SCALAR, tag, text, line, column, style)    style: ' " | > or None/"" when plain
#   (SEQUENCE, tag, [items], line, column)
#   (MAPPING, tag, [(key, value), ...], line, column)
# line and column are the editor's, 1-based, of the node's start. The kind says what each item is.
Node: TypeAlias = tuple[Any, ...]
SCALAR, SEQUENCE, MAPPING = 0, 1, 2
KIND, TAG, VALUE, LINE, COLUMN, STYLE = range(6)
STR_TAG = "tag:yaml.org,2002:str"
# PyYAML's Resolver.resolve(kind, value, implicit) -> tag (its stub leaves it unannotated)
Resolve: TypeAlias = Callable[[type[yaml.Node], str | None, "bool | tuple[bool, bool]"], str]


class Mark(Protocol):
    """What a mark of PyYAML's parser, or of libyaml's, tells of a position."""

    index: int
    line: int
    column: int


def start_of(mark: Mark | None, editor_at: Callable[[int], tuple[int, int]] | None) -> tuple[int, int]:
    """The 1-based (line, column) of ``mark``: YAML's, or the editor's through ``editor_at``."""
    assert mark is not None, "the parser marks every event"
    return (mark.line + 1, mark.column + 1) if editor_at is None else editor_at(mark.index)


def scalar_tags() -> Callable[[yaml.ScalarEvent], str]:
    """The tag of a scalar event, its explicit one or the one PyYAML resolves for its spelling;
    each spelling is resolved once (a spec's names repeat)."""
    resolve: Resolve = Resolver().resolve
    resolved: dict[tuple[str, tuple[bool, bool]], str] = {}

    def tag_of(event: yaml.ScalarEvent) -> str:
        tag = event.tag
        if tag is None or tag == "!":
            spelling = (event.value, event.implicit)
            tag = resolved.get(spelling)
            if tag is None:
                tag = resolved[spelling] = resolve(yaml.ScalarNode, event.value, event.implicit)
        return tag

    return tag_of


def scalar_value(constructor: yaml.SafeLoader, tag: str, text: str) -> object:
    """A scalar's Python value: its text for a string (without the constructor's call chain),
    else what PyYAML's safe constructor makes of it."""
    return text if tag == STR_TAG else constructor.construct_object(yaml.ScalarNode(tag, text), deep=True)


def compose(text: str, editor_at: Callable[[int], tuple[int, int]] | None = None,
            loader: type | None = None) -> Node | None:
    """The node graph of the single document in ``text`` (None when it is empty). Lines and
    columns are YAML's, 1-based, unless ``editor_at`` is given: it turns a character index into
    the editor's (line, column), for texts where YAML breaks lines that editors do not. Raises
    PyYAML's errors, with their marks."""
    resolve: Resolve = Resolver().resolve
    tag_of = scalar_tags()
    anchors: dict[str, Node] = {}
    stack: list[tuple[list[Any], list[Node] | None]] = []  # open collections' children; a mapping's pending key
    root: Node | None = None
    documents = 0
    scalar_event, alias_event = yaml.ScalarEvent, yaml.AliasEvent
    sequence_start, mapping_start = yaml.SequenceStartEvent, yaml.MappingStartEvent
    for event in yaml.parse(text, Loader=loader or FAST_LOADER):
        kind = type(event)
        node: Node
        if isinstance(event, scalar_event):
            node = (SCALAR, tag_of(event), event.value, *start_of(event.start_mark, editor_at), event.style)
        elif isinstance(event, yaml.CollectionStartEvent):
            if len(stack) >= limits.MAX_NESTING:
                raise yaml.composer.ComposerError(None, None, f"collections nested more than {limits.MAX_NESTING} deep",
                                                  event.start_mark)  # type: ignore[arg-type]  # the stub: PyYAML's Mark, not libyaml's
            sequence = kind is sequence_start
            tag = event.tag
            if tag is None or tag == "!":
                tag = resolve(yaml.SequenceNode if sequence else yaml.MappingNode, None, True)
            node = (SEQUENCE if sequence else MAPPING, tag, [], *start_of(event.start_mark, editor_at))
        elif isinstance(event, yaml.CollectionEndEvent):
            stack.pop()
            continue
        elif isinstance(event, alias_event):
            if event.anchor not in anchors:
                raise yaml.composer.ComposerError(None, None, f"found undefined alias {event.anchor!r}",
                                                  event.start_mark)  # type: ignore[arg-type]  # the stub: PyYAML's Mark, not libyaml's
            node = anchors[event.anchor]
        else:
            if kind is yaml.DocumentStartEvent:
                documents += 1
                if documents > 1:
                    raise yaml.composer.ComposerError("expected a single document in the stream", None,
                                                      "but found another document", event.start_mark)  # type: ignore[arg-type]  # the stub: PyYAML's Mark, not libyaml's
            continue
        if not isinstance(event, alias_event) and event.anchor is not None:
            anchors[event.anchor] = node
        if not stack:
            root = node
        else:
            children, pending = stack[-1]
            if pending is None:
                children.append(node)
            elif pending:
                children.append((pending.pop(), node))
            else:
                pending.append(node)
        if kind is sequence_start:
            stack.append((node[VALUE], None))
        elif kind is mapping_start:
            stack.append((node[VALUE], []))
    return root
