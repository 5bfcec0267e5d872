"""The kinds of repair, and the re-solves that check a set of changes (``explain.repairs`` searches them).

Stage: ``Solution`` -> per kind, the candidate changes by name and whether a set of them wins a
state. Every try is a re-solve of a game compiled once, under an edge mask or with a relaxed
target or lost set, never a recompile per try:

* ``forbid``: environment actions whose edges are switched off everywhere, on the solution's
  game (under its own mask, the switching mask a learner uses, eq. extendsw, if it has one);
* ``drop``: targets dropped from a ``visit_all`` task: the agent wins once its task state holds
  the targets left (F relaxed on the solution's game). ``visit_in_order`` is not relaxed: its
  task state counts the targets visited in order, so skipping an inner one is a new automaton;
* ``allow``: avoided states the agent may enter after all: the game compiled once more without
  the ``avoid`` set, the states still avoided marked lost (``Game.lost``) and their edges off;
* ``add``: agent moves through doors of the spec's ``world`` (its physical model) that the
  agent's ``links`` lack: the game compiled once more with those links, their edges off but
  for the doors a try adds. Only doors neither of whose moves the agent already has by name;
* ``switch``: the environment's move b at its state q2, switched off (the switching mask's pairs
  sw(q2, b) = 0, eq. extendsw), on the solution's game: for a Strictly 2-Local rule over actions
  named by the states they enter (the door game's), each pair is the 2-factor "q2 b".

The last two map a state of the solution's game to the other game by its components' names
(an initial state in an avoided room: by the other game's initial state of the same rooms).
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from gisynth.arrays import narrowest_int, readonly
from gisynth.automata.acceptance import Acceptance
from gisynth.automata.conditions import task_states
from gisynth.automata.model import Model, build_model
from gisynth.automata.task import build_task
from gisynth.errors import GisynthError
from gisynth.game.compiled import AGENT, ENVIRONMENT, Game
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.game.true_game import compile_game
from gisynth.solve.attractor import attractor
from gisynth.solve.objective import on_states, solve_objective
from gisynth.solve.solution import Solution
from gisynth.spec.expand import expand_transitions


class Resolver:
    """Re-solves ``game`` (default the solution's, under its own edge mask if it has one) with
    some changes made; ``acceptance`` None is reach (F, or the target a try gives). ``solves``
    counts the re-solves of this resolver and of those it derives for other kinds of change;
    a game compiled for those has at most ``max_states`` states (``--max-states``)."""

    def __init__(self, solution: Solution, game: Game | None = None, acceptance: Acceptance | None = None,
                 count: list[int] | None = None, max_states: int = DEFAULT_MAX_STATES):
        self.solution = solution
        self.max_states = max_states  # for the games the ``allow`` and ``add`` kinds compile
        own = game is None
        self.game = solution.game if game is None else game
        self.acceptance = (None if solution.outcome is None else solution.outcome.acceptance) if own else acceptance
        self.mask = None
        if own:
            self.mask = solution.region.edge_mask if solution.outcome is None else solution.outcome.edge_mask
        self.environment_edge = self.game.turn[self.game.source] != AGENT
        # each edge's action if the environment's, else one past the last: a try's mask is one lookup
        past = len(self.game.action_names)
        wide = narrowest_int(past + 1)  # cast first: np.where would wrap ``past`` into int8
        self._environment_action = np.where(self.environment_edge, self.game.actions.astype(wide, copy=False),
                                            wide(past))
        self._count = [0] if count is None else count

    @property
    def solves(self) -> int:
        return self._count[0]

    @solves.setter
    def solves(self, value: int) -> None:
        self._count[0] = value

    def derived(self, game: Game, acceptance: Acceptance | None) -> Resolver:
        """A resolver of another game of the same spec, counting into this one's ``solves``."""
        return Resolver(self.solution, game, acceptance, self._count, self.max_states)

    def won(self, state: int, edge_mask: np.ndarray | None = None, target: np.ndarray | None = None,
            game: Game | None = None) -> bool:
        """Whether ``state`` is won on ``game`` (default this resolver's) with only ``edge_mask``'s
        edges and, for reach, ``target`` as F."""
        game = self.game if game is None else game
        dead_ends = self.solution.region.dead_ends
        self.solves += 1
        if self.mask is not None:
            edge_mask = self.mask if edge_mask is None else edge_mask & self.mask
        if self.acceptance is None:
            return bool(attractor(game, target, edge_mask=edge_mask, dead_ends=dead_ends).winning[state])
        assert target is None
        return bool(solve_objective(game, self.acceptance, edge_mask, dead_ends=dead_ends).winning[state])

    def wins(self, state: int, forbidden: frozenset[int]) -> bool:
        """Whether ``state`` is won once the environment's edges of ``forbidden`` actions are off."""
        keep = np.ones(len(self.game.action_names) + 1, dtype=bool)  # the last: the agent's edges
        keep[list(forbidden)] = False
        return self.won(state, keep[self._environment_action])


@dataclass(frozen=True)
class Kind:
    """The candidates of one kind of change, by name, and whether a set of them (indices into
    ``names``) wins a state of the solution's game."""

    kind: str
    names: tuple[str, ...]
    wins: Callable[[int, frozenset[int]], bool]


def _actions_on(game: Game, edges: np.ndarray) -> list[int]:
    """The action ids that label some of ``edges``, in the spec's order (a count, not a sort:
    the game may have 10^7 edges)."""
    return np.flatnonzero(np.bincount(game.actions[edges], minlength=len(game.action_names))).tolist()


def forbid(resolver: Resolver, monotone: bool) -> Kind | None:
    """Environment actions to forbid; when winning is monotone, only those the environment has
    at a state the agent loses: forbidding a move where the agent wins already cannot help."""
    solution, game = resolver.solution, resolver.game
    ids = _actions_on(game, resolver.environment_edge)
    if monotone:
        winning = solution.region.winning if solution.outcome is None else solution.outcome.winning
        lost_edge = resolver.environment_edge & ~np.asarray(winning, dtype=bool)[game.source]
        ids = _actions_on(game, lost_edge)
    return Kind("forbid", tuple(game.action_names[a] for a in ids),
                lambda q, chosen: resolver.wins(q, frozenset(ids[i] for i in chosen)))


def drop(resolver: Resolver, monotone: bool) -> Kind | None:
    """visit_all targets to drop, as a relaxed F (module docstring)."""
    solution = resolver.solution
    if solution.outcome is not None or solution.spec.task.visit_all is None:
        return None
    task = build_model(solution.spec).task
    if task.visited is None or not task.parts:
        return None
    game = solution.game
    visited = on_states(game, task.visited)
    alive = game.turn == ENVIRONMENT
    if task.lost is not None:
        alive &= ~on_states(game, task.lost)
    full = (1 << len(task.parts)) - 1

    def wins(q: int, chosen: frozenset[int]) -> bool:
        required = full & ~sum(1 << i for i in chosen)
        return resolver.won(q, target=alive & ((visited & required) == required))

    return Kind("drop", task.parts, wins)


def _mapper(game: Game, other: Game) -> Callable[[int], int | None]:
    """``_same_state`` from ``game`` to ``other``, once per state (each try of a search asks again)."""
    known: dict[int, int | None] = {}

    def same(q: int) -> int | None:
        if q not in known:
            known[q] = _same_state(game, other, q)
        return known[q]

    return same


def _compiled(resolver: Resolver, model: Model) -> Resolver | None:
    """A resolver of ``model``'s game, or None where it does not compile (over the state limit)."""
    try:
        game = compile_game(model, resolver.max_states)
    except GisynthError:
        return None
    condition = model.task.condition()
    return resolver.derived(game, None if condition.kind == "reach" else condition)


def _same_state(game: Game, other: Game, q: int) -> int | None:
    """The state of ``other`` with ``game``'s state ``q``'s names; for an initial state of ``q``'s
    rooms and turn that ``other`` names no such way (its task state), ``other``'s only one."""
    d = game.describe(q)
    if d["agent"] not in other.agent_states or d["environment"] not in other.environment_states:
        return None
    rooms = (other.agent_states.index(str(d["agent"])), other.environment_states.index(str(d["environment"])), d["turn"])
    if d["task"] in other.task_states:
        key = np.array(rooms + (other.task_states.index(str(d["task"])),))
        hit = np.flatnonzero((other.components[:] == key).all(axis=1))
    else:
        hit = other.initial[(other.components[other.initial, :3] == np.array(rooms)).all(axis=1)]
        hit = hit if q in game.initial else hit[:0]
    return int(hit[0]) if len(hit) == 1 else None


def allow(resolver: Resolver, monotone: bool) -> Kind | None:
    """Avoided states the agent may enter after all (module docstring)."""
    solution = resolver.solution
    spec = solution.spec
    if spec.task.avoid is None or resolver.mask is not None:
        return None
    model = build_model(spec)
    bad = task_states(spec, model.agent, "avoid")
    base = _compiled(resolver, replace(model, task=build_task(spec, model.agent, model.environment, avoid=False)))
    if base is None:
        return None
    ids = np.flatnonzero(bad)
    same = _mapper(solution.game, base.game)
    agent_of = base.game.components[:, 0]
    final = base.game.final

    def wins(q: int, chosen: frozenset[int]) -> bool:
        state = same(q)
        if state is None:
            return False
        still = bad.copy()
        still[ids[list(chosen)]] = False
        lost = still[agent_of]
        game = copy.copy(base.game)  # its cached arrays kept; Game.lost is a cached property, seeded here
        game.__dict__["lost"] = readonly(lost) if lost.any() else None
        target = (final & ~lost) if base.acceptance is None else None
        return base.won(state, ~lost[game.source], target, game)

    return Kind("allow", tuple(model.agent.states[i] for i in ids), wins)


def add(resolver: Resolver, monotone: bool) -> Kind | None:
    """Agent moves through the world's doors its links lack (module docstring)."""
    solution = resolver.solution
    spec = solution.spec
    if spec.world is None or spec.agent.vars is not None or resolver.mask is not None:
        return None
    have = {(t.source, t.action) for t in expand_transitions(spec.agent, "agent")}
    used = set(spec.agent.links) | {u for t in spec.agent.transitions for u in t.uses}
    doors = {name: door.between for name, door in spec.world.doors.items()
             if name not in used and set(door.between) <= set(spec.agent.states)
             and (door.between[0], door.between[1]) not in have and (door.between[1], door.between[0]) not in have}
    if not doors:
        return None
    agent_spec = spec.agent.model_copy(update={"links": dict(spec.agent.links) | doors})
    wider = _compiled(resolver, build_model(spec.model_copy(update={"agent": agent_spec})))
    if wider is None:
        return None
    game = wider.game
    names = tuple(doors)
    agent_index = {name: i for i, name in enumerate(game.agent_states)}
    action_index = {name: a for a, name in enumerate(game.action_names[:game.n_agent_actions])}
    same = _mapper(solution.game, game)
    door_of = np.full(game.n_transitions, -1, dtype=np.int64)
    source_agent = game.components[game.source, 0]
    for k, (one, other) in enumerate(doors.values()):
        for at, entered in ((one, other), (other, one)):
            door_of[(source_agent == agent_index[at]) & (game.actions == action_index[entered])] = k

    def wins(q: int, chosen: frozenset[int]) -> bool:
        state = same(q)
        on = np.zeros(len(names) + 1, dtype=bool)
        on[[-1, *chosen]] = True  # -1: every edge but the doors' (door_of[e] == -1)
        return state is not None and wider.won(state, on[door_of])

    return Kind("add", names, wins)


def switch(resolver: Resolver, monotone: bool) -> Kind | None:
    """The environment's moves at one of its states to switch off (``q2``, ``b``): the switching
    mask's pairs, finer than ``forbid``'s actions everywhere; for a Strictly 2-Local rule over
    actions named by the states they enter, its 2-factors. When winning is monotone, only the
    pairs the environment has at a state the agent loses."""
    solution, game = resolver.solution, resolver.game
    edges = resolver.environment_edge
    if monotone:
        winning = solution.region.winning if solution.outcome is None else solution.outcome.winning
        edges = edges & ~np.asarray(winning, dtype=bool)[game.source]
    pairs = np.flatnonzero(np.bincount(game.switch[edges], minlength=1)).tolist()
    m1, m2 = game.n_agent_actions, game.n_environment_actions
    names = tuple(f"{game.action_names[m1 + pair % m2]} at {game.environment_states[pair // m2]}" for pair in pairs)
    shape = len(game.environment_states) * m2

    def wins(q: int, chosen: frozenset[int]) -> bool:
        on = np.ones(shape, dtype=bool)
        on[[pairs[i] for i in chosen]] = False
        return resolver.won(q, game.switch_mask(on))

    return Kind("switch", names, wins) if pairs else None


BUILDERS: tuple[Callable[[Resolver, bool], Kind | None], ...] = (forbid, drop, allow, add, switch)
