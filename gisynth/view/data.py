"""What the HTML page shows, as plain JSON-ready data: the summary, the world, the initial states
with their verdicts, the plays, the strategy and (optionally) a learning session.

Stage: ``Solution`` (+ ``Model``, + an ``ExperimentReport``) -> dict. Everything here is drawn from
the same solution ``gisynth solve`` reports, so the page states what ``solve`` states; the page
(``view.html``) only lays it out. Lists past a documented size are cut to a sample, and the data
says how many there were, so a page for a game of 10^6 states stays small and quick to open.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from gisynth.automata.model import Model
from gisynth.errors import GisynthError
from gisynth.explain.spoiling import Spoiler, spoiler, spoiling_play
from gisynth.game.compiled import AGENT, Game
from gisynth.pipeline import agent_grid, world_of
from gisynth.solve.objective import lasso
from gisynth.solve.solution import InitialStates, Solution, find_initial_state
from gisynth.solve.strategies import agent_moves
from gisynth.solve.strategy import Play, fastest_play
from gisynth.view.html import page_name
from gisynth.view.world import cells_of_names, cells_of_variables, grid_world, rooms_world

MAX_INITIAL_ROWS = 20_000
"""Initial states listed (and used by the heat map); past it, the first ones in compile order."""
MAX_STRATEGY_ROWS = 5_000
"""Rows of the strategy table; past it, the first ones in state order."""
MAX_PLAYS = 12
"""Plays stepped on the page: the chosen start's, then other initial states' in compile order."""
MAX_POSITIONS = 50_000
"""Agent-turn states the heat map can colour; past it, the first ones in state order."""
MAX_GRAPH_STATES = 400
"""Game states drawn when the world is the game graph; past it, the nearest to Q0 by rank."""



def _states(game: Game, q: int) -> dict[str, Any]:
    d = game.describe(q)
    return {"agent": d["agent"], "environment": d["environment"], "turn": int(d["turn"]), "task": d["task"]}


def _blocked(game: Game, model: Model, q: int) -> list[str]:
    """The agent's moves its own automaton allows at q that the environment's state blocks."""
    if game.turn[q] != AGENT:
        return []
    a = int(game.components[q, 0])
    lo, hi = int(game.indptr[q]), int(game.indptr[q + 1])
    present = {game.action_names[x] for x in game.actions[lo:hi]}
    agent = model.agent
    names = [agent.actions[x] for x in agent.enabled(a)] if a < agent.n_states else []
    return [name for name in names if name not in present]


def _play_data(game: Game, model: Model, states: Sequence[int], edges: Sequence[int], cycle_start: int | None,
               end: str, cause: str | None = None) -> dict[str, Any]:
    steps = [{"player": 1 if game.turn[q] == AGENT else 2, "action": game.action_names[game.actions[e]],
              "blocked": _blocked(game, model, q), "state": _states(game, int(game.targets[e]))}
             for e, q in zip(edges, states)]
    return {"start": _states(game, states[0]), "start_blocked": _blocked(game, model, states[0]),
            "steps": steps, "end": end, "cycle_start": cycle_start, "cause": cause}


def _winning_play(solution: Solution, model: Model, q: int) -> dict[str, Any]:
    """The play ``solve`` would report from a won q: the fastest (reach) or a lasso."""
    game = solution.game
    if solution.outcome is None:
        play: Play = fastest_play(game, solution.region, q)
        cycle_start = None
    else:
        found = lasso(game, solution.outcome, q)
        play, cycle_start = found.play, found.cycle_start
    end = "cycle" if cycle_start is not None else ("dead-end" if play.dead_end else "task")
    return _play_data(game, model, play.states, play.edges, cycle_start, end)


def _spoiling_play(solution: Solution, model: Model, q: int, shared: Spoiler | None) -> dict[str, Any]:
    """The environment's spoiling play from a lost q, as ``solve --explain`` gives it."""
    found = spoiling_play(solution, q, shared)
    return _play_data(solution.game, model, found.states, found.edges, found.cycle_start,
                      f"spoiled-{found.end}", found.cause)


