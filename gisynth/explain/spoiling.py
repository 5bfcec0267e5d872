"""Spoiling plays: the counter-strategy against the agent's best try, from a lost state.

Stage: ``Solution`` (+ a start) -> ``Spoiling``, consumed by ``report.solution`` (``gisynth
solve --explain``). The environment plays its counter-strategy (``solve.counter``); the agent
cannot win, so its "best try" is a relaxation, documented in docs/explain.md:

* where the environment's objective has ranks (avoid, persist tasks), the agent takes the move
  of highest rank: the one that keeps the violation (or the push out of the set) furthest away;
* otherwise it heads for its goal (F, the Büchi set, the even priorities) as if the environment
  helped: the move of least distance to the goal in the game where every move is the agent's.

Ties go to the lowest edge (the spec's action order). The play stops where a state repeats (a
lasso: prefix, then a cycle forever), in an unsafe state (the avoided state entered) or at a dead
end. The cause is one line: what the environment blocks and with which of its moves, and, for a
spec whose adversary follows a Strictly k-Local rule, the k-factors of its word the play uses.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from gisynth.game.compiled import AGENT, Game
from gisynth.explain.lassos import best_steps, distances, lassos, walk
from gisynth.solve.counter import CounterStrategy, counter_strategy
from gisynth.solve.gr1_counter import Memory
from gisynth.solve.objective import on_states
from gisynth.solve.solution import Solution, find_initial_state, initial_states

ENDS = ("cycle", "violation", "agent-stuck", "environment-stuck")


@dataclass(eq=False)
class Spoiling:
    """A play from a lost ``start`` of ``length`` turns: ``states[i] -edges[i]-> states[i+1]``;
    with ``end`` "cycle" the last state is ``states[cycle_start]`` and the play repeats from
    there forever. The states and edges are walked from the shared arrays when first asked."""

    start: int
    length: int
    cycle_start: int | None
    end: str
    cause: str
    environment_actions: tuple[str, ...]
    factors: tuple[tuple[str, ...], ...]
    shared: Spoiler = field(repr=False)

    @cached_property
    def _walked(self) -> tuple[tuple[int, ...], tuple[int, ...]]:
        shared = self.shared
        states, edges = walk(shared.game, shared.step, self.start * shared.memory.size, self.length)
        return tuple(shared.memory.states(states).tolist()), tuple(shared.memory.edges(edges).tolist())

    @property
    def states(self) -> tuple[int, ...]:
        return self._walked[0]

    @property
    def edges(self) -> tuple[int, ...]:
        return self._walked[1]


def _enabled(game: Game, mask: np.ndarray | None) -> np.ndarray:
    return np.ones(game.n_transitions, dtype=bool) if mask is None else np.asarray(mask, dtype=bool)


def _goal(game: Game, solution: Solution) -> np.ndarray:
    """The states the agent heads for when the environment has no ranks to dodge."""
    if solution.outcome is None:
        return np.asarray(game.final, dtype=bool)
    acceptance = solution.outcome.acceptance
    if acceptance.kind == "parity":
        even: np.ndarray = on_states(game, acceptance.priorities()) % 2 == 0
        return even
    return on_states(game, acceptance.marks)


def _agent_score(game: Game, goal: np.ndarray, counter: CounterStrategy, enabled: np.ndarray) -> np.ndarray:
    """Per state, how good it is for the agent to move there (higher is better)."""
    if counter.ranked:
        return counter.rank.astype(np.int64)
    distance = distances(game, goal, enabled)
    return np.where(distance >= 0, -distance, -np.int64(game.n_states) - 1)


def _names(game: Game, task_mask: np.ndarray) -> str:
    names = [game.task_states[t] for t in np.flatnonzero(task_mask)]
    return ", ".join(names[:6]) + (", ..." if len(names) > 6 else "")


def _factors(solution: Solution, play: Spoiling) -> tuple[tuple[str, ...], ...]:
    """The k-factors of the adversary's word along the play, for a Strictly k-Local rule (a walk
    of the play: the rules' games are small)."""
    adversary = solution.spec.adversary
    assert adversary is not None
    game = solution.game
    actions = [game.action_names[game.actions[e]] for e in play.edges if game.turn[game.source[e]] != AGENT]
    alphabet = set(adversary.alphabet or actions)
    word = ["⋊"] + [a for a in actions if a in alphabet]
    if play.cycle_start is not None:  # once more round the cycle: the windows across its seam
        cycle = play.edges[play.cycle_start:]
        word += [game.action_names[game.actions[e]] for e in cycle
                 if game.turn[game.source[e]] != AGENT and game.action_names[game.actions[e]] in alphabet]
    k = adversary.k
    return tuple(dict.fromkeys(tuple(word[i:i + k]) for i in range(max(len(word) - k + 1, 0))))


