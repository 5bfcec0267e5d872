"""A play on BDDs in the reports of ``gisynth solve --from START --backend symbolic``.

Stage: ``SymbolicPlay`` (``symbolic.play``) -> the console lines and the JSON ``play``, in the
explicit report's shape: the agent's moves ``-a->``, the environment's ``=b=>``, a lasso as its
prefix and its cycle.
"""

from __future__ import annotations

from typing import Any

from gisynth.report.wording import play_text
from gisynth.symbolic.play import SymbolicPlay


def play_document(play: SymbolicPlay) -> dict[str, Any]:
    """The play in the report's JSON: each step's mover (1 the agent, 2 the environment), action
    and the state it enters, as the explicit report's ``play``."""
    steps = [{"player": 1 if play.states[i][2] else 2, "action": action,
              "state": dict(zip(("agent", "environment", "turn", "task"), play.states[i + 1]))}
             for i, action in enumerate(play.actions)]
    return {"start": dict(zip(("agent", "environment", "turn", "task"), play.states[0])), "won": play.won,
            "end": play.end, "cycle_start": play.cycle_start, "steps": steps}


def play_lines(play: SymbolicPlay) -> list[str]:
    """The play on the console: the agent's moves ``-a->``, the environment's ``=b=>``."""
    steps = [("-{}->" if play.states[i][2] else "={}=>").format(action) + f" {play.label(i + 1)}"
             for i, action in enumerate(play.actions)]
    verdict = "winning play" if play.won else "spoiling play"
    if play.cycle_start is None:
        return [f"{verdict} (symbolic, {len(steps):,} turns, then {play.end}):" + play_text(play.label(0), steps)]
    loop = play.cycle_start
    return [f"{verdict} (symbolic): prefix of {loop:,} turns:" + play_text(play.label(0), steps[:loop]),
            f"then forever, a cycle of {len(steps) - loop:,} turns:" + play_text(play.label(loop), steps[loop:], loop)]
