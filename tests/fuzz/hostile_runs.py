"""Seeded hostile cases for the commands that keep state across their input: ``control``'s request
lines (malformed, oversized, of the wrong types, not UTF-8) and ``sweep``'s plans and results
folders (bad plans, outputs that cannot be written, folders an interrupted run left, then
damaged). ``hostile.make_case`` draws from here; everything follows from the ``random.Random``.
"""

from __future__ import annotations

import json
import random
import shutil
import tempfile
from pathlib import Path

from hostile import HOSTILE_SNIPPETS, Case, mutate_json, mutate_text, special_file, write

ROOT = Path(__file__).resolve().parents[2]
OPPOSITE = ROOT / "specs" / "door_robot" / "opposite.yaml"

REQUESTS: list[dict] = [
    {"type": "hello"}, {"type": "hello", "token": "x"},
    {"type": "start", "agent": "1", "environment": "ad"}, {"type": "start", "agent": "2", "environment": "bf", "id": 1},
    {"type": "start", "agent": {"x": 0}, "environment": "ad", "task": "1"}, {"type": "move", "id": "m"},
    {"type": "move"}, {"type": "environment", "action": "ae"}, {"type": "environment", "state": "ef"},
    {"type": "environment", "action": "bf", "id": [1]}, {"type": "end"},
]
# A plan of four tiny sessions: the fuzz test runs it, so it must take well under a second.
PLAN = """name: fuzz
specs: opposite.yaml
seeds: {first: 0, count: 2}
agents: [learning, no-learning]
adversaries: [optimal]
games: 2
max_turns_per_game: 8
"""


def control_input(rng: random.Random, max_line_bytes: int) -> bytes:
    """A session's worth of request lines, some valid, most not."""
    lines = []
    for _ in range(rng.randint(1, 12)):
        text = json.dumps(rng.choice(REQUESTS))
        choice = rng.random()
        if choice < 0.3:
            line = text.encode()
        elif choice < 0.6:
            line = mutate_json(rng, text).encode("utf-8", "surrogatepass")
        elif choice < 0.75:  # oversized: a long value, or no JSON at all
            line = text.replace('"1"', json.dumps("9" * rng.randint(max_line_bytes - 40, 3 * max_line_bytes))).encode()
            line = line if len(line) > max_line_bytes or rng.random() < 0.5 else b"x" * (max_line_bytes + 1)
        elif choice < 0.9:
            line = mutate_text(rng, text).replace("\n", " ").encode("utf-8", "surrogatepass")
        else:
            line = rng.choice([b"", b"\xff\xfe", b"\r", b"[" * 5000, b"{}", b"null", b'"move"', b"1e400",
                               rng.choice(HOSTILE_SNIPPETS).encode("utf-8", "surrogatepass")])
        lines.append(line)
    data = rng.choice([b"\n", b"\r\n"]).join(lines)
    return data if rng.random() < 0.3 else data + b"\n"


def control_case(rng: random.Random, model: str, folder: Path) -> Case:
    """``control`` on stdin with hostile lines, a hostile model file, or a token file it cannot use."""
    limit = rng.choice([64, 200, 65536])
    args = ["control", "--max-line-bytes", str(limit), "--seed", str(rng.randint(0, 3))]
    files: list[Path] = []
    choice = rng.random()
    if choice < 0.2:
        path = write(folder, "model.json", mutate_json(rng, model), rng)
        args += ["--model", str(path)]
        files.append(path)
    elif choice < 0.3:
        path = special_file(rng, folder)
        args += ["--model", str(path)]
        files.append(path)
    elif choice < 0.4:  # never a usable token: a valid one would start a server that waits for clients
        path = special_file(rng, folder) if rng.random() < 0.7 else write(folder, "token", rng.choice(["", " \n", "x" * 1001]), rng)
        args += ["--listen", rng.choice(["127.0.0.1:0", "0.0.0.0:0", "[::1]:0"]), "--token-file", str(path)]
        files.append(path)
    elif choice < 0.45:
        args += ["--listen", rng.choice(["0.0.0.0:0", "[::]:0", "192.0.2.1:1", "127.0.0.1:99999", "127.0.0.1", ":0"])]
    return Case(args, files, "control", stdin=control_input(rng, limit))


def reference_folder() -> dict[str, bytes]:
    """The files a finished run of ``PLAN`` writes (made once, with the library itself)."""
    from gisynth.sweep.engines import LocalEngine
    from gisynth.sweep.run import run_sweep

    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        shutil.copy(OPPOSITE, folder / "opposite.yaml")
        (folder / "plan.yaml").write_text(PLAN)
        run_sweep(folder / "plan.yaml", folder / "out", LocalEngine(1))
        return {path.name: path.read_bytes() for path in sorted((folder / "out").iterdir())}


def _damaged(rng: random.Random, data: bytes) -> bytes:
    """A file as a crash, a full disk or a careless hand leaves it."""
    choice = rng.random()
    if choice < 0.3:  # a run cut short: fewer rows, whole lines
        lines = data.splitlines(keepends=True)
        return b"".join(lines[:rng.randint(0, len(lines))])
    if choice < 0.5:
        return data[:rng.randint(0, len(data))]
    if choice < 0.6:
        return b""
    if choice < 0.7:
        k = rng.randint(0, len(data))
        return data[:k] + rng.choice([b"\xff", b"\x00", b"\n", b",", b'"']) + data[k:]
    return mutate_text(rng, data.decode("utf-8", "replace")).encode("utf-8", "surrogatepass")


def sweep_case(rng: random.Random, results: dict[str, bytes], folder: Path) -> Case:
    """``sweep`` on a hostile plan, into an output it cannot use, or resuming a damaged folder."""
    shutil.copy(OPPOSITE, folder / "opposite.yaml")
    plan_text = PLAN if rng.random() < 0.5 else mutate_text(rng, PLAN)
    plan = write(folder, "plan.yaml", plan_text, rng)
    out = folder / "out"
    choice = rng.random()
    if choice < 0.25:
        out = special_file(rng, folder) if rng.random() < 0.7 else write(folder, "a-file", "x", rng)
    elif choice < 0.85:  # what an interrupted run left, then damaged
        out.mkdir()
        for name, data in results.items():
            fate = rng.random()
            if fate < 0.15:
                continue
            if fate < 0.2:
                (out / name).mkdir()
            elif fate < 0.6:
                (out / name).write_bytes(_damaged(rng, data))
            else:
                (out / name).write_bytes(data)
    args = ["sweep", str(plan), "-o", str(out), "--workers", "1"]
    files = [plan, out, folder / "opposite.yaml"]
    if rng.random() < 0.15:
        files.append(special_file(rng, folder))
        args += ["--plot", str(files[-1])]
    return Case(args, files, "sweep")