def _cause(game: Game, solution: Solution, shared: Spoiler, end: str, last: int, length: int, top: int,
           moves: str | None) -> str:
    """The cause line of a play that ends (or cycles) so, from its last state and the
    environment's moves it uses (None: none)."""
    kind = solution.objective
    named = moves or "no move"
    if end == "agent-stuck":
        return f"the environment ({named}) drives the play to a dead end: the agent cannot move at {game.label(last)}"
    if end == "environment-stuck":
        return f"the environment ({named}) stops at {game.label(last)}, where it cannot move, and task.dead_ends is agent-loses"
    if end == "violation":
        task = game.task_states[int(game.components[last, 3])]
        if not length:
            return f"the avoided state is entered: the play starts in {task} at {game.label(last)}"
        if moves is None:
            return f"the avoided state is entered: every move of the agent leads into {task} at {game.label(last)}"
        return f"the avoided state is entered: the environment ({named}) forces the play into {task} at {game.label(last)}"
    if kind == "reach":
        return f"the target is never reached: the environment ({named}) keeps the play out of Attr(F) forever"
    if kind == "buchi":
        return f"the Büchi set ({shared.goal_names}) is left for good: the environment ({named}) keeps the play away from it"
    if kind == "cobuchi":
        return (f"the play never stays in the persist set ({shared.goal_names}): the environment ({named}) "
                "keeps pushing it out")
    if kind == "gr1":
        return (f"the patrol's round ({shared.goal_names}) is seen only finitely often: the environment ({named}) "
                "keeps the play away from it while it sees every assumption (task.assume) again and again")
    return f"the highest priority seen forever is {top}, odd: the environment ({named}) forces it"


@dataclass(frozen=True, eq=False)
class Spoiler:
    """What every spoiling play of one solution shares, as arrays over its game, computed once:
    the counter-strategy, the agent's scores of its moves (module docstring), the edge each
    state plays (``step``, -1 where the play ends) and how a play ending there ends (``ends``,
    an index into ``ENDS``). They are over ``game``: the solution's, or against GR(1) its product
    with the environment's counter (``memory``, which leads back to the solution's states)."""

    game: Game
    memory: Memory
    counter: CounterStrategy
    enabled: np.ndarray
    score: np.ndarray
    step: np.ndarray
    ends: np.ndarray
    value: np.ndarray | None
    goal_names: str


def spoiler(solution: Solution) -> Spoiler:
    """The counter-strategy, the agent's move scores and both players' moves of ``solution``."""
    counter = counter_strategy(solution.game, solution.region, solution.outcome)
    memory = counter.memory or Memory(solution.game)
    game = memory.game
    enabled = _enabled(game, counter.edge_mask)
    score = _agent_score(game, memory.lift(_goal(solution.game, solution)), counter, enabled)
    step = best_steps(game, enabled, score)  # the agent's best try; the environment's first move
    countered = (counter.move >= 0) & (game.turn != AGENT)
    step = np.where(countered, counter.move, step)  # but for its counter-strategy's, where it wins
    ends = np.where(game.turn == AGENT, ENDS.index("agent-stuck"), ENDS.index("environment-stuck")).astype(np.int8)
    outcome = solution.outcome
    if outcome is not None and outcome.acceptance.kind == "safety":
        unsafe = on_states(game, outcome.acceptance.marks)
        step[unsafe] = -1
        ends[unsafe] = ENDS.index("violation")
    value = None
    goal_names = ""
    if outcome is not None and outcome.acceptance.kind == "parity":
        value = on_states(game, outcome.acceptance.priorities())
    elif outcome is not None:
        goal_names = _names(solution.game, outcome.acceptance.marks)
    return Spoiler(game, memory, counter, enabled, score, step, ends, value, goal_names)


