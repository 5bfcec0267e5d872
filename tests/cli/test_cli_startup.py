"""What a process imports before it does any work: ``--help`` and ``import gisynth`` stay cheap.

Every ``gisynth`` process pays its imports (benchmarks/startup.py measures them); a command
imports what it needs when it runs. Checked by the modules loaded, not by a timing, so that a
busy machine cannot fail it: one fresh interpreter records ``sys.modules`` after each step.
"""

import json
import subprocess
import sys

from conftest import HANG_SECONDS, ROOT

# numpy and the spec models are the pipeline's; the others are single commands' (numba: large
# games, lark: parametric specs, networkx: references, the rest: plots, sweeps, BDDs).
HEAVY = ("numpy", "numba", "lark", "networkx", "matplotlib", "dask", "distributed", "pyarrow", "dd", "oxidd", "yaml",
         "gisynth.spec.models", "gisynth.pipeline")
PYDANTIC = "pydantic.main"  # typer validates a command's options with pydantic, so only the root --help goes without
# What solving the door game (a listed spec, a visit_all task, a small game) has no use for.
NOT_FOR_THE_DOOR_GAME = ("lark", "numba", "networkx", "matplotlib", "dask", "pyarrow", "dd", "oxidd", "gisynth.hybrid",
                         "gisynth.learn.session", "gisynth.control.controller")

_STEPS = """
import contextlib, json, sys
steps = {}
import gisynth
steps["import gisynth"] = sorted(sys.modules)
import gisynth.errors, gisynth.limits, gisynth.files
steps["import gisynth.errors, limits, files"] = sorted(sys.modules)
import gisynth.cli.app
steps["import gisynth.cli.app"] = sorted(sys.modules)
from gisynth.cli import main
for argv in (["--help"], ["--version"], ["solve", "--help"], ["check", "--help"], ["export", "strategy", "--help"]):
    sys.argv = ["gisynth", *argv]
    with contextlib.redirect_stdout(None), contextlib.suppress(SystemExit):
        main()
    steps["gisynth " + " ".join(argv)] = sorted(sys.modules)
sys.argv = ["gisynth", "solve", "specs/door_robot/opposite.yaml"]
with contextlib.redirect_stdout(None), contextlib.suppress(SystemExit):
    main()
solved = sorted(sys.modules)
print(json.dumps([steps, solved]))
"""


def test_help_and_the_package_import_nothing_heavy():
    result = subprocess.run([sys.executable, "-c", _STEPS], cwd=ROOT, capture_output=True, text=True,
                            timeout=HANG_SECONDS, check=True)
    steps, solved = json.loads(result.stdout)
    for step, modules in steps.items():
        loaded = [name for name in HEAVY if name in modules]
        assert not loaded, f"{step} imports {loaded}"
    for step in ("import gisynth", "import gisynth.errors, limits, files", "import gisynth.cli.app", "gisynth --help",
                 "gisynth --version"):
        assert PYDANTIC not in steps[step], f"{step} imports pydantic"
    assert not [name for name in steps["import gisynth"] if name.startswith("gisynth.")]
    assert "gisynth.pipeline" in solved
    assert not [name for name in NOT_FOR_THE_DOOR_GAME if name in solved]
