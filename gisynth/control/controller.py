"""The online learning agent: ``gisynth learn``'s learning agent, driven one message at a time.

Stage: ``Spec`` -> ``Controller`` (consumed by ``control.protocol``). The controller builds the
learner's hypothesis A2^(0) and G^(0) as ``learn.experiment.prepare`` does (the spec's adversary
class, or the class, k and tier given), plans with ``learn.planner.Planner`` (on the symbolic
backend ``learn.symbolic_planner``'s, the same answers from BDDs) and learns with
``Planner.observe`` (eq. updatesw). A ``Play`` is one game's position in G^(0); several plays (one
per TCP client) share one controller, so what any of them sees updates the one hypothesis.

The agent's tie-breaks come from ``learn.outcomes.agent_stream``: with the same seed, the same
start and the same adversary replies, the controller makes the moves ``gisynth learn --agent
learning`` makes. The controller never sees the true game: the client reports what the
environment did, and a report G^(0) cannot have (no such action there, or a move the
interaction blocks) is refused with a ``ControlError`` that leaves the play as it was.

With the tier learned (``learn.learned_tier``) the controller reads each play's word as
``gisynth learn`` does; when the tier changes it plans on that tier's G^(0) and follows every
running play there by replaying its moves from its start.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gisynth.automata.adversary import true_environment
from gisynth.automata.model import build_model
from gisynth.errors import GisynthError, did_you_mean
from gisynth.game.compiled import AGENT, Game
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.learn.hypothesis import Hypothesis, build_hypothesis
from gisynth.learn.learned_tier import needs_tier, tier_games_for
from gisynth.learn.model_file import load_model, save_model
from gisynth.learn.planner import Planner
from gisynth.learn.outcomes import DEAD_ENDS, RESIGNED, WIN, agent_stream, dead_end
from gisynth.learn.switching import FactorSwitching
from gisynth.learn.symbolic_planner import SymbolicModels
from gisynth.spec.models import Spec

StateName = str | Mapping[str, int | bool]


class ControlError(GisynthError):
    """A message the controller cannot act on; the reply names why, and the play is unchanged."""


@dataclass
class Play:
    """One game: the state of G^(0) it is at (None before a start), its turns and how it ended."""

    state: int | None = None
    turns: int = 0
    outcome: str | None = None
    origin: tuple[str, str, str] = ("", "", "")  # the start's agent, environment and task states
    history: list[int] = field(default_factory=list)  # the actions since the start
    word: list[str] = field(default_factory=list)  # what the tier learner has read of the play


def _valuation_name(values: Mapping[str, int | bool]) -> dict[str, str]:
    """A parametric state given by its variables, written as ``automata.parametric`` names them."""
    return {k: ("true" if v else "false") if isinstance(v, bool) else str(v) for k, v in values.items()}


def _parse_valuation(name: str) -> dict[str, str] | None:
    """``x=0,y=1`` -> {x: 0, y: 1} (as strings); None for a name that is not a valuation."""
    pairs = [part.partition("=") for part in name.split(",")]
    return {k: v for k, _, v in pairs} if all(sep for _, sep, _ in pairs) else None


def _resolve(given: StateName, names: tuple[str, ...], what: str) -> str:
    """The state name ``given`` stands for: a name, or a parametric player's variable values."""
    if isinstance(given, str):
        if given not in names:
            raise ControlError(f"unknown {what} state {given!r}", hint=did_you_mean(given, names))
        return given
    wanted = _valuation_name(given)
    for name in names:
        if _parse_valuation(name) == wanted:
            return name
    text = ",".join(f"{k}={v}" for k, v in wanted.items())
    raise ControlError(f"no {what} state has the values {text}", hint=did_you_mean(text, names))


