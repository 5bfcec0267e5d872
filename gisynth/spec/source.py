"""Safe YAML reading that remembers where every value came from.

Stage: file -> plain Python data plus a ``SourceMap`` (spec path -> line and column). Nothing in a
spec is ever executed: only the standard YAML tags are accepted, aliases are expanded under a node
budget (no "billion laughs"), and oversize files are refused before they are parsed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from gisynth.errors import Location, SpecError

MAX_SPEC_BYTES = 8 * 1024 * 1024
# libyaml's composer when PyYAML was built with it (several times faster on large specs); it gives
# the same node graph with the same marks. Nothing is constructed by it: values are built below.
# A syntax error is composed again in pure Python, so messages are the same on every machine.
_FAST_COMPOSER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _compose(text: str) -> yaml.Node | None:
    try:
        return yaml.compose(text, Loader=_FAST_COMPOSER)
    except yaml.YAMLError:
        return yaml.compose(text, Loader=yaml.SafeLoader)
MAX_SPEC_NODES = 2_000_000

_STANDARD_TAGS = {
    "tag:yaml.org,2002:str",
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
            out += ("." if out else "") + str(part)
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


class _Builder:
    """Turns a composed YAML node graph into Python data, recording marks and counting nodes."""

    def __init__(self, file: Path | None):
        self.file = file
        self.marks: dict[tuple[str | int, ...], tuple[int, int]] = {}
        self.quoted: set[tuple[str | int, ...]] = set()
        self.nodes = 0
        self.constructor = yaml.SafeLoader("")

    def fail(self, node: yaml.Node, message: str, loc: tuple, hint: str | None = None) -> SpecError:
        mark = node.start_mark
        return SpecError(message, Location(self.file, mark.line + 1, mark.column + 1, format_path(loc) or None), hint)

    def build(self, node: yaml.Node, loc: tuple[str | int, ...]) -> Any:
        self.nodes += 1
        if self.nodes > MAX_SPEC_NODES:
            raise self.fail(node, f"spec expands to more than {MAX_SPEC_NODES:,} YAML nodes", loc,
                            "anchors and aliases are expanded; is this an alias bomb?")
        self.marks.setdefault(loc, (node.start_mark.line + 1, node.start_mark.column + 1))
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
        return self.constructor.construct_object(node, deep=True)


def read_input(path: Path | str, what: str = "spec file", error: type[SpecError] = SpecError) -> str:
    """The text of an input file, or one ``error`` saying why not (missing, a folder, over
    ``MAX_SPEC_BYTES``, unreadable, not UTF-8 with the line and column of the bad byte).

    A UTF-8 byte-order mark is dropped.
    """
    path = Path(path)
    limit = MAX_SPEC_BYTES
    if path.is_dir():
        raise error(f"is a folder, not a {what}", Location(path))
    try:
        size = path.stat().st_size
        if size > limit:
            raise error(f"{what} is {size:,} bytes, over the limit of {limit:,}", Location(path))
        data = path.read_bytes()
    except FileNotFoundError:
        raise error("no such file", Location(path)) from None
    except OSError as exc:
        raise error(f"cannot read: {exc.strerror}", Location(path)) from None
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        column = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise error("not UTF-8 text", Location(path, line, column), f"byte 0x{data[exc.start]:02x}") from None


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
    try:
        root = _compose(text)
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        line, column = (mark.line + 1, mark.column + 1) if mark else (None, None)
        problem = error.problem or error.context or "invalid YAML"
        raise SpecError(f"YAML syntax error: {problem}", Location(file, line, column)) from None
    except yaml.YAMLError as error:
        raise SpecError(f"YAML error: {error}", Location(file)) from None
    if root is None:
        raise SpecError("spec file is empty", Location(file))
    builder = _Builder(file)
    try:
        data = builder.build(root, ())
    except yaml.constructor.ConstructorError as error:
        mark = error.problem_mark
        raise SpecError(f"cannot read value: {error.problem}",
                        Location(file, mark.line + 1 if mark else None, mark.column + 1 if mark else None)) from None
    return data, SourceMap(file, builder.marks, frozenset(builder.quoted))
