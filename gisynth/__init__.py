"""gisynth: symbolic planning and control with game theory and grammatical inference.

The pipeline is one call away::

    import gisynth
    spec = gisynth.load_spec("specs/door_robot/opposite.yaml")
    game = gisynth.compile_game(spec)
    region = gisynth.solve(game)
"""

from gisynth.errors import CompileError, GisynthError, LearnError, SolveError, SpecError
from gisynth.pipeline import (
    Solution,
    build_model,
    builtin_spec_path,
    compile_game,
    solve,
    solve_spec,
)
from gisynth.spec.load import load_spec, loads_spec

__version__ = "0.1.0"

__all__ = [
    "CompileError", "GisynthError", "LearnError", "SolveError", "SpecError", "Solution",
    "build_model", "builtin_spec_path", "compile_game", "load_spec", "loads_spec", "solve",
    "solve_spec", "__version__",
]
