"""The spec's JSON Schema: up to date with the models, accepts every shipped spec, rejects faults.

If ``test_committed_schema_is_up_to_date`` fails after a change to gisynth/spec/models.py,
regenerate the file: ``gisynth schema -o docs/spec.schema.json``.
"""

import json
import os
from pathlib import Path

import jsonschema
import pytest
import yaml

from gisynth import builtin_spec_path
from gisynth.check.schema import (
    SCHEMA_DIALECT,
    SCHEMA_ID,
    spec_schema,
    spec_schema_json,
)

ROOT = Path(__file__).resolve().parent.parent.parent
SCHEMA_FILE = ROOT / "docs" / "spec.schema.json"
SPECS = [p for p in sorted((ROOT / "specs").rglob("*.yaml")) if p.parent.name != "sweeps"]  # sweeps: plans (tests/sweep)
SHIPPED = [*SPECS, builtin_spec_path()]
GOOD_TEST_SPECS = [ROOT / "tests" / "data" / "two_rooms.yaml", *sorted((ROOT / "tests" / "data" / "export").glob("*.yaml"))]


def all_messages(errors):
    """The messages of the errors and of the errors under their anyOf branches."""
    for error in errors:
        yield error.message
        yield from all_messages(error.context or ())


@pytest.fixture(scope="module")
def validator():
    schema = spec_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def test_committed_schema_is_up_to_date():
    assert SCHEMA_FILE.read_text(encoding="utf-8") == spec_schema_json(), \
        "docs/spec.schema.json is stale: regenerate it with `gisynth schema -o docs/spec.schema.json`"


def test_header_and_help():
    schema = spec_schema()
    assert schema["$schema"] == SCHEMA_DIALECT and schema["$id"] == SCHEMA_ID
    assert schema["title"] == "gisynth spec" and schema["description"]
    assert schema["$defs"]["AgentSpec"]["properties"]["states"]["description"].startswith("The states Q")
    assert all(prop.get("description") for prop in schema["properties"].values())


@pytest.mark.parametrize("path", SHIPPED + GOOD_TEST_SPECS, ids=lambda p: p.name)
def test_every_shipped_spec_validates(validator, path):
    errors = [e.message for e in validator.iter_errors(yaml.safe_load(path.read_text(encoding="utf-8")))]
    assert errors == []


@pytest.mark.parametrize("path", SPECS, ids=lambda p: p.name)
def test_every_spec_in_specs_points_editors_at_the_schema(path):
    relative = Path(os.path.relpath(SCHEMA_FILE, path.parent)).as_posix()
    assert path.read_text(encoding="utf-8").splitlines()[0] == f"# yaml-language-server: $schema={relative}"


@pytest.mark.parametrize("change, message", [
    (lambda d: d["agent"].update(intial=["1"]), "Additional properties are not allowed ('intial' was unexpected)"),
    (lambda d: d.pop("task"), "'task' is a required property"),
    (lambda d: d["adversary"].update(k=0), "0 is less than the minimum of 1"),
    (lambda d: d["agent"].update(states=[]), "should be non-empty"),
    (lambda d: d["environment"].update(moves="teleport"), "is not valid under any of the given schemas"),
])
def test_faults_are_rejected(validator, change, message):
    data = yaml.safe_load((ROOT / "specs" / "door_robot" / "opposite.yaml").read_text(encoding="utf-8"))
    change(data)
    messages = list(all_messages(validator.iter_errors(data)))
    assert any(message in m for m in messages), messages


def test_compact_transitions_and_integer_names_are_accepted(validator):
    data = {"agent": {"states": [1, 2], "transitions": [[1, "go", 2]]}, "environment": {"states": ["x"]},
            "task": {"fsa": {"states": ["s"], "initial": ["s"], "final": ["s"], "transitions": [["s", 1, "s"]]}}}
    assert list(validator.iter_errors(data)) == []
    data["agent"]["transitions"] = [[1, "go"]]
    assert list(validator.iter_errors(data))


def test_schema_text_is_json_and_stable():
    assert json.loads(spec_schema_json()) == spec_schema()
    assert spec_schema_json() == spec_schema_json()


def test_field_descriptions_are_the_docstrings_pydantic_would_read():
    """check.schema reads the models' field docstrings itself (so that importing the models does
    not): it finds what pydantic's use_attribute_docstrings finds, class by class, and a field
    keeps the docstring of the class that declares it."""
    from pydantic import BaseModel
    from pydantic._internal._docs_extraction import extract_docstrings_from_cls

    from gisynth.check.schema import _class_docstrings, field_docstrings
    from gisynth.spec import models

    classes = [c for c in vars(models).values() if isinstance(c, type) and issubclass(c, BaseModel)
               and c.__module__ == models.__name__]
    assert len(classes) > 10
    for cls in classes:
        assert _class_docstrings(cls.__module__, cls.__qualname__) == extract_docstrings_from_cls(cls, use_inspect=True), cls
    assert field_docstrings(models.AgentSpec)["states"] == field_docstrings(models.PlayerSpec)["states"]
    assert field_docstrings(models.Transition)["source"] == "The state the move leaves."
