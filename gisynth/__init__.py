"""gisynth: symbolic planning and control with game theory and grammatical inference.

The pipeline is one call away::

    import gisynth
    spec = gisynth.load_spec("specs/door_robot/opposite.yaml")
    game = gisynth.compile_game(spec)
    region = gisynth.solve_game(game)

The stages stay importable as modules (``gisynth.solve.attractor``, ``gisynth.game.compiled``):
the top-level function is ``solve_game`` so that it never shadows the ``gisynth.solve`` package.
Each name is imported when it is first used (PEP 562), so that ``import gisynth.errors`` (or the
CLI's ``--help``) does not pay for numpy, pydantic and the spec models.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from gisynth.automata.model import Model, build_model
    from gisynth.errors import CompileError, GisynthError, LearnError, Location, SolveError, SpecError
    from gisynth.game.compiled import Game
    from gisynth.game.true_game import compile_game
    from gisynth.pipeline import builtin_spec_path, solve_spec
    from gisynth.pipeline import solve as solve_game
    from gisynth.solve.attractor import Region
    from gisynth.solve.solution import InitialState, Solution
    from gisynth.solve.strategy import Play
    from gisynth.spec.load import load_spec, loads_spec
    from gisynth.spec.models import Spec

__version__ = "0.1.0"

# name -> (module, its name there): the imports above, done on first use.
_EXPORTS = {
    "Model": ("gisynth.automata.model", "Model"), "build_model": ("gisynth.automata.model", "build_model"),
    **{name: ("gisynth.errors", name) for name in ("CompileError", "GisynthError", "LearnError", "Location",
                                                   "SolveError", "SpecError")},
    "Game": ("gisynth.game.compiled", "Game"), "compile_game": ("gisynth.game.true_game", "compile_game"),
    "builtin_spec_path": ("gisynth.pipeline", "builtin_spec_path"), "solve_spec": ("gisynth.pipeline", "solve_spec"),
    "solve_game": ("gisynth.pipeline", "solve"), "Region": ("gisynth.solve.attractor", "Region"),
    "InitialState": ("gisynth.solve.solution", "InitialState"), "Solution": ("gisynth.solve.solution", "Solution"),
    "Play": ("gisynth.solve.strategy", "Play"), "load_spec": ("gisynth.spec.load", "load_spec"),
    "loads_spec": ("gisynth.spec.load", "loads_spec"), "Spec": ("gisynth.spec.models", "Spec"),
}

__all__ = [
    "CompileError", "Game", "GisynthError", "InitialState", "LearnError", "Location", "Model", "Play", "Region",
    "SolveError", "Solution", "Spec", "SpecError", "build_model", "builtin_spec_path", "compile_game", "load_spec",
    "loads_spec", "solve_game", "solve_spec", "__version__",
]

if not TYPE_CHECKING:  # mypy reads the imports above; a module __getattr__ would make every typo Any

    def __getattr__(name: str) -> Any:
        if name in _EXPORTS:
            module, attribute = _EXPORTS[name]
            value = getattr(importlib.import_module(module), attribute)
            globals()[name] = value  # the next use is a plain lookup
            return value
        if not name.startswith("__"):  # a stage, as ``gisynth.solve.attractor`` after ``import gisynth``
            try:
                return importlib.import_module(f"{__name__}.{name}")
            except ModuleNotFoundError as error:
                if error.name != f"{__name__}.{name}":
                    raise
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return sorted({*globals(), *_EXPORTS})
