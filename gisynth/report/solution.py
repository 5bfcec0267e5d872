"""Reports of a solved game: the JSON document and the rich console view.

Stage: ``Solution`` -> JSON text / terminal output. Order is fixed (Q0 in compile order, play in
turn order), so the same spec gives the same bytes.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from typing import Any

import numpy as np
from rich.console import Console
from rich.table import Table

from gisynth.game.compiled import AGENT
from gisynth.report.columns import Choice, Const, Ints, json_strings, text_chunks
from gisynth.report.wording import counted, play_text
from gisynth.solve.dead_ends import dead_end_states, won_by_dead_ends
from gisynth.solve.solution import InitialStates, Solution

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


def by_dead_end(solution: Solution) -> np.ndarray:
    """Per initial state, whether it is won only because the environment can get stuck: one
    extra solve of the objective under ``agent-loses``, made once however many reports ask
    (``InitialStates.by_dead_end``)."""
    rows = solution.initial_states
    if isinstance(rows, InitialStates):
        return rows.by_dead_end
    acceptance = None if solution.outcome is None else solution.outcome.acceptance
    won: np.ndarray = won_by_dead_ends(solution.game, solution.region, acceptance)[solution.game.initial]
    return won


def _initial_states_json(solution: Solution) -> Iterator[bytes | bytearray]:
    """The ``initial_states`` list as ``json.dumps(indent=2)`` lays it out inside the report,
    written from the arrays and streamed (``report.columns``): millions of starts take a second,
    not minutes."""
    game, rows = solution.game, solution.initial_states
    if not len(rows):
        yield b"[]"
        return
    q = game.initial
    c = game.components[q]
    win = np.asarray(solution.region.winning[q], dtype=bool)
    ranked = win & (solution.region.rank[q] >= 0)  # an infinite objective's winners have no rank
    escaped = [json_strings(names) for names in (game.agent_states, game.environment_states, game.task_states)]
    last = np.zeros(len(q), dtype=bool)
    last[-1] = True
    yield b"[\n"
    yield from text_chunks([
        Const(b'    {\n      "agent": '), Choice(c[:, 0], escaped[0]), Const(b',\n      "environment": '),
        Choice(c[:, 1], escaped[1]), Const(b',\n      "task": '), Choice(c[:, 3], escaped[2]),
        Const(b',\n      "winning": '), Choice(win.astype(np.int64), [b"false", b"true"]), Const(b',\n      "rank": '),
        Ints(solution.region.rank[q], ranked), Const(b"null", ~ranked), Const(b',\n      "by_dead_end": '),
        Choice(by_dead_end(solution).astype(np.int64), [b"false", b"true"]),
        Const(b"\n    },\n", ~last), Const(b"\n    }\n", last),
    ], len(q))
    yield b"  ]"


def _members(document: dict[str, Any]) -> str:
    """The members of ``document`` as ``json.dumps(indent=2)`` writes them at the top level."""
    return json.dumps(document, indent=2, ensure_ascii=False)[2:-2]


def solution_json(solution: Solution) -> str:
    """The ``gisynth solve --json`` document (see docs/spec.md, "Reports"): ``solution_json_chunks``, joined."""
    return b"".join(solution_json_chunks(solution)).decode()


def solution_json_chunks(solution: Solution, explain: list[dict[str, Any]] | None = None) -> Iterator[bytes | bytearray]:
    """The ``gisynth solve --json`` document as UTF-8 chunks (Q0 streamed from the arrays), with
    the ``explain`` list of ``solve --explain`` when given (``report.explanation``)."""
    game, region = solution.game, solution.region
    before = {
        "version": REPORT_VERSION,
        "spec": solution.spec.name,
        "game": {
            "states": game.n_states,
            "transitions": game.n_transitions,
            "final_states": int(game.final.sum()),
            "attractor_states": int(region.winning.sum()),
            "max_rank": region.max_rank,
            "dead_ends": region.dead_ends,
            "dead_end_states": dead_end_counts(solution),
        },
    }
    after = {
        "winning_fraction": solution.winning_fraction,
        "start": game.describe(solution.play.states[0]) if solution.play else None,
        "play": play_steps(solution),
        "play_end": play_end(solution),
    }
    if solution.objective != "reach":  # a lasso: the play repeats from move cycle_start on
        after["objective"] = solution.objective
        after["cycle_start"] = solution.cycle_start
    if explain is not None:
        after["explain"] = explain
    yield ("{\n" + _members(before) + ',\n  "initial_states": ').encode()
    yield from _initial_states_json(solution)
    yield (",\n" + _members(after) + "\n}\n").encode()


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
        won = "[yellow]won by a dead end[/]" if s.by_dead_end else "[green]won[/]"
        verdict = won if s.winning else "[red]lost[/]"
        table.add_row(s.agent, s.environment, s.task, verdict, "-" if s.rank is None else str(s.rank))
    console.print(table)
    hidden = len(solution.initial_states) - MAX_TABLE_ROWS
    if hidden > 0:
        console.print(f"... and {hidden:,} more initial states (all of them are in the --json report)")
    wins = int(np.count_nonzero(solution.region.winning[game.initial]))
    by_dead_end_count = int(np.count_nonzero(by_dead_end(solution)))
    console.print(f"winning initial states: {wins:,} of {len(solution.initial_states):,} "
                  f"({solution.winning_fraction:.0%})"
                  + (f", {by_dead_end_count:,} of them only because the environment can get stuck" if by_dead_end_count else ""))
    show_dead_ends(console, solution)
    if solution.play is None:
        console.print("no winning play: the agent cannot force the task from any chosen initial state")
        return
    play = solution.play
    if solution.objective != "reach":
        _show_lasso(console, solution)
        return
    path = _path(solution, 0, play.turns)
    if play.dead_end:
        path += ("\n  " if path.startswith("\n") else " ") + "(the environment cannot move: the play ends in a dead end, the task not done)"
    console.print(f"fastest winning play ({counted(play.turns, 'turn')}):{path}", soft_wrap=True)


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


def _path(solution: Solution, start: int, stop: int) -> str:
    """Turns ``start`` .. ``stop`` of the play, laid out by ``play_text``."""
    game, play = solution.game, solution.play
    assert play is not None
    return play_text(game.label(play.states[start]), [
        f"-{game.action_names[game.actions[e]]}-> {game.label(q)}"
        for e, q in zip(play.edges[start:stop], play.states[start + 1:stop + 1])], start)


def _show_lasso(console: Console, solution: Solution) -> None:
    """A winning play of an infinite objective: a prefix, then a cycle repeated forever."""
    play = solution.play
    assert play is not None
    loop = solution.cycle_start
    if loop is None:
        console.print(f"winning play ({play.turns:,} turns, the environment is then stuck):"
                      f"{_path(solution, 0, play.turns)}", soft_wrap=True)
        return
    console.print(f"winning play ({solution.objective}): prefix of {loop:,} turns:{_path(solution, 0, loop)}", soft_wrap=True)
    console.print(f"then forever, a cycle of {play.turns - loop:,} turns:{_path(solution, loop, play.turns)}",
                  soft_wrap=True)
