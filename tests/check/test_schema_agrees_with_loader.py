"""The JSON Schema accepts exactly the specs whose shape the loader accepts (hypothesis).

Random spec-like documents, valid and not: every section and field with values of the right
kind, of a near kind (a number written as a string, a name with a space around it, a list one
item short) or of any kind, fields left out and unknown fields added. The schema (on the JSON
view of the document, as an editor sees it) and the loader's shape validation (pydantic, what
``gisynth.spec.load`` runs before it checks references) must agree on each.
"""

from __future__ import annotations

import json
from typing import Any

import jsonschema
import pytest
from hypothesis import HealthCheck, Phase, find, given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from gisynth.check.schema import spec_schema
from gisynth.spec.models import Spec

SCALARS = st.one_of(st.none(), st.booleans(), st.integers(-2, 20), st.sampled_from([0.5, 2.0, -1.5]),
                    st.sampled_from(["", " ", "a", "1", "yes", "all", "true", "2", "0.5", " a", "b "]))
ANY = st.recursive(SCALARS, lambda inner: st.lists(inner, max_size=3)
                   | st.dictionaries(st.sampled_from(["a", "1", "from", "to"]), inner, max_size=2), max_leaves=6)
NAMES = st.one_of(st.sampled_from(["1", "2", "a", "b", "x y"]), st.integers(0, 3))


def names(min_size: int = 1) -> st.SearchStrategy:
    return st.lists(NAMES, min_size=min_size, max_size=3)


def name_maps(values: st.SearchStrategy) -> st.SearchStrategy:
    return st.dictionaries(st.sampled_from(["1", "2", "a", "ab"]), values, max_size=3)


@st.composite
def sections(draw: st.DrawFn, fields: dict[str, st.SearchStrategy], required: tuple[str, ...] = ()) -> dict:
    """A mapping with its required fields and some of the others."""
    return {key: draw(strategy) for key, strategy in fields.items() if key in required or draw(st.booleans())}


def transitions(middle: str) -> st.SearchStrategy:
    triple = st.lists(NAMES, min_size=3, max_size=3)
    mapping = sections({"from": NAMES, middle: NAMES, "to": NAMES, "uses": names(0)}, ("from", middle, "to"))
    return st.lists(st.one_of(triple, mapping), max_size=3)


def players(environment: bool) -> st.SearchStrategy:
    fields = {
        "states": names(),
        "initial": st.one_of(st.just("all"), names()),
        "transitions": transitions("action"),
        "links": name_maps(st.lists(NAMES, min_size=2, max_size=2)),
        "adjacency": name_maps(names(0)),
        "moves": st.sampled_from(["complete", "swap-one", None]),
        "blocks": st.one_of(st.just("by-name"), st.none(), name_maps(names(0))),
    }
    if environment:
        fields["silent"] = st.one_of(st.none(), NAMES)
    return sections(fields, ("states",))


POINT = st.lists(st.sampled_from([0, 1, 2.5, -1.0]), min_size=2, max_size=2)
ROOM = st.one_of(st.lists(POINT, min_size=3, max_size=4),
                 sections({"polygon": st.lists(POINT, min_size=3, max_size=4), "centre": st.one_of(st.none(), POINT)},
                          ("polygon",)))
WORLD = sections({
    "rooms": st.dictionaries(st.sampled_from(["1", "2"]), ROOM, min_size=1, max_size=2),
    "doors": name_maps(sections({"between": st.lists(NAMES, min_size=2, max_size=2),
                                 "segment": st.lists(POINT, min_size=2, max_size=2)}, ("between", "segment"))),
    "robot": sections({key: st.sampled_from([0.05, 1, 2.5])
                       for key in ("offset", "speed", "gain", "epsilon", "margin")}),
}, ("rooms",))
FSA = sections({
    "states": names(),
    "initial": st.one_of(names(), name_maps(NAMES)),
    "final": names(),
    "transitions": transitions("symbol"),
    "reads": st.sampled_from(["actions", "states"]),
    "missing": st.sampled_from(["reject", "stay"]),
}, ("states", "initial", "final"))


