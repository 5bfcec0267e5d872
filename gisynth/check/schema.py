"""The JSON Schema of the spec language, derived from the pydantic models (``gisynth schema``).

Stage: ``gisynth.spec.models`` -> JSON Schema (draft 2020-12), written to docs/spec.schema.json
so that editors validate and complete specs (``# yaml-language-server: $schema=...``) and CI can
check shape before gisynth runs. The models stay the one source of truth; this module only says
what pydantic cannot see from the types:

* a name (state, action, resource) may be written as a YAML integer (``states: [1, 2]``); the
  models read it as its digits, so the schema accepts strings and integers there;
* a transition may be written compactly as ``[from, action, to]`` (a model validator accepts
  it), so the schema offers that array form beside the mapping;
* each field gets the description of docs/spec.md, for hover help in editors.

Validation beyond shape (references between names, determinism) needs gisynth itself:
``gisynth check``.
"""

from __future__ import annotations

import json
from typing import Any

from pydantic.json_schema import GenerateJsonSchema, JsonSchemaValue
from pydantic_core import core_schema

from gisynth.spec import models
from gisynth.spec.names import as_name

SCHEMA_DIALECT = "https://json-schema.org/draft/2020-12/schema"
SCHEMA_ID = "urn:gisynth:spec:1"
_NAME: dict[str, Any] = {"type": ["string", "integer"], "pattern": r"\S",
                         "description": "a name; an integer is read as its digits"}

FIELD_HELP: dict[str, dict[str, str]] = {
    "Spec": {
        "name": "Shown in reports.",
        "description": "Free text about the game.",
        "agent": "Player 1: the agent's semiautomaton A1 with its legitimate initial states I1.",
        "environment": "Player 2: the environment's semiautomaton A2 with its legitimate initial states I2.",
        "interaction": "The interaction functions U1 and U2: how one player's state blocks the other's moves.",
        "task": "The task automaton A_s the agent must satisfy.",
        "adversary": "The class the agent assumes of its adversary's language (gisynth learn, gisynth check).",
        "world": "Room geometry for gisynth simulate.",
    },
    "Player": {
        "states": "The states Q: a non-empty list of unique names.",
        "initial": "The legitimate initial states I: a list, or 'all'.",
        "transitions": "Explicit moves {from, action, to, uses} or [from, action, to].",
        "links": "Named two-way links (doors): name: [q, r] gives q -r-> r and r -q-> q, each using the link.",
        "adjacency": "q: [r, ...] gives the moves q -r-> r (each named by the state entered).",
        "moves": "A rule: 'complete' (every state to every other) or 'swap-one' (exchange one member of blocks).",
        "blocks": "The resources each state holds closed: state: [resources], or 'by-name' (each character).",
        "silent": "The silent action, a self-loop at every state (environment only; null for none).",
    },
    "Transition": {
        "from": "The state the move leaves.",
        "action": "The action's name (an action belongs to one player only).",
        "to": "The state the move enters.",
        "uses": "Resources the move needs; a state of the other player that blocks one blocks the move.",
    },
    "InteractionSpec": {
        "resources": "Attribute form: a move is blocked when the other player's state blocks a resource it uses.",
        "agent_blocked": "Explicit U2: agent actions blocked at (agent, environment).",
        "environment_blocked": "Explicit U1: environment actions blocked at (agent, environment).",
    },
    "BlockedActions": {
        "agent": "The agent's state.",
        "environment": "The environment's state.",
        "actions": "The actions blocked there.",
    },
    "TaskSpec": {
        "visit_all": "Visit all these agent states in any order (the starting state counts).",
        "visit_in_order": "Visit these agent states in this order.",
        "reach": "Reach one of these agent states.",
        "fsa": "A task automaton written out.",
        "hoa": "A task automaton in a HOA v1 file (path relative to this spec), e.g. from Spot or Owl.",
    },
    "TaskFSASpec": {
        "states": "The task states Q_s.",
        "initial": "The initial states I_s: a list, or a mapping agent initial state -> task state.",
        "final": "The final states F_s.",
        "transitions": "Moves {from, symbol, to} or [from, symbol, to].",
        "reads": "'actions' (symbols are actions of either player) or 'states' (agent states entered).",
        "missing": "'reject' (an undefined transition blocks the move) or 'stay' (a self-loop).",
    },
    "SymbolTransition": {
        "from": "The task state the move leaves.",
        "symbol": "The symbol read: an action, or an agent state when the task reads states.",
        "to": "The task state entered.",
    },
    "AdversarySpec": {
        "class": "The language class: sl (Strictly k-Local), sp (Strictly k-Piecewise) or tsl (Tier-based SL).",
        "k": "The k of the class.",
        "alphabet": "The adversary's alphabet; default: the environment's actions other than the silent one.",
        "tier": "The tier of a tsl class.",
    },
}
_HELP_OF = {"AgentSpec": "Player", "EnvironmentSpec": "Player"}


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
        if cls in (models.Transition, models.SymbolTransition):
            middle = "action" if cls is models.Transition else "symbol"
            mapping = {k: v for k, v in generated.items() if k not in ("title", "description")}
            triple = {"type": "array", "prefixItems": [dict(_NAME)] * 3, "minItems": 3, "maxItems": 3,
                      "description": f"[from, {middle}, to]"}
            return {"title": generated.get("title", cls.__name__),
                    "description": generated.get("description", ""),
                    "anyOf": [mapping, triple]}
        return generated


def _describe(definitions: dict[str, Any]) -> None:
    for name, definition in definitions.items():
        help_table = FIELD_HELP.get(_HELP_OF.get(name, name), {})
        properties = definition.get("properties")
        if properties is None:  # a transition: the mapping form is the first alternative
            properties = definition.get("anyOf", [{}])[0].get("properties", {})
        for field, text in help_table.items():
            if field in properties:
                properties[field]["description"] = text


def spec_schema() -> dict[str, Any]:
    """The JSON Schema of a gisynth spec, as plain data."""
    generated = models.Spec.model_json_schema(by_alias=True, schema_generator=_SpecSchema)
    _describe(generated.get("$defs", {}))
    _describe({"Spec": generated})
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
