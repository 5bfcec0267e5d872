"""Who may talk to ``gisynth control --listen``: the token file, loopback only without one, the
first line's hello, and the pace of a client's requests."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from conftest import HANG_SECONDS
from typer.testing import CliRunner

from gisynth.cli import app
from gisynth.control.auth import greet, is_loopback, read_token
from gisynth.control.server import Pace
from gisynth.errors import GisynthError

GISYNTH = [sys.executable, "-m", "gisynth", "control"]


def control(*options: str):
    """``gisynth control`` in-process (the app ``python -m gisynth`` runs): its start-up checks, without
    the 2 CPU s of a Python start; the stdin protocol below keeps a true subprocess."""
    return CliRunner().invoke(app, ["control", *options], input=b"")


@pytest.mark.parametrize("host, loopback", [("127.0.0.1", True), ("127.5.6.7", True), ("::1", True),
                                            ("localhost", True), ("0.0.0.0", False), ("::", False),
                                            ("192.168.1.10", False), ("no-such-host.invalid", False)])
def test_loopback_addresses(host, loopback):
    assert is_loopback(host) == loopback


@pytest.mark.parametrize("listen", ["0.0.0.0:0", "[::]:0", "192.0.2.1:7000"])
def test_no_service_on_a_non_loopback_address_without_a_token(listen):
    result = control("--listen", listen)
    assert result.exit_code == 2
    assert result.stderr.startswith(f"gisynth: error: --listen {listen}: ")
    assert "is not a loopback address" in result.stderr and result.stderr.count("\n") == 1


@pytest.mark.parametrize("content, message", [("", "the token file is empty"), (" \n\t\n", "the token file is empty"),
                                              ("x" * 1001, "longer than 1000 characters")])
def test_an_unusable_token_file_is_one_located_error(tmp_path, content, message):
    path = tmp_path / "token"
    path.write_text(content)
    with pytest.raises(GisynthError, match=message) as raised:
        read_token(path)
    assert raised.value.diagnostic().startswith(f"{path}: error: ")
    result = control("--listen", "127.0.0.1:0", "--token-file", str(path))
    assert result.exit_code == 2 and result.stderr == raised.value.diagnostic() + "\n"


def test_a_missing_token_file_is_refused_before_listening(tmp_path):
    result = control("--listen", "127.0.0.1:0", "--token-file", str(tmp_path / "nope"))
    assert result.exit_code == 2 and result.stderr == f"{tmp_path / 'nope'}: error: no such file\n"


def test_the_first_line(tmp_path):
    path = tmp_path / "token"
    path.write_text("abc\n")
    token = read_token(path)
    hello = b'{"type": "hello", "token": "abc", "id": 3}'
    assert json.loads(greet(hello, token)[0]) == {"version": 1, "type": "welcome", "id": 3}
    assert greet(hello, token)[1] is None
    for line, refusal in [(b'{"type": "hello", "token": "abd"}', "wrong token"), (b'{"type": "hello"}', "no token"),
                          (b'{"type": "move"}', "no hello"), (b"\xff", "no hello"), (None, "no hello")]:
        reply, why = greet(line, token)
        assert why == refusal and json.loads(reply)["type"] == "error"
    assert greet(b'{"type": "move"}', None) == (None, None)  # no token: any first line is a request
    assert json.loads(greet(b'{"type": "hello", "token": "anything"}', None)[0])["type"] == "welcome"


def test_a_hello_on_stdin_is_welcomed_once():
    lines = b'{"type": "hello"}\n{"type": "start", "agent": "1", "environment": "ad"}\n{"type": "hello"}\n'
    result = subprocess.run(GISYNTH, input=lines, capture_output=True, timeout=HANG_SECONDS)
    assert [json.loads(line)["type"] for line in result.stdout.splitlines()] == ["welcome", "started", "error"]


def test_a_token_file_without_listen_is_a_warning(tmp_path):
    result = control("--token-file", str(tmp_path / "t"))
    assert result.exit_code == 0
    assert result.stderr == "gisynth: warning: --token-file has no effect without --listen\n"


class Clock:
    def __init__(self):
        self.now = 0.0
        self.slept = 0.0

    def __call__(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        self.slept += seconds
        self.now += seconds


def test_the_pace_lets_a_second_s_worth_through_then_the_rate():
    clock = Clock()
    pace = Pace(10, clock, clock.sleep)
    for _ in range(10):
        pace.wait()
    assert clock.slept == 0  # a burst of one second's worth
    for _ in range(50):
        pace.wait()
    assert clock.slept == pytest.approx(5.0)  # then 10 a second
    clock.now += 100  # a quiet client saves up one second's worth, no more
    for _ in range(11):
        pace.wait()
    assert clock.slept == pytest.approx(5.1)
