"""A client of the control protocol that plays ``gisynth learn``'s side of a session: the
reference client of the acceptance tests and of benchmarks/control.py.

Stage: ``LearningSetup`` + a way to send requests -> each game's outcome. It is a
``learn.session.Session`` of the learning agent whose agent's side is the controller: the session's
own loop draws the starts and the adversary's replies from the session's streams, moves on the
true game and cuts a game after ``max_turns_per_game`` turns, and asks the controller for the
agent's moves. Against a controller with the same seed, the games it plays are the games
``gisynth learn --agent learning`` plays. One difference: for an objective other than
reachability a game cut at the turn cap stays a ``timeout`` here, since judging it
(``learn.judge``) needs the agent's strategy, which the controller keeps to itself.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import IO, Any

from gisynth.automata.model import build_model
from gisynth.control.controller import ControlError
from gisynth.learn.experiment import LearningSetup
from gisynth.learn.outcomes import DEFAULT_MAX_TURNS_PER_GAME
from gisynth.learn.session import Session

Send = Callable[[dict[str, Any]], dict[str, Any]]


def pipe_sender(requests: IO[bytes], replies: IO[bytes]) -> Send:
    """Requests written to ``requests`` (a ``gisynth control`` process's stdin), replies read from
    ``replies`` (its stdout)."""

    def send(request: dict[str, Any]) -> dict[str, Any]:
        requests.write((json.dumps(request) + "\n").encode())
        requests.flush()
        reply: dict[str, Any] = json.loads(replies.readline())
        return reply

    return send


def _expect(reply: dict[str, Any], kind: str) -> dict[str, Any]:
    if reply.get("type") != kind:
        raise ControlError(f"expected a reply of type {kind}, got {json.dumps(reply)}")
    return reply


@dataclass
class RemoteSession(Session):
    """A session whose agent's side is a controller reached through ``send``; ``physical`` names
    the environment's states as the spec writes them (a rule's true game names its states by
    history)."""

    send: Send = field(kw_only=True)
    physical: tuple[str, ...] = field(kw_only=True)
    _reply: dict[str, Any] = field(default_factory=dict)

    def _begin(self, q: int) -> None:
        true, h = self.true_game, self.hypothesis
        a, e = (int(x) for x in true.components[q, :2])
        environment = self.physical[int(h.stands_for[h.start[e]])]
        _expect(self.send({"type": "start", "agent": true.agent_states[a], "environment": environment}), "started")

    def _resigns(self, p: int) -> bool:
        self._reply = _expect(self.send({"type": "move"}), "move")
        return bool(self._reply["resign"])

    def _agent_action(self, p: int) -> int:
        return self.true_game.action_names.index(self._reply["move"])

    def _observe(self, p: int, action: int) -> list[tuple[int, int]]:
        request = {"type": "environment", "action": self.true_game.action_names[action]}
        self._reply = _expect(self.send(request), "observed")
        return []

    def _entered(self, q: int) -> None:
        if self._reply["won"] != self._judge.won_on_entering(q):
            raise ControlError(f"the controller says won={self._reply['won']} at {self.true_game.label(q)}")

    def _won_when_cut(self, q: int, p: int) -> bool:
        return False

    def _end(self) -> None:
        _expect(self.send({"type": "end"}), "ended")


def play_session(send: Send, setup: LearningSetup, seed: int, games: int, adversary: str = "optimal",
                 max_turns_per_game: int = DEFAULT_MAX_TURNS_PER_GAME) -> list[tuple[str, int, bool]]:
    """Play ``games`` games; return each one's (outcome, turns, won) as the session counts them."""
    session = RemoteSession(setup.true_game, setup.true_region, setup.hypothesis, "learning", adversary, seed,
                            max_turns_per_game, true_outcome=setup.true_outcome, send=send,
                            physical=build_model(setup.spec).environment.states)
    report = session.run(games)
    return list(zip(report.outcomes, report.game_turns, session.won_games))
