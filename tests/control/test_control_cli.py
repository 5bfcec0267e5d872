"""``gisynth control`` as a subprocess (the acceptance of issue 14): it plays ``gisynth learn``'s
learning agent game for game, its model file survives a SIGKILL, and no line breaks it; its
start-up checks (in-process)."""

from __future__ import annotations

import csv
import json
import random
import signal
import subprocess
import sys

import pytest
from conftest import HANG_SECONDS
from typer.testing import CliRunner

import gisynth
from gisynth.cli import app
from gisynth.control.session_client import pipe_sender, play_session
from gisynth.learn.experiment import prepare
from gisynth.learn.model_file import load_model
from gisynth.pipeline import builtin_spec_path

GISYNTH = [sys.executable, "-m", "gisynth"]


@pytest.fixture(scope="module")
def door_setup():
    return prepare(gisynth.load_spec(builtin_spec_path()))


def controller(*options: str) -> subprocess.Popen:
    return subprocess.Popen([*GISYNTH, "control", *options], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE)


def test_300_games_against_learns_adversary_are_learns_games(door_setup, tmp_path):
    seed = 4
    process = controller("--seed", str(seed), "--model", str(tmp_path / "control.json"))
    got = play_session(pipe_sender(process.stdin, process.stdout), door_setup, seed, 300)
    process.stdin.close()
    assert process.wait(timeout=HANG_SECONDS) == 0, process.stderr.read()
    learned = subprocess.run([*GISYNTH, "--quiet", "learn", "--agent", "learning", "--seed", str(seed), "--games", "300",
                              "--save-model", str(tmp_path / "learn.json"), "--csv", str(tmp_path / "learn.csv")],
                             capture_output=True, text=True, timeout=HANG_SECONDS)
    assert learned.returncode == 0, learned.stderr
    with open(tmp_path / "learn.csv", newline="") as rows:
        games = [(row["outcome"], int(row["turns"])) for row in csv.DictReader(rows)]
    assert [(outcome, turns) for outcome, turns, _ in got] == games
    assert sum(won for *_, won in got) == 70  # learn --agent learning --seed 4 --games 300: 70 wins
    assert (tmp_path / "control.json").read_bytes() == (tmp_path / "learn.json").read_bytes()


def _learned(send, expected, states, actions, request):
    """Send ``request``; switch on in ``expected`` what its reply says learning switched on."""
    reply = send(request)
    for state, action in reply.get("switched_on", []):
        expected[states.index(state), actions.index(action)] = True
    return reply


def test_a_model_survives_sigkill_mid_game(door_setup, tmp_path):
    model = tmp_path / "model.json"
    process = controller("--seed", "1", "--model", str(model))
    h = door_setup.hypothesis
    states, actions = h.environment.states, h.environment.actions
    expected = h.static_switching()
    raw = pipe_sender(process.stdin, process.stdout)

    def send(request):
        return _learned(raw, expected, states, actions, request)

    play_session(send, door_setup, 1, 20)
    assert send({"type": "start", "agent": "1", "environment": "ad"})["type"] == "started"
    assert send({"type": "move"})["move"] == "4"
    assert not send({"type": "environment", "action": "ae"})["over"]  # mid-game
    assert expected.sum() > h.static_switching().sum()
    process.kill()
    process.wait(timeout=HANG_SECONDS)
    assert (load_model(model, h) == expected).all()
    # Killed while it may be writing: the file is the last model or the next one, never half of one.
    process = controller("--seed", "1", "--model", str(model))
    raw = pipe_sender(process.stdin, process.stdout)
    send({"type": "start", "agent": "2", "environment": "bf"})
    process.stdin.write(b'{"type": "move"}\n{"type": "environment", "action": "ef"}\n')
    process.stdin.flush()
    process.send_signal(signal.SIGKILL)
    process.wait(timeout=HANG_SECONDS)
    assert (load_model(model, h) >= expected).all()


