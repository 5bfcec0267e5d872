"""Learning sessions as the page shows them: each agent's wins game by game, the turn it
identified the adversary, and the adversary's moves in the order the learner met them, with the
moves of the hypothesis that learning each one switched on with it (its factors' other uses).

Stage: ``Experiment`` runs (``learn.experiment``) -> JSON-ready dict, for ``view.data``. A run
is traced (``trace``) before it plays, so the page needs no second session.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from gisynth.learn.experiment import Experiment, LearningSetup
from gisynth.learn.outcomes import Move, Resignation


@dataclass
class FactorLog:
    """Hears the learning agent's turns and keeps each adversary move it switched on."""

    setup: LearningSetup
    factors: list[dict[str, Any]] = field(default_factory=list)
    turns: int = 0

    def _pair(self, pair: tuple[int, int], move: Move) -> dict[str, str]:
        env = move.environment or self.setup.hypothesis.environment
        return {"state": env.states[pair[0]], "action": env.actions[pair[1]]}

    def __call__(self, agent: str, move: Move | Resignation) -> None:
        if agent != "learning" or not isinstance(move, Move):
            return
        self.turns += 1
        if move.switched_on is not None:
            self.factors.append({"turn": self.turns, "learned": self._pair(move.switched_on, move),
                                 "also": [self._pair(p, move) for p in move.also_switched_on]})


def trace(experiment: Experiment) -> FactorLog:
    """Attach a log to an experiment before it runs."""
    log = FactorLog(experiment.setup)
    experiment.on_move = log
    return log


def _run(experiment: Experiment, log: FactorLog) -> dict[str, Any]:
    report = experiment.report()
    agents = {}
    for session in experiment.sessions:
        agent = report.agents[session.agent]
        wins, total = [], 0
        for won in session.won_games:
            total += won
            wins.append(total)
        agents[session.agent] = {"games": agent.games, "wins": agent.wins, "cumulative_wins": wins,
                                 "identified_at_turn": agent.identified_at_turn,
                                 "identified_at_game": agent.identified_at_game}
    return {"seed": experiment.seed, "agents": agents, "factors": log.factors}


def learning_data(runs: Sequence[tuple[Experiment, FactorLog]]) -> dict[str, Any]:
    """The runs of one ``gisynth learn`` (one per seed), each agent's curve and the factors."""
    first = runs[0][0]
    return {"games": first.games, "adversary": first.adversary, "k": first.setup.hypothesis.k,
            "runs": [_run(experiment, log) for experiment, log in runs]}


def play_learning(setup: LearningSetup, games: int, seed: int) -> dict[str, Any]:
    """Play ``games`` games per agent with ``seed``, as ``gisynth learn`` does, for ``view --learn``."""
    experiment = Experiment(setup, seed=seed)
    log = trace(experiment)
    experiment.run(games)
    return learning_data([(experiment, log)])
