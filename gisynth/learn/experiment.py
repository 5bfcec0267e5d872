"""A learning experiment: the same spec, seed and adversary for each chosen agent, one
``Session`` each, optionally repeated over consecutive seeds.

Stage: ``Spec`` -> ``ExperimentReport``. The true game and the hypothesis are compiled once and
shared by every session and every seed. The true game is the physical environment, or, when the
spec writes the adversary's rule, the product the rule allows (``automata.adversary``), compiled with the
interaction evaluated on its physical states. The true game is solved for the task's objective
(``learn.objective``): the attractor for reachability, ``solve_objective`` for the others.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from gisynth.automata.adversary import true_environment
from gisynth.automata.model import build_model
from gisynth.errors import LearnError, diagnostic
from gisynth.game.compiled import Game
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.game.true_game import compile_game
from gisynth.learn.hypothesis import Hypothesis, build_hypothesis
from gisynth.learn.learned_tier import TierGames, needs_tier, tier_games_for
from gisynth.learn.objective import solve_truth
from gisynth.learn.outcomes import AGENTS, DEFAULT_MAX_TURNS_PER_GAME, AgentReport, Move, Resignation
from gisynth.learn.session import Session
from gisynth.solve.attractor import Region
from gisynth.solve.objective import Outcome
from gisynth.spec.models import Spec

if TYPE_CHECKING:
    from gisynth.learn.symbolic_planner import SymbolicModels


@dataclass(frozen=True, eq=False)
class LearningSetup:
    """The true game with its winning region (the attractor, for reach) and the agent's
    precompiled hypothesis; ``true_outcome`` is the true game solved for an objective other
    than reach (None for reach); ``tier_games`` is set when the learning agent learns the tier
    (``learn.learned_tier``; ``hypothesis`` is then the one on every symbol, where it starts)."""

    spec: Spec
    true_game: Game
    true_region: Region
    hypothesis: Hypothesis
    true_outcome: Outcome | None = None
    tier_games: TierGames | None = None
    symbolic: SymbolicModels | None = None  # the agents' models on BDDs (``learn.symbolic_planner``)


def prepare(spec: Spec, max_states: int = DEFAULT_MAX_STATES, language_class: str | None = None,
            k: int | None = None, tier: tuple[str, ...] | None = None, backend: str = "explicit") -> LearningSetup:
    """Compile the true game and G^(0) once (for the spec's class, or the class, k, tier given);
    on the ``symbolic`` backend the agents plan on G^(0) as BDDs, the true game staying explicit.

    Raises ``LearnError`` for a GR(1) task (once the adversary is known, as ``check`` reports it):
    its assumptions read the spec's environment states, which the learner's hypothesis does not have.
    """
    model = build_model(spec)
    game = compile_game(model, max_states)
    truth = true_environment(spec, model.environment)
    hypothesis = build_hypothesis(model, truth, language_class, k, tier, max_states)
    if spec.task.assume is not None:
        raise LearnError("learning on a GR(1) task (task.assume) is not supported yet: the assumptions read the "
                         "environment's states, which the learner's hypothesis does not have",
                         spec.source.locate(("task", "assume")), "solve it with gisynth solve, or drop task.assume")
    symbolic = None
    if backend == "symbolic":
        from gisynth.learn.symbolic_planner import SymbolicModels
        symbolic = SymbolicModels(spec, model)
        symbolic.compiled(hypothesis)
    region, outcome = solve_truth(game, model.task.condition(), spec.task.dead_ends)
    return LearningSetup(spec, game, region, hypothesis, outcome, tier_games_for(model, truth, hypothesis, tier, max_states),
                         symbolic)


def check_policy(spec: Spec, setup: LearningSetup, adversary: str, no_learning: str = "replan") -> None:
    """Refuse a policy the spec cannot play: ``--adversary static`` stays put with the silent
    action, and ``--no-learning blind`` keeps its model where the silent action leaves it.

    Raises ``LearnError`` naming the environment's ``silent`` line.
    """
    if setup.hypothesis.silent is not None:
        return
    where = spec.source.locate(("environment", "silent"))
    if adversary == "static":
        raise LearnError("--adversary static stays put with the silent action, and the environment has none "
                         "(silent: null)", where, "use --adversary optimal or random, or give the environment a silent action")
    if no_learning == "blind":
        raise LearnError("--no-learning blind keeps its model where the silent action leaves it, and the environment "
                         "has none (silent: null)", where, "use --no-learning replan")


def assumption_warnings(spec: Spec, language_class: str | None = None, k: int | None = None,
                        tier: tuple[str, ...] | None = None) -> list[str]:
    """One warning line for each override that assumes less than, or other than, the class the
    spec declares for its adversary: the learner may then never identify it (``learn.exactness``)."""
    adversary = spec.adversary
    if adversary is None:
        return []
    declared = adversary.language_class
    cost = "the agent may learn a model that allows moves the adversary never makes"
    if language_class is not None and language_class != declared:
        return [diagnostic("warning", f"--class {language_class} is not the class the spec declares for its "
                           f"adversary ({declared}): {cost}", spec.source.locate(("adversary", "class")))]
    warnings = []
    if k is not None and k < adversary.k:
        warnings.append(diagnostic("warning", f"--k {k} is below the k the spec declares for its adversary "
                                   f"({adversary.k}): {cost}", spec.source.locate(("adversary", "k"))))
    if tier is not None and declared == "tsl" and set(tier) != set(adversary.tier or ()):
        warnings.append(diagnostic("warning", f"--tier {','.join(tier)} is not the tier the spec declares for its "
                                   f"adversary ({','.join(adversary.tier or ())}): {cost}",
                                   spec.source.locate(("adversary", "tier"))))
    return warnings


@dataclass(frozen=True)
class ExperimentReport:
    """One seed's reports, one per agent, in the order of ``AGENTS``."""

    seed: int
    games: int
    adversary: str
    max_turns_per_game: int
    agents: dict[str, AgentReport]
    interrupted: bool = False
    no_learning: str = "replan"


@dataclass
class Experiment:
    """Runs the chosen agents for one seed; ``report`` works after an interruption too."""

    setup: LearningSetup
    agents: Sequence[str] = AGENTS
    seed: int = 0
    adversary: str = "optimal"
    max_turns_per_game: int = DEFAULT_MAX_TURNS_PER_GAME
    initial_switching: np.ndarray | None = None
    no_learning: str = "replan"
    sessions: list[Session] = field(default_factory=list)
    interrupted: bool = False
    on_move: Callable[[str, Move | Resignation], None] | None = None
    """Hears every turn of every agent's session with the agent's name (a page or a trace)."""
    games: int = 0

    def run(self, games: int, max_turns: int | None = None,
            on_game: Callable[[str, int, str], None] | None = None) -> ExperimentReport:
        self.games = games
        s = self.setup
        if s.tier_games is not None and self.initial_switching is not None and "learning" in self.agents:
            raise needs_tier(s.tier_games.spec, "an initial switching function (a full or loaded model)")
        for agent in self.agents:
            session = Session(s.true_game, s.true_region, s.hypothesis, agent, self.adversary, self.seed,
                              self.max_turns_per_game, self.initial_switching, no_learning=self.no_learning,
                              true_outcome=s.true_outcome, tier_games=s.tier_games, symbolic=s.symbolic)
            if self.on_move is not None:
                session.on_move = lambda move, agent=agent, hear=self.on_move: hear(agent, move)
            self.sessions.append(session)
            session.run(games, max_turns, on_game)
        return self.report()

    def report(self) -> ExperimentReport:
        return ExperimentReport(self.seed, self.games, self.adversary, self.max_turns_per_game,
                                {s.agent: s.report() for s in self.sessions}, self.interrupted, self.no_learning)

    @property
    def learned(self) -> np.ndarray | None:
        """The learning agent's switching function, if it played."""
        for session in self.sessions:
            if session.agent == "learning":
                return session.learned
        return None
