"""Spec data -> YAML text or a validated ``Spec`` (the two ways a generated family is used).

Generators build plain mappings; ``flow`` marks the small ones (a transition, a list of names)
that read best on one line, so a generated spec looks like a hand-written one.
"""

from __future__ import annotations

from typing import Any

import yaml

from gisynth.spec.load import spec_from_data
from gisynth.spec.models import Spec
from gisynth.spec.source import SourceMap


class Flow(dict[str, object]):
    """A mapping written on one line: ``{from: r0c0, action: E, to: r0c1}``."""


class FlowList(list[str]):
    """A list written on one line: ``[r0c0, r0c1]``."""


class Block(str):
    """A multi-line string written as a YAML literal block (``|``): an ASCII map."""


class _Dumper(yaml.SafeDumper):
    pass


_Dumper.add_representer(Flow, lambda d, v: d.represent_mapping("tag:yaml.org,2002:map", v.items(), flow_style=True))
_Dumper.add_representer(Block, lambda d, v: d.represent_scalar("tag:yaml.org,2002:str", str(v), style="|"))
_Dumper.add_representer(FlowList, lambda d, v: d.represent_sequence("tag:yaml.org,2002:seq", v, flow_style=True))


def to_yaml(data: dict[str, Any]) -> str:
    """Spec data as YAML text, keys in the generator's order.

    >>> print(to_yaml({"task": {"reach": FlowList(["r0c1"])}}), end="")
    task:
      reach: [r0c1]
    """
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, width=120, allow_unicode=True)


def to_spec(data: dict[str, Any]) -> Spec:
    """Validate spec data (shape and references) without going through YAML text."""
    return spec_from_data(data, SourceMap(None))
