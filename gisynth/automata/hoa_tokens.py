"""The HOA format's tokens: 1-based positions, nested comments in one pass, bounded integers.

Stage: HOA text -> ``Token`` stream, consumed by ``automata.hoa_parser``. Every problem is a
``SpecError`` naming the file, line and column.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from gisynth.errors import Location, SpecError


@dataclass(frozen=True)
class Token:
    kind: str      # HEADER, STRING, INT, BOOL, IDENT, ANAME, PUNCT, BODY, END, ABORT, EOF
    value: str
    line: int
    column: int


_TOKEN = re.compile(r"""
    (?P<ws>[ \t\r\n]+)
  | (?P<comment>/\*)
  | (?P<string>"(?:\\.|[^\\"])*")
  | (?P<marker>--BODY--|--END--|--ABORT--)
  | (?P<header>[A-Za-z_][0-9A-Za-z_-]*:)
  | (?P<int>0|[1-9][0-9]*)
  | (?P<word>[A-Za-z_][0-9A-Za-z_-]*)
  | (?P<aname>@[0-9A-Za-z_-]+)
  | (?P<punct>[\[\]{}()!&|])
""", re.VERBOSE)

_COMMENT_DELIMITER = re.compile(r"/\*|\*/")

_ESCAPES = {"n": "\n", "t": "\t", "r": "\r", "\\": "\\", '"': '"'}


def _unescape(body: str) -> str:
    return re.sub(r"\\(.)", lambda m: _ESCAPES.get(m.group(1), m.group(1)), body)


def tokenize(text: str, file: Path | None = None) -> list[Token]:
    """Split HOA text into tokens with 1-based positions; comments nest, as the format says.

    >>> [t.value for t in tokenize('HOA: v1 /* a /* nested */ comment */ States: 2')]
    ['HOA', 'v1', 'States', '2', '']
    """
    return list(iter_tokens(text, file))


def iter_tokens(text: str, file: Path | None = None) -> Iterator[Token]:
    """The tokens of ``tokenize`` one at a time, so that the parser holds one token, not the file's."""
    pos, line, line_start = 0, 1, 0
    kinds = {"string": "STRING", "header": "HEADER", "int": "INT", "aname": "ANAME", "punct": "PUNCT"}
    while pos < len(text):
        column = pos - line_start + 1
        match = _TOKEN.match(text, pos)
        if match is None:
            raise SpecError(f"HOA: unexpected character {text[pos]!r}", Location(file, line, column))
        kind, value, end = match.lastgroup, match.group(), match.end()
        if kind == "comment":
            depth = 0
            for delimiter in _COMMENT_DELIMITER.finditer(text, pos):  # one pass, however deep
                depth += 1 if delimiter.group() == "/*" else -1
                if depth == 0:
                    end = delimiter.end()
                    break
            else:
                raise SpecError("HOA: unterminated comment", Location(file, line, column))
        elif kind == "int" and (len(value) > 10 or int(value) >= 2**31):
            shown = value if len(value) <= 12 else f"of {len(value):,} digits"
            raise SpecError(f"HOA: integer {shown} is not below 2^31", Location(file, line, column))
        elif kind == "word":
            yield Token("BOOL" if value in ("t", "f") else "IDENT", value, line, column)
        elif kind == "marker":
            yield Token(value.strip("-"), value, line, column)
        elif kind == "string":
            yield Token("STRING", _unescape(value[1:-1]), line, column)
        elif kind == "header":
            yield Token("HEADER", value[:-1], line, column)
        if kind in kinds and kind not in ("string", "header"):
            yield Token(kinds[kind], value, line, column)
        newlines = text.count("\n", pos, end)
        if newlines:
            line += newlines
            line_start = text.rfind("\n", pos, end) + 1
        pos = end
    yield Token("EOF", "", line, pos - line_start + 1)
