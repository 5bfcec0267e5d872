"""Every command block of every page (README.md, docs/*.md) runs as written from a fresh set-up.

A page's ```` ```sh ```` (or ``bash``, ``shell``) block is run by bash, ``set -e``, in a copy of the
checkout whose ``.venv`` is this test's environment (so ``.venv/bin/gisynth`` works as after the
README's set-up, and a bare ``gisynth`` is on PATH); a ```` ```python ```` block is run by that
environment's Python, in the same folder. A block must leave the checkout as it found it: outputs go
to a temporary folder or /tmp, never into the repository. The page's ``/tmp/`` is a folder of this
run's own, one per page (its blocks run in order and share it): another run of the tests, or of the
same commands by hand, on the machine then neither collides with it nor hands it stale results.

Markers (docs/getting-started.md, "Writing docs"):

* ```` ```console ```` or ```` ```text ````: output or a transcript, never run;
* ``<!-- docs-test: skip (reason) -->`` on the line before a block: not run, for the reason given
  (a fresh-machine install, a benchmark of minutes);
* ``<!-- docs-test: timeout 1800 -->`` before a block: allow it more than the default seconds;
* ``<!-- docs-test: slow (reason) -->`` before a block: a run of minutes, left to ``pytest -m slow``
  (``.ci/run`` runs both), so that the default suite stays under its 5 minutes.

The time limit is a guard against a hang, never a speed check: a block that takes 5 s on a quiet
machine may take 20 times that with both cores busy, and the default allows for it.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest
from conftest import HANG_SECONDS, ROOT
from zygote import SHIM

RUN = {"sh": "bash", "bash": "bash", "shell": "bash", "python": "python", "py": "python"}
DEFAULT_TIMEOUT = 900
_FENCE = re.compile(r"^(`{3,})\s*([^`\s]*)[^`]*$")  # CommonMark: no backtick in a backtick fence's info string
_MARKER = re.compile(r"^<!--\s*docs-test:\s*(skip|timeout|slow)\b\s*(.*?)\s*-->$")


@dataclass(frozen=True)
class Block:
    """One fenced block of a page: where it starts, its language, its text and its markers."""

    page: str
    line: int
    language: str
    text: str
    skip: str | None
    timeout: int
    slow: bool = False

    @property
    def name(self) -> str:
        return f"{self.page}:{self.line}"


def page_blocks(page: Path) -> list[Block]:
    """The fenced blocks of a Markdown page, each with the marker on the line before it."""
    lines = page.read_text(encoding="utf-8").splitlines()
    blocks, i = [], 0
    while i < len(lines):
        fence = _FENCE.match(lines[i])
        if not fence:
            i += 1
            continue
        ticks = fence.group(1)
        end = next((j for j in range(i + 1, len(lines)) if re.fullmatch(f"{ticks}`*\\s*", lines[j])), len(lines))
        marker = _MARKER.match(lines[i - 1].strip()) if i else None
        skip = marker.group(2) or "no reason given" if marker and marker.group(1) == "skip" else None
        timeout = max(DEFAULT_TIMEOUT, int(marker.group(2)) if marker and marker.group(1) == "timeout" else 0)
        blocks.append(Block(page.relative_to(ROOT).as_posix(), i + 1, fence.group(2).lower(),
                            "\n".join(lines[i + 1:end]) + "\n", skip, timeout,
                            bool(marker and marker.group(1) == "slow")))
        i = end + 1
    return blocks


def runnable_blocks() -> list[Block]:
    pages = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    return [b for page in pages for b in page_blocks(page) if b.language in RUN]


def _tracked_files() -> list[str]:
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, text=True)
    if listed.returncode != 0:
        pytest.skip("not a git checkout: the docs runner copies the tracked files")
    return [name for name in listed.stdout.split("\0") if name]


def _snapshot(folder: Path) -> dict[str, tuple[int, int]]:
    return {p.relative_to(folder).as_posix(): (p.stat().st_size, p.stat().st_mtime_ns)
            for p in folder.rglob("*") if p.is_file() and ".venv" not in p.parts}


def _environment(folder: Path, server: Path) -> Path:
    """This environment as a venv of its own whose ``bin/gisynth`` is the client of ``server``."""
    folder.mkdir()
    for entry in Path(sys.prefix).iterdir():
        if entry.name != "bin":
            (folder / entry.name).symlink_to(entry)
    (folder / "bin").mkdir()
    for entry in (Path(sys.prefix) / "bin").iterdir():
        if entry.name != "gisynth":
            (folder / "bin" / entry.name).symlink_to(entry)
    shim = folder / "bin" / "gisynth"
    shim.write_text(f"#!{sys.executable} -IS\n" + SHIM.format(socket=str(server)))
    shim.chmod(0o755)
    return folder


@pytest.fixture(scope="module")
def checkout(tmp_path_factory) -> Iterator[Path]:
    """A copy of the tracked files with this environment as its ``.venv``: the README's set-up,
    with ``.venv/bin/gisynth`` served by a pre-imported gisynth of the copy (tests/docs/zygote.py)."""
    if shutil.which("bash") is None:
        pytest.skip("bash is not installed")
    folder = tmp_path_factory.mktemp("checkout")
    for name in _tracked_files():
        source = ROOT / name
        if source.is_file():
            (folder / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, folder / name)
    with tempfile.TemporaryDirectory(prefix="gisynth-docs-") as sockets:  # short: a socket's path is at most 107 bytes
        socket = Path(sockets) / "gisynth"
        venv = _environment(tmp_path_factory.mktemp("venv") / ".venv", socket)
        (folder / ".venv").symlink_to(venv, target_is_directory=True)
        server = subprocess.Popen([sys.executable, str(Path(__file__).with_name("zygote.py")), str(socket)], cwd=folder,
                                  env={**os.environ, "COLUMNS": "100", "PYTHONPATH": str(folder), "PYTHONDONTWRITEBYTECODE": "1"},
                                  stdin=subprocess.DEVNULL)
        try:
            deadline = time.monotonic() + HANG_SECONDS  # a guard against a hang, not a speed check
            while not socket.exists():
                assert server.poll() is None and time.monotonic() < deadline, "the gisynth server did not start"
                time.sleep(0.05)
            yield folder
        finally:
            server.kill()
            server.wait(timeout=HANG_SECONDS)


def block_text(block: Block, page_tmp: Path) -> str:
    """What runs for a block: its text with the page's ``/tmp/`` in ``page_tmp``."""
    return block.text.replace("/tmp/", f"{page_tmp}/")


