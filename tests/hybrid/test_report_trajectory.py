"""Trajectory reports: CSV and JSON columns agree with the run, the table, PNG and GIF bytes."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest
from rich.console import Console

from gisynth.errors import GisynthError
from gisynth.hybrid.execution import simulate_play
from gisynth.report.trajectory import (
    animate_execution,
    plot_execution,
    show_execution,
    trajectory_csv,
    trajectory_json,
)
from gisynth.spec.world_file import default_door_world

WORLD = default_door_world()


@pytest.fixture(scope="module")
def opposite_run():
    return simulate_play(WORLD, "1", ["4", "2", "1", "3"], [set("ad"), set("ae"), set("ce"), set("ef")], seed=2)


@pytest.fixture(scope="module")
def short_run():
    return simulate_play(WORLD, "4", ["1"], [set("ab")], seed=0)


def test_csv_rows_are_the_samples(opposite_run):
    lines = trajectory_csv(opposite_run).splitlines()
    assert lines[0] == "t,x,y,theta,room,move"
    assert len(lines) == len(opposite_run.trajectory) + 1
    rows = [line.split(",") for line in lines[1:]]
    tr = opposite_run.trajectory
    assert np.allclose([float(r[1]) for r in rows], tr.x, atol=5e-7)
    assert [r[4] for r in rows] == tr.room.tolist()
    assert rows[-1][4] == "3" and rows[-1][5] == "3"


def test_json_document(opposite_run):
    doc = json.loads(trajectory_json(opposite_run))
    assert doc["realized"] is True and doc["start_room"] == "1" and doc["seed"] == 2
    assert [t["door"] for t in doc["transitions"]] == ["e", "f", "a", "b"]
    assert [m["closed"] for m in doc["moves"]] == [["a", "d"], ["a", "e"], ["c", "e"], ["e", "f"]]
    assert all(t["violations"] == [] and t["reached_post"] for t in doc["transitions"])
    columns = doc["trajectory"]
    assert set(columns) == {"t", "x", "y", "theta", "room", "move"}
    assert all(len(v) == len(opposite_run.trajectory) for v in columns.values())
    assert doc["transitions"][1]["duration"] == pytest.approx(opposite_run.transitions[1].duration, abs=1e-6)


def test_summary_table_lists_moves_and_unrun_ones():
    ex = simulate_play(WORLD, "1", ["4", "2"], [set(), set()], seed=0, time_limit=2.0)
    console = Console(record=True, width=160)
    show_execution(console, ex)
    text = console.export_text()
    assert "1 -> 4" in text and "not reached" in text and "not run" in text
    assert "the play was not realized: 1 of 2 moves" in text


def test_png_and_gif(short_run):
    png = plot_execution(short_run)
    assert png.startswith(b"\x89PNG\r\n\x1a\n")
    assert plot_execution(short_run) == png                 # deterministic bytes
    gif = animate_execution(short_run, max_frames=20)
    assert gif.startswith(b"GIF89a")
    from PIL import Image
    with Image.open(io.BytesIO(gif)) as image:
        assert image.n_frames == 20


def test_gif_without_pillow_is_a_clear_error(short_run, monkeypatch):
    import sys
    monkeypatch.setitem(sys.modules, "PIL", None)
    with pytest.raises(GisynthError, match=r"^--gif needs Pillow; .* \(in gisynth's checkout: pip install '\.\[plot\]'\)"):
        animate_execution(short_run)


@pytest.fixture(scope="module")
def long_grid_run():
    """13 moves (more than the 12 panels the plot once stopped at), to and fro on a two-cell map."""
    from gisynth.hybrid.grid_world import grid_world
    from gisynth.spec.models import GridSpec

    world = grid_world(GridSpec(map=".."))
    moves = ["r0c1", "r0c0"] * 6 + ["r0c1"]
    return simulate_play(world, "r0c0", moves, [set()] * len(moves), seed=0)


def test_the_plot_draws_every_move_and_keeps_its_text_inside(long_grid_run):
    from gisynth.report.trajectory import execution_figure

    fig = execution_figure(long_grid_run)
    fig.canvas.draw()
    overview, *panels = fig.axes
    drawn = {line.get_gid() for ax in panels for line in ax.get_lines()} - {None}
    assert drawn == {f"move {k}" for k in range(1, 14)} and len(panels) == 13
    assert {line.get_gid() for line in overview.get_lines()} - {None} == drawn
    box = fig.bbox
    for ax in fig.axes:
        title = ax.title.get_window_extent()
        assert box.x0 <= title.x0 and title.x1 <= box.x1 and title.y1 <= box.y1, ax.get_title()
    legend = overview.get_legend().get_window_extent()
    assert box.y0 <= legend.y0 and not legend.overlaps(overview.get_window_extent())
