"""Engines: local processes and a real Dask cluster give the in-process table, even when a
worker is killed mid-cell."""

from __future__ import annotations

import multiprocessing
import os
import signal

import pytest

from gisynth.sweep.engines import DaskEngine, LocalEngine, SweepError
from gisynth.sweep.resume import RESULTS
from gisynth.sweep.run import run_sweep
from sweep_fixtures import plan_writer, reference_csv  # noqa: F401  (fixtures)


@pytest.fixture(scope="module")
def busy_plan(tmp_path_factory):
    """Cells of about 0.1-0.3 s (the non-learning agent plays 300 games, most cut at 60 turns)."""
    write = plan_writer(tmp_path_factory.mktemp("busy"))
    return write(seeds={"first": 0, "count": 6}, agents=["no-learning", "learning"], games=300)


@pytest.mark.slow  # 12 s: the killed-worker case below runs the same engine and table by default
def test_two_local_workers_give_the_in_process_table(busy_plan, tmp_path, reference_csv):
    expected = reference_csv(busy_plan, tmp_path / "one")
    outcome = run_sweep(busy_plan, tmp_path / "two", LocalEngine(2))
    assert outcome.ran == outcome.cells == 12
    assert (tmp_path / "two" / RESULTS).read_text() == expected


def test_a_killed_local_worker_has_its_cell_run_again(busy_plan, tmp_path, reference_csv):
    expected = reference_csv(busy_plan, tmp_path / "one")
    killed: list[int] = []

    def kill_one(done: int, total: int) -> None:
        workers = multiprocessing.active_children()
        if done == 1 and not killed and workers:
            killed.append(workers[0].pid)
            os.kill(workers[0].pid, signal.SIGKILL)

    outcome = run_sweep(busy_plan, tmp_path / "two", LocalEngine(2), on_progress=kill_one)
    assert killed and outcome.ran == 12
    assert (tmp_path / "two" / RESULTS).read_text() == expected


def test_an_unreachable_scheduler_is_one_error(busy_plan, tmp_path):
    pytest.importorskip("distributed", reason="the Dask engine needs dask.distributed")
    with pytest.raises(SweepError, match=r"cannot reach the Dask scheduler at tcp://127\.0\.0\.1:9"):
        run_sweep(busy_plan, tmp_path / "out", DaskEngine("tcp://127.0.0.1:9", timeout=1))


@pytest.mark.slow  # a scheduler, two nannies and their workers, each importing gisynth: 19 CPU s
def test_a_dask_cluster_with_a_killed_worker_gives_the_local_table(busy_plan, tmp_path, reference_csv):
    distributed = pytest.importorskip("distributed", reason="the Dask engine needs dask.distributed")
    expected = reference_csv(busy_plan, tmp_path / "local")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=":0", silence_logs=50) as cluster:
        pids = [nanny.process.process.pid for nanny in cluster.workers.values()]
        killed: list[int] = []

        def kill_one(done: int, total: int) -> None:
            if done == 2 and not killed:
                killed.append(pids[0])
                os.kill(pids[0], signal.SIGKILL)

        outcome = run_sweep(busy_plan, tmp_path / "dask", DaskEngine(cluster.scheduler_address), on_progress=kill_one)
    assert killed and outcome.ran == 12
    assert (tmp_path / "dask" / RESULTS).read_text() == expected
