"""What a sweep's rows say: medians per axis value (a rich table) and wins against an axis (PNG).

Stage: result rows -> text / PNG. Medians follow ``gisynth learn --repeat``: a count that some
session of the group never reached (identification) has no median ("never"). Cells that failed
are counted apart, not in the medians. Groups: each agent, then each value of every other axis that
varies, for each agent.
"""

from __future__ import annotations

import io
import statistics
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import cast

from rich import box
from rich.console import Console
from rich.table import Table

from gisynth.errors import GisynthError
from gisynth.files import write_atomic
from gisynth.report.wording import count_text
from gisynth.sweep.results import Row

# The axes a summary can group by (result column names); seeds are what medians run over.
SUMMARY_AXES = ("agent", "spec", "objective", "class", "k", "initial_hypothesis", "adversary", "games",
                "max_turns_per_game", "max_turns")
MEDIANS = ("wins", "resigned", "timeouts", "identified_at_turn", "identified_at_game", "solves")
SHOWN = MEDIANS[:-1]  # the table is for a terminal: solves stay in the CSV
PLOT_AXES = SUMMARY_AXES + ("seed",)


def varying_axes(rows: Sequence[Row]) -> list[str]:
    """The axes with more than one value among the rows, and ``agent`` always."""
    return [axis for axis in SUMMARY_AXES if axis == "agent" or len({row[axis] for row in rows}) > 1]


def _median(values: list[float | None]) -> float | None:
    numbers = [v for v in values if v is not None]
    return None if not values or len(numbers) < len(values) else statistics.median(numbers)


def _label(value: object) -> str:
    return "-" if value is None else str(value)


def summary_groups(rows: Sequence[Row]) -> list[tuple[str | None, object, str, list[Row]]]:
    """(axis, value, agent, rows): each agent (axis None), then each value of every other varying
    axis for each agent (the agents differ too much for a median across them to say anything)."""
    agents = list(dict.fromkeys(row["agent"] for row in rows))
    groups: list[tuple[str | None, object, str, list[Row]]] = [
        (None, None, agent, [row for row in rows if row["agent"] == agent]) for agent in agents]
    for axis in varying_axes(rows):
        if axis == "agent":
            continue
        for value in dict.fromkeys(row[axis] for row in rows):
            for agent in agents:
                groups.append((axis, value, agent, [row for row in rows if row[axis] == value and row["agent"] == agent]))
    return groups


def group_medians(group: Sequence[Row], seconds: Mapping[int, float]) -> dict[str, float | int | None]:
    """cells, failed, the median of each count over the cells that ran, and compute seconds."""
    good = [row for row in group if not row["error"]]
    entry: dict[str, float | int | None] = {"cells": len(group), "failed": len(group) - len(good)}
    for name in MEDIANS:
        entry[name] = _median([row[name] for row in good])
    times = [seconds[row["cell"]] for row in good if row["cell"] in seconds]
    entry["seconds"] = statistics.median(times) if times else None
    return entry


def show_summary(console: Console, rows: Sequence[Row], seconds: Mapping[int, float], title: str) -> None:
    """One medians table by agent (with compute seconds per cell), then one per other varying
    axis, by its value and agent; ``cells`` says ran/all when some failed."""
    tables: dict[str | None, Table] = {}
    for axis, value, agent, group in summary_groups(rows):
        if axis not in tables:
            tables[axis] = _table(title if axis is None else f"by {axis}", axis)
        entry = group_medians(group, seconds)
        counted, failed = cast(int, entry["cells"]), cast(int, entry["failed"])  # group_medians counts them
        ran = counted > failed
        cells = f"{counted - failed:,}/{counted:,}" if failed else f"{counted:,}"
        numbers = [("-" if not ran else count_text(entry[name])) for name in SHOWN]
        head = [agent] if axis is None else [_label(value), agent]
        tail = ["-" if entry["seconds"] is None else f"{entry['seconds']:.3f}"] if axis is None else []
        tables[axis].add_row(*head, cells, *numbers, *tail)
    for table in tables.values():
        console.print(table)


def _table(title: str, axis: str | None) -> Table:
    table = Table(title=title, box=box.SIMPLE_HEAD, pad_edge=False)
    if axis is not None:
        table.add_column(axis, overflow="fold")
    table.add_column("agent", no_wrap=True)
    for column in ("cells", "wins", "resigned", "timeouts", "id. turn", "id. game", *(("s/cell",) if axis is None else ())):
        table.add_column(column, justify="right", min_width=5 if column.startswith("id.") else len(column))
    return table


def quartiles(values: list[int]) -> tuple[float, float, float]:
    """Lower quartile, median, upper quartile (NaN for no values: a gap in the plot)."""
    if len(values) < 2:
        value = float(values[0]) if values else float("nan")
        return value, value, value
    low, _, high = statistics.quantiles(values, n=4)
    return low, float(statistics.median(values)), high


def plot_wins(rows: Sequence[Row], axis: str, path: Path) -> None:
    """Wins per session against ``axis``, one series per agent: the median with the quartiles,
    as a line over a numeric axis and as markers with bars over a categorical one."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if axis not in PLOT_AXES:
        raise GisynthError(f"cannot plot against {axis!r} (axes: {', '.join(PLOT_AXES)})")
    good = [row for row in rows if not row["error"]]
    values = list(dict.fromkeys(row[axis] for row in good))  # cell order
    numeric = all(isinstance(v, int) for v in values)
    if numeric:
        values.sort()
    series = ["all"] if axis == "agent" else list(dict.fromkeys(row["agent"] for row in good))
    figure, plot = plt.subplots(figsize=(7, 4), dpi=120)
    for i, agent in enumerate(series):
        low, middle, high = zip(*(quartiles([row["wins"] for row in good if row[axis] == value
                                              and agent in ("all", row["agent"])]) for value in values)) \
            if values else ((), (), ())
        label = None if agent == "all" else agent
        if numeric:
            plot.plot(values, middle, marker="o", label=label)
            plot.fill_between(values, low, high, alpha=0.2)
        else:
            offset = (i - (len(series) - 1) / 2) * 0.12
            bars = [[m - lo for m, lo in zip(middle, low)], [hi - m for m, hi in zip(middle, high)]]
            plot.errorbar([x + offset for x in range(len(values))], middle, yerr=bars, fmt="o", capsize=4, label=label)
    if not numeric:
        plot.set_xticks(list(range(len(values))), ["-" if v is None else str(v) for v in values],
                        rotation=45 if len(values) > 12 else 0, fontsize=7 if len(values) > 12 else 9)
    plot.set_xlabel(axis)
    plot.set_ylabel("wins per session (median, quartiles)")
    plot.grid(alpha=0.3)
    if len(series) > 1:
        plot.legend(fontsize=8)
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", metadata={"Software": None})
    plt.close(figure)
    write_atomic(path, buffer.getvalue())
