"""Safe YAML reading that remembers where every value came from.

Stage: file -> plain Python data plus a ``SourceMap`` (spec path -> line and column). Nothing in a
spec is ever executed: only the standard YAML tags are accepted, aliases are expanded under a node
budget (no "billion laughs"), and oversize files are refused before they are parsed.
"""

from __future__ import annotations

import bisect
import gc
import json
import re
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from yaml.resolver import Resolver

from gisynth import limits
from gisynth.errors import GisynthError, Location, SpecError, one_line
from gisynth.spec.input_files import read_input

# libyaml's parser when PyYAML was built with it (several times faster on large specs); it gives
# the same events with the same marks. A syntax error is parsed again in pure Python, so messages
# are the same on every machine.
_FAST_COMPOSER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
# What YAML 1.1 allows in a stream (its "printable" set), plus the lone surrogates it forbids.
_NOT_PRINTABLE = re.compile("[^\x09\x0A\x0D\x20-\x7E\x85\xA0-\uD7FF\uE000-\uFFFD\U00010000-\U0010FFFF]")
_SURROGATE = re.compile("[\ud800-\udfff]")
# YAML also breaks lines at U+0085, U+2028 and U+2029; editors break only at these.
_EDITOR_BREAK = re.compile(r"\r\n|\r|\n")

_STR = "tag:yaml.org,2002:str"
_STANDARD_TAGS = {
    _STR,
    "tag:yaml.org,2002:int",
    "tag:yaml.org,2002:float",
    "tag:yaml.org,2002:bool",
    "tag:yaml.org,2002:null",
    "tag:yaml.org,2002:seq",
    "tag:yaml.org,2002:map",
}


def format_path(loc: tuple[str | int, ...]) -> str:
    """Render a key path the way users read it.

    >>> format_path(("agent", "transitions", 3, "to"))
    'agent.transitions[3].to'
    """
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + one_line(str(part))
    return out


def parse_path(path: str) -> tuple[str | int, ...]:
    """The inverse of ``format_path``, for code that names places by their dotted path.

    >>> parse_path("world.doors.a.between[0]")
    ('world', 'doors', 'a', 'between', 0)
    """
    parts: list[str | int] = []
    for chunk in path.split("."):
        name, _, rest = chunk.partition("[")
        if name:
            parts.append(name)
        for index in rest.replace("]", "").split("[") if rest else ():
            parts.append(int(index))
    return tuple(parts)


@dataclass(frozen=True)
class SourceMap:
    """Positions of the values of one spec file, keyed by spec path tuples."""

    file: Path | None
    marks: dict[tuple[str | int, ...], tuple[int, int]] = field(default_factory=dict)
    quoted: frozenset[tuple[str | int, ...]] = frozenset()
    """The paths of quoted scalars (an expression's first character is one column further on)."""

    def locate(self, loc: tuple[str | int, ...]) -> Location:
        """The location of ``loc``, or of its nearest ancestor that has a known position."""
        probe = tuple(loc)
        while probe and probe not in self.marks:
            probe = probe[:-1]
        line, column = self.marks.get(probe, (None, None))
        return Location(self.file, line, column, format_path(loc) or None)

    def locate_path(self, path: str) -> Location:
        """``locate`` for a dotted path such as ``world.doors.a``."""
        return self.locate(parse_path(path))


class TextPositions:
    r"""1-based (line, column) of a character index, counting lines as editors do (at ``\n``,
    ``\r\n`` and ``\r``; YAML also counts U+0085, U+2028 and U+2029, which would shift every
    later line)."""

    def __init__(self, text: str):
        self.starts = [0] + [m.end() for m in _EDITOR_BREAK.finditer(text)]
        self.same_as_yaml = not any(ch in text for ch in "\x85\u2028\u2029")

    def at(self, index: int) -> tuple[int, int]:
        line = bisect.bisect_right(self.starts, index)
        return line, index - self.starts[line - 1] + 1

    def of_mark(self, mark: yaml.Mark) -> tuple[int, int]:
        return (mark.line + 1, mark.column + 1) if self.same_as_yaml else self.at(mark.index)


def editor_lines(text: str) -> list[str]:
    r"""The lines of ``text`` as an editor numbers them (see ``TextPositions``).

    >>> editor_lines("a\r\nb\u2028c\n")
    ['a', 'b\u2028c']
    """
    lines = _EDITOR_BREAK.split(text)
    return lines[:-1] if lines and lines[-1] == "" else lines


