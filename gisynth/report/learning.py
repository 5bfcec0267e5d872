"""Reports of learning experiments: JSON, CSV, the rich table and the convergence plot.

Stage: ``ExperimentReport`` (one per seed) -> text / PNG. Floats are rounded to 6 places and keys
kept in a fixed order, so the same spec and seed give the same bytes.
"""

from __future__ import annotations

import csv
import io
import json
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table

from gisynth.learn.experiment import ExperimentReport
from gisynth.learn.outcomes import AgentReport
from gisynth.report.wording import count_text, number

REPORT_VERSION = 1
_COUNTS = ("games", "wins", "resigned", "timeouts", "turns", "winning_starts", "wins_from_winning_starts",
           "identified_at_turn", "identified_at_game", "solves", "environment_stuck", "agent_stuck", "blocked",
           "over_general")


def _agent_json(report: AgentReport) -> dict[str, Any]:
    document: dict[str, Any] = {name: getattr(report, name) for name in _COUNTS}
    example = report.over_general_example
    document["over_general_example"] = None if example is None else {
        "start": example.start, "history": list(example.history), "state": example.state, "move": example.move}
    if report.tier is not None:  # the tier learned (learn.learned_tier)
        document["tier"] = list(report.tier)
        document["tier_identified_at_turn"] = report.tier_identified_at_turn
    document["curve"] = [[turn, round(a2, 6)] for turn, a2, _ in report.curve]
    document["curve_game_automaton"] = [[turn, round(g, 6)] for turn, _, g in report.curve]
    return document


def _run_json(report: ExperimentReport) -> dict[str, Any]:
    return {"seed": report.seed, "games": report.games, "adversary": report.adversary,
            "max_turns_per_game": report.max_turns_per_game, "no_learning": report.no_learning,
            "interrupted": report.interrupted,
            "agents": {name: _agent_json(r) for name, r in report.agents.items()}}


def medians(reports: Sequence[ExperimentReport]) -> dict[str, dict[str, float | None]]:
    """Per agent, the median of each count over the seeds (None if any seed never got there)."""
    out: dict[str, dict[str, float | None]] = {}
    for agent in reports[0].agents:
        row: dict[str, float | None] = {}
        for name in _COUNTS:
            values = [getattr(r.agents[agent], name) for r in reports if agent in r.agents]
            row[name] = None if any(v is None for v in values) else number(statistics.median(values))
        out[agent] = row
    return out


def learning_json(reports: Sequence[ExperimentReport], spec_name: str | None) -> str:
    """One seed: the run itself; several: ``seeds``, ``runs`` and ``median``."""
    head: dict[str, Any] = {"version": REPORT_VERSION, "spec": spec_name}
    if len(reports) == 1:
        document = head | _run_json(reports[0])
    else:
        document = head | {"seeds": [r.seed for r in reports], "games": reports[0].games,
                           "runs": [_run_json(r) for r in reports], "median": medians(reports)}
    return json.dumps(document, indent=2, ensure_ascii=False) + "\n"


def learning_csv(reports: Sequence[ExperimentReport]) -> str:
    """One row per game: seed, agent, game number, outcome, turns in the game."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["seed", "agent", "game", "outcome", "turns"])
    for report in reports:
        for agent, r in report.agents.items():
            for index, (outcome, turns) in enumerate(zip(r.outcomes, r.game_turns), start=1):
                writer.writerow([report.seed, agent, index, outcome, turns])
    return out.getvalue()


def tier_line(agent: str, report: AgentReport) -> str:
    """What an agent that learns the tier found: the tier, the turn since which the data has
    identified it with its grammar (``TierLearner.identified``), and the turn the switching
    function on it was identified (``learn.exactness``), or that they are not yet."""
    tier = "{" + ", ".join(report.tier or ()) + "}"
    if report.tier_identified_at_turn is None:
        return f"{agent}: learned tier {tier}: tier and grammar not yet identified by the data"
    model = ("the model not yet identified" if report.identified_at_turn is None
             else f"the model identified at turn {report.identified_at_turn}")
    return (f"{agent}: learned tier {tier}: tier and grammar identified by the data at turn "
            f"{report.tier_identified_at_turn}; {model}")


def show_learning(console: Console, reports: Sequence[ExperimentReport]) -> None:
    """The paper's comparison table (games and wins per agent) with the identification turn."""
    several = len(reports) > 1
    title = f"Repeated games, {'median over seeds ' + ', '.join(str(r.seed) for r in reports) if several else 'seed ' + str(reports[0].seed)}"
    table = Table(title=title)
    for column in ("agent", "games", "wins", "resigned", "timeouts", "turns", "ident. turn", "ident. game"):
        table.add_column(column, justify="left" if column == "agent" else "right")
    rows = medians(reports)

    for agent, row in rows.items():
        table.add_row(agent, *(count_text(row[name]) for name in ("games", "wins", "resigned", "timeouts", "turns",
                                                                 "identified_at_turn", "identified_at_game")))
    console.print(table)
    ended = {name: sum(row[key] or 0 for row in rows.values())
             for name, key in (("the environment could not move", "environment_stuck"),
                               ("the agent could not move", "agent_stuck"),
                               ("the agent's move was blocked", "blocked"))}
    for name, count in ended.items():
        if count:
            console.print(f"games that ended because {name}: {count_text(count)} (median over seeds, all agents)")
    for agent, row in rows.items():
        examples = [r.agents[agent].over_general_example for r in reports if agent in r.agents]
        example = next((e for e in reversed(examples) if e is not None), None)
        if example is not None:
            median = "" if not several else " (median over seeds)"
            console.print(f"{agent}: not identified: its model is consistent with every move seen but over-general, "
                          f"allowing {count_text(row['over_general'])} moves the adversary cannot make{median}, e.g. "
                          f"{example.describe()}")
    for report in reports:
        for agent, r in report.agents.items():
            if r.tier is not None:
                console.print(tier_line(agent, r) + (f" (seed {report.seed})" if several else ""))
    if any(r.interrupted for r in reports):
        console.print("[yellow]interrupted: the figures cover the games played so far[/]")


def plot_convergence(reports: Sequence[ExperimentReport], path: Path) -> None:
    """Fraction of the adversary's transitions identified against turns, one line per seed, as
    the file ``path`` names (PNG, SVG or PDF)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from gisynth.files import write_atomic
    from gisynth.report.figures import figure_bytes, plot_format

    figure, axis = plt.subplots(figsize=(7, 4), dpi=120)
    for report in reports:
        learning = report.agents.get("learning")
        if learning is None:
            continue
        turns = [t for t, _, _ in learning.curve]
        fractions = [a for _, a, _ in learning.curve]
        axis.step(turns, fractions, where="post", alpha=0.8, label=f"seed {report.seed}")
    turns_at = [r.agents["learning"].identified_at_turn for r in reports if "learning" in r.agents]
    identified = [t for t in turns_at if t is not None]
    if identified:
        axis.axvline(statistics.median(identified), color="black", linestyle="--", linewidth=1,
                     label=f"median identification: {statistics.median(identified):g} turns")
    axis.set_xlabel("turns played (both players)")
    axis.set_ylabel("fraction of adversary transitions identified")
    axis.set_ylim(0, 1.05)
    axis.grid(alpha=0.3)
    if len(reports) <= 12:
        axis.legend(fontsize=7, loc="lower right")
    figure.tight_layout()
    data = figure_bytes(figure, plot_format(path))
    plt.close(figure)
    write_atomic(path, data)
