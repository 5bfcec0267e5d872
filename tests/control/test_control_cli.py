"""``gisynth control`` as a subprocess (the acceptance of issue 14): it plays ``gisynth learn``'s
learning agent game for game, its model file survives a SIGKILL, and no line breaks it."""

from __future__ import annotations

import csv
import json
import os
import random
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from learn_adversary import pipe_sender, play_session

import gisynth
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
    got = play_session(pipe_sender(process), door_setup, seed, 300)
    process.stdin.close()
    assert process.wait(timeout=30) == 0, process.stderr.read()
    learned = subprocess.run([*GISYNTH, "--quiet", "learn", "--agent", "learning", "--seed", str(seed), "--games", "300",
                              "--save-model", str(tmp_path / "learn.json"), "--csv", str(tmp_path / "learn.csv")],
                             capture_output=True, text=True, timeout=120)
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
    raw = pipe_sender(process)

    def send(request):
        return _learned(raw, expected, states, actions, request)

    play_session(send, door_setup, 1, 20)
    assert send({"type": "start", "agent": "1", "environment": "ad"})["type"] == "started"
    assert send({"type": "move"})["move"] == "4"
    assert not send({"type": "environment", "action": "ae"})["over"]  # mid-game
    assert expected.sum() > h.static_switching().sum()
    process.kill()
    process.wait(timeout=10)
    assert (load_model(model, h) == expected).all()
    # Killed while it may be writing: the file is the last model or the next one, never half of one.
    process = controller("--seed", "1", "--model", str(model))
    raw = pipe_sender(process)
    send({"type": "start", "agent": "2", "environment": "bf"})
    process.stdin.write(b'{"type": "move"}\n{"type": "environment", "action": "ef"}\n')
    process.stdin.flush()
    process.send_signal(signal.SIGKILL)
    process.wait(timeout=10)
    assert (load_model(model, h) >= expected).all()
