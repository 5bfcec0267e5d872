"""Resume: an interrupted sweep, started again, runs only the missing cells and gives the same bytes."""

from __future__ import annotations

import random
import subprocess
import sys
import time

import pytest
from conftest import HANG_SECONDS
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.errors import GisynthError
from gisynth.sweep.cells import CellResult, run_cell
from gisynth.sweep.resume import RESULTS, ResultStore
from gisynth.sweep.run import plan_cells, run_sweep
from sweep_fixtures import OPPOSITE, door_plan, reference_csv  # noqa: F401  (fixtures)


class InterruptedEngine:
    """Runs the cells in a shuffled order and presses Ctrl-C after ``stop_after`` of them."""

    def __init__(self, stop_after: int, order_seed: int):
        self.stop_after, self.order_seed = stop_after, order_seed

    def run(self, cells, on_result):
        cells = list(cells)
        random.Random(self.order_seed).shuffle(cells)
        for n, cell in enumerate(cells):
            if n == self.stop_after:
                raise KeyboardInterrupt
            on_result(run_cell(cell))


@pytest.fixture
def small_plan(door_plan):
    return door_plan(seeds={"first": 0, "count": 4}, games=6, k=[2, 1])


def test_interrupted_then_resumed_gives_the_bytes_of_an_uninterrupted_run(small_plan, tmp_path, reference_csv):
    expected = reference_csv(small_plan, tmp_path / "whole")
    out = tmp_path / "out"
    first = run_sweep(small_plan, out, InterruptedEngine(7, 0), flush_every=0)
    assert first.interrupted and first.ran == 7
    assert len((out / RESULTS).read_text().splitlines()) == 1 + 7
    second = run_sweep(small_plan, out, InterruptedEngine(10**6, 1))
    assert not second.interrupted and second.resumed == 7 and second.ran == first.cells - 7
    assert (out / RESULTS).read_text() == expected


@settings(max_examples=8, deadline=None)
@given(st.lists(st.integers(0, 30), min_size=1, max_size=3), st.integers(0, 10**6))
def test_any_sequence_of_interruptions_ends_in_the_same_table(small_plan_path_and_expected, stops, seed):
    plan, expected, scratch = small_plan_path_and_expected
    out = scratch / f"out-{seed}-{'-'.join(map(str, stops))}"
    for i, stop in enumerate(stops):
        run_sweep(plan, out, InterruptedEngine(stop, seed + i), flush_every=0)
    run_sweep(plan, out, InterruptedEngine(10**6, seed))
    assert (out / RESULTS).read_text() == expected


@pytest.fixture(scope="module")
def small_plan_path_and_expected(tmp_path_factory, reference_csv):
    root = tmp_path_factory.mktemp("resume")
    (root / "opposite.yaml").write_text(OPPOSITE.read_text())
    plan = root / "plan.yaml"
    plan.write_text("specs: opposite.yaml\nseeds: {first: 0, count: 4}\ngames: 6\nk: [2, 1]\n")
    return plan, reference_csv(plan, root / "whole"), root


def test_a_cell_is_recorded_once(small_plan, tmp_path):
    _, cells, _ = plan_cells(small_plan)
    store = ResultStore.open(tmp_path / "out", cells)
    result = run_cell(cells[0])
    assert store.add(result) is True
    assert store.add(CellResult(0, {**result.counts, "wins": 999}, None, 1.0)) is False
    assert store.rows[0]["wins"] == result.counts["wins"]


def test_another_plan_on_the_same_folder_is_refused(small_plan, door_plan, tmp_path):
    out = tmp_path / "out"
    run_sweep(small_plan, out, InterruptedEngine(2, 0))
    other = door_plan("other.yaml", seeds=[9], games=6)
    with pytest.raises(GisynthError, match=r"out: holds the results of another plan"):
        run_sweep(other, out, InterruptedEngine(0, 0))
    (out / RESULTS).write_text("not,a,table\n")
    with pytest.raises(GisynthError, match=r"results\.csv: cannot resume from it"):
        run_sweep(small_plan, out, InterruptedEngine(0, 0))


@pytest.mark.slow  # 14 s: a real process killed mid-sweep (the in-process interruptions above run by default)
def test_a_killed_sweep_process_resumes_to_the_same_bytes(door_plan, tmp_path, reference_csv):
    plan = door_plan(seeds={"first": 0, "count": 10}, agents="no-learning", games=150)
    out = tmp_path / "out"
    process = subprocess.Popen([sys.executable, "-m", "gisynth", "sweep", str(plan), "-o", str(out), "--workers", "1"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    results = out / RESULTS
    deadline = time.monotonic() + HANG_SECONDS
    while time.monotonic() < deadline and process.poll() is None:
        if results.is_file():  # the first cell is written at once, the next ones every 2 s
            break
        time.sleep(0.05)
    process.kill()
    process.wait()
    done = len(results.read_text().splitlines()) - 1
    assert 1 <= done < 10, "the sweep finished before it could be killed"
    resumed = run_sweep(plan, out, InterruptedEngine(10**6, 0))
    assert resumed.resumed == done and resumed.ran == 10 - done
    assert results.read_text() == reference_csv(plan, tmp_path / "whole")


def test_a_damaged_folder_of_an_interrupted_run_is_one_error_or_resumed(small_plan, tmp_path):
    out = tmp_path / "out"
    run_sweep(small_plan, out, InterruptedEngine(2, 0))
    (out / "timings.csv").write_bytes(b"cell,compute_seconds\n0,\xff\n" + b'"' + b"9" * 200_000 + b"\n")
    assert run_sweep(small_plan, out, InterruptedEngine(99, 0)).resumed == 2  # timings are only timings
    (out / RESULTS).write_text((out / RESULTS).read_text() + '"' + "x" * 200_000 + '"\n')  # over csv's field limit
    with pytest.raises(GisynthError, match=r"results\.csv: cannot resume from it"):
        run_sweep(small_plan, out, InterruptedEngine(0, 0))


def test_an_output_name_too_long_for_the_file_system_is_one_error(small_plan, tmp_path):
    with pytest.raises(GisynthError, match=r"x{300}: cannot create: File name too long"):
        run_sweep(small_plan, tmp_path / ("x" * 300), InterruptedEngine(0, 0))


def test_more_seeds_and_agents_reuse_the_finished_cells(door_plan, tmp_path, reference_csv):
    """A plan extended by a seed and an agent (the earlier cells renumbered: the agent varies
    fastest) runs only the new cells and writes the table of the extended plan run from scratch."""
    out = tmp_path / "out"
    first = run_sweep(door_plan(seeds={"first": 0, "count": 2}, games=3, agents=["learning"]), out,
                      InterruptedEngine(10**6, 0))
    extended = door_plan("extended.yaml", seeds={"first": 0, "count": 3}, games=3, agents=["learning", "full-knowledge"])
    second = run_sweep(extended, out, InterruptedEngine(10**6, 0))
    assert (first.ran, second.resumed, second.ran) == (2, 2, 4)
    assert (out / RESULTS).read_text() == reference_csv(extended, tmp_path / "whole")
