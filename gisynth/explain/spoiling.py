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

from dataclasses import dataclass

import numpy as np

from gisynth.game.compiled import AGENT, Game
from gisynth.solve.attractor import layered_ranks
from gisynth.solve.counter import CounterStrategy, counter_strategy
from gisynth.solve.objective import on_states
from gisynth.solve.solution import Solution, find_initial_state, initial_states

ENDS = ("cycle", "violation", "agent-stuck", "environment-stuck")


@dataclass(frozen=True)
class Spoiling:
    """A play from a lost ``start``: ``states[i] -edges[i]-> states[i+1]``; with ``end`` "cycle"
    the last state is ``states[cycle_start]`` and the play repeats from there forever."""

    start: int
    states: tuple[int, ...]
    edges: tuple[int, ...]
    cycle_start: int | None
    end: str
    cause: str
    environment_actions: tuple[str, ...]
    factors: tuple[tuple[str, ...], ...] = ()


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


def _agent_score(game: Game, solution: Solution, counter: CounterStrategy, enabled: np.ndarray) -> np.ndarray:
    """Per state, how good it is for the agent to move there (higher is better)."""
    if counter.ranked:
        return counter.rank.astype(np.int64)
    everyone = np.ones(game.n_states, dtype=bool)
    distance = layered_ranks(game, _goal(game, solution), enabled, everyone, stuck_join=False).astype(np.int64)
    return np.where(distance >= 0, -distance, -np.int64(game.n_states) - 1)


def _names(game: Game, task_mask: np.ndarray) -> str:
    names = [game.task_states[t] for t in np.flatnonzero(task_mask)]
    return ", ".join(names[:6]) + (", ..." if len(names) > 6 else "")


def _factors(solution: Solution, actions: list[str], cycle: list[str] | None) -> tuple[tuple[str, ...], ...]:
    """The k-factors of the adversary's word along the play, for a Strictly k-Local rule."""
    adversary = solution.spec.adversary
    if adversary is None or adversary.language_class != "sl" or adversary.reads != "actions":
        return ()
    alphabet = set(adversary.alphabet or actions)
    word = ["⋊"] + [a for a in actions if a in alphabet]
    if cycle:
        word += [a for a in cycle if a in alphabet]  # once more round the cycle: the windows across its seam
    k = adversary.k
    return tuple(dict.fromkeys(tuple(word[i:i + k]) for i in range(max(len(word) - k + 1, 0))))


def _cause(game: Game, solution: Solution, play: Spoiling, moves: str) -> str:
    kind = solution.objective
    last = game.label(play.states[-1])
    if play.end == "agent-stuck":
        return f"the environment ({moves}) drives the play to a dead end: the agent cannot move at {last}"
    if play.end == "environment-stuck":
        return f"the environment ({moves}) stops at {last}, where it cannot move, and task.dead_ends is agent-loses"
    if play.end == "violation":
        task = game.task_states[int(game.components[play.states[-1], 3])]
        if not play.edges:
            return f"the avoided state is entered: the play starts in {task} at {last}"
        if not play.environment_actions:
            return f"the avoided state is entered: every move of the agent leads into {task} at {last}"
        return f"the avoided state is entered: the environment ({moves}) forces the play into {task} at {last}"
    assert solution.outcome is not None or kind == "reach"
    if kind == "reach":
        return f"the target is never reached: the environment ({moves}) keeps the play out of Attr(F) forever"
    acceptance = solution.outcome.acceptance if solution.outcome is not None else None
    assert acceptance is not None
    if kind == "buchi":
        return f"the Büchi set ({_names(game, acceptance.marks)}) is left for good: the environment ({moves}) keeps the play away from it"
    if kind == "cobuchi":
        return (f"the play never stays in the persist set ({_names(game, acceptance.marks)}): the environment ({moves}) "
                "keeps pushing it out")
    cycle = list(play.states[play.cycle_start or 0:])
    top = int(on_states(game, acceptance.priorities())[cycle].max())
    return f"the highest priority seen forever is {top}, odd: the environment ({moves}) forces it"


@dataclass(frozen=True, eq=False)
class Spoiler:
    """What every spoiling play of one solution shares: the counter-strategy and the agent's
    scores of its moves (module docstring), computed once."""

    counter: CounterStrategy
    enabled: np.ndarray
    score: np.ndarray


def spoiler(solution: Solution) -> Spoiler:
    """The counter-strategy and the agent's move scores of ``solution``."""
    game = solution.game
    counter = counter_strategy(game, solution.region, solution.outcome)
    enabled = _enabled(game, counter.edge_mask)
    return Spoiler(counter, enabled, _agent_score(game, solution, counter, enabled))


def spoiling_play(solution: Solution, start: int, shared: Spoiler | None = None) -> Spoiling:
    """The counter-strategy against the agent's best try from the lost state ``start``."""
    game = solution.game
    shared = shared or spoiler(solution)
    counter, enabled, score = shared.counter, shared.enabled, shared.score
    outcome = solution.outcome
    unsafe = on_states(game, outcome.acceptance.marks) if outcome is not None and outcome.acceptance.kind == "safety" else None
    seen: dict[int, int] = {}
    states, edges = [start], []
    q, end, cycle_start = start, "cycle", None
    while True:
        if unsafe is not None and unsafe[q]:
            end = "violation"
            break
        if q in seen:
            cycle_start = seen[q]
            break
        seen[q] = len(states) - 1
        options = [e for e in game.edges(q) if enabled[e]]
        if not options:
            end = "agent-stuck" if game.turn[q] == AGENT else "environment-stuck"
            break
        if game.turn[q] == AGENT:
            e = max(options, key=lambda f: (score[game.targets[f]], -f))
        else:
            e = int(counter.move[q]) if counter.move[q] >= 0 else options[0]
        edges.append(int(e))
        q = int(game.targets[e])
        states.append(q)
    env_edges = [e for e in edges if game.turn[game.source[e]] != AGENT]
    actions = [game.action_names[game.actions[e]] for e in env_edges]
    distinct = tuple(dict.fromkeys(actions))
    cycle_actions = None
    if cycle_start is not None:
        cycle_actions = [game.action_names[game.actions[e]] for e in edges[cycle_start:] if game.turn[game.source[e]] != AGENT]
    play = Spoiling(start, tuple(states), tuple(edges), cycle_start, end, "", distinct,
                    _factors(solution, actions, cycle_actions))
    moves = ", ".join(distinct) or "no move"
    cause = _cause(game, solution, play, moves)
    if play.factors:
        cause += "; its rule's factors: " + ", ".join(" ".join(f) for f in play.factors)
    return Spoiling(**{**play.__dict__, "cause": cause})


def explain(solution: Solution, start: str | None = None) -> list[tuple[int, Spoiling | None]]:
    """Each lost initial state with its spoiling play, or the one ``start`` names (with None
    when it is won: the solution's play is its winning play); one counter-strategy for all.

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
    shared = spoiler(solution) if starts else None
    return [(q, None if solution.region.winning[q] else spoiling_play(solution, q, shared)) for q in starts]
