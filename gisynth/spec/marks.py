"""Where each value of a spec stands, read off the YAML event stream with no node graph.

A spec that loads without a problem never needs a position, so the reader keeps none
(``source.SourceMap`` keeps the text); the first location asked for walks the events once more,
which costs half of composing and building again. The text was read without error before, so
nothing is checked here; a text with aliases is left to the builder (None), which expands them.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import yaml

from gisynth.spec.compose import FAST_LOADER, scalar_tags, scalar_value, start_of

SpecPath = tuple[str | int, ...]
Marks = dict[SpecPath, tuple[int, int]]


def event_marks(text: str, editor_at: Callable[[int], tuple[int, int]] | None = None
                ) -> tuple[Marks, set[SpecPath]] | None:
    """(spec path -> (line, column) of every value, the paths of quoted scalar values), as the
    builder records them; None when the text has an alias. ``editor_at`` as for ``compose``."""
    tag_of = scalar_tags()
    constructor = yaml.SafeLoader("")
    marks: Marks = {}
    quoted: set[SpecPath] = set()
    # Open collections: [path, next index] for a sequence, [path, None or the pending key] for a
    # mapping (a mapping's entry is a key when nothing is pending).
    stack: list[list[Any]] = []
    is_mapping: list[bool] = []
    scalar_event = yaml.ScalarEvent
    for event in yaml.parse(text, Loader=FAST_LOADER):
        kind = type(event)
        if kind is yaml.AliasEvent:
            return None
        if isinstance(event, yaml.CollectionEndEvent):
            stack.pop()
            is_mapping.pop()
            continue
        if not isinstance(event, (scalar_event, yaml.CollectionStartEvent)):
            continue
        if not stack:
            path: SpecPath = ()
        elif is_mapping[-1]:
            top = stack[-1]
            if top[1] is None:  # a key: its text, as the builder turns it into a string
                assert isinstance(event, scalar_event)  # the builder read the text: keys are scalars
                top[1] = str(scalar_value(constructor, tag_of(event), event.value))
                continue
            path = top[0] + (top[1],)
            top[1] = None
        else:
            top = stack[-1]
            path = top[0] + (top[1],)
            top[1] += 1
        marks[path] = start_of(event.start_mark, editor_at)
        if isinstance(event, scalar_event):
            if event.style == "'" or event.style == '"':
                quoted.add(path)
        else:
            mapping = kind is yaml.MappingStartEvent
            stack.append([path, None if mapping else 0])
            is_mapping.append(mapping)
    return marks, quoted