def _plays(solution: Solution, model: Model, start: str | None) -> list[dict[str, Any]]:
    """The chosen start's play first (``--from``, else solve's), then others', winning ones first:
    a won start's winning play, a lost one's spoiling play (one counter-strategy for all)."""
    rows = solution.initial_states
    game = solution.game
    if start is not None:
        assert isinstance(rows, InitialStates)  # the pipeline's solutions carry InitialStates
        first = find_initial_state(rows, start).state
    elif solution.play is not None:
        first = solution.play.states[0]
    else:
        first = int(game.initial[0]) if len(game.initial) else -1
    won = np.asarray(solution.region.winning[game.initial], dtype=bool)
    order = [first] + [int(q) for q in game.initial[won] if int(q) != first]
    order += [int(q) for q in game.initial[~won] if int(q) != first]
    chosen = order[:MAX_PLAYS] if first >= 0 else []
    shared = spoiler(solution) if any(not solution.region.winning[q] for q in chosen) else None
    plays = []
    for q in chosen:
        winning = bool(solution.region.winning[q])
        play = _winning_play(solution, model, q) if winning else _spoiling_play(solution, model, q, shared)
        plays.append({"from": _states(game, q), "winning": winning, "play": play})
    return plays


def _initial_rows(solution: Solution) -> list[list[Any]]:
    game, region = solution.game, solution.region
    q = game.initial[:MAX_INITIAL_ROWS]
    c = game.components[q]
    win = np.asarray(region.winning[q], dtype=bool)
    rank = np.where(win, region.rank[q], -1)
    dead = np.asarray(getattr(solution.initial_states, "by_dead_end", np.zeros(len(game.initial), dtype=bool)))
    return [[game.agent_states[int(a)], game.environment_states[int(e)], game.task_states[int(s)], bool(w),
             int(r) if r >= 0 else None, bool(d)]
            for (a, e, _, s), w, r, d in zip(c.tolist(), win.tolist(), rank.tolist(), dead[:len(q)].tolist())]


def _positions(solution: Solution) -> dict[str, Any]:
    """Every reachable state where the agent moves, as (agent, environment, task, rank) indices
    into the game's name tables (rank -1: lost, None-ranked winners get 0): the heat map."""
    game, region = solution.game, solution.region
    q = np.flatnonzero(game.turn == AGENT)
    total = len(q)
    q = q[:MAX_POSITIONS]
    c = game.components[q]
    win = np.asarray(region.winning[q], dtype=bool)
    rank = np.where(win, np.maximum(region.rank[q], 0), -1)
    return {"total": total, "agent": list(game.agent_states), "environment": list(game.environment_states),
            "task": list(game.task_states),
            "rows": np.stack([c[:, 0], c[:, 1], c[:, 3], rank], axis=1).astype(np.int64).tolist()}


def _strategy(solution: Solution) -> dict[str, Any]:
    game = solution.game
    edges = agent_moves(game, solution.region, solution.outcome)
    states = np.flatnonzero(edges >= 0)
    rows = []
    for q in states[:MAX_STRATEGY_ROWS].tolist():
        d = game.describe(q)
        rank = int(solution.region.rank[q])
        rows.append([d["agent"], d["environment"], d["task"], game.action_names[game.actions[edges[q]]],
                     _states(game, int(game.targets[edges[q]]))["agent"], rank if rank >= 0 else None])
    return {"total": int(len(states)), "rows": rows}


