"""Reports of a solved game: the JSON document and the rich console view.

Stage: ``Solution`` -> JSON text / terminal output. Order is fixed (Q0 in compile order, play in
turn order), so the same spec gives the same bytes.
"""

from __future__ import annotations

import json
from typing import Any

from rich.console import Console
from rich.table import Table

from gisynth.game.compiled import AGENT
from gisynth.pipeline import Solution

REPORT_VERSION = 1
MAX_TABLE_ROWS = 64


def play_steps(solution: Solution) -> list[dict[str, Any]]:
    """The play as a list of moves: who moved, the action, the state reached."""
    game, play = solution.game, solution.play
    if play is None:
        return []
    steps = []
    for e, q_from, q_to in zip(play.edges, play.states, play.states[1:]):
        steps.append({
            "player": 1 if game.turn[q_from] == AGENT else 2,
            "action": game.action_names[game.actions[e]],
            "state": game.describe(q_to),
        })
    return steps


def solution_json(solution: Solution) -> str:
    """The ``gisynth solve --json`` document (see docs/spec.md, "Reports")."""
    game, region = solution.game, solution.region
    document = {
        "version": REPORT_VERSION,
        "spec": solution.spec.name,
        "game": {
            "states": game.n_states,
            "transitions": game.n_transitions,
            "final_states": int(game.final.sum()),
            "attractor_states": int(region.winning.sum()),
            "max_rank": region.max_rank,
        },
        "initial_states": [
            {"agent": s.agent, "environment": s.environment, "task": s.task, "winning": s.winning, "rank": s.rank}
            for s in solution.initial_states
        ],
        "winning_fraction": solution.winning_fraction,
        "start": game.describe(solution.play.states[0]) if solution.play else None,
        "play": play_steps(solution),
    }
    if solution.objective != "reach":  # a lasso: the play repeats from move cycle_start on
        document["objective"] = solution.objective
        document["cycle_start"] = solution.cycle_start
    return json.dumps(document, indent=2, ensure_ascii=False) + "\n"


def show_solution(console: Console, solution: Solution) -> None:
    """Print the initial states (won or lost, with ranks), the winning fraction and a fastest play."""
    game = solution.game
    title = solution.spec.name or "game"
    if solution.objective == "reach":
        console.print(f"[bold]{title}[/]: {game.n_states:,} states, {game.n_transitions:,} transitions, "
                      f"attractor {int(solution.region.winning.sum()):,} states, max rank {solution.region.max_rank}")
    else:
        console.print(f"[bold]{title}[/]: {game.n_states:,} states, {game.n_transitions:,} transitions, "
                      f"{solution.objective} objective, winning region {int(solution.region.winning.sum()):,} states")
    table = Table(title="Initial states Q0", show_lines=False)
    for column in ("agent", "environment", "task", "winning", "rank"):
        table.add_column(column, justify="right" if column == "rank" else "left")
    for s in solution.initial_states[:MAX_TABLE_ROWS]:
        verdict = "[green]won[/]" if s.winning else "[red]lost[/]"
        table.add_row(s.agent, s.environment, s.task, verdict, "-" if s.rank is None else str(s.rank))
    console.print(table)
    hidden = len(solution.initial_states) - MAX_TABLE_ROWS
    if hidden > 0:
        console.print(f"... and {hidden:,} more initial states (all of them are in the --json report)")
    wins = sum(s.winning for s in solution.initial_states)
    console.print(f"winning initial states: {wins} of {len(solution.initial_states)} "
                  f"({solution.winning_fraction:.0%})")
    if solution.play is None:
        console.print("no winning play: the agent cannot force the task from any chosen initial state")
        return
    play = solution.play
    if solution.objective != "reach":
        _show_lasso(console, solution)
        return
    path = game.label(play.states[0])
    for e, q in zip(play.edges, play.states[1:]):
        path += f" -{game.action_names[game.actions[e]]}-> {game.label(q)}"
    console.print(f"fastest winning play ({play.turns} turns): {path}", soft_wrap=True)


def _path(solution: Solution, start: int, stop: int) -> str:
    game, play = solution.game, solution.play
    assert play is not None
    text = game.label(play.states[start])
    for e, q in zip(play.edges[start:stop], play.states[start + 1:stop + 1]):
        text += f" -{game.action_names[game.actions[e]]}-> {game.label(q)}"
    return text


def _show_lasso(console: Console, solution: Solution) -> None:
    """A winning play of an infinite objective: a prefix, then a cycle repeated forever."""
    play = solution.play
    assert play is not None
    loop = solution.cycle_start
    if loop is None:
        console.print(f"winning play ({play.turns} turns, the environment is then stuck): "
                      f"{_path(solution, 0, play.turns)}", soft_wrap=True)
        return
    console.print(f"winning play ({solution.objective}): prefix of {loop} turns: {_path(solution, 0, loop)}", soft_wrap=True)
    console.print(f"then forever, a cycle of {play.turns - loop} turns: {_path(solution, loop, play.turns)}",
                  soft_wrap=True)