class Controller:
    """The learning agent of ``gisynth learn``, shared by every play of one process.

    ``model_path``: where the learned switching function is written (atomically) after every
    update, and read from at start-up when it exists.
    """

    def __init__(self, spec: Spec, seed: int = 0, model_path: Path | None = None,
                 language_class: str | None = None, k: int | None = None, tier: tuple[str, ...] | None = None,
                 max_states: int = DEFAULT_MAX_STATES, backend: str = "explicit"):
        model = build_model(spec)
        self._symbolic = None if backend != "symbolic" else SymbolicModels(spec, model)
        self.spec = spec
        self.physical = model.environment
        truth = true_environment(spec, model.environment)
        h = build_hypothesis(model, truth, language_class, k, tier, max_states)
        self.tier_games = tier_games_for(model, truth, h, tier, max_states)
        self._tiers = None if self.tier_games is None else self.tier_games.learner()
        if model_path is not None and self.tier_games is not None:
            raise needs_tier(spec, "--model")
        self.model_path = model_path
        # os.path.exists, not Path.exists: a name too long for the file system is "not there", not a crash
        self.resumed = model_path is not None and os.path.exists(model_path)
        self._dead_ends, self._acceptance = spec.task.dead_ends, model.task.condition()
        self._plays: list[Play] = []
        if self.tier_games is not None and self._tiers is not None:
            h = self.tier_games.hypothesis(self._tiers.tier)
            self._plan_on(h, self.tier_games.switching(h, self._tiers))
        else:
            self._plan_on(h, load_model(model_path, h) if model_path is not None and self.resumed else h.static_switching())
        self.rng: np.random.Generator = agent_stream(seed, "learning")
        self.games = 0

    def _plan_on(self, h: Hypothesis, switching: np.ndarray) -> None:
        """Plan on ``h`` with ``switching`` (the planner's own array: learning updates it in place)."""
        self.hypothesis, self.switching = h, switching
        learner = FactorSwitching(h, switching)
        self.planner = (Planner(h.game, switching, learner, dead_ends=self._dead_ends, acceptance=self._acceptance)
                        if self._symbolic is None else self._symbolic.planner(h, switching, learner, self._dead_ends))
        game = h.game
        self._env_names = tuple(self.physical.states[int(u)] for u in h.stands_for)
        self._starts: dict[tuple[str, str], list[int]] = {}
        for p in game.initial:
            a, u = (int(x) for x in game.components[p, :2])
            self._starts.setdefault((game.agent_states[a], self._env_names[u]), []).append(int(p))

    def _learn(self, word: list[str]) -> bool:
        """Give the tier learner a play's word so far; when its tier changes, plan on that tier's
        game, follow every running play there, and return True."""
        if self._tiers is None or self.tier_games is None:
            return False
        before = self._tiers.tier
        self._tiers.observe(tuple(word))
        if self._tiers.tier == before:
            return False
        h = self.tier_games.hypothesis(self._tiers.tier)
        self._plan_on(h, self.tier_games.switching(h, self._tiers))
        game = self.game
        for play in self._plays:
            if play.state is None:
                continue
            a, e, task = play.origin
            p = next(s for s in self._starts[(a, e)] if game.task_states[game.components[s, 3]] == task)
            for action in play.history:
                p = int(game.targets[game.edge_labelled(p, action)])
            play.state = p
        return True

    @property
    def game(self) -> Game:
        """G^(0), the game the controller plans on."""
        return self.hypothesis.game

    def describe(self, p: int) -> dict[str, str]:
        """A state of G^(0) by names: the agent's, the environment's (physical) and the task's."""
        a, u, c, s = (int(x) for x in self.game.components[p])
        return {"agent": self.game.agent_states[a], "environment": self._env_names[u],
                "task": self.game.task_states[s], "turn": "agent" if c == AGENT else "environment"}

    def switched_on(self) -> list[list[str]]:
        """The switched-on moves of A2^(i) as [state, action] names, in table order."""
        env = self.hypothesis.environment
        return [[env.states[u], env.actions[b]] for u, b in zip(*np.nonzero(self.switching))]

    def start(self, play: Play, agent: StateName, environment: StateName, task: str | None = None) -> dict[str, object]:
        """Start ``play`` at the initial state of G^(0) with these names (the task state may be left out)."""
        game = self.game
        a = _resolve(agent, game.agent_states, "agent")
        e = _resolve(environment, tuple(self.physical.states), "environment")
        candidates = self._starts.get((a, e), [])
        if task is not None:
            candidates = [p for p in candidates if game.task_states[game.components[p, 3]] == task]
        if len(candidates) != 1:
            known = sorted({f"({n[0]}, {n[1]})" for n in self._starts})
            what = f"({a}, {e}" + (f", task {task})" if task is not None else ")")
            if not candidates:
                raise ControlError(f"{what} is not an initial state", hint=did_you_mean(f"({a}, {e})", known))
            tasks = ", ".join(game.task_states[game.components[p, 3]] for p in candidates)
            raise ControlError(f"{what} is the start of several games: give the task state ({tasks})")
        self.games += 1
        p = candidates[0]
        play.state, play.turns, play.outcome, play.history = p, 0, None, []
        play.origin = (a, e, game.task_states[game.components[p, 3]])
        if play not in self._plays:
            self._plays.append(play)
        if self.tier_games is not None:
            play.word = self.tier_games.first_word(int(self.hypothesis.stands_for[game.components[p, 1]]))
            if play.word and self._learn(play.word):
                p = play.state
        return {"state": self.describe(p), "winning": self.planner.wins(p), "rank": self.planner.rank(p),
                **self._ending(play, p)}

    def _at(self, play: Play, turn: int) -> int:
        if play.state is None:
            raise ControlError("no game is running: send a start first")
        if play.outcome is not None:
            raise ControlError(f"the game is over ({play.outcome}): send a start for the next one")
        if int(self.game.turn[play.state]) != turn:
            raise ControlError("it is the environment's turn: report its action" if turn == AGENT
                               else "it is the agent's turn: ask for its move")
        return play.state

    def _ending(self, play: Play, p: int) -> dict[str, object]:
        """Whether the game is over at ``p``, the play's state: a reachability task done, or a dead
        end in G^(0). A play of any other objective goes on until the client ends it."""
        game = self.game
        if play.outcome is None and self.planner.reach and game.final[p]:
            play.outcome = WIN
        elif play.outcome is None:
            play.outcome = dead_end(game, p)
        won = play.outcome == WIN or (play.outcome in DEAD_ENDS and self.planner.wins(p))
        return {"won": won, "over": play.outcome is not None, "outcome": play.outcome}

    def move(self, play: Play) -> dict[str, object]:
        """The agent's move at ``play``'s state (a move of WS1*), or its resignation outside the
        hypothesised attractor (condition termination)."""
        p = self._at(play, AGENT)
        plan = self.planner
        if not plan.wins(p):
            play.outcome = RESIGNED
            return {"move": None, "rank": -1, "resign": True, "state": self.describe(p), **self._ending(play, p)}
        rank = plan.rank(p)
        e = plan.choose(p, self.rng)
        q = play.state = int(self.game.targets[e])
        play.turns += 1
        play.history.append(int(self.game.actions[e]))
        return {"move": self.game.action_names[int(self.game.actions[e])], "rank": rank, "resign": False,
                "state": self.describe(q), **self._ending(play, q)}

    def _action_reaching(self, p: int, state: StateName) -> int:
        """The environment action from ``p`` whose move enters the physical state ``state``."""
        game = self.game
        name = _resolve(state, tuple(self.physical.states), "environment")
        actions = [int(game.actions[e]) for e in game.edges(p)
                   if self._env_names[int(game.components[game.targets[e], 1])] == name]
        if not actions:
            raise ControlError(f"the environment cannot reach {name} from {self.describe(p)['environment']}")
        if len(actions) > 1:
            names = ", ".join(game.action_names[b] for b in actions)
            raise ControlError(f"several actions reach {name} from {self.describe(p)['environment']}: {names}; "
                               "report the action")
        return actions[0]

    def observe(self, play: Play, action: str | None = None, state: StateName | None = None) -> dict[str, object]:
        """Take the environment's move (its action, or the state it reached) and learn from it."""
        p = self._at(play, 1 - AGENT)
        game = self.game
        if action is None:
            if state is None:
                raise ControlError("give the environment's action or the state it reached")
            b = self._action_reaching(p, state)
        else:
            env_actions = game.action_names[game.n_agent_actions:]
            if action not in env_actions:
                raise ControlError(f"unknown environment action {action!r}", hint=did_you_mean(action, env_actions))
            b = game.n_agent_actions + env_actions.index(action)
        where = self.describe(p)
        if game.edge_labelled(p, b) < 0:
            u = int(self.hypothesis.stands_for[game.components[p, 1]])
            if self.physical.next[u, b - game.n_agent_actions] < 0:
                raise ControlError(f"the environment has no action {game.action_names[b]} from {where['environment']}")
            raise ControlError(f"{game.action_names[b]} is blocked at (agent {where['agent']}, environment "
                               f"{where['environment']}): the interaction allows no such move")
        env = self.hypothesis.environment
        q = int(game.targets[game.edge_labelled(p, b)])
        play.history.append(b)
        symbol = None if self.tier_games is None else self.tier_games.symbol(
            int(self.hypothesis.stands_for[game.components[p, 1]]), b - game.n_agent_actions)
        play.word += [] if symbol is None else [symbol]
        rebuilt = symbol is not None and self._learn(play.word)  # a new tier: the play, moved on, is in its game
        switched = [] if rebuilt else self.planner.observe(p, b)
        if rebuilt and play.state is not None:  # a running play: _learn followed it
            game, q = self.game, play.state
        play.state = q
        play.turns += 1
        if switched and self.model_path is not None:
            try:
                save_model(self.model_path, self.hypothesis, self.switching, self.spec.name)
            except GisynthError as error:
                raise ControlError(f"{game.action_names[b]} taken and learned, but the model was not saved: "
                                   f"{error}") from None
        return {"action": game.action_names[b], "switched_on": [[env.states[u], env.actions[c]] for u, c in switched],
                "state": self.describe(q), **self._ending(play, q)}

    def end(self, play: Play) -> dict[str, object]:
        """End ``play`` (the client's decision: a timeout, a win it saw, a new task)."""
        outcome = play.outcome
        turns = play.turns
        play.state, play.turns, play.outcome = None, 0, None
        return {"outcome": outcome, "turns": turns, "games": self.games}
