"""Repeated games between an agent and the true adversary (Sec. IV-E and the case study's algorithm).

Stage: true ``Game`` + ``Hypothesis`` -> ``AgentReport``. One turn is one move of either player.
Each agent turn: re-solve the hypothesised game only if the hypothesis changed (G^(i) is G^(0)
with a mask, eq. extendsw), resign when the current state is outside the hypothesised attractor
(condition termination), otherwise play a move of WS1*. The adversary moves on the true game.
After a win, a resignation or ``max_turns_per_game`` turns, the next game starts at a random q0
of the true Q0, the agent keeping what it learned.

A play can also end at a dead end, where the player to move has no move in the true game
(``environment-stuck``, ``agent-stuck``), or, for the blind non-learning agent, at a move the true
game does not allow (``blocked``: a closed door it did not see close). A dead end counts as won
exactly when the solved true game says so (``Region.winning`` at that state).

For an objective other than reachability (``true_outcome``) the planner plays its objective, the
optimal adversary follows ``learn.objective``, and ``learn.judge`` decides: a play cut at the turn
cap is won exactly when the agent's strategy then wins from there against every true adversary
move (else ``timeout``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from gisynth.game.compiled import AGENT, Game
from gisynth.learn.exactness import over_general
from gisynth.learn.hypothesis import Hypothesis
from gisynth.learn.judge import Judge
from gisynth.learn.learned_tier import TierGames
from gisynth.learn.objective import counter_replies, optimal_replies
from gisynth.learn.outcomes import (
    ADVERSARIES,
    AGENT_STUCK,
    AGENTS,
    BLOCKED,
    DEAD_ENDS,
    DEFAULT_MAX_TURNS_PER_GAME,
    ENVIRONMENT_STUCK,
    NO_LEARNING,
    RESIGNED,
    TIMEOUT,
    WIN,
    AgentReport,
    Move,
    Resignation,
    adversary_stream,
    agent_stream,
    dead_end,
    start_stream,
)
from gisynth.learn.planner import Planner
from gisynth.learn.switching import FactorSwitching
from gisynth.solve.attractor import Region
from gisynth.solve.objective import Outcome

if TYPE_CHECKING:
    from gisynth.learn.symbolic_planner import SymbolicModels


@dataclass
class Session:
    """One agent against the true adversary; ``run`` may be interrupted and ``report`` still works."""

    true_game: Game
    true_region: Region
    hypothesis: Hypothesis
    agent: str
    adversary: str = "optimal"
    seed: int = 0
    max_turns_per_game: int = DEFAULT_MAX_TURNS_PER_GAME
    switching: np.ndarray | None = None
    on_move: Callable[[Move | Resignation], None] | None = None
    incremental: bool = True
    no_learning: str = "replan"
    true_outcome: Outcome | None = None  # the true game solved for an objective other than reach
    tier_games: TierGames | None = None  # the tier learned: the learning agent's games by tier
    symbolic: SymbolicModels | None = None  # the agent's model on BDDs (learn --backend symbolic)
    _outcomes: list[str] = field(default_factory=list)
    _won: list[bool] = field(default_factory=list)
    _game_turns: list[int] = field(default_factory=list)
    _turns: int = 0
    _winning_starts: int = 0
    _wins_from_winning_starts: int = 0
    _identified: tuple[int, int] | None = None
    _curve: list[tuple[int, float, float]] = field(default_factory=list)
    _tier_turn: int = 0  # the turn the tier learner's hypothesis last changed

    def __post_init__(self) -> None:
        if self.agent not in AGENTS:
            raise ValueError(f"unknown agent {self.agent!r}")
        if self.adversary not in ADVERSARIES:
            raise ValueError(f"unknown adversary {self.adversary!r}")
        if self.no_learning not in NO_LEARNING:
            raise ValueError(f"unknown no-learning reading {self.no_learning!r}")
        h = self.hypothesis
        self._acceptance = None if self.true_outcome is None else self.true_outcome.acceptance
        self._judge = Judge(self.true_game, self.true_outcome)
        self._tiers = self.tier_games.learner() if self.tier_games is not None and self.agent == "learning" else None
        if self.agent == "full-knowledge":
            self.planner = Planner(self.true_game, None, None, self.true_region, self.incremental,
                                   dead_ends=self.true_region.dead_ends, acceptance=self._acceptance,
                                   outcome=self.true_outcome)
        elif self._tiers is not None and self.tier_games is not None:
            h = self.tier_games.hypothesis(self._tiers.tier)
            self._plan_on(h, self.tier_games.switching(h, self._tiers))
        else:
            sw = h.static_switching() if self.switching is None or self.agent == "no-learning" else self.switching.copy()
            self.planner = self._planner(h, sw, FactorSwitching(h, sw) if self.agent == "learning" else None)
        # The blind reading does not track the adversary: its model stays where the silent
        # action would leave it (``experiment.check_policy`` refuses it without one).
        self._blind = self.agent == "no-learning" and self.no_learning == "blind"
        self._starts = start_stream(self.seed)
        self._agent_rng = agent_stream(self.seed, self.agent)
        self._adversary_rng = adversary_stream(self.seed, self.agent)
        game = self.true_game
        if self.adversary == "optimal":
            self._replies = optimal_replies(game, self.true_region, self.true_outcome)
        elif self.adversary == "counter":
            self._replies = counter_replies(game, self.true_region, self.true_outcome)
        elif self.adversary == "random":
            self._replies = game.turn[game.source] != AGENT
        else:
            self._replies = game.actions == self._silent_action
        self._measure()
        self._record()

    def _plan_on(self, h: Hypothesis, switching: np.ndarray) -> None:
        """Plan on ``h`` (a learned tier's hypothesis) with ``switching``."""
        self.hypothesis = h
        self.planner = self._planner(h, switching, FactorSwitching(h, switching))

    def _planner(self, h: Hypothesis, switching: np.ndarray, learner: FactorSwitching | None) -> Planner:
        """The agent's model of ``h``: explicit, or on BDDs when the session has ``symbolic`` models."""
        if self.symbolic is not None:
            return self.symbolic.planner(h, switching, learner, self.true_region.dead_ends)
        return Planner(h.game, switching, learner, incremental=self.incremental,
                       dead_ends=self.true_region.dead_ends, acceptance=self._acceptance)

    def _measure(self) -> None:
        """What the identified fractions count on the hypothesis planned on, and where it starts."""
        h = self.hypothesis
        observable = np.ones(h.truth.shape, dtype=bool)
        if h.silent is not None:
            observable[:, h.silent] = False
        self._observable = observable & h.truth
        env_edges = h.game.switch[h.game.switch >= 0]
        self._edges_per_pair = np.bincount(env_edges, minlength=h.truth.size).reshape(h.truth.shape)
        self._totals = (int(self._observable.sum()), int(self._edges_per_pair[self._observable].sum()))
        if self.agent == "full-knowledge":
            self._known = list(self._totals)
            self._impossible_allowed = 0
        else:
            known = self.planner.switching & self._observable
            self._known = [int(known.sum()), int(self._edges_per_pair[known].sum())]
            self._impossible_allowed = int((self.planner.switching & h.joint.impossible).sum())
        self._plan_starts = self._map_starts()

    def _map_starts(self) -> dict[int, int]:
        """Each true initial state's counterpart in the game the agent plans on."""
        true = self.true_game
        if self.agent == "full-knowledge":
            return {int(q): int(q) for q in true.initial}
        game, start = self.hypothesis.game, self.hypothesis.start
        by_components = {tuple(int(x) for x in game.components[p]): int(p) for p in game.initial}
        mapping = {}
        for q in true.initial:
            q1, q2, c, qs = (int(x) for x in true.components[q])
            mapping[int(q)] = by_components[(q1, int(start[q2]), c, qs)]
        return mapping

    @property
    def _silent_action(self) -> int:
        silent = self.hypothesis.silent
        if silent is None:
            raise ValueError("the static adversary needs a silent action")
        return self.true_game.n_agent_actions + silent

    def _fractions(self) -> tuple[float, float]:
        (a2, g), (known_a2, known_g) = self._totals, self._known
        return (known_a2 / a2 if a2 else 1.0, known_g / g if g else 1.0)

    def _record(self) -> None:
        fractions = self._fractions()
        if not self._curve or self._curve[-1][1:] != fractions:
            self._curve.append((self._turns, *fractions))
        exact = fractions[0] == 1.0 and self._impossible_allowed == 0
        if not exact and self._tiers is not None:
            self._identified = None  # a new tier's model may allow less, or more, than the last
        if self._identified is None and exact and self.agent != "no-learning":
            # The game it happened in, counting from 1; 0 means known before the first game.
            self._identified = (self._turns, len(self._outcomes) + (1 if self._turns else 0))

    def _choose(self, options: np.ndarray) -> int:
        return int(options[self._adversary_rng.integers(len(options))])

    # The agent's side of a game, which ``play_game`` drives: the session's own planner here; a
    # remote controller's in ``control.session_client.RemoteSession``, so the loop is one.
    def _begin(self, q: int) -> None:
        """A game starts at true state ``q``."""

    def _resigns(self, p: int) -> bool:
        return not self.planner.wins(p)

    def _agent_action(self, p: int) -> int:
        return int(self.planner.game.actions[self.planner.choose(p, self._agent_rng)])  # a move of WS1*

    def _observe(self, p: int, action: int) -> list[tuple[int, int]]:
        return self.planner.observe(p, action)

    def _entered(self, q: int) -> None:
        """The play has entered true state ``q``."""

    def _won_when_cut(self, q: int, p: int) -> bool:
        return self._judge.won_when_cut(q, p, self.planner, self._silent_action if self._blind else None)

    def _end(self) -> None:
        """The game is over."""

    def play_game(self, max_turns: int | None = None) -> str:
        """Play one game from a random q0; return its outcome (one of ``OUTCOMES``)."""
        true, plan = self.true_game, self.planner
        q = int(true.initial[self._starts.integers(len(true.initial))])
        start, played, word = q, [], self._first_word(q)
        if word and self._learn(word, self._turns):
            self._record()
        plan = self.planner
        p = self._plan_starts[q]
        starts_winning = bool(self.true_region.winning[q])
        self._winning_starts += starts_winning
        self._begin(q)
        turns = 0
        outcome = TIMEOUT
        while turns < self.max_turns_per_game and (max_turns is None or self._turns < max_turns):
            switched: list[tuple[int, int]] = []
            stuck = dead_end(true, q)
            if stuck is not None:
                outcome = stuck
                break
            if true.turn[q] == AGENT:
                if self._resigns(p):
                    outcome = RESIGNED
                    if self.on_move is not None:
                        self.on_move(Resignation(q, p))
                    break
                action = self._agent_action(p)
                if true.edge_labelled(q, action) < 0:  # only a blind model plans this
                    outcome = BLOCKED
                    break
            else:
                lo, hi = int(true.indptr[q]), int(true.indptr[q + 1])
                options = np.flatnonzero(self._replies[lo:hi]) + lo
                if len(options) == 0:  # the policy has no move here (static without a silent action)
                    outcome = ENVIRONMENT_STUCK
                    break
                action = int(true.actions[self._choose(options)])
                symbol = self._symbol(p, action - true.n_agent_actions)
                rebuilt = symbol is not None and self._learn(word + [symbol], self._turns + 1)
                word += [] if symbol is None else [symbol]
                switched = [] if rebuilt else self._observe(p, action)
                for pair in switched:
                    if self._observable[pair]:
                        self._known[0] += 1
                        self._known[1] += int(self._edges_per_pair[pair])
                    self._impossible_allowed += int(self.hypothesis.joint.impossible[pair])
            if self.on_move is not None:
                self.on_move(Move(1 if true.turn[q] == AGENT else 2, action, q, p, switched[0] if switched else None,
                                  tuple(switched[1:]), None if self._tiers is None else self.hypothesis.environment))
            tracked = self._silent_action if self._blind and true.turn[q] != AGENT else action
            q = int(true.targets[true.edge_labelled(q, action)])
            played.append(action)
            if plan is not self.planner:  # a new tier: the same play, followed in its game
                plan = self.planner
                p = self._replay(start, played)
            else:
                p = int(plan.game.targets[plan.game.edge_labelled(p, tracked)])
            turns += 1
            self._turns += 1
            self._record()
            self._entered(q)
            if self._judge.won_on_entering(q):
                outcome = WIN
                break
        if outcome == TIMEOUT and self._won_when_cut(q, p):
            outcome = WIN
        self._end()
        won = outcome == WIN or (outcome in DEAD_ENDS and bool(self.true_region.winning[q]))
        self._outcomes.append(outcome)
        self._won.append(won)
        self._game_turns.append(turns)
        self._wins_from_winning_starts += starts_winning and won
        return outcome

    def _symbol(self, p: int, b: int) -> str | None:
        """What the tier learner reads of the adversary's move ``b`` at planning state ``p``
        (None: nothing, or the tier is not learned)."""
        if self._tiers is None or self.tier_games is None:
            return None
        return self.tier_games.symbol(int(self.hypothesis.stands_for[self.planner.game.components[p, 1]]), b)

    def _first_word(self, q: int) -> list[str]:
        """What the tier learner reads of a play from true state ``q`` before any move."""
        if self._tiers is None or self.tier_games is None:
            return []
        h = self.hypothesis
        return self.tier_games.first_word(int(h.stands_for[h.start[self.true_game.components[q, 1]]]))

    def _learn(self, word: list[str], turn: int) -> bool:
        """Give the tier learner the play's word so far (read at ``turn``); when its tier
        changes, plan on that tier's game and return True."""
        games, learner = self.tier_games, self._tiers
        assert games is not None and learner is not None
        before = learner.tier
        if learner.observe(tuple(word)):
            self._tier_turn = turn
        if learner.tier == before:
            return False
        h = games.hypothesis(learner.tier)
        self._plan_on(h, games.switching(h, learner))
        self._measure()
        return True

    def _replay(self, start: int, played: list[int]) -> int:
        """Where the play from true start ``start`` through ``played`` is in the game planned on."""
        game = self.planner.game
        p = self._plan_starts[start]
        for action in played:
            p = int(game.targets[game.edge_labelled(p, action)])
        return p

    def run(self, games: int, max_turns: int | None = None,
            on_game: Callable[[str, int, str], None] | None = None) -> AgentReport:
        """Play up to ``games`` games (and ``max_turns`` turns in all)."""
        while len(self._outcomes) < games and (max_turns is None or self._turns < max_turns):
            outcome = self.play_game(max_turns)
            if on_game is not None:
                on_game(self.agent, len(self._outcomes), outcome)
        return self.report()

    @property
    def won_games(self) -> tuple[bool, ...]:
        """Per game played so far, whether the agent won it (a dead end counts as the task says)."""
        return tuple(self._won)

    def report(self) -> AgentReport:
        """The tally so far (also after an interruption)."""
        fractions = self._fractions()
        curve = list(self._curve)
        if curve[-1][0] != self._turns:
            curve.append((self._turns, *fractions))
        identified = self._identified
        switching = self.planner.switching  # None for the full-knowledge agent, which plans on the truth
        wrong = None if switching is None else over_general(self.hypothesis.joint, self.hypothesis.environment, switching)
        return AgentReport(
            agent=self.agent,
            games=len(self._outcomes),
            wins=sum(self._won),
            resigned=self._outcomes.count(RESIGNED),
            timeouts=self._outcomes.count(TIMEOUT),
            environment_stuck=self._outcomes.count(ENVIRONMENT_STUCK),
            agent_stuck=self._outcomes.count(AGENT_STUCK),
            blocked=self._outcomes.count(BLOCKED),
            turns=self._turns,
            winning_starts=self._winning_starts,
            wins_from_winning_starts=self._wins_from_winning_starts,
            identified_at_turn=identified[0] if identified else None,
            identified_at_game=identified[1] if identified else None,
            curve=tuple(curve),
            outcomes=tuple(self._outcomes),
            game_turns=tuple(self._game_turns),
            solves=self.planner.solves,
            over_general=0 if wrong is None else wrong.count,
            over_general_example=wrong,
            tier=None if self._tiers is None else self._tiers.tier,
            tier_identified_at_turn=self._tier_turn if self._tiers is not None and self._tiers.identified else None,
        )

    @property
    def learned(self) -> np.ndarray | None:
        """The agent's current switching function (None for the full-knowledge agent)."""
        switching = self.planner.switching  # None for the full-knowledge agent only
        return None if switching is None else switching.copy()
