"""``gisynth control --listen``: one game per client, one shared model, the client and line limits,
a slot freed by a client that leaves mid-game, and a clean stop on SIGTERM."""

from __future__ import annotations

import json
import signal
import socket
import subprocess
import sys
import time

import pytest
from conftest import HANG_SECONDS


@pytest.fixture
def serve():
    started = []

    def start(*options: str) -> tuple[str, int]:
        process = subprocess.Popen([sys.executable, "-m", "gisynth", "control", "--listen", "127.0.0.1:0", *options],
                                   stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        started.append(process)
        line = process.stderr.readline().decode()
        assert line.startswith("gisynth: listening on 127.0.0.1:"), line
        return process, int(line.rsplit(":", 1)[1])

    yield start
    for process in started:
        if process.poll() is None:
            process.kill()
        process.wait(timeout=HANG_SECONDS)


class Client:
    def __init__(self, port: int):
        self.socket = socket.create_connection(("127.0.0.1", port), timeout=HANG_SECONDS)
        self.file = self.socket.makefile("rwb")

    def send(self, request: dict | bytes) -> dict:
        self.file.write(request if isinstance(request, bytes) else json.dumps(request).encode() + b"\n")
        self.file.flush()
        return self.receive()

    def receive(self) -> dict:
        line = self.file.readline()
        return json.loads(line) if line else {}

    def close(self) -> None:
        self.file.close()
        self.socket.close()


START = {"type": "start", "agent": "1", "environment": "ad"}


def test_clients_play_their_own_games_on_one_model(serve):
    process, port = serve()
    a, b = Client(port), Client(port)
    assert a.send(START)["type"] == "started"
    assert b.send({**START, "agent": "2", "environment": "bf"})["state"]["agent"] == "2"
    assert a.send({"type": "move"})["move"] == "4"
    assert a.send({"type": "environment", "action": "ae"})["switched_on"] == [["ad", "ae"]]
    assert b.send(START)["type"] == "started" and b.send({"type": "move"})["move"] == "4"
    assert b.send({"type": "environment", "action": "ae"})["switched_on"] == []  # learned from a's game
    a.close()
    b.close()
    process.send_signal(signal.SIGTERM)
    assert process.wait(timeout=HANG_SECONDS) == 0


def test_the_client_limit_and_a_slot_freed_mid_game(serve):
    process, port = serve("--max-clients", "1")
    first = Client(port)
    assert first.send(START)["type"] == "started" and first.send({"type": "move"})["move"] == "4"
    second = Client(port)
    refused = second.receive()
    assert refused["type"] == "error" and "1 clients at a time" in refused["error"]
    assert second.receive() == {}  # and closed
    second.close()
    first.close()  # mid-game
    deadline = time.monotonic() + HANG_SECONDS  # 50 tries 0.1 s apart were too few on a busy machine
    while True:
        third = Client(port)
        reply = third.send(START)
        if reply.get("type") == "started" or time.monotonic() > deadline:
            break
        third.close()
        time.sleep(0.1)
    assert reply["type"] == "started"
    third.close()
    process.send_signal(signal.SIGINT)
    assert process.wait(timeout=HANG_SECONDS) == 0


def test_a_line_over_the_limit_gets_an_error_and_the_client_goes_on(serve):
    process, port = serve("--max-line-bytes", "100")
    client = Client(port)
    reply = client.send(b'{"type": "start", "agent": "' + b"1" * 5000 + b'"}\n')
    assert reply["type"] == "error" and reply["error"] == "the line is longer than the limit of 100 bytes"
    assert client.send(b"\xff\n")["type"] == "error"
    assert client.send(START)["type"] == "started"
    client.close()


def test_an_address_in_use_is_one_line(serve):
    process, port = serve()
    result = subprocess.run([sys.executable, "-m", "gisynth", "control", "--listen", f"127.0.0.1:{port}"],
                            capture_output=True, text=True, timeout=HANG_SECONDS)
    assert result.returncode == 2
    assert result.stderr.startswith(f"gisynth: error: cannot listen on 127.0.0.1:{port}: ")
    assert result.stderr.count("\n") == 1


@pytest.fixture
def token_file(tmp_path):
    path = tmp_path / "token"
    path.write_text("s3cret-of-the-robot\n")
    return path


HELLO = {"type": "hello", "token": "s3cret-of-the-robot"}


def test_a_client_without_or_with_a_wrong_token_changes_nothing(serve, token_file, tmp_path):
    model = tmp_path / "model.json"
    process, port = serve("--token-file", str(token_file), "--model", str(model))
    saved = model.read_bytes()
    game = [START, {"type": "move"}, {"type": "environment", "action": "ae"}]
    for first in [None, {"type": "hello"}, {"type": "hello", "token": "s3cret"}, {**HELLO, "token": HELLO["token"] + "x"}]:
        client = Client(port)
        lines = ([first] if first else []) + game
        client.file.write(b"".join(json.dumps(line).encode() + b"\n" for line in lines))  # all at once
        client.file.flush()
        refused = client.receive()
        assert refused["type"] == "error", refused
        assert client.receive() == {}  # one error, then closed: nothing after the first line is read
        client.close()
    assert model.read_bytes() == saved
    client = Client(port)
    assert client.send(HELLO)["type"] == "welcome"
    assert client.send(START)["type"] == "started" and client.send({"type": "move"})["move"] == "4"
    assert client.send({"type": "environment", "action": "ae"})["switched_on"] == [["ad", "ae"]]  # not learned before
    assert client.send(HELLO)["type"] == "error"  # hello is the first line only
    client.close()
    process.send_signal(signal.SIGTERM)
    assert process.wait(timeout=HANG_SECONDS) == 0
    log = process.stderr.read().decode().splitlines()
    assert [line.rsplit(": ", 1)[1] for line in log] == ["no hello", "no token", "wrong token", "wrong token"]
    assert all(line.startswith("gisynth: warning: refused 127.0.0.1:") for line in log)


@pytest.mark.slow  # 7 s of real connections; the refusals and the served games run by default
def test_a_flood_of_connections_and_lines_leaves_the_served_games_answering(serve, token_file):
    process, port = serve("--token-file", str(token_file), "--max-clients", "4", "--max-rate", "50")
    player = Client(port)
    assert player.send(HELLO)["type"] == "welcome" and player.send(START)["type"] == "started"
    flooder = Client(port)
    assert flooder.send(HELLO)["type"] == "welcome"
    flooder.socket.setblocking(False)
    flood = (json.dumps(START).encode() + b"\n") * 2000 + b"x" * 100_000
    sent = 0
    for _ in range(200):  # until its socket is full: it never reads a reply
        try:
            sent += flooder.socket.send(flood[sent:])
        except BlockingIOError:
            break
    strangers = []
    for index in range(40):  # silent, garbage, or refused for want of a slot
        try:
            stranger = socket.create_connection(("127.0.0.1", port), timeout=10)
        except OSError:
            continue
        if index % 2:
            stranger.sendall(b"\xff" * 1000 + b"\n")
        strangers.append(stranger)
    replies = [player.send(request) for request in ({"type": "move"}, {"type": "environment", "action": "ae"},
                                                     {"type": "move"})]
    assert [reply["type"] for reply in replies] == ["move", "observed", "move"]
    assert replies[1]["switched_on"] == [["ad", "ae"]]  # the flood's starts taught the model nothing
    for stranger in strangers:
        stranger.close()
    player.close()
    flooder.close()
