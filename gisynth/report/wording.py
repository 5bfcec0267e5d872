"""Numbers in sentences: counts with the right noun form, a verb agreeing with a count, plays.

Stage: used by every renderer (console, check findings), so "1 turn" and "2 turns" agree
everywhere.
"""

from __future__ import annotations


def counted(n: int, noun: str, plural: str | None = None) -> str:
    """``n`` and the noun in the form ``n`` takes.

    >>> counted(1, "turn"), counted(7, "turn"), counted(2, "state", "states")
    ('1 turn', '7 turns', '2 states')
    """
    return f"{n:,} {noun if n == 1 else plural or noun + 's'}"


def is_are(k: int) -> str:
    """The verb agreeing with a count: ``is`` for 1, ``are`` otherwise."""
    return "is" if k == 1 else "are"


def count_text(value: float | None) -> str:
    """A count, or a median of counts, as a console report prints it: thousands separated;
    None (a count never reached, such as an identification turn) is ``never``.

    >>> count_text(1234567), count_text(6.5), count_text(12.0), count_text(None)
    ('1,234,567', '6.5', '12', 'never')
    """
    return "never" if value is None else f"{number(value):,}"


def number(value: float) -> int | float:
    """A count that went through a median: an int when whole (``47`` rather than ``47.0``).

    >>> number(47.0), number(6.5), number(3)
    (47, 6.5, 3)
    """
    return int(value) if float(value).is_integer() else value


# Past this many turns a play is printed one step a line (numbered by turn), not as one long line.
LONG_PLAY = 10


def play_text(first: str, steps: list[str], start: int = 0, indent: str = "  ") -> str:
    """A play from the state ``first`` through ``steps`` (each a move and the state it enters),
    after a space on one line; one step a line, each numbered by its turn from ``start``, when
    there are more than ``LONG_PLAY``.

    >>> play_text("a", ["-x-> b"])
    ' a -x-> b'
    >>> play_text("a", [f"-x-> b{i}" for i in range(11)], indent="").splitlines()[:3]
    ['', ' 0  a', ' 1  -x-> b0']
    """
    if len(steps) <= LONG_PLAY:
        return " " + " ".join([first, *steps])
    width = len(f"{start + len(steps):,}")
    return "".join(f"\n{indent}{k:>{width},}  {step}" for k, step in enumerate([first, *steps], start=start))
