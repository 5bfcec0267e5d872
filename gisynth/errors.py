"""Error types: every failure a user can cause is a ``GisynthError`` that knows where it happened.

The CLI prints ``error.diagnostic()`` on one line, ``file:line:col: error: path: message``, the
compiler convention editors and CI parse (``diagnostic`` is also the format of ``gisynth check``),
and exits with ``error.exit_code``; anything that is not a ``GisynthError`` is a bug and keeps its
traceback.
"""

from __future__ import annotations

import contextlib
import difflib
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, replace
from pathlib import Path


@dataclass(frozen=True)
class Location:
    """Where in a spec something is: file, 1-based line and column, and the dotted spec path."""

    file: Path | None = None
    line: int | None = None
    column: int | None = None
    path: str | None = None

    def __str__(self) -> str:
        parts: list[str] = []
        if self.file is not None:
            where = str(self.file)
            if self.line is not None:
                where += f":{self.line}"
                if self.column is not None:
                    where += f":{self.column}"
            parts.append(where)
        elif self.line is not None:
            parts.append(f"line {self.line}" + (f":{self.column}" if self.column is not None else ""))
        if self.path:
            parts.append(self.path)
        return ": ".join(parts)

    @property
    def where(self) -> str | None:
        """``file:line:col`` (line and column left out when unknown), or None without a file."""
        if self.file is None:
            return None
        where = str(self.file)
        if self.line is not None:
            where += f":{self.line}"
            if self.column is not None:
                where += f":{self.column}"
        return where


PROGRAM = "gisynth"


def diagnostic(level: str, message: str, location: Location, hint: str | None = None) -> str:
    """One line ``file:line:col: level: path: message (hint)``; ``gisynth:`` stands for an unknown file.

    >>> diagnostic("error", "unknown state 'q9'", Location(Path("a.yaml"), 3, 5, "agent.initial"))
    "a.yaml:3:5: error: agent.initial: unknown state 'q9'"
    >>> diagnostic("error", "give --moves", Location())
    'gisynth: error: give --moves'
    """
    body = f"{location.path}: {message}" if location.path else message
    if hint:
        body += f" ({hint})"
    return f"{location.where or PROGRAM}: {level}: {body}"


def install_hint(extra: str) -> str:
    """How to add an extra: from gisynth's checkout, for gisynth is not on PyPI (``pip install
    'gisynth[...]'`` would ask the index for a project it does not have).

    >>> install_hint("sweep")
    "in gisynth's checkout: pip install '.[sweep]'"
    """
    return f"in gisynth's checkout: pip install '.[{extra}]'"


class GisynthError(ValueError):
    """Base of all user-facing errors; ``exit_code`` 2 means bad input."""

    exit_code = 2

    def __init__(self, message: str, location: Location | None = None, hint: str | None = None):
        self.message = one_line(message)
        self.location = location or Location()
        self.hint = one_line(hint) if hint is not None else None
        super().__init__(str(self))

    def diagnostic(self) -> str:
        """The one line the CLI prints: ``file:line:col: error: path: message (hint)``."""
        return diagnostic("error", self.message, self.location, self.hint)

    def __str__(self) -> str:
        where = str(self.location)
        text = f"{where}: {self.message}" if where else self.message
        return f"{text} ({self.hint})" if self.hint else text


_LINE_BREAKING = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029\ud800-\udfff]")


def one_line(text: str) -> str:
    r"""``text`` with line breaks and other control characters escaped, so that a message that
    quotes a name with a newline in it stays on one line.

    >>> print(one_line("move a -> new\nline"))
    move a -> new\nline
    """
    return _LINE_BREAKING.sub(lambda m: repr(m.group())[1:-1], text)


class SpecError(GisynthError):
    """A spec (or another input file) cannot be read or is not a valid gisynth spec."""


class CompileError(GisynthError):
    """The spec is valid but its game cannot be built (too large, nondeterministic, ...)."""


class SolveError(GisynthError):
    """A question to the solver that has no answer (unknown initial state, no winning play)."""


class LearnError(GisynthError):
    """A learning session cannot run as asked (bad model file, spec without adversary class)."""


@contextlib.contextmanager
def in_file(file: Path | str | None) -> Iterator[None]:
    """Name ``file`` in any ``GisynthError`` raised inside that names no file yet, so that an
    error found while compiling a spec ("Q0 is empty") still says which spec."""
    try:
        yield
    except GisynthError as error:
        if error.location.file is None and file is not None:
            error.location = replace(error.location, file=Path(file))
            error.args = (str(error),)
        raise


def did_you_mean(word: str, choices: Iterable[str], limit: int = 8) -> str | None:
    """Return a hint naming the closest choices, or the first few known ones; None when there are
    none (an empty "known:" list helps no one).

    >>> did_you_mean("q9", ["q1", "q2", "x"])
    "did you mean 'q2', 'q1'?"
    >>> did_you_mean("q9", []) is None
    True
    """
    choices = [str(c) for c in choices]
    if not choices:
        return None
    close = difflib.get_close_matches(str(word), choices, n=3, cutoff=0.5)
    if close:
        return "did you mean " + ", ".join(repr(c) for c in close) + "?"
    shown = ", ".join(choices[:limit]) + (", ..." if len(choices) > limit else "")
    return f"known: {shown}"
