"""Reports of a symbolic solution: the console view and the JSON document.

Stage: ``SymbolicSolution`` -> terminal output / JSON text, in the shape of the explicit
``report.solution`` where the two say the same thing (``version``, ``spec``, ``game`` counts,
``initial_states`` with ``winning`` and ``rank``, ``winning_fraction``), plus ``backend``.
A play (``solve --from``) is ``symbolic.play``'s, shown after the table by ``report.symbolic_play``.
"""

from __future__ import annotations

import json
from typing import Any

from rich.console import Console
from rich.table import Table
from rich.text import Text

from gisynth.symbolic.solution import MAX_LISTED, SymbolicSolution

REPORT_VERSION = 1
MAX_TABLE_ROWS = 64


def solution_document(solution: SymbolicSolution) -> dict[str, Any]:
    return {
        "version": REPORT_VERSION, "spec": solution.name, "backend": "symbolic", "objective": solution.objective,
        "game": {"states": solution.states, "attractor_states": solution.winning_states,
                 "max_rank": solution.max_rank, "dead_ends": solution.dead_ends,
                 "initial_states": solution.n_initial, "winning_initial_states": solution.n_winning_initial},
        "initial_states": [{"agent": r.agent, "environment": r.environment, "task": r.task,
                            "winning": r.winning, "rank": r.rank} for r in solution.initial],
        "winning_fraction": solution.winning_fraction,
    }


def solution_json(solution: SymbolicSolution) -> bytes:
    return (json.dumps(solution_document(solution), ensure_ascii=False) + "\n").encode("utf-8")


def show_symbolic_solution(console: Console, solution: SymbolicSolution, reason: str, no_play: bool = True) -> None:
    """The report; ``reason`` (which backend and why) is its first line; ``no_play`` says that no
    play follows (``solve --from`` shows one: ``symbolic.play``)."""
    console.print(reason, markup=False)
    title = solution.name or "game"
    console.print(f"{title}: {solution.objective}, {solution.states:,} reachable states (symbolic), "
                  f"{solution.winning_states:,} won by the agent"
                  + (f", max rank {solution.max_rank}" if solution.max_rank is not None else ""), markup=False)
    console.print(f"winning initial states: {solution.n_winning_initial:,} of {solution.n_initial:,} "
                  f"({100 * solution.winning_fraction:.1f}%)", markup=False)
    if not solution.initial:
        console.print(f"(more than {MAX_LISTED:,} initial states: not listed)", markup=False)
        return
    table = Table("agent", "environment", "task", "winning", "rank")
    for row in solution.initial[:MAX_TABLE_ROWS]:
        table.add_row(Text(row.agent), Text(row.environment), Text(row.task), "yes" if row.winning else "no",
                      "" if row.rank is None else str(row.rank))
    console.print(table)
    if len(solution.initial) > MAX_TABLE_ROWS:
        console.print(f"... and {len(solution.initial) - MAX_TABLE_ROWS:,} more (--json lists them all)", markup=False)
    if no_play:
        console.print("no play: the symbolic backend plays one from --from START only", markup=False)
