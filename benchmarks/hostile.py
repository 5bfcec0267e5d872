"""Benchmark: the hostile inputs of issue 16, each run as ``gisynth`` would be, with its wall time
and peak memory against the baseline measured in the same run (``gisynth check`` on the door
spec: the interpreter, the imports and a small spec).

Run: ``.venv/bin/python benchmarks/hostile.py [--repeat 3]``.

Each row is one subprocess per repeat (its own peak RSS, from ``os.wait4``), the fastest repeat
shown, so that a busy machine's noise does not land on one row or the baseline; "extra" is its
time and memory beyond the baseline. CPU seconds (user + system, from the same ``wait4``) are
shown too: on a shared machine they vary less than wall time. The acceptance of issue 16 is one located error line (or the documented
behaviour) within a second and under 200 MiB beyond the interpreter.
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
OPPOSITE = (ROOT / "specs" / "door_robot" / "opposite.yaml").read_text(encoding="utf-8")


def ring(n: int, action: str) -> dict:
    return {"states": [f"s{i}" for i in range(n)], "initial": "all",
            "transitions": [[f"s{i}", action, f"s{(i + 1) % n}"] for i in range(n)]}


def inputs(folder: Path) -> list[tuple[str, list[str]]]:
    """(name, arguments) of each case, its files written into ``folder``."""
    def put(name: str, text: str | bytes) -> str:
        path = folder / name
        path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8"))
        return str(path)

    os.mkfifo(folder / "fifo.yaml")
    line = {"agent": {"states": [f"q{i}" for i in range(200)], "initial": ["q0"],
                      "adjacency": {f"q{i}": [f"q{i + 1}"] for i in range(199)}},
            "environment": {"states": ["e"], "silent": "w"}, "task": {"visit_all": [f"q{i}" for i in range(1, 21)]}}
    big = {"agent": {"states": [f"s{i}" for i in range(20_000)],
                     "transitions": [[f"s{i}", f"a{i}", f"s{(i + 1) % 20_000}"] for i in range(20_000)]},
           "environment": {"states": ["e"], "silent": "w"}, "task": {"reach": ["s5"]}}
    polygon = [[1000 * math.cos(6.283 * i / 2000), 1000 * math.sin(6.283 * i / 2000)]
               for i in range(2000)]
    put("states.hoa", "HOA: v1 States: 2000000000 Start: 0 AP: 0 Acceptance: 0 t --BODY-- --END--")
    put("flat.hoa", 'HOA: v1 States: 1 Start: 0 AP: 1 "at_1" Acceptance: 1 Inf(0) --BODY-- State: 0 {0} ['
        + " & ".join(["0"] * 100_000) + "] 0 --END--")
    put("comments.hoa", "HOA: v1 " + "/*" * 100_000 + "*/" * 100_000 + " States: 1")
    return [
        ("baseline: check the door spec", ["check", str(ROOT / "specs" / "door_robot" / "opposite.yaml")]),
        ("YAML nested 100,000 deep", ["solve", put("deep.yaml", "a: " + "[" * 100_000 + "]" * 100_000)]),
        ("a 5,000-digit integer", ["solve", put("int.yaml", "agent: " + "9" * 5000)]),
        ("HOA States: 2000000000", ["solve", put("hoa1.yaml", OPPOSITE.replace("  visit_all: [1, 2, 3, 4]", "  hoa: states.hoa"))]),
        ("HOA flat conjunction of 100,000", ["solve", put("hoa2.yaml", OPPOSITE.replace("  visit_all: [1, 2, 3, 4]", "  hoa: flat.hoa"))]),
        ("HOA comments nested 100,000 deep", ["solve", put("hoa3.yaml", OPPOSITE.replace("  visit_all: [1, 2, 3, 4]", "  hoa: comments.hoa"))]),
        ("/dev/zero as the spec", ["solve", "/dev/zero"]),
        ("a FIFO as the spec", ["solve", str(folder / "fifo.yaml")]),
        ("two 6,000-state players, initial: all", ["solve", "--max-states", "1000", put("init.yaml", yaml.safe_dump(
            {"agent": ring(6000, "go"), "environment": ring(6000, "turn"), "task": {"reach": ["s1"]}}))]),
        ("moves: complete over 2,000 states", ["solve", put("complete.yaml", yaml.safe_dump(
            {"agent": ring(3, "go"), "environment": {"states": [f"e{i}" for i in range(2000)], "moves": "complete"},
             "task": {"reach": ["s1"]}}))]),
        ("20,000 states, 20,000 action names", ["solve", "--max-states", "1000", put("big.yaml", yaml.safe_dump(big))]),
        ("visit_all of 20 on a 200-state path", ["solve", put("visit.yaml", yaml.safe_dump(line))]),
        ("a room of 2,000 vertices", ["solve", put("room.yaml", OPPOSITE + "world:\n  rooms:\n    1: " + yaml.safe_dump(polygon, default_flow_style=True))]),
        ("a play file nested 100,000 deep", ["simulate", "--play", put("play.json", "[" * 100_000 + "]" * 100_000)]),
        ("a play file that is not UTF-8", ["simulate", "--play", put("bad.json", b'{"play": "\xff"}')]),
    ]


def run(args: list[str]) -> tuple[int, float, float, float, str]:
    """Exit code, wall seconds, CPU seconds (user + system), peak RSS in MiB and the last stderr
    line of ``gisynth ARGS``."""
    started = time.perf_counter()
    with tempfile.TemporaryFile() as err:
        process = subprocess.Popen([sys.executable, "-m", "gisynth", *args], stdout=subprocess.DEVNULL,
                                   stderr=err, stdin=subprocess.DEVNULL)
        _, status, usage = os.wait4(process.pid, 0)
        seconds = time.perf_counter() - started
        err.seek(0)
        lines = err.read().decode("utf-8", "replace").strip().splitlines()
    cpu = usage.ru_utime + usage.ru_stime
    return os.waitstatus_to_exitcode(status), seconds, cpu, usage.ru_maxrss / 1024, lines[-1] if lines else ""


def fastest(args: list[str], repeat: int) -> tuple[int, float, float, float, str]:
    """``run`` ``repeat`` times: the exit code, time and memory of the fastest, its message."""
    return min((run(args) for _ in range(repeat)), key=lambda result: result[1])


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per case; the fastest is shown")
    repeat = parser.parse_args(argv).repeat
    with tempfile.TemporaryDirectory() as folder:
        cases = inputs(Path(folder))
        rows = [(name, *fastest(args, repeat)) for name, args in cases]
    _, _, base_s, base_cpu, base_mib, _ = rows[0]
    print(f"{'case':40} {'exit':>4} {'s':>6} {'extra s':>8} {'CPU s':>6} {'extra':>6} {'MiB':>6} {'extra MiB':>9}  message")
    for name, code, seconds, cpu, mib, message in rows:
        print(f"{name:40} {code:>4} {seconds:6.2f} {seconds - base_s:8.2f} {cpu:6.2f} {cpu - base_cpu:6.2f} {mib:6.0f} "
              f"{mib - base_mib:9.0f}  {message[:100].replace(folder, '')}")


if __name__ == "__main__":
    main()
