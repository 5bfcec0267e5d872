"""The package as pip sees it: a wheel and an sdist that build and pass twine, and a core install
light enough for the pre-commit hook (``gisynth check`` without numba, matplotlib or pillow)."""

from __future__ import annotations

import importlib.util
import re
import shutil
import subprocess
import sys
import zipfile
from email.parser import Parser
from pathlib import Path

import pytest
from conftest import DOOR_SPECS, ROOT

HEAVY = ("numba", "llvmlite", "matplotlib", "PIL", "networkx")


def _tracked_copy(folder: Path) -> Path:
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, text=True)
    if listed.returncode != 0:
        pytest.skip("not a git checkout")
    for name in filter(None, listed.stdout.split("\0")):
        if (ROOT / name).is_file():
            (folder / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, folder / name)
    return folder


@pytest.fixture(scope="module")
def dist(tmp_path_factory) -> Path:
    """The wheel and the sdist, built from a copy of the checkout (the build writes next to its sources)."""
    for module in ("build", "twine", "setuptools"):
        if importlib.util.find_spec(module) is None:
            pytest.skip(f"{module} is not installed (a test dependency: pip install -e '.[test]')")
    source = _tracked_copy(tmp_path_factory.mktemp("source"))
    out = tmp_path_factory.mktemp("dist")
    built = subprocess.run([sys.executable, "-m", "build", "--no-isolation", "--sdist", "--wheel", "--outdir", str(out),
                            str(source)], capture_output=True, text=True)
    assert built.returncode == 0, built.stdout[-3000:] + built.stderr[-3000:]
    return out


def test_wheel_and_sdist_pass_twine_check(dist):
    files = sorted(str(p) for p in dist.iterdir())
    assert any(f.endswith(".whl") for f in files) and any(f.endswith(".tar.gz") for f in files)
    checked = subprocess.run([sys.executable, "-m", "twine", "check", "--strict", *files], capture_output=True, text=True)
    assert checked.returncode == 0, checked.stdout + checked.stderr


def test_wheel_ships_the_data_and_the_type_marker_and_keeps_heavy_dependencies_optional(dist):
    wheel = next(dist.glob("*.whl"))
    with zipfile.ZipFile(wheel) as archive:
        names = set(archive.namelist())
        metadata = Parser().parsestr(archive.read(next(n for n in names if n.endswith("/METADATA"))).decode())
    assert {"gisynth/py.typed", "gisynth/data/door_robot_opposite.yaml", "gisynth/cli/app.py"} <= names
    required = metadata.get_all("Requires-Dist")
    core = [r for r in required if "extra ==" not in r]
    assert not [r for r in core if r.split(">")[0].split("[")[0].strip().lower() in {"numba", "matplotlib", "pillow"}]
    assert {"fast", "plot", "test"} <= set(metadata.get_all("Provides-Extra"))


# A None in sys.modules is how Python spells "not installed" for import and find_spec alike.
BLOCK_HEAVY = f"""
import sys
sys.modules.update(dict.fromkeys({HEAVY!r}))
sys.argv = ["gisynth", *sys.argv[1:]]
from gisynth.cli import main
main()
"""


def test_check_and_solve_run_without_the_heavy_dependencies():
    for args in (["check", str(DOOR_SPECS / "opposite.yaml")], ["solve", "--require", "any"]):
        result = subprocess.run([sys.executable, "-c", BLOCK_HEAVY, *args], capture_output=True, text=True)
        assert result.returncode == 0, result.stdout + result.stderr


def test_a_plot_without_matplotlib_names_the_extra(tmp_path):
    result = subprocess.run([sys.executable, "-c", BLOCK_HEAVY, "simulate", "--plot", str(tmp_path / "p.png")],
                            capture_output=True, text=True)
    assert result.returncode == 2, result.stdout + result.stderr
    assert result.stderr == "gisynth: error: --plot needs matplotlib (in gisynth's checkout: pip install '.[plot]')\n"
    assert not (tmp_path / "p.png").exists()


def _extras() -> set[str]:
    import tomllib

    return set(tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["optional-dependencies"])


def test_every_install_hint_names_an_extra_of_this_checkout():
    # gisynth is not on PyPI: a hint must be the checkout's `pip install '.[extra]'`, made in one place
    sources = {path: path.read_text() for path in (ROOT / "gisynth").rglob("*.py") if path.name != "errors.py"}
    assert not [path for path, text in sources.items() if "pip install" in text]
    named = {extra for text in sources.values()
             for extra in re.findall(r"install_hint\(['\"](\w+)['\"]\)", text)}
    assert named and named <= _extras() - {"test"}


def test_every_install_the_docs_name_is_the_checkouts():
    # `pip install 'gisynth[extra]'` asks the package index for a project that is not there
    pages = [ROOT / "README.md", ROOT / "pyproject.toml", *(ROOT / "docs").glob("*.md")]
    index = re.compile(r"pip install(\s+[^\s&;|`]+)*?\s+'?gisynth(?![-\w])")
    assert not [f"{page.name}:{n}" for page in pages for n, line in enumerate(page.read_text().splitlines(), 1)
                if index.search(line) and "@ git+" not in line]


def test_the_readme_install_serves_every_command():
    readme = (ROOT / "README.md").read_text()
    main_command = next(line for line in readme.splitlines() if "gisynth solve" in line and "pip install" in line)
    installed = set(re.search(r"pip install '\.\[([\w,]+)\]'", main_command).group(1).split(","))
    assert installed == _extras() - {"test"}


def test_a_sweep_without_pyarrow_names_the_checkouts_install(tmp_path):
    script = BLOCK_HEAVY.replace(repr(HEAVY), repr(("pyarrow",)))
    result = subprocess.run([sys.executable, "-c", script, "sweep", str(ROOT / "specs" / "sweeps" / "paper.yaml"),
                             "-o", str(tmp_path / "out")], capture_output=True, text=True)
    assert result.returncode == 2, result.stdout + result.stderr
    assert result.stderr == ("gisynth: error: gisynth sweep writes Parquet with pyarrow "
                             "(in gisynth's checkout: pip install '.[sweep]')\n")
