"""The control protocol: the committed schema is the parser's, the schema accepts exactly the
requests the parser accepts, every reply is a reply of the schema, and bad lines get error replies."""

from __future__ import annotations

import io
import json

import jsonschema
import pytest
from conftest import ROOT
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

import gisynth
from gisynth.cli import app
from gisynth.control.controller import Controller, Play
from gisynth.control.lines import bounded_lines
from gisynth.control.protocol import PROTOCOL_VERSION, control_schema, loads, parse_request, respond
from gisynth.pipeline import builtin_spec_path

DEFS = {"$defs": control_schema()["$defs"]}
REQUEST = jsonschema.Draft202012Validator(DEFS | {"$ref": "#/$defs/request"})
REPLY = jsonschema.Draft202012Validator(DEFS | {"$ref": "#/$defs/reply"})


def test_the_committed_schema_is_current():
    result = CliRunner().invoke(app, ["schema", "--control"])
    assert result.exit_code == 0, result.output
    assert result.stdout == (ROOT / "docs" / "control.schema.json").read_text(encoding="utf-8")
    jsonschema.Draft202012Validator.check_schema(json.loads(result.stdout))


names = st.sampled_from(["1", "4", "ad", "ae", "", "x", "epsilon"]) | st.text(max_size=3)
values = st.recursive(st.none() | st.booleans() | st.integers(-3, 3) | st.floats(allow_nan=False) | names,
                      lambda inner: st.lists(inner, max_size=2) | st.dictionaries(names, inner, max_size=2),
                      max_leaves=4)
documents = st.dictionaries(st.sampled_from(["type", "agent", "environment", "task", "action", "state", "token", "id", "other"]),
                            st.sampled_from(["hello", "start", "move", "environment", "end", "stop"]) | values, max_size=5)


@settings(max_examples=200, deadline=None)  # 15 ms each: 400 cost 6 CPU s (issue 26)
@given(document=documents | values)
def test_the_schema_accepts_exactly_what_the_parser_accepts(document):
    document = loads(json.dumps(document))
    parsed = parse_request(json.dumps(document).encode())
    assert REQUEST.is_valid(document) == (not isinstance(parsed, dict)), (document, parsed)


@pytest.mark.parametrize("line, message", [
    (b"\xff\xfe", "not UTF-8 (byte 0)"),
    (b"{", "not JSON"),
    (b"[" * 100_000, "not JSON"),
    (b'{"type": "start"}', "start.agent: Field required"),
    (b'{"type": "fly"}', "does not match any of the expected tags"),
    (b'{"type": "environment", "action": "ae", "state": "ae"}', "exactly one of 'action' and 'state'"),
    (b'{"type": "move", "extra": 1}', "move.extra: Extra inputs are not permitted"),
    (b'"move"', "not a request"),
])
def test_a_malformed_line_gets_an_error_reply(line, message):
    reply = parse_request(line)
    assert reply["type"] == "error" and reply["version"] == PROTOCOL_VERSION
    assert message in reply["error"]


def test_every_reply_is_a_reply_of_the_schema():
    controller = Controller(gisynth.load_spec(builtin_spec_path()))
    play = Play()
    lines = [b'{"type": "start", "agent": "1", "environment": "ad", "id": 7}', b'{"type": "move"}',
             b'{"type": "environment", "action": "ae"}', b'{"type": "move", "id": "m"}',
             b'{"type": "environment", "state": "ef"}', b'{"type": "move"}', b'{"type": "end"}', b'{"type": "move"}',
             b"nonsense", None, b'{"type": "start", "agent": "3", "environment": "ad"}', b'{"type": "move"}']
    replies = [json.loads(respond(controller, play, line, 1000)) for line in lines]
    for reply in replies:
        REPLY.validate(reply)
    assert [r["type"] for r in replies] == ["started", "move", "observed", "move", "observed", "move", "ended",
                                            "error", "error", "error", "started", "move"]
    assert replies[0]["id"] == 7 and replies[3]["id"] == "m"
    assert replies[9]["error"] == "the line is longer than the limit of 1000 bytes"


def test_lines_over_the_limit_are_skipped_whole():
    stream = io.BytesIO(b"abcd\n" + b"x" * 10 + b"\nabcde\nlast")
    assert list(bounded_lines(stream, 5)) == [b"abcd", None, b"abcde", b"last"]
    assert list(bounded_lines(io.BytesIO(b"x" * 200_000 + b"\nok\n"), 5)) == [None, b"ok"]
