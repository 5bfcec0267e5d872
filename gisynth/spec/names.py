"""The one rule for names in specs: strings, with YAML integers read as their digits."""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import BeforeValidator


def as_name(value: Any) -> str:
    """Accept a string or an integer (room ``1`` is ``"1"``); refuse booleans and empty names.

    >>> as_name(1), as_name(" ad ")
    ('1', 'ad')
    """
    if isinstance(value, bool) or not isinstance(value, (str, int)):
        raise ValueError("a name must be a string or an integer (quote words such as 'yes' or 'on')")
    text = str(value).strip()
    if not text:
        raise ValueError("a name must not be empty")
    return text


Name = Annotated[str, BeforeValidator(as_name)]
