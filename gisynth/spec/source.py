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
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

import yaml

from gisynth import limits
from gisynth.errors import GisynthError, Location, SpecError, one_line
from gisynth.spec.compose import (COLUMN, KIND, LINE, MAPPING, SCALAR, SEQUENCE, STR_TAG, STYLE, TAG, VALUE, Node,
                                  compose, scalar_value, start_of)
from gisynth.spec.input_files import read_input
from gisynth.spec.marks import Marks, SpecPath, event_marks

# What YAML 1.1 allows in a stream (its "printable" set), plus the lone surrogates it forbids.
_NOT_PRINTABLE = re.compile("[^\x09\x0A\x0D\x20-\x7E\x85\xA0-\uD7FF\uE000-\uFFFD\U00010000-\U0010FFFF]")
_SURROGATE = re.compile("[\ud800-\udfff]")
# YAML also breaks lines at U+0085, U+2028 and U+2029; editors break only at these.
_EDITOR_BREAK = re.compile(r"\r\n|\r|\n")

# The booleans of YAML 1.2 (and of JSON Schema's view of a spec): a flag is true or false. YAML 1.1,
# which PyYAML reads, also makes yes, no, on and off booleans; those are refused, with the field.
_BOOL_TAG = "tag:yaml.org,2002:bool"
_BOOLEANS = frozenset({"true", "True", "TRUE", "false", "False", "FALSE"})