def malformed_lines(count: int, seed: int, limit: int) -> list[bytes]:
    """``count`` lines no controller can act on before a game starts: broken bytes, broken JSON,
    wrong fields and values, requests out of turn, starts at states that do not exist, lines
    over ``limit``; none holds a newline."""
    rng = random.Random(seed)
    valid = [b'{"type": "start", "agent": "1", "environment": "ad"}', b'{"type": "move"}',
             b'{"type": "environment", "action": "ae"}', b'{"type": "end", "id": 3}']
    junk = ["null", "1.5", '"x"', "[]", "{}", "true", '{"a": 1}', "-0", "1e999", '"\\ud800"']
    kinds = [
        lambda: bytes(rng.choice(range(256)) for _ in range(rng.randint(1, 40))).replace(b"\n", b"\xff") + b"\xff",
        lambda: (line := rng.choice(valid))[:rng.randint(0, len(line) - 1)],
        lambda: rng.choice(valid)[:-1] + b', "' + rng.choice([b"x", b"type", b"agent"]) + b'": ' +
                rng.choice(junk).encode() + b"}",
        lambda: json.dumps({"type": rng.choice(["start", "environment", "fly", 7, None]),
                            rng.choice(["agent", "action", "state", "task"]): rng.choice([1, [], {}, True, ""])}).encode(),
        lambda: json.dumps({"type": "start", "agent": rng.choice(["0", "5", "ad", {"x": 1}]),
                            "environment": rng.choice(["ad", "zz", "1", {"y": True}])}).encode(),
        lambda: rng.choice([b'{"type": "move"}', b'{"type": "environment", "action": "ae"}',
                            b'{"type": "environment", "state": "bf"}']),
        lambda: rng.choice(junk).encode(),
        lambda: b"[" * rng.randint(1, 3000),
        lambda: b'{"type": "move", "id": "' + b"x" * rng.randint(limit, 2 * limit) + b'"}',
        lambda: b"",
    ]
    return [rng.choice(kinds)() for _ in range(count)]


def test_10000_malformed_lines_each_get_an_error_and_the_controller_goes_on():
    lines = malformed_lines(10_000, seed=14, limit=512)
    assert not any(b"\n" in line for line in lines)
    payload = b"\n".join(lines) + b'\n{"type": "start", "agent": "1", "environment": "ad"}\n'
    result = subprocess.run([*GISYNTH, "control", "--max-line-bytes", "512"], input=payload, capture_output=True,
                            timeout=HANG_SECONDS)
    assert result.returncode == 0, result.stderr
    replies = [json.loads(line) for line in result.stdout.splitlines()]
    assert len(replies) == len(lines) + 1
    assert all(r["type"] == "error" and r["version"] == 1 for r in replies[:-1])
    assert replies[-1]["type"] == "started" and replies[-1]["state"]["agent"] == "1"
    assert sum("longer than the limit of 512 bytes" in r["error"] for r in replies[:-1]) > 500


def control(*options: str, stdin: bytes = b""):
    """``gisynth control`` in-process (the app ``python -m gisynth`` runs): the start-up checks below
    are not about the process boundary, and a Python start costs 1.4 CPU s each."""
    return CliRunner().invoke(app, ["control", *options], input=stdin)


def test_a_bad_spec_is_one_line_and_exit_2(tmp_path):
    spec = tmp_path / "bad.yaml"
    spec.write_text("agent:\n  states: [1]\n  bogus: 2\n")
    result = control(str(spec))
    assert result.exit_code == 2
    assert result.stderr.count("\n") == 1 and result.stderr.startswith(f"{spec}:")


def test_a_model_for_another_k_is_refused_at_start_up(tmp_path):
    model = tmp_path / "m.json"
    assert control("--k", "3", "--model", str(model)).exit_code == 0
    result = control("--model", str(model))
    assert result.exit_code == 2
    assert "error: model is for class sl, k=3" in result.stderr


def test_a_tcp_limit_without_listen_is_a_warning():
    result = control("--max-clients", "3")
    assert result.exit_code == 0
    assert result.stderr == "gisynth: warning: --max-clients has no effect without --listen\n"


def test_a_model_path_too_long_for_the_file_system_is_one_line(tmp_path):
    model = tmp_path / ("m" * 300)
    result = control("--model", str(model))
    assert result.exit_code == 2
    assert result.stderr == f"{model}: error: cannot write: File name too long\n"


@pytest.mark.parametrize("value", ["99999999999999999999999", str(2**30 + 1)])
def test_a_line_limit_past_what_memory_holds_is_a_usage_error(value):
    result = control("--max-line-bytes", value, stdin=b'{"type": "move"}\n')
    assert result.exit_code == 2 and isinstance(result.exception, SystemExit)  # no traceback
    assert "--max-line-bytes" in result.stderr
