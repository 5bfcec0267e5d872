"""The public API (gisynth/__init__.py): what imports as documented, and its types checked by mypy."""

import importlib
import subprocess
import sys
import types
from pathlib import Path

import pytest
from conftest import ROOT

import gisynth


def test_the_solve_package_is_not_shadowed_by_a_function():
    import gisynth.solve as solve_package
    import gisynth.solve.attractor

    assert isinstance(solve_package, types.ModuleType)
    assert gisynth.solve is solve_package and gisynth.solve.attractor.attractor is not None
    assert callable(gisynth.solve_game)


def test_every_exported_name_exists_and_the_result_types_are_there():
    for name in gisynth.__all__:
        assert hasattr(gisynth, name), name
    for name in ("Spec", "Game", "Region", "Play", "Solution"):
        assert isinstance(getattr(gisynth, name), type)


def test_the_package_says_it_is_typed():
    assert (Path(gisynth.__file__).parent / "py.typed").is_file()


@pytest.mark.slow  # 8.5 s of mypy; .ci/run runs it after the default suite, beside the package check
def test_public_api_type_checks(tmp_path):
    if importlib.util.find_spec("mypy") is None:
        pytest.skip("mypy is not installed (it is a test dependency: pip install -e '.[test]')")
    # the API as a notebook uses it, under [tool.mypy] (strict); the package's own modules are read for their
    # types here, and checked by a plain `mypy` in .ci/run
    result = subprocess.run([sys.executable, "-m", "mypy", "--cache-dir", str(tmp_path), "tests/api/api_usage.py"],
                            cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def test_names_and_stages_load_on_first_use():
    """``import gisynth`` imports nothing of the pipeline (tests/cli/test_cli_startup.py); a name or a
    stage's package is imported when it is first used, and a misspelt one is an AttributeError."""
    assert isinstance(gisynth.game, types.ModuleType) and gisynth.game.__name__ == "gisynth.game"
    assert {"solve_game", "Spec", "__version__"} <= set(dir(gisynth))
    assert not hasattr(gisynth, "solve_gam")
    with pytest.raises(AttributeError, match="no attribute 'Sepc'"):
        gisynth.Sepc  # noqa: B018
