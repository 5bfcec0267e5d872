"""Findings of ``gisynth check``: what is wrong (or worth knowing), how bad, and where.

Stage: produced by ``gisynth.check.checks``, rendered by the CLI as ``file:line:col: level:
message`` lines or GitHub Actions annotations. Levels are ordered: ``error`` fails CI (exit 1),
``warning`` and ``info`` do not (docs/check.md lists which finding has which level).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from gisynth.errors import GisynthError, Location, diagnostic

ERROR, WARNING, INFO = "error", "warning", "info"
LEVELS = (ERROR, WARNING, INFO)  # most severe first
_GITHUB = {ERROR: "error", WARNING: "warning", INFO: "notice"}


@dataclass(frozen=True)
class Finding:
    """One finding: ``level`` (error, warning, info), a one-line message, and where it is."""

    level: str
    message: str
    location: Location
    hint: str | None = None
    rule: str | None = None

    @classmethod
    def from_error(cls, error: GisynthError) -> Finding:
        """A ``GisynthError`` (a load, determinism or compile problem) as an error finding."""
        return cls(ERROR, error.message, error.location, error.hint, rule_of(error))

    @property
    def rule_id(self) -> str:
        """The kind of finding, for SARIF's rules: the error type, or ``gisynth-LEVEL``."""
        return self.rule or f"gisynth-{self.level}"

    def at_least(self, level: str) -> bool:
        """Whether this finding is ``level`` or more severe."""
        return LEVELS.index(self.level) <= LEVELS.index(level)

    @property
    def text(self) -> str:
        """The message with the spec path before it and the hint after it."""
        body = f"{self.location.path}: {self.message}" if self.location.path else self.message
        return f"{body} ({self.hint})" if self.hint else body


def rule_of(error: GisynthError) -> str:
    """``SpecError`` -> ``spec-error``: the kebab-case name of an error's type.

    >>> from gisynth.errors import CompileError
    >>> rule_of(CompileError("too large"))
    'compile-error'
    """
    name = type(error).__name__
    return "".join("-" + c.lower() if c.isupper() and i else c.lower() for i, c in enumerate(name))


def text_line(finding: Finding) -> str:
    """``file:line:col: level: message``; line and column are left out when unknown.

    >>> from pathlib import Path
    >>> text_line(Finding("warning", "unreachable", Location(Path("a.yaml"), 3, 5, "agent.states[2]")))
    'a.yaml:3:5: warning: agent.states[2]: unreachable'
    """
    return diagnostic(finding.level, finding.message, finding.location, finding.hint)


def _escape_data(text: str) -> str:
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _escape_property(text: str) -> str:
    return _escape_data(text).replace(":", "%3A").replace(",", "%2C")


def github_line(finding: Finding) -> str:
    """A GitHub Actions workflow command: ``::error file=F,line=L,col=C::message``.

    ``info`` becomes ``notice``; values are escaped as the runner expects (``%``, newlines, and
    ``:`` and ``,`` inside properties).

    >>> from pathlib import Path
    >>> github_line(Finding("info", "fits", Location(Path("a.yaml"), 3, 5)))
    '::notice file=a.yaml,line=3,col=5::fits'
    """
    location = finding.location
    properties = [f"file={_escape_property(str(location.file))}"] if location.file is not None else []
    if location.line is not None:
        properties.append(f"line={location.line}")
        if location.column is not None:
            properties.append(f"col={location.column}")
    head = f"::{_GITHUB[finding.level]}"
    if properties:
        head += " " + ",".join(properties)
    return f"{head}::{_escape_data(finding.text)}"


def exit_code(findings: Iterable[Finding], unreadable: bool) -> int:
    """2 when a spec could not be read at all, else 1 when any finding is an error, else 0."""
    if unreadable:
        return 2
    return 1 if any(f.level == ERROR for f in findings) else 0
