"""A client of the control protocol that plays ``gisynth learn``'s side of a session: the
reference client of the acceptance tests and of benchmarks/control.py.

Stage: ``LearningSetup`` + a way to send requests -> each game's outcome. It draws the starts
and the adversary's replies from the session's own streams (``learn.session.start_stream``,
``adversary_stream``), moves on the true game and cuts a game
after ``max_turns_per_game`` turns, exactly as ``Session.play_game`` does, and asks the
controller for the agent's moves. Against a controller with the same seed, the games it plays
are the games ``gisynth learn --agent learning`` plays. One difference: for an objective other
than reachability a game cut at the turn cap stays a ``timeout`` here, since judging it
(``learn.judge``) needs the agent's strategy, which the controller keeps to itself.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import IO, Any

import numpy as np

from gisynth.automata.model import build_model
from gisynth.control.controller import ControlError
from gisynth.game.compiled import AGENT
from gisynth.learn.experiment import LearningSetup
from gisynth.learn.judge import Judge
from gisynth.learn.objective import optimal_replies
from gisynth.learn.session import (
    DEAD_ENDS,
    DEFAULT_MAX_TURNS_PER_GAME,
    ENVIRONMENT_STUCK,
    RESIGNED,
    TIMEOUT,
    WIN,
    adversary_stream,
    dead_end,
    start_stream,
)

Send = Callable[[dict[str, Any]], dict[str, Any]]


def pipe_sender(requests: IO[bytes], replies: IO[bytes]) -> Send:
    """Requests written to ``requests`` (a ``gisynth control`` process's stdin), replies read from
    ``replies`` (its stdout)."""

    def send(request: dict[str, Any]) -> dict[str, Any]:
        requests.write((json.dumps(request) + "\n").encode())
        requests.flush()
        return json.loads(replies.readline())

    return send


def _expect(reply: dict[str, Any], kind: str) -> dict[str, Any]:
    if reply.get("type") != kind:
        raise ControlError(f"expected a reply of type {kind}, got {json.dumps(reply)}")
    return reply


def play_session(send: Send, setup: LearningSetup, seed: int, games: int, adversary: str = "optimal",
                 max_turns_per_game: int = DEFAULT_MAX_TURNS_PER_GAME) -> list[tuple[str, int, bool]]:
    """Play ``games`` games; return each one's (outcome, turns, won) as the session counts them."""
    true, region = setup.true_game, setup.true_region
    starts, rng = start_stream(seed), adversary_stream(seed, "learning")
    replies = (optimal_replies(true, region, setup.true_outcome) if adversary == "optimal"
               else true.turn[true.source] != AGENT)
    judge = Judge(true, setup.true_outcome)
    h = setup.hypothesis
    physical = build_model(setup.spec).environment.states  # a rule's true game names its states by history
    results = []
    for _ in range(games):
        q = int(true.initial[starts.integers(len(true.initial))])
        a, e = (int(x) for x in true.components[q, :2])
        environment = physical[int(h.stands_for[h.start[e]])]
        _expect(send({"type": "start", "agent": true.agent_states[a], "environment": environment}), "started")
        turns, outcome = 0, TIMEOUT
        while turns < max_turns_per_game:
            stuck = dead_end(true, q)
            if stuck is not None:
                outcome = stuck
                break
            if true.turn[q] == AGENT:
                reply = _expect(send({"type": "move"}), "move")
                if reply["resign"]:
                    outcome = RESIGNED
                    break
                action = true.action_names.index(reply["move"])
            else:
                lo, hi = int(true.indptr[q]), int(true.indptr[q + 1])
                options = np.flatnonzero(replies[lo:hi]) + lo
                if len(options) == 0:
                    outcome = ENVIRONMENT_STUCK
                    break
                action = int(true.actions[options[rng.integers(len(options))]])
                reply = _expect(send({"type": "environment", "action": true.action_names[action]}), "observed")
            q = int(true.targets[true.edge_labelled(q, action)])
            turns += 1
            if reply["won"] != judge.won_on_entering(q):
                raise ControlError(f"the controller says won={reply['won']} at {true.label(q)}")
            if judge.won_on_entering(q):
                outcome = WIN
                break
        _expect(send({"type": "end"}), "ended")
        won = outcome == WIN or (outcome in DEAD_ENDS and bool(region.winning[q]))
        results.append((outcome, turns, won))
    return results
