"""Load a spec file: safe YAML -> validated, frozen ``Spec`` with positions, references checked.

Every problem becomes one ``SpecError`` naming file:line:column, the spec path and a hint.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from gisynth.errors import SpecError, did_you_mean
from gisynth.spec import models
from gisynth.spec.references import check_references
from gisynth.spec.source import SourceMap, parse_yaml, read_yaml


def _field_names() -> list[str]:
    names: set[str] = set()
    for value in vars(models).values():
        if isinstance(value, type) and issubclass(value, BaseModel):
            for name, info in value.model_fields.items():
                names.add(info.alias or name)
    return sorted(names)


def _data_path(data: Any, loc: tuple) -> tuple:
    """Keep the parts of a pydantic ``loc`` that index the user's data (drop union branch tags)."""
    path: list = []
    node = data
    for part in loc:
        if isinstance(node, dict) and part in node:
            node = node[part]
            path.append(part)
        elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
            node = node[part]
            path.append(part)
        elif isinstance(node, dict) and isinstance(part, str) and not part.startswith(("tuple[", "dict[", "literal[", "function-")) and part.isidentifier():
            path.append(part)  # a missing or unknown field: name it
            node = None
    return tuple(path)


def _describe(error: dict, path: tuple) -> tuple[str, str | None]:
    kind = error["type"]
    last = path[-1] if path else None
    if kind == "missing":
        return f"missing required field '{last}'", None
    if kind == "extra_forbidden":
        return f"unknown field '{last}'", did_you_mean(str(last), _field_names())
    message = error["msg"]
    if message.startswith("Value error, "):
        message = message[len("Value error, "):]
    message = message.replace("a valid tuple", "a list").replace("a valid dictionary", "a mapping")
    return message[0].lower() + message[1:], None


def spec_from_data(data: Any, source: SourceMap) -> models.Spec:
    """Validate plain data as a ``Spec`` and check its references."""
    if not isinstance(data, dict):
        raise SpecError("a spec is a mapping with agent, environment and task sections", source.locate(()))
    try:
        spec = models.Spec.model_validate(data)
    except ValidationError as exc:
        errors = exc.errors()
        # Report the most specific error: the one whose path reaches deepest into the data.
        best = max(errors, key=lambda e: len(_data_path(data, e["loc"])))
        path = _data_path(data, best["loc"])
        message, hint = _describe(best, path)
        more = len(errors) - 1
        if more and best["type"] not in ("missing", "extra_forbidden"):
            message += f" (and {more} more problem{'s' if more > 1 else ''})"
        raise SpecError(message, source.locate(path), hint) from None
    spec._source = source
    check_references(spec)
    if spec.world is not None:  # every command refuses a world that simulate would refuse
        from gisynth.hybrid.world import compile_world  # late: geometry is not needed otherwise

        compile_world(spec.world, source.locate_path, source.file)
    return spec


def load_spec(path: Path | str) -> models.Spec:
    """Read, validate and check the spec at ``path``.

    Raises
    ------
    SpecError
        With file, line, column and spec path for any problem.
    """
    data, source = read_yaml(path)
    return spec_from_data(data, source)


def loads_spec(text: str, name: str = "<string>") -> models.Spec:
    """Like ``load_spec`` for spec text held in memory (notebooks, tests)."""
    data, source = parse_yaml(text, Path(name))
    return spec_from_data(data, source)