def _graph(solution: Solution) -> dict[str, Any]:
    """The game graph near Q0 (breadth first), each state with its rank, for specs with no map."""
    game = solution.game
    seen: dict[int, int] = {}
    frontier = [int(q) for q in game.initial]
    while frontier and len(seen) < MAX_GRAPH_STATES:
        nxt: list[int] = []
        for q in frontier:
            if q in seen or len(seen) >= MAX_GRAPH_STATES:
                continue
            seen[q] = len(seen)
            nxt.extend(int(t) for t in game.targets[game.indptr[q]:game.indptr[q + 1]])
        frontier = nxt
    nodes = [{"label": game.label(q), "turn": int(game.turn[q]), "winning": bool(solution.region.winning[q]),
              "rank": int(solution.region.rank[q]) if solution.region.rank[q] >= 0 else None,
              "initial": False} for q in seen]
    for q in game.initial.tolist():
        if q in seen:
            nodes[seen[q]]["initial"] = True
    edges = [[seen[q], seen[int(t)], game.action_names[game.actions[e]]]
             for q in seen for e, t in zip(range(int(game.indptr[q]), int(game.indptr[q + 1])),
                                           game.targets[game.indptr[q]:game.indptr[q + 1]].tolist())
             if int(t) in seen]
    return {"kind": "graph", "total": game.n_states, "nodes": nodes, "edges": edges}


def _task_cells(solution: Solution, model: Model) -> dict[str, list[str]]:
    """Agent states the task names: goals (reach, visit, patrol, persist) and avoided ones. A
    goal written as a condition (a parametric agent's ``reach: "r == 0"``) is where the agent
    stands on the moves that enter F from another task state."""
    task = model.spec.task
    goals: list[str] = []
    for names in (task.reach, task.visit_all, task.visit_in_order, task.patrol, task.persist):
        if isinstance(names, tuple):
            goals.extend(names)
    if isinstance(task.reach, str):  # the agent's states on the moves that enter F
        game = solution.game
        task_state = game.components[:, 3]
        entering = game.final[game.targets] & (task_state[game.targets] != task_state[game.source])
        goals.extend(game.agent_states[a] for a in np.unique(game.components[game.targets[entering], 0]))
    avoid = task.avoid if isinstance(task.avoid, tuple) else ()
    return {"goal": sorted(set(goals)), "avoid": sorted(set(avoid))}


def world_data(solution: Solution, model: Model) -> dict[str, Any]:
    """The map (grid specs, ``r{R}c{C}`` state names, or a parametric agent with two integer
    variables: row and column), the rooms (a ``world:`` or the door
    world the hybrid layer uses), or else the game graph."""
    marks = _task_cells(solution, model)
    grid = agent_grid(model.spec)
    if grid is not None:
        return grid_world(grid.map, model, marks)
    cells = cells_of_names(model.agent.states) or cells_of_variables(model.agent)
    if cells is not None:
        return grid_world(None, model, marks, cells)
    try:
        world = world_of(model)
    except GisynthError:
        return _graph(solution)
    return rooms_world(world, model, marks)


def page_data(solution: Solution, model: Model, start: str | None = None,
              learning: dict[str, Any] | None = None) -> dict[str, Any]:
    """Everything the page shows (module docstring); ``start`` as ``solve --from`` takes it."""
    game = solution.game
    won = int(np.count_nonzero(solution.region.winning[game.initial]))
    rank = solution.region.rank
    summary = {"name": page_name(model.spec), "description": model.spec.description or "",
               "objective": solution.objective, "states": game.n_states, "transitions": game.n_transitions,
               "initial": len(game.initial), "winning": won,
               "region": int(np.count_nonzero(solution.region.winning)),
               "max_rank": int(rank.max()) if solution.outcome is None and len(rank) else None,
               "dead_ends": model.spec.task.dead_ends}
    return {"summary": summary, "world": world_data(solution, model), "initial_states": _initial_rows(solution),
            "initial_total": len(game.initial), "positions": _positions(solution), "plays": _plays(solution, model, start),
            "strategy": _strategy(solution), "learning": learning,
            "limits": {"initial": MAX_INITIAL_ROWS, "strategy": MAX_STRATEGY_ROWS, "plays": MAX_PLAYS,
                       "positions": MAX_POSITIONS, "graph": MAX_GRAPH_STATES}}
