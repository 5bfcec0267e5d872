"""The ``world:`` section read: plain data or a YAML file -> ``WorldSpec`` -> the checked ``World``.

Stage: spec. The reading half of the world (``spec.world`` is the checked model): validation
errors become ``SpecError``s naming the spec path (and the file's line when the loader gives
one); ``default_door_world`` is the case study's apartment shipped with the package.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from importlib import resources
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from gisynth.errors import Location, SpecError
from gisynth.spec.source import format_path, read_yaml
from gisynth.spec.world import PathErrors, World, compile_world
from gisynth.spec.world_spec import WorldSpec

DEFAULT_WORLD_FILE = "door_world.yaml"


def world_spec_from_data(data: Any, source: Path | None = None, prefix: str = "world",
                         locate: Callable[[str], Location] | None = None) -> WorldSpec:
    """Validate plain data (the value of ``world:``) into a ``WorldSpec``; errors are
    ``SpecError``s naming the spec path of the first problem."""
    if isinstance(data, WorldSpec):
        return data
    try:
        return WorldSpec.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        loc = list(first["loc"])
        if loc and loc[-1] == "[key]":      # an invalid mapping key: name it by its value
            loc[-2:] = [str(first["input"])]
        path = format_path((prefix, *loc))
        message = first["msg"].removeprefix("Value error, ")
        raise PathErrors(locate, source)(path, message) from None


def load_world(path: Path | str) -> World:
    """Read a YAML file whose top level has a ``world:`` section (a spec or a fragment of one)
    safely, and compile it; errors name the file, line and spec path."""
    data, source = read_yaml(path, "world file")
    if not isinstance(data, dict) or "world" not in data:
        raise SpecError("no 'world:' section", Location(file=Path(path)))
    return compile_world(world_spec_from_data(data["world"], Path(path), locate=source.locate_path),
                         source.locate_path, Path(path))


@functools.lru_cache(maxsize=1)
def default_door_world() -> World:
    """The triangular apartment of the case study (Sec. VI-A), shipped as
    ``gisynth/data/door_world.yaml``.

    An inner triangle (room 4) sits inside an outer one; the ring between them is cut into the
    quadrilaterals 1 (bottom), 2 (right) and 3 (left) by segments joining corresponding vertices,
    so every pair of rooms shares a wall (K4 is planar). The doors follow the door table:
    a 1-2, b 1-3, c 2-3, d 3-4, e 1-4, f 2-4.

    >>> default_door_world().door("a").rooms
    ('1', '2')
    """
    with resources.as_file(resources.files("gisynth") / "data" / DEFAULT_WORLD_FILE) as path:
        return load_world(path)
