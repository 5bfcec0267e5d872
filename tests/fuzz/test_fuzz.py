"""Fuzz test: hostile and careless input to every command never gives a traceback, a hang, an
unbounded allocation, a message over several lines or a half-written file; control answers every
line it reads with one reply of the protocol.

Each case (``hostile.make_case``) runs in-process with typer's CliRunner under a wall-clock
alarm; the cases that need a real process (FIFOs, ``/dev/zero``, a share of the special files)
run in a subprocess under ``RLIMIT_AS``. The default profile is ``GISYNTH_FUZZ_CASES=150`` cases
(well under a minute); ``GISYNTH_FUZZ_CASES=10000 pytest tests/fuzz`` is the long profile, and
``GISYNTH_FUZZ_SEED`` picks another sequence (docs/spec.md, "Errors").
"""

from __future__ import annotations

import json
import os
import random
import resource
import signal
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest
from conftest import HANG_SECONDS
from hostile import Case, load_seeds, make_case, make_dev_zero_case
from typer.testing import CliRunner

from gisynth.cli import app
from gisynth.control.protocol import control_schema

CASES = int(os.environ.get("GISYNTH_FUZZ_CASES", "150"))
SEED = int(os.environ.get("GISYNTH_FUZZ_SEED", "16"))
# A hang, not a speed target: the slowest valid case takes ~2 s on a quiet machine, and a subprocess
# (which also starts Python and imports gisynth) took 8.6 s for `solve /dev/zero` at a load of 18 on
# 2 cores and over 30 s once (seed 1); 20 s and 90 s were limits a busy machine could trip.
SECONDS_PER_CASE = SUBPROCESS_SECONDS = HANG_SECONDS
MEMORY_LIMIT = 400 * 2**20     # the interpreter with numpy maps ~170 MiB; 200 MiB on top, and margin


REPLY = jsonschema.Draft202012Validator({"$defs": control_schema()["$defs"], "$ref": "#/$defs/reply"})
SWEEP_REPORT = ": results.csv, results.parquet, timings.csv ("  # sweep's last line on stderr, after the folder


class Hang(Exception):
    pass


def _alarm(signum, frame):
    raise Hang


def _control_replies(case: Case, stdout: str) -> list[str]:
    """control on stdin answers each line it read with one reply of the schema."""
    lines = case.stdin.count(b"\n") + (1 if case.stdin and not case.stdin.endswith(b"\n") else 0)
    replies = stdout.splitlines()
    if len(replies) != lines:
        return [f"control: {len(replies)} replies to {lines} lines"]
    problems = []
    for reply in replies:
        try:
            REPLY.validate(json.loads(reply))
        except (ValueError, jsonschema.ValidationError) as error:
            problems.append(f"control: a reply not of the schema: {reply[:200]} ({str(error)[:200]})")
    return problems


def _problems(case: Case, code: int, stdout: str, stderr: str, folder: Path) -> list[str]:
    """What is wrong with one run (empty when it behaved)."""
    problems = []
    if code not in (0, 1, 2):
        problems.append(f"exit code {code}")
    if "Traceback" in stdout + stderr:
        problems.append("traceback")
    problems += [f"half-written: {path.name} left behind" for path in folder.rglob(".*.tmp")]
    if case.args[0] == "control" and code == 0 and "--listen" not in case.args:
        problems += _control_replies(case, stdout)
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
    if case.args[0] == "sweep":  # one line per finding (cells' errors, plan warnings), then where it wrote
        stray = [line for line in lines if ": error: " not in line and ": warning: " not in line
                 and SWEEP_REPORT not in line]
        problems += [f"sweep: a line that is no finding: {stray[0]}"] if stray else []
    elif errors and not usage and len(lines) != len(errors):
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
        result = runner.invoke(app, case.args, input=case.stdin)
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
                              cwd=folder, preexec_fn=_limit_memory, timeout=SUBPROCESS_SECONDS,
                              stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return -1, "", "hang"
    return done.returncode, done.stdout, done.stderr


@pytest.fixture(scope="module")
def seeds():
    return load_seeds()


SHARDS = 4  # the cases in shards, so that the parallel run spreads them over its workers


@pytest.mark.parametrize("shard", range(SHARDS))
def test_hostile_inputs_to_every_command(shard, seeds, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # outputs of default-named files stay in the temp folder
    rng = random.Random(SEED)  # every shard draws all the cases (the same ones) and runs its own
    runner = CliRunner()
    failures = []
    cases = [(make_dev_zero_case(), tmp_path / "none")] if Path("/dev/zero").exists() else []
    for index in range(CASES):
        folder = tmp_path / f"case{index}"
        folder.mkdir()
        cases.append((make_case(rng, seeds, folder), folder))
    for index, (case, folder) in enumerate(cases):
        if index % SHARDS != shard:
            continue
        if case.subprocess:
            code, stdout, stderr = _run_in_subprocess(case, tmp_path)
        else:
            code, stdout, stderr = _run_in_process(case, runner)
        problems = _problems(case, code, stdout, stderr, folder)
        if problems:
            failures.append(f"case {index} ({case.kind}) {case.args}: {problems}\n{stderr[-2000:]}")
    summary = "\n".join(f.splitlines()[0] for f in failures)
    assert not failures, (f"{len(failures)} of {len(cases)} cases misbehaved (seed {SEED}):\n{summary}\n\n"
                          + "\n".join(failures[:10]))


def _command_paths() -> set[tuple[str, ...]]:
    """Every command of the CLI, a group's subcommands by their group (``("export", "strategy")``)."""
    import typer

    paths = set()
    for name, command in typer.main.get_command(app).commands.items():  # typer's own click: a group has .commands
        if hasattr(command, "commands"):
            paths |= {(name, sub) for sub in command.commands}
        else:
            paths.add((name,))
    return paths


def test_the_cases_cover_every_command(seeds, tmp_path):
    """A command added to the CLI without hostile cases of its own fails here."""
    rng = random.Random(SEED)
    covered = set()
    for index in range(CASES):
        folder = tmp_path / f"case{index}"
        folder.mkdir()
        args = make_case(rng, seeds, folder).args
        covered |= {tuple(args[:1]), tuple(args[:2])}
    assert _command_paths() - covered == set()
