"""Numbers in sentences: counts with the right noun form, a verb agreeing with a count.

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
