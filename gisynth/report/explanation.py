"""``gisynth solve --explain``: the spoiling plays of lost initial states, on the console and in JSON.

Stage: ``Solution`` + ``explain.spoiling.explain`` -> text / the report's ``explain`` list
(docs/explain.md). A play is shown as a lasso, prefix then cycle, the environment's moves marked
``=action=>`` (the agent's ``-action->``), with its one-line cause.
"""

from __future__ import annotations

from typing import Any

from rich.console import Console
from rich.markup import escape

from gisynth.explain.spoiling import Spoiling
from gisynth.game.compiled import AGENT, Game
from gisynth.report.wording import counted
from gisynth.solve.solution import Solution

Explanations = list[tuple[int, Spoiling | None]]
Repairs = dict[int, list[tuple[str, ...]]] | None


def _path(game: Game, play: Spoiling, start: int, stop: int) -> str:
    text = game.label(play.states[start])
    for e, q in zip(play.edges[start:stop], play.states[start + 1:stop + 1]):
        arrow = "-{}->" if game.turn[game.source[e]] == AGENT else "={}=>"
        text += f" {arrow.format(game.action_names[game.actions[e]])} {game.label(q)}"
    return text


def _repair_lines(console: Console, found: list[tuple[str, ...]] | None) -> None:
    if found is None:
        return
    if not found:
        console.print("  no repair: forbidding environment actions does not win it")
    for repair in found:
        console.print(f"  repair: forbid the environment's {', '.join(repair)} (checked by re-solving: then won)",
                      soft_wrap=True)


def show_explanations(console: Console, solution: Solution, explanations: Explanations, repairs: Repairs = None) -> None:
    """Print each spoiling play and its cause (a won state says so: its winning play is above),
    with the repairs found for it."""
    game = solution.game
    if not explanations:
        console.print("every initial state is won: nothing to explain")
        return
    if any(play is not None for _, play in explanations):
        console.print("[bold]why lost[/] (the environment's moves are =action=>, the agent's -action->)")
    for q, play in explanations:
        if play is None:
            console.print(f"{escape(game.label(q))} is won: the winning play above starts there", soft_wrap=True)
            continue
        console.print(f"[red]{escape(game.label(q))}[/]: {escape(play.cause)}", soft_wrap=True)
        turns = len(play.edges)
        if play.cycle_start is None:
            console.print(f"  spoiling play ({counted(turns, 'turn')}, then {play.end}): {escape(_path(game, play, 0, turns))}",
                          soft_wrap=True)
        else:
            loop = play.cycle_start
            console.print(f"  spoiling play: prefix of {loop} turns: {escape(_path(game, play, 0, loop))}", soft_wrap=True)
            console.print(f"  then forever, a cycle of {turns - loop} turns: {escape(_path(game, play, loop, turns))}",
                          soft_wrap=True)
        _repair_lines(console, None if repairs is None else repairs.get(q))


def explanations_json(solution: Solution, explanations: Explanations, repairs: Repairs = None) -> list[dict[str, Any]]:
    """The report's ``explain`` list: per state its names, whether it is won, and for a lost
    one the spoiling play (moves with ``player`` 1 or 2), how it ends, its cause and, with
    ``--repairs``, the repairs (lists of environment actions to forbid)."""
    game = solution.game
    out: list[dict[str, Any]] = []
    for q, play in explanations:
        item: dict[str, Any] = {"start": game.describe(q), "winning": play is None}
        if play is not None:
            item |= {
                "play": [{"player": 1 if game.turn[game.source[e]] == AGENT else 2,
                          "action": game.action_names[game.actions[e]], "state": game.describe(t)}
                         for e, t in zip(play.edges, play.states[1:])],
                "cycle_start": play.cycle_start,
                "end": play.end,
                "cause": play.cause,
                "environment_actions": list(play.environment_actions),
                "factors": [list(f) for f in play.factors],
            }
            if repairs is not None:
                item["repairs"] = [list(r) for r in repairs.get(q, [])]
        out.append(item)
    return out