@pytest.fixture(scope="module")
def page_tmps(tmp_path_factory) -> dict[str, Path]:
    """One temporary folder per page, made when the page's first block runs."""
    return {}


BLOCKS = runnable_blocks()


# A page's blocks run in order in one pytest-xdist worker (they share the page's /tmp); pages spread.
@pytest.mark.parametrize("block", [pytest.param(b, id=b.name, marks=[pytest.mark.xdist_group(b.page)]
                                                + ([pytest.mark.slow] if b.slow else [])) for b in BLOCKS])
def test_block_runs_as_written(block: Block, checkout: Path, tmp_path: Path, page_tmps, tmp_path_factory):
    if block.skip:
        pytest.skip(f"{block.name}: {block.skip}")
    if block.page not in page_tmps:
        page_tmps[block.page] = tmp_path_factory.mktemp(Path(block.page).stem)
    text = block_text(block, page_tmps[block.page])
    if RUN[block.language] == "bash":
        command = ["bash", "-e", "-o", "pipefail", "-c", text]
    else:
        command = [str(checkout / ".venv" / "bin" / "python"), "-c", text]
    env = {**os.environ, "PATH": f"{checkout / '.venv' / 'bin'}{os.pathsep}{os.environ.get('PATH', '')}",
           "TMPDIR": str(tmp_path), "COLUMNS": "100"}
    before = _snapshot(checkout)
    try:
        result = subprocess.run(command, cwd=checkout, env=env, capture_output=True, text=True, timeout=block.timeout)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{block.name}: still running after {block.timeout} s (mark it <!-- docs-test: timeout N -->)")
    assert result.returncode == 0, f"{block.name} failed ({result.returncode}):\n{block.text}\n{result.stdout}\n{result.stderr}"
    after = _snapshot(checkout)
    changed = sorted(name for name in after.keys() | before.keys() if after.get(name) != before.get(name))
    assert not changed, f"{block.name} wrote into the repository: {', '.join(changed)} (write to a temp folder or /tmp)"


def test_markers_are_read():
    page = ROOT / "tests" / "data" / "docs" / "marked.md"
    blocks = {b.line: b for b in page_blocks(page)}
    assert blocks[4].language == "sh" and blocks[4].skip == "(a fresh machine)"
    assert blocks[9].timeout == 1800 and blocks[9].skip is None
    assert blocks[13].language == "console"
    assert blocks[26].slow and not blocks[9].slow and blocks[26].timeout == DEFAULT_TIMEOUT
    assert sorted(blocks) == [4, 9, 13, 19, 26]  # the inline fence is text, the nested one is inside a block
    assert blocks[19].language == "markdown"


def test_the_time_limit_only_guards_against_a_hang():
    # a block is never failed for being slow on a busy machine: 60 s failed three blocks under load (issue 26)
    assert min(block.timeout for block in BLOCKS) >= 900


def test_every_tmp_of_a_block_is_the_pages():
    # a bare /tmp (no slash after it) is the machine's, where another run's files may lie: control.md's
    # controller import passed on a stale /tmp/door_controller.py, and failed once that was gone
    assert not [b.name for b in BLOCKS if re.search(r"/tmp\b(?!/)", b.text)]


def test_a_pages_tmp_is_its_own(tmp_path):
    block = Block("docs/x.md", 1, "sh", "gisynth solve --json /tmp/a.json && cat /tmp/a.json\n", None, DEFAULT_TIMEOUT)
    assert block_text(block, tmp_path) == f"gisynth solve --json {tmp_path}/a.json && cat {tmp_path}/a.json\n"
