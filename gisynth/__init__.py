"""gisynth: symbolic planning and control with game theory and grammatical inference.

The pipeline is one call away::

    import gisynth
    spec = gisynth.load_spec("specs/door_robot/opposite.yaml")
    game = gisynth.compile_game(spec)
    region = gisynth.solve_game(game)

The stages stay importable as modules (``gisynth.solve.attractor``, ``gisynth.game.compiled``):
the top-level function is ``solve_game`` so that it never shadows the ``gisynth.solve`` package.
"""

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

__all__ = [
    "CompileError", "Game", "GisynthError", "InitialState", "LearnError", "Location", "Model", "Play", "Region",
    "SolveError", "Solution", "Spec", "SpecError", "build_model", "builtin_spec_path", "compile_game", "load_spec",
    "loads_spec", "solve_game", "solve_spec", "__version__",
]