@st.composite
def tasks(draw: st.DrawFn) -> dict:
    form = draw(st.sampled_from(["visit_all", "visit_in_order", "reach", "fsa", "hoa", "patrol"]))
    task = {form: draw({"fsa": FSA, "hoa": st.just("task.hoa")}.get(form, names()))}
    if draw(st.integers(0, 3)) == 0:  # GR(1)'s assumptions, beside patrol only (refused beside the others)
        task["assume"] = draw(st.one_of(names(), st.none()))
    if draw(st.booleans()):
        task["dead_ends"] = draw(st.sampled_from(["agent-wins", "agent-loses"]))
    return task


@st.composite
def adversaries(draw: st.DrawFn) -> dict:
    adversary = {"class": draw(st.sampled_from(["sl", "sp", "tsl"])), "k": draw(st.integers(1, 12))}
    if adversary["class"] == "tsl":
        adversary["tier"] = draw(names())
    if draw(st.booleans()):
        adversary["alphabet"] = draw(names())
    return adversary


ROWS = st.lists(sections({"agent": NAMES, "environment": NAMES, "actions": names()},
                         ("agent", "environment", "actions")), max_size=2)
VALID = sections({
    "name": st.just("door game"),
    "description": st.just("text"),
    "agent": players(environment=False),
    "environment": players(environment=True),
    "interaction": sections({"resources": st.booleans(), "agent_blocked": ROWS, "environment_blocked": ROWS}),
    "task": tasks(),
    "adversary": adversaries(),
    "world": WORLD,
}, ("agent", "environment", "task"))
"""Documents of the right shape (the loader may still refuse their references, which are not shape)."""


def _places(node: Any, path: tuple = ()) -> list[tuple]:
    """Every path into ``node`` (the root included)."""
    found = [path]
    if isinstance(node, dict):
        for key, value in node.items():
            found += _places(value, path + (key,))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            found += _places(value, path + (index,))
    return found


def _get(node: Any, path: tuple) -> Any:
    for part in path:
        node = node[part]
    return node


@st.composite
def specs(draw: st.DrawFn) -> dict:
    """A document of the right shape with up to three faults: a value replaced by another of any
    kind (a number as a string, a name with spaces around it, ...), an entry dropped, a field added."""
    data = draw(VALID)
    for _ in range(draw(st.integers(0, 3))):
        path = draw(st.sampled_from(_places(data)))
        what = draw(st.sampled_from(["replace", "drop", "add"]))
        if not path:
            continue
        parent, last = _get(data, path[:-1]), path[-1]
        if what == "replace":
            parent[last] = draw(st.one_of(ANY, NAMES))
        elif what == "drop":
            del parent[last]
        elif isinstance(parent, dict):
            parent[draw(st.sampled_from(["unknown", "silent", "uses", "tier", "reach", "centre"]))] = draw(ANY)
        else:
            parent.append(draw(ANY))
    return data


@pytest.fixture(scope="module")
def validator() -> jsonschema.Draft202012Validator:
    return jsonschema.Draft202012Validator(spec_schema())


def loader_accepts(data: Any) -> bool:
    try:
        Spec.model_validate(data)
    except ValidationError:
        return False
    return True


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                                   HealthCheck.too_slow])
@given(data=specs())
def test_schema_and_loader_agree(validator: jsonschema.Draft202012Validator, data: dict) -> None:
    as_json = json.loads(json.dumps(data))  # what an editor validates: the same document as JSON
    assert validator.is_valid(as_json) == loader_accepts(data), json.dumps(data)


def test_the_generator_gives_both_verdicts() -> None:
    # Both are common, so the property above is tested on either side of the boundary.
    quick = settings(database=None, phases=[Phase.generate], max_examples=100)  # no shrinking: any one will do
    find(specs(), loader_accepts, settings=quick)
    find(specs(), lambda data: not loader_accepts(data), settings=quick)


@pytest.mark.parametrize("document", [
    {"rooms": {"1": [[0, 0], [1, 0], [0, 1]]}},             # the room short form
    {"rooms": {"1": {"polygon": [[0, 0], [1, 0], [0, 1]]}}},
])
def test_world_room_forms_are_in_the_schema(validator: jsonschema.Draft202012Validator, document: dict) -> None:
    spec = {"agent": {"states": [1]}, "environment": {"states": ["x"]}, "task": {"reach": [1]}, "world": document}
    assert validator.is_valid(spec) and loader_accepts(spec)
