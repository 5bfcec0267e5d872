"""The one rule for names in specs: strings, with YAML integers read as their digits."""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import BeforeValidator


def as_name(value: Any) -> str:
    """Accept a string or an integer (room ``1`` is ``"1"``, and so is ``1.0``: JSON Schema counts
    it an integer); refuse booleans, empty names and names that begin or end with a space (two
    names differing only by such spaces would otherwise be one).

    >>> as_name(1), as_name(2.0), as_name("a b")
    ('1', '2', 'a b')
    """
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    if isinstance(value, bool):
        raise ValueError("a name must be a string or an integer (quote 'true' or 'false' to use the word)")
    if not isinstance(value, (str, int)):
        raise ValueError(f"a name must be a string or an integer, not a {_kind(value)}")
    text = str(value)
    if not text.strip():
        raise ValueError("a name must not be empty")
    if text != text.strip():
        raise ValueError(f"the name {text!r} begins or ends with a space; write it without")
    return text


def _kind(value: Any) -> str:
    """What a YAML value is, in YAML's words."""
    if isinstance(value, (list, tuple)):
        return "list"
    if isinstance(value, dict):
        return "mapping"
    return "number" if isinstance(value, float) else ("null" if value is None else type(value).__name__)


Name = Annotated[str, BeforeValidator(as_name)]
