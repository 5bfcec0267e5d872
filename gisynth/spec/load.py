"""Load a spec file: safe YAML -> validated, frozen ``Spec`` with positions, references checked.

Every problem becomes one ``SpecError`` naming file:line:column, the spec path and a hint.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, get_args

from pydantic import BaseModel, ValidationError
from pydantic_core import ErrorDetails

from gisynth.errors import Location, SpecError, did_you_mean
from gisynth.spec import models
from gisynth.spec.grid_map import MapError
from gisynth.spec.marks import SpecPath
from gisynth.spec.references import check_references
from gisynth.spec.source import SourceMap, format_path, parse_yaml, paused_gc, read_yaml


def _models_in(annotation: Any) -> list[type[BaseModel]]:
    """The pydantic models a field's annotation can hold (through unions, tuples, lists, dicts)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    found: list[type[BaseModel]] = []
    for argument in get_args(annotation):
        found.extend(m for m in _models_in(argument) if m not in found)
    return found


def _fields_at(path: SpecPath) -> list[str]:
    """The field names valid in the mapping at ``path`` (the parent of an unknown field)."""
    candidates: list[type[BaseModel]] = [models.Spec]
    for part in path:
        if isinstance(part, int):
            continue  # an index into a list: the element's models are already the candidates
        inner: list[type[BaseModel]] = []
        for model in candidates:
            for name, info in model.model_fields.items():
                if part in (name, info.alias):
                    inner.extend(m for m in _models_in(info.annotation) if m not in inner)
        candidates = inner
    return sorted({info.alias or name for model in candidates for name, info in model.model_fields.items()})


_UNION_TAGS = ("str", "int", "bool", "float")  # pydantic's names of scalar union branches, not fields
# pydantic names a model branch of a union by its class (``GridSpec``): the user's data has no such key.
_MODEL_TAGS = frozenset(name for name, value in vars(models).items()
                        if isinstance(value, type) and issubclass(value, BaseModel))


# "a mapping or instance of GridSpec": the class is no word of the user's.
_MODEL_BRANCH = re.compile(r" or instance of \w+")


def _data_path(data: Any, loc: SpecPath) -> SpecPath:
    """Keep the parts of a pydantic ``loc`` that index the user's data (drop union branch tags)."""
    path: list[str | int] = []
    node = data
    for part in loc:
        if isinstance(node, dict) and part in _MODEL_TAGS and part not in node:
            continue
        if isinstance(node, dict) and part in node:
            node = node[part]
            path.append(part)
        elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
            node = node[part]
            path.append(part)
        elif isinstance(node, dict) and isinstance(part, str) and not part.startswith(("tuple[", "dict[", "literal[", "function-")) and part.isidentifier() \
                and part not in _UNION_TAGS:
            path.append(part)  # a missing or unknown field: name it
            node = None
    return tuple(path)


def _describe(error: ErrorDetails, path: SpecPath) -> tuple[str, str | None]:
    kind = error["type"]
    last = path[-1] if path else None
    if kind == "missing":
        return f"missing required field '{last}'", None
    if kind == "extra_forbidden":
        return f"unknown field '{last}'", did_you_mean(str(last), _fields_at(path[:-1]))
    message = error["msg"]
    if message.startswith("Value error, "):
        message = message[len("Value error, "):]
    message = message.replace("a valid tuple", "a list").replace("a valid dictionary", "a mapping")
    message = _MODEL_BRANCH.sub("", message).replace("a valid boolean", "true or false")
    return message[0].lower() + message[1:], None


MAX_LISTED = 3


def _listed(errors: list[ErrorDetails], data: Any) -> str:
    """The other problems of one validation, the first ``MAX_LISTED`` by spec path, with a count."""
    shown = []
    for error in errors[:MAX_LISTED]:
        path = _data_path(data, error["loc"])
        message, _ = _describe(error, path)
        shown.append(f"{format_path(path)}: {message}" if path else message)
    rest = len(errors) - len(shown)
    text = f"{len(errors)} more: " + "; ".join(shown)
    return text + (f"; {rest} more not shown" if rest > 0 else "")


# What may stand before a block scalar's indicator: an anchor (``grid: &map |``) or a tag.
_PROPERTIES = re.compile(r"^(?:[&!]\S*\s+)*")


def _map_cell(error: ErrorDetails, path: SpecPath, data: Any, source: SourceMap) -> Location | None:
    """Where a map's bad cell is in the file: its row's line when the map is a block scalar
    (``grid: |``) whose rows are the file's lines, else the map's own scalar (a quoted map's rows
    are escapes, not lines); None when the map has no mark."""
    cause = (error.get("ctx") or {}).get("error")
    if not isinstance(cause, MapError) or source.text is None:
        return None
    player = data
    for part in path:
        player = player[part] if isinstance(player, dict) and part in player else None
    grid = player.get("grid") if isinstance(player, dict) else None
    at = path + ("grid",) if isinstance(grid, str) else path + ("grid", "map")
    line, column = source.marks.get(at, (None, None))
    if line is None or column is None:
        return None
    lines = source.text.splitlines()
    if not _PROPERTIES.sub("", lines[line - 1][column - 1:]).startswith(("|", ">")):
        return Location(source.file, line, column, format_path(path + ("grid",)))
    rows = [n for n in range(line, len(lines)) if lines[n].strip()]
    if cause.row >= len(rows):
        return None
    row = lines[rows[cause.row]]
    return Location(source.file, rows[cause.row] + 1, len(row) - len(row.lstrip()) + cause.column + 1,
                    format_path(path + ("grid",)))


def spec_from_data(data: Any, source: SourceMap) -> models.Spec:
    """Validate plain data as a ``Spec`` and check its references."""
    if not isinstance(data, dict):
        raise SpecError("a spec is a mapping with agent, environment and task sections", source.locate(()))
    try:
        with paused_gc():  # thousands of frozen models, none of them garbage (source.paused_gc)
            spec = models.Spec.model_validate(data)
    except ValidationError as exc:
        errors = exc.errors()
        # Report the most specific error: the one whose path reaches deepest into the data.
        best = max(errors, key=lambda e: len(_data_path(data, e["loc"])))
        path = _data_path(data, best["loc"])
        message, hint = _describe(best, path)
        # A union's scalar branch ("agent.grid: should be a valid string") says nothing once the
        # data went deeper into its mapping branch.
        others = [e for e in errors if e is not best and not (
            e["loc"][-1:] and e["loc"][-1] in _UNION_TAGS and len(_data_path(data, e["loc"])) < len(path))]
        if others and best["type"] not in ("missing", "extra_forbidden"):
            message += f" (and {_listed(others, data)})"
        raise SpecError(message, _map_cell(best, path, data, source) or source.locate(path), hint) from None
    spec._source = source
    with paused_gc():
        check_references(spec)
    if spec.world is not None:  # every command refuses a world that simulate would refuse
        from gisynth.spec.world import compile_world  # late: geometry is not needed otherwise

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
