"""A learning session as the page shows it: each agent's wins game by game, the turn it
identified the adversary, and the adversary's factors in the order the learner met them, with
the moves of the hypothesis each one switched on.

Stage: ``Experiment`` (``learn.experiment``) -> JSON-ready dict, for ``view.data``.
"""

from __future__ import annotations

from typing import Any

from gisynth.learn.experiment import Experiment, LearningSetup
from gisynth.learn.session import Move, Resignation

def _pair(setup: LearningSetup, pair: tuple[int, int]) -> dict[str, str]:
    env = setup.hypothesis.environment
    return {"state": env.states[pair[0]], "action": env.actions[pair[1]]}


def learning_data(setup: LearningSetup, games: int, seed: int, adversary: str = "optimal") -> dict[str, Any]:
    """Play ``games`` games per agent with ``seed`` (as ``gisynth learn`` does) and keep what the
    page draws."""
    factors: list[dict[str, Any]] = []
    turns = {"learning": 0}

    def hear(agent: str, move: Move | Resignation) -> None:
        if agent != "learning" or not isinstance(move, Move):
            return
        turns["learning"] += 1
        if move.switched_on is not None:
            factors.append({"turn": turns["learning"], "learned": _pair(setup, move.switched_on),
                            "also": [_pair(setup, p) for p in move.also_switched_on]})

    experiment = Experiment(setup, seed=seed, adversary=adversary, on_move=hear)
    report = experiment.run(games)
    agents = {}
    for session in experiment.sessions:
        name, agent = session.agent, report.agents[session.agent]
        wins, total = [], 0
        for won in session.won_games:
            total += won
            wins.append(total)
        agents[name] = {"games": agent.games, "wins": agent.wins, "cumulative_wins": wins,
                        "identified_at_turn": agent.identified_at_turn,
                        "identified_at_game": agent.identified_at_game}
    return {"games": games, "seed": seed, "adversary": adversary, "agents": agents, "factors": factors,
            "k": setup.hypothesis.k}
