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
from gisynth.solve.dead_ends import dead_end_states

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


def play_end(solution: Solution) -> str | None:
    """How the play ends: ``task`` (in F), ``dead-end`` (the environment cannot move), or None."""
    if solution.play is None:
        return None
    return "dead-end" if solution.play.dead_end else "task"


def dead_end_counts(solution: Solution) -> dict[str, int]:
    """The reachable states outside F where the agent / the environment has no move."""
    game = solution.game
    stuck = dead_end_states(game)
    agent = int((stuck & (game.turn == AGENT)).sum())
    return {"agent": agent, "environment": int(stuck.sum()) - agent}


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
            {"agent": s.agent, "environment": s.environment, "task": s.task, "winning": s.winning, "rank": s.rank,
             "by_dead_end": s.by_dead_end}
            for s in solution.initial_states
        ],
        "winning_fraction": solution.winning_fraction,
        "start": game.describe(solution.play.states[0]) if solution.play else None,
        "play": play_steps(solution),
        "play_end": play_end(solution),
    }
    document["game"]["dead_ends"] = region.dead_ends
    document["game"]["dead_end_states"] = dead_end_counts(solution)
    return json.dumps(document, indent=2, ensure_ascii=False) + "\n"


def show_solution(console: Console, solution: Solution) -> None:
    """Print the initial states (won or lost, with ranks), the winning fraction and a fastest play."""
    game = solution.game
    title = solution.spec.name or "game"
    console.print(f"[bold]{title}[/]: {game.n_states:,} states, {game.n_transitions:,} transitions, "
                  f"attractor {int(solution.region.winning.sum()):,} states, max rank {solution.region.max_rank}")
    table = Table(title="Initial states Q0", show_lines=False)
    for column in ("agent", "environment", "task", "winning", "rank"):
        table.add_column(column, justify="right" if column == "rank" else "left")
    for s in solution.initial_states[:MAX_TABLE_ROWS]:
        won = "[yellow]won by a dead end[/]" if s.by_dead_end else "[green]won[/]"
        verdict = won if s.winning else "[red]lost[/]"
        table.add_row(s.agent, s.environment, s.task, verdict, "-" if s.rank is None else str(s.rank))
    console.print(table)
    hidden = len(solution.initial_states) - MAX_TABLE_ROWS
    if hidden > 0:
        console.print(f"... and {hidden:,} more initial states (all of them are in the --json report)")
    wins = sum(s.winning for s in solution.initial_states)
    by_dead_end = sum(s.by_dead_end for s in solution.initial_states)
    console.print(f"winning initial states: {wins} of {len(solution.initial_states)} "
                  f"({solution.winning_fraction:.0%})"
                  + (f", {by_dead_end} of them only because the environment can get stuck" if by_dead_end else ""))
    show_dead_ends(console, solution)
    if solution.play is None:
        console.print("no winning play: the agent cannot force the task from any chosen initial state")
        return
    play = solution.play
    path = game.label(play.states[0])
    for e, q in zip(play.edges, play.states[1:]):
        path += f" -{game.action_names[game.actions[e]]}-> {game.label(q)}"
    if play.dead_end:
        path += " (the environment cannot move: the play ends in a dead end, the task not done)"
    console.print(f"fastest winning play ({play.turns} turns): {path}", soft_wrap=True)


def show_dead_ends(console: Console, solution: Solution) -> None:
    """One line when some reachable state has no move: how many, and the rule that decides them."""
    counts = dead_end_counts(solution)
    if not any(counts.values()):
        return
    rule = solution.region.dead_ends
    verdict = ("won by the agent (the paper's rule)" if rule == "agent-wins" else "lost by the agent")
    console.print(f"[yellow]dead ends[/]: {_states(counts['environment'], 'environment')} and "
                  f"{_states(counts['agent'], 'agent')} have no move; task.dead_ends: {rule}: "
                  f"a stuck environment is {verdict}, a stuck agent loses")


def _states(count: int, player: str) -> str:
    return f"{count:,} {player} state" + ("" if count == 1 else "s")
