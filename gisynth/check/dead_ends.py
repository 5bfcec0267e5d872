"""The dead-end finding of ``gisynth check``: reachable game states where a player cannot move.

Stage: ``Spec`` + compiled ``Game`` -> ``Finding`` values. A dead end decides the play by a rule
(``task.dead_ends``, docs/spec.md "Dead ends") rather than by the task, which is legitimate but
rarely what a spec means, so it is a warning that counts them and names one.
"""

from __future__ import annotations

import numpy as np

from gisynth.check.findings import WARNING, Finding
from gisynth.game.compiled import AGENT, ENVIRONMENT, Game
from gisynth.solve.attractor import PAPERS_RULE
from gisynth.solve.dead_ends import dead_end_states
from gisynth.spec.models import Spec


def _states(count: int) -> str:
    return f"{count:,} reachable game state leaves" if count == 1 else f"{count:,} reachable game states leave"


def dead_end_findings(spec: Spec, game: Game) -> list[Finding]:
    """A warning for the environment's dead ends and one for the agent's, each with an example."""
    stuck = dead_end_states(game)
    rule = spec.task.dead_ends
    findings = []
    for turn, section, column in ((ENVIRONMENT, "environment", 1), (AGENT, "agent", 0)):
        states = np.flatnonzero(stuck & (game.turn == turn))
        if len(states) == 0:
            continue
        q = int(states[0])
        index = int(game.components[q, column])
        where = spec.source.locate((section, "states", index))
        if turn == ENVIRONMENT:
            verdict = "wins" if rule == PAPERS_RULE else "loses"
            message = (f"{_states(len(states))} the environment without a move, e.g. {game.label(q)}; "
                       f"task.dead_ends: {rule}: the agent {verdict} there")
            hint = ("set task.dead_ends: agent-loses if the task must be done, or give the environment a move there"
                    if rule == PAPERS_RULE else "give the environment a move there, e.g. a silent action")
        else:
            message = f"{_states(len(states))} the agent without a move, e.g. {game.label(q)}: the agent loses there"
            hint = f"give the agent a move from state {game.agent_states[index]!r}"
        findings.append(Finding(WARNING, message, where, hint))
    return findings
