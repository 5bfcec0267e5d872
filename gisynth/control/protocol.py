"""The control protocol: JSON lines in, JSON lines out, version ``PROTOCOL_VERSION``.

Stage: one line of bytes -> a request model -> the ``Controller``'s answer -> one reply line.
The request models below are what the parser validates with, and, with the reply models, what
``gisynth schema --control`` writes as docs/control.schema.json, so the schema and the parser
cannot drift apart. Every reply is one JSON object on one line carrying ``"version": 1`` and
``"type"``; a line that cannot be acted on (not UTF-8, not JSON, unknown fields, over the line
limit, a move the game does not allow) gets a reply of type ``error`` and changes nothing.
"""

from __future__ import annotations

import json
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, ValidationError, model_validator

from gisynth.control.controller import Controller, ControlError, Play
from gisynth.errors import one_line
from gisynth.limits import DEFAULT_MAX_LINE_BYTES, MAX_LINE_BYTES

PROTOCOL_VERSION = 1
MAX_TOKEN_CHARS = 1000

Name = Annotated[str, Field(min_length=1, max_length=1000)]
Valuation = Annotated[dict[Name, int | bool], Field(min_length=1, max_length=1000)]
StateName = Annotated[Name | Valuation, Field(description="a state's name, or a parametric player's "
                                                          "variable values such as {\"x\": 0, \"y\": 1}")]
RequestId = Annotated[int | Name | None, Field(description="echoed in the reply, to match replies to requests")]


class _Message(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", strict=True)


class Hello(_Message):
    """Open a connection: the first line only; a TCP server with ``--token-file`` requires it, with
    the file's token, before anything else."""

    type: Literal["hello"]
    token: Annotated[str, Field(min_length=1, max_length=MAX_TOKEN_CHARS)] | None = None
    id: RequestId = None


class Start(_Message):
    """Start a game at an initial state; the task state may be left out when it is unique."""

    type: Literal["start"]
    agent: StateName
    environment: StateName
    task: Name | None = None
    id: RequestId = None


class Environment(_Message):
    """What the environment did: its action, or the state it reached (one of the two)."""

    model_config = ConfigDict(json_schema_extra={"oneOf": [{"required": ["action"]}, {"required": ["state"]}]})

    type: Literal["environment"]
    # Absent, never null: the schema's oneOf says "exactly one of the two keys".
    action: Name = None  # type: ignore[assignment]  # pydantic: a None default not in the annotation, so not in the schema
    state: StateName = None  # type: ignore[assignment]  # as action
    id: RequestId = None

    @model_validator(mode="after")
    def _one_of(self) -> Environment:
        if (self.action is None) == (self.state is None):
            raise ValueError("give exactly one of 'action' and 'state'")
        return self


class Move(_Message):
    """Ask for the agent's move at the current state."""

    type: Literal["move"]
    id: RequestId = None


class End(_Message):
    """End the current game (a client's timeout, or a game it has seen end)."""

    type: Literal["end"]
    id: RequestId = None


Request = Annotated[Hello | Start | Environment | Move | End, Field(discriminator="type")]
_REQUEST = TypeAdapter(Request)


class State(_Message):
    agent: str
    environment: str
    task: str
    turn: Literal["agent", "environment"]


Outcome = Literal["win", "resigned", "agent-stuck", "environment-stuck"] | None


class _Reply(_Message):
    version: Literal[1]
    id: RequestId = None


class _Position(_Reply):
    state: State
    won: bool = Field(description="the task is done (or the play is at a dead end the hypothesis counts as won)")
    over: bool = Field(description="the game has ended: won, resigned, or at a dead end of G^(0)")
    outcome: Outcome


class Started(_Position):
    type: Literal["started"]
    winning: bool = Field(description="the start is in the hypothesised winning region")
    rank: int = Field(description="turns to the task's end under WS1* (-1 outside the region)")


class Moved(_Position):
    type: Literal["move"]
    move: str | None = Field(description="the agent's action (null when it resigns)")
    rank: int = Field(description="the rank of the state the move is made from (-1 when it resigns)")
    resign: bool


class Observed(_Position):
    type: Literal["observed"]
    action: str
    switched_on: list[list[str]] = Field(description="[state, action] moves of A2 learning switched on, the one "
                                                     "seen first; empty when the hypothesis allowed the move")


class Welcome(_Reply):
    type: Literal["welcome"]


class Ended(_Reply):
    type: Literal["ended"]
    outcome: Outcome
    turns: int
    games: int = Field(description="games started on this controller so far")


class Error(_Reply):
    type: Literal["error"]
    error: str


Reply = Annotated[Welcome | Started | Moved | Observed | Ended | Error, Field(discriminator="type")]


def control_schema() -> dict[str, Any]:
    """The JSON Schema of the protocol: a request is one of ``request``, a reply one of ``reply``."""
    requests = TypeAdapter(Request).json_schema(ref_template="#/$defs/{model}")
    replies = TypeAdapter(Reply).json_schema(ref_template="#/$defs/{model}")
    defs = {**requests.pop("$defs"), **replies.pop("$defs")}
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", "title": "gisynth control protocol",
            "description": f"JSON lines, version {PROTOCOL_VERSION}: one request per line in, one reply per line out",
            "$defs": {**defs, "request": requests, "reply": replies},
            "anyOf": [{"$ref": "#/$defs/request"}, {"$ref": "#/$defs/reply"}]}


