"""``gisynth solve --explain``: the spoiling plays of lost initial states, on the console and in JSON.

Stage: ``Solution`` + ``explain.spoiling.explain`` -> text / the report's ``explain`` list
(docs/explain.md). A play is shown as a lasso, prefix then cycle, the environment's moves marked
``=action=>`` (the agent's ``-action->``), with its one-line cause.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from rich.console import Console
from rich.markup import escape

from gisynth.explain.repair_kinds import Resolver
from gisynth.explain.repairs import Repair, repairs
from gisynth.explain.spoiling import Spoiling, explain
from gisynth.game.compiled import AGENT, Game
from gisynth.report.wording import counted, play_text
from gisynth.solve.solution import Solution

Explanations = list[tuple[int, Spoiling | None]]
Repairs = dict[int, list[Repair]] | None


def explained(solution: Solution, start: str | None, limit: int | None, on_stage: Callable[[str], None],
              max_states: int) -> tuple[Explanations, Repairs]:
    """The spoiling play of each lost initial state (or of ``start``), and up to ``limit``
    repairs of each (None: not asked; a game a repair compiles has at most ``max_states``
    states), for ``solve --explain``."""
    on_stage("explaining the lost states")
    plays = explain(solution, start)
    if limit is None:
        return plays, None
    on_stage("searching repairs")
    resolver = Resolver(solution, max_states=max_states)
    return plays, {q: repairs(solution, q, limit, resolver) for q, play in plays if play is not None}


def _path(game: Game, play: Spoiling, start: int, stop: int) -> str:
    steps = [("-{}->" if game.turn[game.source[e]] == AGENT else "={}=>").format(game.action_names[game.actions[e]])
             + f" {game.label(q)}" for e, q in zip(play.edges[start:stop], play.states[start + 1:stop + 1])]
    return play_text(game.label(play.states[start]), steps, start, indent="    ")


def _repair_lines(console: Console, found: list[Repair] | None) -> None:
    if found is None:
        return
    if not found:
        console.print("  no repair found: no set of environment actions to forbid, task targets to drop, avoided states to allow, world doors to add or environment moves to switch off wins it")
    for repair in found:
        console.print(f"  repair: {escape(repair.sentence())} (checked by re-solving: then won)", soft_wrap=True)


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
            console.print(f"  spoiling play ({counted(turns, 'turn')}, then {play.end}):{escape(_path(game, play, 0, turns))}",
                          soft_wrap=True)
        else:
            loop = play.cycle_start
            console.print(f"  spoiling play: prefix of {loop:,} turns:{escape(_path(game, play, 0, loop))}", soft_wrap=True)
            console.print(f"  then forever, a cycle of {turns - loop:,} turns:{escape(_path(game, play, loop, turns))}",
                          soft_wrap=True)
        _repair_lines(console, None if repairs is None else repairs.get(q))


def explanations_json(solution: Solution, explanations: Explanations, repairs: Repairs = None) -> list[dict[str, Any]]:
    """The report's ``explain`` list: per state its names, whether it is won, and for a lost
    one the spoiling play (moves with ``player`` 1 or 2), how it ends, its cause and, with
    ``--repairs``, the repairs (``kind`` and ``changes``: environment actions to forbid, targets
    to drop)."""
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
                item["repairs"] = [{"kind": r.kind, "changes": list(r.changes)} for r in repairs.get(q, [])]
        out.append(item)
    return out
