"""The vocabulary a learning session speaks: its agents and adversaries, how a play ends, what each
turn and each agent reports, and the seeded random streams that ``learn``, ``control`` and
``sweep`` share (so that the same seed makes the same choices in each of them)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np

from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.game.compiled import AGENT, Game
from gisynth.learn.exactness import OverGeneral
from gisynth.limits import DEFAULT_MAX_TURNS_PER_GAME as DEFAULT_MAX_TURNS_PER_GAME

Agent = Literal["learning", "no-learning", "full-knowledge"]
AGENTS: tuple[Agent, ...] = get_args(Agent)
Adversary = Literal["optimal", "counter", "random", "static"]
ADVERSARIES: tuple[Adversary, ...] = get_args(Adversary)
NO_LEARNING = ("replan", "blind")
WIN, RESIGNED, TIMEOUT = "win", "resigned", "timeout"
ENVIRONMENT_STUCK, AGENT_STUCK, BLOCKED = "environment-stuck", "agent-stuck", "blocked"
OUTCOMES = (WIN, RESIGNED, TIMEOUT, ENVIRONMENT_STUCK, AGENT_STUCK, BLOCKED)
DEAD_ENDS = (AGENT_STUCK, ENVIRONMENT_STUCK)


def dead_end(game: Game, q: int) -> str | None:
    """``agent-stuck`` or ``environment-stuck`` when the player to move at ``q`` has no move."""
    if game.indptr[q] != game.indptr[q + 1]:
        return None
    return AGENT_STUCK if game.turn[q] == AGENT else ENVIRONMENT_STUCK


@dataclass(frozen=True)
class AgentReport:
    """What one agent did in a session; ``curve`` holds (turn, fraction identified in A2, in G)
    at the start and at every turn where the fraction changed (a step function). Identified
    means the model allows exactly the adversary's moves; ``over_general`` says how many moves
    the final model allows that the adversary cannot make (``learn.exactness``), with an example.
    With the tier learned (``learn.learned_tier``), ``tier`` is the tier learner's last tier and
    ``tier_identified_at_turn`` the turn since which it has held its last tier and grammar, when
    the data identifies them (``TierLearner.identified``; None: not yet); ``identified_at_turn``
    is then about the switching function on that tier's A2^(0) (a new tier can undo it)."""

    agent: str
    games: int
    wins: int
    resigned: int
    timeouts: int
    environment_stuck: int
    agent_stuck: int
    blocked: int
    turns: int
    winning_starts: int
    wins_from_winning_starts: int
    identified_at_turn: int | None
    identified_at_game: int | None
    curve: tuple[tuple[int, float, float], ...]
    outcomes: tuple[str, ...]
    game_turns: tuple[int, ...]
    solves: int
    over_general: int = 0
    over_general_example: OverGeneral | None = None
    tier: tuple[str, ...] | None = None
    tier_identified_at_turn: int | None = None


@dataclass(frozen=True)
class Move:
    """One turn, as reported to ``Session.on_move``: who moved, the action, the true and the
    planning states it was taken from, the adversary pair it switched on (if any) and the other
    pairs that learning its factors switched on with it; ``environment`` is the A2^(0) those
    pairs are of when the tier is learned (None: the setup's)."""

    player: int
    action: int
    true_state: int
    plan_state: int
    switched_on: tuple[int, int] | None
    also_switched_on: tuple[tuple[int, int], ...] = ()
    environment: Semiautomaton | None = None


@dataclass(frozen=True)
class Resignation:
    """The agent resigned at these states (outside its hypothesised attractor)."""

    true_state: int
    plan_state: int


def start_stream(seed: int) -> np.random.Generator:
    """Where each game starts: one stream per seed, shared by every agent (they meet the same starts)."""
    return np.random.default_rng([seed, 0])


def agent_stream(seed: int, agent: str) -> np.random.Generator:
    """The agent's tie-breaks among WS1* moves, apart from the adversary's replies, so that an
    online controller (``gisynth control --seed``) makes the choices ``gisynth learn`` makes."""
    return np.random.default_rng([seed, 1, AGENTS.index(agent)])


def adversary_stream(seed: int, agent: str) -> np.random.Generator:
    """The adversary's choices among its replies in the session of ``agent``."""
    return np.random.default_rng([seed, 2, AGENTS.index(agent)])
