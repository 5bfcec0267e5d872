"""The scalar types of specs: numbers and flags as YAML and JSON Schema both read them.

pydantic's lax mode would read the string ``"2"`` as the integer 2 and ``"yes"`` as True, which
the spec's JSON Schema (``gisynth schema``) rejects; these types refuse strings (and booleans
where a number is meant), so the loader accepts exactly what the schema does. A number with no
fraction (``2.0``) is still an integer where one is meant, as JSON Schema counts integers.
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import AllowInfNan, BeforeValidator, Field, Strict
from pydantic_core import PydanticKnownError


def _number(value: Any) -> Any:
    """Let only numbers through (not strings, not booleans); the type then checks the rest.

    >>> _number(2), _number(0.5)
    (2, 0.5)
    """
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise PydanticKnownError("float_type")  # pydantic's own "Input should be a valid number"
    return value


NUMBERS_ONLY = BeforeValidator(_number)
"""Put it last in ``Annotated[...]``, after any constraint: it then runs before the constraints
and the JSON Schema keeps them (``minimum``, ``exclusiveMinimum``)."""
Flag = Annotated[bool, Strict()]
"""true or false (not 'yes', 1 or "true")."""
FiniteNumber = Annotated[float, AllowInfNan(False), NUMBERS_ONLY]
"""A finite number (integers allowed)."""
PositiveNumber = Annotated[float, Field(gt=0, allow_inf_nan=False), NUMBERS_ONLY]
"""A finite number above 0."""