def control_schema_json() -> str:
    return json.dumps(control_schema(), indent=2, ensure_ascii=False) + "\n"


def error_reply(message: str, request_id: int | str | None = None) -> dict[str, Any]:
    return {"version": PROTOCOL_VERSION, "type": "error", "id": request_id, "error": one_line(message)}


def _validation_message(error: ValidationError) -> str:
    parts = []
    for item in error.errors()[:3]:
        where = ".".join(str(x) for x in item["loc"])
        parts.append(f"{where}: {item['msg']}" if where else item["msg"])
    return "; ".join(parts)


def _number(text: str) -> int | float:
    """A JSON number with no fraction is an integer, as JSON Schema's ``integer`` counts it."""
    value = float(text)
    return int(value) if value.is_integer() else value


def loads(text: str) -> Any:
    """JSON as the protocol reads it (``1.0`` is the integer 1, as the schema has it)."""
    return json.loads(text, parse_float=_number)


def parse_request(line: bytes) -> Hello | Start | Environment | Move | End | dict[str, Any]:
    """The request on ``line``, or the error reply that says why there is none."""
    try:
        text = line.decode("utf-8")
    except UnicodeDecodeError as error:
        return error_reply(f"the line is not UTF-8 (byte {error.start})")
    try:
        document = loads(text)
    except (ValueError, RecursionError) as error:
        return error_reply(f"the line is not JSON: {error}")
    try:
        return _REQUEST.validate_python(document)
    except ValidationError as error:
        return error_reply(f"not a request: {_validation_message(error)}")


def answer(controller: Controller, play: Play, request: Hello | Start | Environment | Move | End) -> dict[str, Any]:
    """The controller's reply to one valid request; a ``ControlError`` becomes an error reply."""
    head: dict[str, Any] = {"version": PROTOCOL_VERSION, "id": request.id}
    if isinstance(request, Hello):  # the first line is greeted before it gets here (control.auth)
        return error_reply("hello is only the first line of a connection", request.id)
    try:
        if isinstance(request, Start):
            return head | {"type": "started"} | controller.start(play, request.agent, request.environment, request.task)
        if isinstance(request, Move):
            return head | {"type": "move"} | controller.move(play)
        if isinstance(request, Environment):
            return head | {"type": "observed"} | controller.observe(play, request.action, request.state)
        return head | {"type": "ended"} | controller.end(play)
    except ControlError as error:
        return error_reply(str(error), request.id)


def respond(controller: Controller, play: Play, line: bytes | None, max_line_bytes: int) -> bytes:
    """One reply line for one input line (None: a line over ``max_line_bytes``, already skipped)."""
    if line is None:
        reply = error_reply(f"the line is longer than the limit of {max_line_bytes} bytes")
    else:
        request = parse_request(line)
        reply = request if isinstance(request, dict) else answer(controller, play, request)
    return reply_line(reply)


def reply_line(reply: dict[str, Any]) -> bytes:
    return (json.dumps(reply, ensure_ascii=False, separators=(",", ":")) + "\n").encode("utf-8")
