"""Engines that run a sweep's cells: local worker processes, or a Dask distributed cluster.

Stage: ``Cell`` list -> ``CellResult`` per cell, handed to ``on_result`` in the driver process as
each finishes (in any order). Every engine calls the same ``cells.run_cell``; each worker
process keeps its own ``SetupCache``, so a spec is compiled once per worker.

A worker process that dies mid-cell loses that cell, never a recorded one: the local engine
starts a new pool and runs every cell that has no result yet; Dask reschedules the lost worker's
tasks by itself. Either way each cell's result reaches ``on_result`` once per completed run, and
``ResultStore.add`` keeps the first.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import signal
import threading
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass

from gisynth.errors import GisynthError, install_hint
from gisynth.sweep.cells import Cell, CellResult, run_cell

log = logging.getLogger(__name__)
OnResult = Callable[[CellResult], None]
MAX_FRUITLESS_RESTARTS = 3


class SweepError(GisynthError):
    """The sweep cannot go on (workers keep dying, no scheduler at the address); exit code 1."""

    exit_code = 1


def default_workers() -> int:
    """The cores this process may run on."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


def _ignore_interrupts() -> None:
    """Workers leave Ctrl-C to the driver, which stops the pool (and writes what finished)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _worker_context() -> multiprocessing.context.BaseContext:
    """Fork this process when it runs no other thread (the workers start with gisynth imported,
    in milliseconds); else a fork server that imports gisynth once (about a second), since
    forking a process with threads can deadlock the child."""
    if threading.active_count() == 1 and "fork" in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("fork")
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(["gisynth.sweep.cells"])
    return context


@dataclass(frozen=True)
class LocalEngine:
    """``workers`` processes on this machine (1: the cells run in this process)."""

    workers: int

    def run(self, cells: Sequence[Cell], on_result: OnResult) -> None:
        if self.workers <= 1 or len(cells) <= 1:
            for cell in cells:
                on_result(run_cell(cell))
            return
        pending = {cell.index: cell for cell in cells}
        fruitless = 0
        while pending:
            before = len(pending)
            try:
                self._run_pool(pending, on_result)
            except BrokenProcessPool:
                fruitless = 0 if len(pending) < before else fruitless + 1
                log.warning("a worker process died; running its %d unfinished cells again", len(pending))
                if fruitless >= MAX_FRUITLESS_RESTARTS:
                    raise SweepError(f"worker processes died {fruitless} times in a row without finishing a cell "
                                     "(out of memory?)") from None

    def _run_pool(self, pending: dict[int, Cell], on_result: OnResult) -> None:
        """One pool for the pending cells; ``pending`` loses each cell as its result arrives."""
        context = _worker_context()
        pool = ProcessPoolExecutor(min(self.workers, len(pending)), mp_context=context,
                                   initializer=_ignore_interrupts)
        try:
            futures = {pool.submit(run_cell, cell) for cell in pending.values()}
            while futures:
                done, futures = wait(futures, return_when=FIRST_COMPLETED)
                broken = None
                for future in done:
                    if isinstance(future.exception(), BrokenProcessPool):
                        broken = future.exception()
                        continue
                    result = future.result()
                    pending.pop(result.index, None)
                    on_result(result)
                if broken is not None:
                    raise broken
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


@dataclass(frozen=True)
class DaskEngine:
    """The workers of a running ``dask.distributed`` scheduler at ``address`` (``tcp://host:8786``).

    Each worker needs gisynth installed; the cells carry their specs' text.
    """

    address: str
    timeout: float = 10.0

    def run(self, cells: Sequence[Cell], on_result: OnResult) -> None:
        try:
            from distributed import Client, as_completed
            from distributed.scheduler import KilledWorker
        except ImportError:
            raise SweepError("--scheduler needs dask.distributed", hint=install_hint("sweep")) from None
        try:
            client = Client(self.address, timeout=self.timeout, set_as_default=False)
        except (OSError, TimeoutError, ValueError) as error:
            raise SweepError(f"cannot reach the Dask scheduler at {self.address}: {error}") from None
        with client:
            futures = client.map(run_cell, list(cells), pure=False)
            try:
                for future, result in as_completed(futures, with_results=True, loop=client.loop):
                    on_result(result)
                    future.release()
            except KilledWorker as error:
                raise SweepError(f"a cell killed {error.args[0] if error.args else 'its'} workers repeatedly; "
                                 "the scheduler gave up on it") from None
            except BaseException:
                client.cancel(futures)
                raise
