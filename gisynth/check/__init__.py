"""``gisynth check``: findings about specs for CI and pre-commit, and the spec's JSON Schema.

Stage: spec files -> ``Finding`` values (``checks``), rendered as text lines or GitHub
annotations (``findings``); ``schema`` derives the JSON Schema of the spec language from the
pydantic models. Nothing here prints; the CLI renders.
"""

from gisynth.check.checks import SpecCheck, check_spec, check_specs
from gisynth.check.findings import (
           ERROR,
           INFO,
           WARNING,
           Finding,
           exit_code,
           github_line,
           text_line,
)

__all__ = ["ERROR", "INFO", "WARNING", "Finding", "SpecCheck", "check_spec", "check_specs", "exit_code",
           "github_line", "text_line"]