def _distinct_rows(table: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct rows of ``table`` and each row's index among them (as ``np.unique(axis=0)``,
    by one lexsort of the columns: the structured sort that does is many times slower)."""
    order = np.lexsort(table.T[::-1])
    ordered = table[order]
    new = np.ones(len(table), dtype=bool)
    new[1:] = (ordered[1:] != ordered[:-1]).any(axis=1)
    which = np.empty(len(table), dtype=np.int64)
    which[order] = np.cumsum(new) - 1
    return ordered[new], which


def _plays(solution: Solution, starts: list[int], shared: Spoiler) -> list[Spoiling]:
    """The spoiling plays of ``starts``, walked together (``explain.lassos``); the cause of a
    cycle reads only the environment's moves and the top priority, so it is worded once for
    each distinct pair of them."""
    game = solution.game
    found = lassos(shared.game, shared.step, np.array(starts, dtype=np.int64) * shared.memory.size, shared.value)
    width = found.used.shape[1]
    used = np.where(np.arange(width) < found.n_used[:, None], found.used, -1)
    rows, which = _distinct_rows(np.column_stack([used, found.top]))
    m1, names = game.n_agent_actions, game.action_names
    moves = [tuple(names[m1 + a] for a in row[:-1] if a >= 0) for row in rows.tolist()]
    cycle_causes = [_cause(game, solution, shared, "cycle", -1, 1, top, ", ".join(m) or None)
                    for m, top in zip(moves, rows[:, -1].tolist())]
    sl = _sl_rule(solution)
    plays = []
    lasts = shared.memory.states(found.last).tolist()  # the solution's states, the product's for ``ends``
    for q, length, cycle, end_at, last, row in zip(starts, found.length.tolist(), found.cycle_start.tolist(),
                                                   found.last.tolist(), lasts, which.tolist()):
        if cycle >= 0:
            play = Spoiling(q, length, cycle, "cycle", cycle_causes[row], moves[row], (), shared)
        else:
            end = ENDS[shared.ends[end_at]]
            cause = _cause(game, solution, shared, end, last, length, -1, ", ".join(moves[row]) or None)
            play = Spoiling(q, length, None, end, cause, moves[row], (), shared)
        if sl:
            factors = _factors(solution, play)
            if factors:
                play = Spoiling(q, length, play.cycle_start, play.end, play.cause + "; its rule's factors: "
                                + ", ".join(" ".join(f) for f in factors), play.environment_actions, factors, shared)
        plays.append(play)
    return plays


def _sl_rule(solution: Solution) -> bool:
    adversary = solution.spec.adversary
    return adversary is not None and adversary.language_class == "sl" and adversary.reads == "actions"


def spoiling_play(solution: Solution, start: int, shared: Spoiler | None = None) -> Spoiling:
    """The counter-strategy against the agent's best try from the lost state ``start``."""
    return _plays(solution, [start], shared or spoiler(solution))[0]


def explain(solution: Solution, start: str | None = None) -> list[tuple[int, Spoiling | None]]:
    """Each lost initial state with its spoiling play, or the one ``start`` names (with None
    when it is won: the solution's play is its winning play); one counter-strategy for all,
    every play walked over its arrays together.

    Raises
    ------
    SolveError
        If ``start`` names no initial state.
    """
    if start is not None:
        starts = [find_initial_state(initial_states(solution.game, solution.region), start).state]
    else:
        initial = solution.game.initial
        starts = [int(q) for q in initial[~solution.region.winning[initial]]]
    won = solution.region.winning[starts].tolist()
    lost = [q for q, w in zip(starts, won) if not w]
    plays = iter(_plays(solution, lost, spoiler(solution)) if lost else [])
    return [(q, None if w else next(plays)) for q, w in zip(starts, won)]
