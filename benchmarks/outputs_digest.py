"""Behaviour check: one sha256 per command output over every shipped spec, to compare two trees.

Run: ``PYTHONPATH=$PWD .venv/bin/python -m benchmarks.outputs_digest [--quick] > digests.txt``
from a tree's root (its own code is imported), then ``diff`` two trees' files. A restructuring
that changes no behaviour leaves every line the same (issue 22's acceptance).

For each spec under ``specs/`` (the gallery's included) and the built-in door game, in-process
through the CLI (``gisynth.cli.app``, as the console script runs it, terminal 100 columns wide):
``solve`` (the console report), ``solve --json``, ``learn --seed 1 --games 3 --agent learning``,
and ``export`` in every format: ``dot --what`` each drawing, ``json``, ``pgsolver``, ``hoa``,
``strategy`` and ``counterstrategy`` in each of their formats. Each line is
``sha256  exit-code  command``; the digest covers stdout, stderr and the written file, so a refusal
(a spec with no adversary class for ``learn``, a drawing over ``--max-states``) is compared too.
``--quick`` skips the two largest gallery specs (the 40-wide gridworld and its map form at 10);
``--spec specs/gallery/warehouse.yaml`` runs only the specs named.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import sys
import tempfile
from pathlib import Path

from typer.testing import CliRunner

QUICK_SKIP = ("tulip_gridworld_40.yaml", "tulip_gridworld_map_10.yaml")
DRAWINGS = ("agent", "environment", "task", "product", "game", "strategy")


def commands(spec: str, out: str) -> list[list[str]]:
    """Every command run on ``spec``; ``out`` is the file each writes (hashed after it)."""
    runs = [["solve", spec], ["solve", spec, "--json", out],
            ["learn", spec, "--seed", "1", "--games", "3", "--agent", "learning", "--json", out]]
    runs += [["export", "dot", spec, "--what", what, "-o", out] for what in DRAWINGS]
    runs += [["export", fmt, spec, "-o", out] for fmt in ("json", "pgsolver", "hoa")]
    runs += [["export", "strategy", spec, "--format", f, "-o", out] for f in ("json", "python", "mealy")]
    runs += [["export", "counterstrategy", spec, "--format", f, "-o", out] for f in ("json", "python", "mealy", "dot")]
    return runs


def specs(root: Path, quick: bool) -> list[str]:
    """The shipped specs (relative paths, sorted), then '' for the built-in door game."""
    found = sorted(str(p.relative_to(root)) for p in (root / "specs").rglob("*.yaml")
                   if "sweeps" not in p.parts and not (quick and p.name in QUICK_SKIP))
    return found + [""]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="skip the two largest gallery specs")
    parser.add_argument("--spec", action="append", help="only this spec (a path under specs/; repeatable)")
    args = parser.parse_args()
    os.environ["COLUMNS"] = "100"
    from gisynth.cli import app

    root = Path.cwd()
    runner = CliRunner()
    count = 0
    with tempfile.TemporaryDirectory() as tmp:
        # Run in a scratch folder that sees specs/ by the same relative path in any tree, so
        # that no output names the tree or the scratch folder.
        os.chdir(tmp)
        (Path(tmp) / "specs").symlink_to(root / "specs")
        out = Path("out")
        for spec in args.spec or specs(root, args.quick):
            for argv in commands(spec, str(out)):
                argv = [a for a in argv if a != ""]
                out.unlink(missing_ok=True)
                result = runner.invoke(app, argv, env={"COLUMNS": "100", "NO_COLOR": "1"})
                digest = hashlib.sha256()
                digest.update(result.stdout_bytes)
                digest.update(b"\0" + (result.stderr_bytes or b""))
                if out.exists():
                    digest.update(b"\0" + out.read_bytes())
                if result.exception is not None and not isinstance(result.exception, SystemExit):
                    digest.update(b"\0" + repr(result.exception).encode())
                print(f"{digest.hexdigest()}  {result.exit_code}  gisynth {' '.join(argv)}", flush=True)
                count += 1
    print(f"{count} outputs", file=sys.stderr)


if __name__ == "__main__":
    main()