def check_printable(text: str, file: Path | None, what: str = "file") -> None:
    """Refuse a control character, NUL or lone surrogate at its line and column."""
    bad = _NOT_PRINTABLE.search(text)
    if bad:
        line, column = TextPositions(text).at(bad.start())
        raise SpecError(f"control character {bad.group()!r} in the {what}", Location(file, line, column),
                        "only tabs and line breaks may appear; write others as escapes in quoted strings")


class _Builder:
    """Turns a composed YAML node graph into Python data, recording marks and counting nodes."""

    def __init__(self, file: Path | None, positions: TextPositions):
        self.file = file
        self.positions = positions
        self.marks: dict[tuple[str | int, ...], tuple[int, int]] = {}
        self.quoted: set[tuple[str | int, ...]] = set()
        self.nodes = 0
        self.constructor = yaml.SafeLoader("")

    def fail(self, node: yaml.Node, message: str, loc: tuple, hint: str | None = None) -> SpecError:
        line, column = self.positions.of_mark(node.start_mark)
        return SpecError(message, Location(self.file, line, column, format_path(loc) or None), hint)

    def build(self, node: yaml.Node, loc: tuple[str | int, ...]) -> Any:
        self.nodes += 1
        if self.nodes > limits.MAX_SPEC_NODES:
            raise self.fail(node, f"spec expands to more than {limits.MAX_SPEC_NODES:,} YAML nodes", loc,
                            "anchors and aliases are expanded; is this an alias bomb?")
        if len(loc) > limits.MAX_NESTING:  # aliases can nest what the text does not
            raise self.fail(node, f"values nested more than {limits.MAX_NESTING} deep", loc)
        self.marks.setdefault(loc, self.positions.of_mark(node.start_mark))
        if node.tag not in _STANDARD_TAGS:
            raise self.fail(node, f"YAML tag {node.tag!r} is not allowed", loc,
                            "specs are data: only plain YAML values are read")
        if isinstance(node, yaml.MappingNode):
            result: dict[Any, Any] = {}
            for key_node, value_node in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":
                    raise self.fail(key_node, "YAML merge keys ('<<') are not supported", loc)
                key = self.build(key_node, loc)
                if isinstance(key, (dict, list)):
                    raise self.fail(key_node, "a mapping key must be a plain value", loc)
                key = str(key) if not isinstance(key, str) else key
                if key in result:
                    raise self.fail(key_node, f"duplicate key {key!r}", loc + (key,))
                result[key] = self.build(value_node, loc + (key,))
            return result
        if isinstance(node, yaml.SequenceNode):
            return [self.build(item, loc + (index,)) for index, item in enumerate(node.value)]
        if node.style in ("'", '"'):
            self.quoted.add(loc)
            # check_printable refused lone surrogates in the text: only a "\ud800" escape makes one
            if node.style == '"' and _SURROGATE.search(node.value):
                raise self.fail(node, "a lone UTF-16 surrogate is not a character", loc, "write the character itself")
        if node.tag == _STR:
            return node.value  # what the constructor returns for a string, without its call chain
        if node.tag == "tag:yaml.org,2002:int" and len(node.value.lstrip("+-").replace("_", "")) > limits.MAX_INTEGER_DIGITS:
            raise self.fail(node, f"integer of more than {limits.MAX_INTEGER_DIGITS} digits", loc)
        try:
            return self.constructor.construct_object(node, deep=True)
        except ValueError as error:  # a value the constructor cannot convert (a bad timestamp)
            raise self.fail(node, f"cannot read value: {' '.join(str(error).split())}", loc) from None