_STANDARD_TAGS = {
    STR_TAG,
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
    """Positions of the values of one spec file, keyed by spec path tuples.

    They are found by reading ``text`` again when first asked for: a spec that loads without a
    problem to point at never holds them (7.6 MiB of tuples for a 10^7-transition grid spec)."""

    file: Path | None
    text: str | None = None
    """The spec's text, as parsed (None: a spec built from data, with no positions)."""

    @cached_property
    def _positions(self) -> tuple[Marks, frozenset[tuple[str | int, ...]]]:
        if self.text is None:
            return {}, frozenset()
        positions = TextPositions(self.text)
        with paused_gc():
            found = event_marks(self.text, positions.editor_at)
        if found is None:  # aliases: the builder expands them, recording each copy's positions
            builder = _Builder(self.file, record=True)
            root = _compose(self.text, positions)
            if root is not None:
                with paused_gc():
                    builder.build(root, ())
            found = builder.marks, builder.quoted
        return found[0], frozenset(found[1])

    @property
    def marks(self) -> Marks:
        """Spec path -> (line, column) of every value the text holds."""
        return self._positions[0]

    @property
    def quoted(self) -> frozenset[tuple[str | int, ...]]:
        """The paths of quoted scalars (an expression's first character is one column further on)."""
        return self._positions[1]

    def locate(self, loc: tuple[str | int, ...]) -> Location:
        """The location of ``loc``, or of its nearest ancestor that has a known position."""
        marks = self.marks
        probe = tuple(loc)
        while probe and probe not in marks:
            probe = probe[:-1]
        line, column = marks.get(probe, (None, None))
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

    @property
    def editor_at(self) -> Callable[[int], tuple[int, int]] | None:
        """``at`` where YAML and editors count lines differently, else None (YAML's own marks)."""
        return None if self.same_as_yaml else self.at

    def of_mark(self, mark: yaml.Mark) -> tuple[int, int]:
        return start_of(mark, self.editor_at)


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
    """Turns a composed node graph into Python data, counting nodes and, when ``record`` is set,
    recording each value's position and which scalars were quoted."""

    def __init__(self, file: Path | None, record: bool = False):
        self.file = file
        self.record = record
        self.marks: Marks = {}
        self.quoted: set[tuple[str | int, ...]] = set()
        self.nodes = 0
        self.constructor = yaml.SafeLoader("")

    def fail(self, node: Node, message: str, loc: SpecPath, hint: str | None = None) -> SpecError:
        return SpecError(message, Location(self.file, node[LINE], node[COLUMN], format_path(loc) or None), hint)

    def build(self, node: Node, loc: tuple[str | int, ...], key: bool = False) -> Any:
        self.nodes += 1
        if self.nodes > limits.MAX_SPEC_NODES:
            raise self.fail(node, f"spec expands to more than {limits.MAX_SPEC_NODES:,} YAML nodes", loc,
                            "anchors and aliases are expanded; is this an alias bomb?")
        if len(loc) > limits.MAX_NESTING:  # aliases can nest what the text does not
            raise self.fail(node, f"values nested more than {limits.MAX_NESTING} deep", loc)
        if self.record and not key:  # a key stands at its mapping's path, which has its mark
            self.marks[loc] = (node[LINE], node[COLUMN])
        kind, tag, value = node[KIND], node[TAG], node[VALUE]
        if tag not in _STANDARD_TAGS:
            raise self.fail(node, f"YAML tag {tag!r} is not allowed", loc, "specs are data: only plain YAML values are read")
        if tag == _BOOL_TAG and kind == SCALAR and value not in _BOOLEANS:
            raise self.fail(node, f"{value} is a boolean only in YAML 1.1: write true or false (a flag) "
                                  f"or '{value}' (the word)", loc)
        if kind == MAPPING:
            result: dict[Any, Any] = {}
            for key_node, value_node in value:
                if key_node[TAG] == "tag:yaml.org,2002:merge":
                    raise self.fail(key_node, "YAML merge keys ('<<') are not supported", loc)
                name = self.build(key_node, loc, key=True)
                if isinstance(name, (dict, list)):
                    raise self.fail(key_node, "a mapping key must be a plain value", loc)
                name = str(name) if not isinstance(name, str) else name
                if name in result:
                    raise self.fail(key_node, f"duplicate key {name!r}", loc + (name,))
                result[name] = self.build(value_node, loc + (name,))
            return result
        if kind == SEQUENCE:
            return [self.build(item, loc + (index,)) for index, item in enumerate(value)]
        style = node[STYLE]
        if style == "'" or style == '"':
            if self.record and not key:
                self.quoted.add(loc)
            # check_printable refused lone surrogates in the text: only a "\ud800" escape makes one
            if style == '"' and _SURROGATE.search(value):
                raise self.fail(node, "a lone UTF-16 surrogate is not a character", loc, "write the character itself")
        if tag == "tag:yaml.org,2002:int" and len(value.lstrip("+-").replace("_", "")) > limits.MAX_INTEGER_DIGITS:
            raise self.fail(node, f"integer of more than {limits.MAX_INTEGER_DIGITS} digits", loc)
        try:
            return scalar_value(self.constructor, tag, value)
        except (ValueError, yaml.constructor.ConstructorError) as error:  # a value it cannot convert (a bad timestamp)
            problem = getattr(error, "problem", None) or str(error)
            raise self.fail(node, f"cannot read value: {' '.join(problem.split())}", loc) from None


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


def read_yaml(path: Path | str, what: str = "spec file") -> tuple[Any, SourceMap]:
    """Read a spec file (or another YAML input: ``what`` names it) safely; return its data and
    where each value stands.

    Raises
    ------
    SpecError
        For a missing file, a folder, an oversize or undecodable file, a YAML syntax error, a
        non-standard tag or an alias bomb; the message names the file and, where known, the line.
    """
    return parse_yaml(read_input(path, what), Path(path))


def _compose(text: str, positions: TextPositions) -> Node | None:
    """The node graph of ``text`` by libyaml, or by pure Python where libyaml finds an error, so
    that the error and its message are the same on every machine."""
    try:
        with paused_gc():
            return compose(text, positions.editor_at)
    except yaml.YAMLError:
        return compose(text, positions.editor_at, yaml.SafeLoader)


def parse_yaml(text: str, file: Path | None = None) -> tuple[Any, SourceMap]:
    """Parse spec text (see ``read_yaml``); ``file`` only names it in messages."""
    check_printable(text, file, "spec")
    positions = TextPositions(text)
    try:
        root = _compose(text, positions)
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        line, column = positions.of_mark(mark) if mark else (None, None)
        problem = error.problem or error.context or "invalid YAML"
        raise SpecError(f"YAML syntax error: {problem}", Location(file, line, column)) from None
    except yaml.YAMLError as error:
        raise SpecError(f"YAML error: {' '.join(str(error).split())}", Location(file)) from None
    if root is None:
        raise SpecError("spec file is empty", Location(file))
    with paused_gc():
        data = _Builder(file).build(root, ())
    return data, SourceMap(file, text)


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
