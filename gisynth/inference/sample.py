"""Word files: one word per line, read into frozen samples with their line numbers.

Stage: inference (input edge). Consumes a UTF-8 text file; produces a ``Sample``. Format:

* a line holds one word, its symbols separated by whitespace (``a a b``); with ``chars=True``
  every non-whitespace character is a symbol (``aab``);
* a line holding only ``λ`` is the empty word;
* blank lines are skipped, and so are lines whose first non-blank character is ``#`` (comments).
  Blank lines are not the empty word because a stray trailing blank line would then silently add
  ``⋊⋉`` to an SL grammar, i.e. put λ into the learned language;
* ``λ`` inside a longer word and the boundary symbols ``⋊``/``⋉`` are errors;
* in a test file (``labels=True``) a line may end with a tab and a label saying whether the word
  is in the language: ``1``, ``true`` (any case) or ``0``, ``false``; any other label is an error.

Every error is a ``SampleError`` naming the file, line and column.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from gisynth.automata.slk import BOUNDARIES
from gisynth.errors import Location, SpecError
from gisynth.spec.input_files import read_input
from gisynth.spec.source import editor_lines

EMPTY_WORD = "λ"
COMMENT = "#"
LABELS = {"1": True, "true": True, "0": False, "false": False}

Word = tuple[str, ...]


class SampleError(SpecError):
    """A word file cannot be read, or one of its lines is not a word."""


@dataclass(frozen=True)
class SampleLine:
    """One word of a file: its 1-based line number, the stripped line text (without a label),
    the word, and its label (``None`` when the line has none)."""

    line: int
    text: str
    word: Word
    label: bool | None = None


@dataclass(frozen=True)
class Sample:
    """The words of one file, in file order."""

    path: Path
    lines: tuple[SampleLine, ...]

    @property
    def words(self) -> tuple[Word, ...]:
        return tuple(line.word for line in self.lines)

    @property
    def symbols(self) -> tuple[str, ...]:
        """The symbols that occur, sorted."""
        return tuple(sorted({s for line in self.lines for s in line.word}))


def parse_word(text: str, chars: bool = False, where: Location | None = None) -> Word | None:
    """The word written on one line, or ``None`` for a blank or comment line.

    >>> parse_word("a  b"), parse_word("ab", chars=True), parse_word("λ"), parse_word("# note")
    (('a', 'b'), ('a', 'b'), (), None)
    """
    stripped = text.strip()
    if not stripped or stripped.startswith(COMMENT):
        return None
    if stripped == EMPTY_WORD:
        return ()
    pattern = r"\S" if chars else r"\S+"
    word = []
    for match in re.finditer(pattern, text):
        symbol = match.group()
        at = Location(where.file, where.line, match.start() + 1) if where else None
        if symbol == EMPTY_WORD:
            raise SampleError(f"{EMPTY_WORD} stands for the empty word, alone on its line", at)
        if symbol in BOUNDARIES:
            raise SampleError(f"the boundary symbol {symbol!r} cannot occur in a word", at)
        if not symbol.isprintable():
            bad = next(ch for ch in symbol if not ch.isprintable())
            at = Location(where.file, where.line, match.start() + symbol.index(bad) + 1) if where else None
            raise SampleError(f"control character {bad!r} in a word", at)
        word.append(symbol)
    return tuple(word)


def read_sample(path: Path | str, chars: bool = False, labels: bool = False) -> Sample:
    """Read a word file (module docstring); ``labels`` reads a tab and a label at a line's end.
    Raises ``SampleError`` naming file, line and column.

    Each distinct symbol is checked once (``parse_word`` runs only on a line with a symbol not
    seen before), so a file of many lines over a small alphabet is read at the speed of
    ``str.split``.
    """
    path = Path(path)
    text = read_input(path, "file of words", SampleError)
    lines = []
    checked: set[str] = set()
    for number, raw in enumerate(editor_lines(text), start=1):
        label = None
        if labels and "\t" in raw.rstrip():
            tab = raw.rindex("\t")
            label = _label(raw[tab + 1:], Location(path, number, tab + 2))
            raw = raw[:tab]
        stripped = raw.strip()
        if not stripped or stripped.startswith(COMMENT):
            if label is not None:
                raise SampleError("a label needs a word before it (λ for the empty word)", Location(path, number))
            continue
        if stripped == EMPTY_WORD:
            word: Word = ()
        else:
            word = tuple(stripped.split() if not chars else (c for c in stripped if not c.isspace()))
            if not checked.issuperset(word):
                parsed = parse_word(raw, chars, Location(path, number))
                assert parsed is not None  # the line is neither blank nor a comment
                word = parsed
                checked.update(word)
        lines.append(SampleLine(number, stripped, word, label))
    return Sample(path, tuple(lines))


def _label(text: str, where: Location) -> bool:
    """The label after a line's last tab."""
    value = LABELS.get(text.strip().lower())
    if value is None:
        known = ", ".join(LABELS)
        raise SampleError(f"label {text.strip()!r} is not one of {known}", where)
    return value


def parse_tier(text: str, chars: bool = False) -> tuple[str, ...]:
    """Tier symbols from the command line: separated by commas or whitespace (each character
    with ``chars=True``), sorted and without repeats.

    >>> parse_tier("s, S"), parse_tier("sS", chars=True)
    (('S', 's'), ('S', 's'))
    """
    pattern = r"[^\s,]" if chars else r"[^\s,]+"
    symbols = tuple(sorted(set(re.findall(pattern, text))))
    if not symbols:
        raise SampleError(f"--tier {text!r} names no symbol")
    bad = [s for s in symbols if s in BOUNDARIES or s == EMPTY_WORD]
    if bad:
        raise SampleError(f"--tier cannot contain {bad[0]!r}")
    return symbols
