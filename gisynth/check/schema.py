"""The JSON Schema of the spec language, derived from the pydantic models (``gisynth schema``).

Stage: ``gisynth.spec.models`` -> JSON Schema (draft 2020-12), written to docs/spec.schema.json
so that editors validate and complete specs (``# yaml-language-server: $schema=...``) and CI can
check shape before gisynth runs. The models stay the one source of truth; this module only says
what pydantic cannot see from the types:

* a name (state, action, resource) may be written as a YAML integer (``states: [1, 2]``); the
  models read it as its digits, so the schema accepts strings and integers there;
* a transition may be written compactly as ``[from, action, to]`` and a room as its vertex
  list (model validators accept them), so the schema offers those array forms beside the mapping;
* the rules the model validators enforce across fields: exactly one task form (or ``avoid`` alone),
  ``assume`` beside ``patrol`` only, ``tier`` only with class ``tsl``, no ``silent`` action for
  the agent, a player written in one of its three forms (listed ``states``, parametric ``vars``, a
  ``grid`` map), or the environment as several ``players``;
* each field's description, for hover help in editors, is its docstring in the models (read
  here from their source, only when a schema is written: pydantic's ``use_attribute_docstrings``
  would read them at every import of the models, most of what that import costs).

Validation beyond shape (references between names, determinism, the expressions of parametric
players) needs gisynth itself:
``gisynth check``.
"""

from __future__ import annotations

import ast
import inspect
import json
import sys
from functools import cache
from pathlib import Path
from typing import Any

from pydantic import BaseModel
from pydantic.json_schema import GenerateJsonSchema, JsonSchemaValue
from pydantic_core import core_schema

from gisynth.spec import models
from gisynth.spec.environment_players import PRODUCT_KEYS
from gisynth.spec.grid_map import NOT_WITH_GRID
from gisynth.spec.models import LISTED_ONLY
from gisynth.spec.names import as_name
from gisynth.spec.world_spec import RoomSpec

SCHEMA_DIALECT = "https://json-schema.org/draft/2020-12/schema"
SCHEMA_ID = "urn:gisynth:spec:1"
_NAME: dict[str, Any] = {"type": ["string", "integer"], "pattern": r"^\S(?:[\s\S]*\S)?$",
                         "description": "a name, without surrounding spaces; an integer is read as its digits"}



def _function(schema: core_schema.BeforeValidatorFunctionSchema) -> Any:
    function = schema["function"]["function"]
    return getattr(function, "__func__", function)


class _SpecSchema(GenerateJsonSchema):
    """pydantic's generator, taught the two input forms the model validators accept."""

    def function_before_schema(self, schema: core_schema.BeforeValidatorFunctionSchema) -> JsonSchemaValue:
        if _function(schema) is as_name:
            return dict(_NAME)
        return super().function_before_schema(schema)

    def model_schema(self, schema: core_schema.ModelSchema) -> JsonSchemaValue:
        generated = super().model_schema(schema)
        cls = schema["cls"]
        _describe(generated, cls)
        if cls in (models.Transition, models.SymbolTransition):
            middle = "action" if cls is models.Transition else "symbol"
            triple = {"type": "array", "prefixItems": [dict(_NAME)] * 3, "minItems": 3, "maxItems": 3,
                      "description": f"[from, {middle}, to]"}
            return _or_compact(generated, cls, triple)
        if cls is RoomSpec:
            vertices = dict(generated["properties"]["polygon"], description="the polygon's vertices alone")
            vertices.pop("title", None)
            return _or_compact(generated, cls, vertices)
        if isinstance(cls, type) and issubclass(cls, models.PlayerSpec):
            generated["anyOf"] = list(_PLAYER_FORMS) + ([_SEVERAL_PLAYERS] if cls is models.EnvironmentSpec else [])
        if cls is models.AgentSpec:
            generated["properties"]["silent"] = {"type": "null", "default": None,
                                                 "description": "The agent may not give up its turn: no silent action."}
        if cls is models.TaskSpec:  # exactly one form, or avoid alone (TaskSpec._exactly_one)
            alone = {"allOf": [_present("avoid"), {"not": {"anyOf": [_present(form) for form in _TASK_FORMS]}}]}
            generated["oneOf"] = [_present(form) for form in _TASK_FORMS] + [alone]
            generated["if"], generated["then"] = _present("assume"), _present("patrol")  # GR(1): beside patrol only
        if cls is models.AdversarySpec:
            generated["if"] = {"properties": {"class": {"const": "tsl"}}}
            generated["else"] = {"properties": {"tier": {"type": "null"}}}
        return generated


