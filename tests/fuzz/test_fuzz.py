"""Fuzz test: hostile and careless input to every command never gives a traceback, a hang, an
unbounded allocation or a message over several lines.

Each case (``hostile.make_case``) runs in-process with typer's CliRunner under a wall-clock
alarm; the cases that need a real process (FIFOs, ``/dev/zero``, a share of the special files)
run in a subprocess under ``RLIMIT_AS``. The default profile is ``GISYNTH_FUZZ_CASES=150`` cases
(well under a minute); ``GISYNTH_FUZZ_CASES=10000 pytest tests/fuzz`` is the long profile, and
``GISYNTH_FUZZ_SEED`` picks another sequence (docs/spec.md, "Errors").
"""

from __future__ import annotations

import os
import random
import resource
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from hostile import Case, load_seeds, make_case, make_dev_zero_case
from typer.testing import CliRunner

from gisynth.cli import app

CASES = int(os.environ.get("GISYNTH_FUZZ_CASES", "150"))
SEED = int(os.environ.get("GISYNTH_FUZZ_SEED", "16"))
SECONDS_PER_CASE = 20          # a hang, not a speed target: the slowest valid case takes ~2 s
MEMORY_LIMIT = 400 * 2**20     # the interpreter with numpy maps ~170 MiB; 200 MiB on top, and margin


class Hang(Exception):
    pass


def _alarm(signum, frame):
    raise Hang


def _problems(case: Case, code: int, stdout: str, stderr: str) -> list[str]:
    """What is wrong with one run (empty when it behaved)."""
    problems = []
    if code not in (0, 1, 2):
        problems.append(f"exit code {code}")
    if "Traceback" in stdout + stderr:
        problems.append("traceback")
    file_names = {f.name for f in case.files}
    usage = "Usage:" in stderr
    if usage and case.usage_errors_allowed:  # click's usage box: its format is the CLI's (issue 13)
        return problems + ([] if code == 2 else [f"a usage error with exit code {code}"])
    if case.args[0] == "check":  # check reports findings on stdout, file:line:col: level: message
        findings = [line for line in stdout.splitlines() if line.strip()]
        if code == 2 and not any(": error: " in line for line in findings):
            problems.append("check: exit 2 without an error finding")
        problems += [f"a finding that names none of the files: {line}" for line in findings
                     if file_names and not any(name in line for name in file_names)]
        return problems
    lines = [line for line in stderr.splitlines() if line.strip()]
    # one error format everywhere (issue 13): file:line:col: error: ..., or gisynth: error: ... with no file
    errors = [line for line in lines if ": error: " in line or line.startswith("gisynth: error:")]
    if code == 2 and not errors:
        problems.append("exit 2 without an error line")
    if errors and not usage and len(lines) != len(errors):
        problems.append("an error over several lines")
    for line in errors:  # an error caused by a file names it (file:line:col where known)
        if (file_names and case.kind != "output" and "error: --" not in line
                and not any(name in line for name in file_names)):
            problems.append(f"an error that names none of the case's files: {line}")
    return problems


def _run_in_process(case: Case, runner: CliRunner) -> tuple[int, str, str]:
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(SECONDS_PER_CASE)
    try:
        result = runner.invoke(app, case.args)
    except Hang:
        return -1, "", f"hang: over {SECONDS_PER_CASE} s"
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        import traceback
        trace = "".join(traceback.format_exception(result.exception))
        return 3, result.stdout, "Traceback (in process)\n" + trace
    return result.exit_code, result.stdout, result.stderr


def _limit_memory() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def _run_in_subprocess(case: Case, folder: Path) -> tuple[int, str, str]:
    try:
        done = subprocess.run([sys.executable, "-m", "gisynth", *case.args], capture_output=True, text=True,
                              cwd=folder, preexec_fn=_limit_memory, timeout=SECONDS_PER_CASE + 10,
                              stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return -1, "", "hang"
    return done.returncode, done.stdout, done.stderr


@pytest.fixture(scope="module")
def seeds():
    return load_seeds()


def test_hostile_inputs_to_every_command(seeds, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # outputs of default-named files stay in the temp folder
    rng = random.Random(SEED)
    runner = CliRunner()
    failures = []
    cases = [make_dev_zero_case()] if Path("/dev/zero").exists() else []
    for index in range(CASES):
        folder = tmp_path / f"case{index}"
        folder.mkdir()
        cases.append(make_case(rng, seeds, folder))
    for index, case in enumerate(cases):
        if case.subprocess:
            code, stdout, stderr = _run_in_subprocess(case, tmp_path)
        else:
            code, stdout, stderr = _run_in_process(case, runner)
        problems = _problems(case, code, stdout, stderr)
        if problems:
            failures.append(f"case {index} ({case.kind}) {case.args}: {problems}\n{stderr[-2000:]}")
    summary = "\n".join(f.splitlines()[0] for f in failures)
    assert not failures, (f"{len(failures)} of {len(cases)} cases misbehaved (seed {SEED}):\n{summary}\n\n"
                          + "\n".join(failures[:10]))
