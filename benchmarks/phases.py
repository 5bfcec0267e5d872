"""Peak memory per phase of one process, and a warm-up that compiles every kernel first.

A phase's peak is the process's resident high-water mark (``VmHWM``) over the phase alone:
Linux resets it to the current resident size when ``5`` is written to ``/proc/self/clear_refs``,
so one process measures its compile, its solve and its report each on its own. Where that file
cannot be written (not Linux), the peak is the process's ``ru_maxrss`` so far.

A child's peak is its own ``VmHWM``, polled from ``/proc/<pid>/status`` while it runs
(``run_with_peak``): the ``ru_maxrss`` that ``wait4`` reports for a child forked from a large
process counts that process's resident set at the fork as well.
"""

from __future__ import annotations

import os
import re
import resource
import subprocess
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

_STATUS = Path("/proc/self/status")
_CLEAR_REFS = Path("/proc/self/clear_refs")


def _status_kib(field: str) -> int | None:
    try:
        match = re.search(rf"^{field}:\s+(\d+) kB", _STATUS.read_text(), re.MULTILINE)
    except OSError:
        return None
    return int(match.group(1)) if match else None


def rss_mib() -> float:
    """The resident set size now (ru_maxrss where /proc is missing)."""
    kib = _status_kib("VmRSS")
    return (kib if kib is not None else resource.getrusage(resource.RUSAGE_SELF).ru_maxrss) / 1024


def reset_peak() -> bool:
    """Start a new phase: the high-water mark becomes the current resident size."""
    try:
        _CLEAR_REFS.write_text("5")
    except OSError:
        return False
    return True


def peak_mib() -> float:
    """The high-water mark since the last ``reset_peak`` (or the process's, without /proc)."""
    kib = _status_kib("VmHWM")
    return (kib if kib is not None else resource.getrusage(resource.RUSAGE_SELF).ru_maxrss) / 1024


@contextmanager
def phase(peaks: dict[str, float], name: str) -> Iterator[None]:
    """Record in ``peaks[name]`` the peak resident MiB reached while the block runs."""
    reset_peak()
    yield
    peaks[name] = peak_mib()


def _poll_peak_kib(pid: int, done: threading.Event, peak: list[int]) -> None:
    status = Path(f"/proc/{pid}/status")
    while not done.is_set():
        try:
            match = re.search(r"^VmHWM:\s+(\d+) kB", status.read_text(), re.MULTILINE)
        except OSError:
            return
        if match:
            peak[0] = max(peak[0], int(match.group(1)))
        done.wait(0.005)


def run_with_peak(command: list[str]) -> tuple[str, int, float]:
    """Run ``command``: (its stdout and stderr, its exit status, its own peak resident MiB)."""
    child = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    done, peak = threading.Event(), [0]
    poller = threading.Thread(target=_poll_peak_kib, args=(child.pid, done, peak), daemon=True)
    poller.start()
    output = child.stdout.read() if child.stdout else ""
    _, status, usage = os.wait4(child.pid, 0)
    done.set()
    poller.join()
    return output, os.waitstatus_to_exitcode(status), (peak[0] or usage.ru_maxrss) / 1024


def warm_up_kernels() -> None:
    """Run every numba kernel of compile, solve and re-solve once on tiny inputs, so that loading
    them (from numba's disk cache, or compiling them on a first run) is never timed."""
    from gisynth.automata.model import build_model
    from gisynth.families import grid_spec, to_spec
    from gisynth.game.build import game_from_edges
    from gisynth.game.kernels import numba_available
    from gisynth.game.product import compile_game
    from gisynth.solve.attractor import attractor
    from gisynth.solve.incremental import resolve_after_switch_on

    if not numba_available():
        return
    model = build_model(to_spec(grid_spec(3)))
    compile_game(model.agent, model.environment, model.interaction, model.task, backend="numba")
    game = game_from_edges([0, 1, 1], [(0, 1), (0, 2), (1, 1), (2, 0)], [False, True, False])
    attractor(game, backend="numba")
    before = attractor(game, edge_mask=[True, False, True, True], backend="numba")
    after = resolve_after_switch_on(game, before, [1], backend="numba", max_affected=game.n_states)
    assert after.rank.tolist() == [-1, 0, -1], "the re-solve warm-up did not reach its kernel's answer"