def _describe(generated: JsonSchemaValue, cls: type[BaseModel]) -> None:
    """Each field's docstring as its property's description, where the field gives none itself."""
    properties = generated.get("properties", {})
    docstrings = field_docstrings(cls)
    for name, field in cls.model_fields.items():
        key = field.alias or name  # the schema is by alias
        if name in docstrings and field.description is None and key in properties:
            properties[key]["description"] = docstrings[name]


def field_docstrings(cls: type) -> dict[str, str]:
    """The docstring below each field of ``cls`` (a string right after the annotated name), as
    pydantic's ``use_attribute_docstrings`` reads it: a field keeps the docstring of the class
    that declares it last."""
    found: dict[str, str] = {}
    for declaring in reversed(cls.__mro__):
        for name in vars(declaring).get("__annotations__", {}):
            text = _class_docstrings(declaring.__module__, declaring.__qualname__).get(name)
            if text is None:
                found.pop(name, None)
            else:
                found[name] = text
    return found


@cache
def _class_docstrings(module: str, qualname: str) -> dict[str, str]:
    """Field name -> docstring in the body of the top-level class ``qualname`` of ``module``."""
    source = sys.modules[module].__file__
    if source is None:
        return {}
    tree = ast.parse(Path(source).read_text(encoding="utf-8"))
    body = next((node.body for node in tree.body if isinstance(node, ast.ClassDef) and node.name == qualname), [])
    docstrings = {}
    for before, node in zip(body, body[1:], strict=False):
        if (isinstance(before, ast.AnnAssign) and isinstance(before.target, ast.Name) and isinstance(node, ast.Expr)
                and isinstance(node.value, ast.Constant) and isinstance(node.value.value, str)):
            docstrings[before.target.id] = inspect.cleandoc(node.value.value)
    return docstrings


_TASK_FORMS = ("visit_all", "visit_in_order", "reach", "fsa", "hoa", "patrol", "persist", "ltlf")


def _present(field: str) -> dict[str, Any]:
    """``field`` is given and not null."""
    return {"required": [field], "properties": {field: {"not": {"type": "null"}}}}

_NULL = {"type": "null"}
_EMPTY = {"anyOf": [_NULL, {"type": "array", "maxItems": 0}, {"type": "object", "maxProperties": 0}]}
# The three ways to write a player (spec.models.check_player_forms, spec.grid_map.expand_grid_player):
_PLAYER_FORMS = (
    {"title": "listed states", "required": ["states"],
     "properties": {"states": {"type": "array", "minItems": 1}, "vars": _NULL, "grid": _NULL, "where": _NULL,
                    "blocked_when": _NULL, "moves": {"not": {"type": "object"}},
                    "initial": {"anyOf": [{"const": "all"}, {"type": "array"}]}}},
    {"title": "parametric (vars)", "required": ["vars"],
     "properties": {"vars": {"type": "object", "minProperties": 1}, "grid": _NULL,
                    "moves": {"not": {"type": "string"}},
                    **{key: _EMPTY for key in LISTED_ONLY}}},
    {"title": "grid map", "required": ["grid"], "properties": {"grid": {"not": _NULL}},
     "not": {"anyOf": [{"required": [key]} for key in NOT_WITH_GRID]}},
)

# The environment's fourth: several players, each giving its own product keys
# (spec.environment_players.expand_environment_players); ``where`` and ``blocked_when`` are shared.
_SEVERAL_PLAYERS = {"title": "several players", "required": ["players"],
                    "properties": {"players": {"type": "array", "minItems": 1},
                                   **{key: _NULL for key in PRODUCT_KEYS}}}


def _or_compact(generated: JsonSchemaValue, cls: type, compact: JsonSchemaValue) -> JsonSchemaValue:
    """The mapping form of ``cls`` or its compact array form."""
    mapping = {k: v for k, v in generated.items() if k not in ("title", "description")}
    return {"title": generated.get("title", cls.__name__), "description": generated.get("description", ""),
            "anyOf": [mapping, compact]}


def spec_schema() -> dict[str, Any]:
    """The JSON Schema of a gisynth spec, as plain data."""
    generated = models.Spec.model_json_schema(by_alias=True, schema_generator=_SpecSchema)
    return {
        "$schema": SCHEMA_DIALECT,
        "$id": SCHEMA_ID,
        "title": "gisynth spec",
        "description": ("A two-player game for gisynth: the agent and its environment as semiautomata, "
                        "their interaction, the task automaton and the adversary class (docs/spec.md)."),
        **{k: v for k, v in generated.items() if k not in ("title", "description")},
    }


def spec_schema_json() -> str:
    """``spec_schema()`` as the bytes of docs/spec.schema.json (indented, key order kept)."""
    return json.dumps(spec_schema(), indent=2, ensure_ascii=False) + "\n"