@contextmanager
def paused_gc() -> Iterator[None]:
    """The cyclic garbage collector off while a reader builds many objects that are no garbage
    (a large spec's nodes: each collection pass would rescan them all, which made composing
    three times slower); back on afterwards if it was on."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


def _compose(text: str, loader: type | None = None) -> yaml.Node | None:
    """``yaml.compose`` without recursion: nodes from the event stream, nesting limited to
    ``MAX_NESTING`` (PyYAML's own composer recurses once per level). One tight loop dispatching
    on the event's type: a large spec has hundreds of thousands of events."""
    resolve = Resolver().resolve
    resolved: dict[tuple[str, tuple[bool, bool]], str] = {}  # names repeat: resolve each once
    anchors: dict[str, yaml.Node] = {}
    stack: list[tuple[yaml.CollectionNode, list | None]] = []  # open collections; a mapping's pending key
    root: yaml.Node | None = None
    documents = 0
    scalar_node, sequence_node, mapping_node = yaml.ScalarNode, yaml.SequenceNode, yaml.MappingNode
    for event in yaml.parse(text, Loader=loader or _FAST_COMPOSER):
        kind = type(event)
        node: yaml.Node
        if kind is yaml.ScalarEvent:
            tag = event.tag
            if tag is None or tag == "!":
                key = (event.value, event.implicit)
                tag = resolved.get(key)
                if tag is None:
                    tag = resolved[key] = resolve(scalar_node, event.value, event.implicit)
            node = scalar_node(tag, event.value, event.start_mark, event.end_mark, style=event.style)
        elif kind is yaml.SequenceStartEvent or kind is yaml.MappingStartEvent:
            if len(stack) >= limits.MAX_NESTING:
                raise yaml.composer.ComposerError(None, None, f"collections nested more than {limits.MAX_NESTING} deep",
                                                  event.start_mark)
            collection = sequence_node if kind is yaml.SequenceStartEvent else mapping_node
            tag = event.tag
            if tag is None or tag == "!":
                tag = resolve(collection, None, True)
            node = collection(tag, [], event.start_mark, event.end_mark, flow_style=event.flow_style)
        elif kind is yaml.SequenceEndEvent or kind is yaml.MappingEndEvent:
            stack.pop()[0].end_mark = event.end_mark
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
                parent.value.append(node)
            elif key:
                parent.value.append((key.pop(), node))
            else:
                key.append(node)
        if kind is yaml.SequenceStartEvent:
            stack.append((node, None))  # type: ignore[arg-type]
        elif kind is yaml.MappingStartEvent:
            stack.append((node, []))  # type: ignore[arg-type]
    return root


def read_yaml(path: Path | str) -> tuple[Any, SourceMap]:
    """Read a spec file safely; return its data and where each value stands.

    Raises
    ------
    SpecError
        For a missing file, a folder, an oversize or undecodable file, a YAML syntax error, a
        non-standard tag or an alias bomb; the message names the file and, where known, the line.
    """
    return parse_yaml(read_input(path), Path(path))


def parse_yaml(text: str, file: Path | None = None) -> tuple[Any, SourceMap]:
    """Parse spec text (see ``read_yaml``); ``file`` only names it in messages."""
    check_printable(text, file, "spec")
    positions = TextPositions(text)
    try:
        try:
            with paused_gc():
                root = _compose(text)
        except yaml.YAMLError:
            root = _compose(text, yaml.SafeLoader)
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        line, column = positions.of_mark(mark) if mark else (None, None)
        problem = error.problem or error.context or "invalid YAML"
        raise SpecError(f"YAML syntax error: {problem}", Location(file, line, column)) from None
    except yaml.YAMLError as error:
        raise SpecError(f"YAML error: {' '.join(str(error).split())}", Location(file)) from None
    if root is None:
        raise SpecError("spec file is empty", Location(file))
    builder = _Builder(file, positions)
    try:
        with paused_gc():
            data = builder.build(root, ())
    except yaml.constructor.ConstructorError as error:
        mark = error.problem_mark
        line, column = positions.of_mark(mark) if mark else (None, None)
        raise SpecError(f"cannot read value: {error.problem}", Location(file, line, column)) from None
    return data, SourceMap(file, builder.marks, frozenset(builder.quoted))


# A JSON string, a bracket, or an integer part too long (not the digits of a fraction or exponent).
_JSON_SCAN = re.compile(r'"(?:[^"\\]|\\.)*"|[\[\]{}]|(?<![.\deE+\-])\d{%d,}' % (limits.MAX_INTEGER_DIGITS + 1))


def parse_json(text: str, file: Path | None, error: type[GisynthError] = SpecError) -> Any:
    """JSON data from ``text``, refusing before parsing what would make the parser recurse too
    deep or build a huge integer; every problem is one ``error`` at its line and column."""
    depth = 0
    for match in _JSON_SCAN.finditer(text):
        token = match.group()
        if token in "[{":
            depth += 1
            if depth > limits.MAX_NESTING:
                raise error(f"arrays and objects nested more than {limits.MAX_NESTING} deep",
                            Location(file, *TextPositions(text).at(match.start())))
        elif token in "]}":
            depth -= 1
        elif token[0] != '"':
            raise error(f"integer of more than {limits.MAX_INTEGER_DIGITS} digits",
                        Location(file, *TextPositions(text).at(match.start())))
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise error(f"not valid JSON: {exc.msg}", Location(file, *TextPositions(text).at(exc.pos))) from None
    except ValueError as exc:  # what the scan let through and the parser still refuses
        raise error(f"not valid JSON: {' '.join(str(exc).split())}", Location(file)) from None


def read_json(path: Path | str, what: str, error: type[GisynthError] = SpecError) -> Any:
    """``read_input`` then ``parse_json``: the data of a JSON input file (model or play file)."""
    return parse_json(read_input(path, what, error), Path(path), error)
