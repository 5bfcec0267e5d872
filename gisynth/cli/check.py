"""``gisynth check``: findings about specs, one line each, for CI and pre-commit."""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from gisynth.cli.app import app
from gisynth.game.product import DEFAULT_MAX_STATES

FormatChoice = Enum("FormatChoice", {"text": "text", "github": "github"}, type=str)
LevelChoice = Enum("LevelChoice", {"info": "info", "warning": "warning", "error": "error"}, type=str)


@app.command()
def check(
    specs: Annotated[list[Path], typer.Argument(help="Spec files (YAML) to check.")],
    output_format: Annotated[FormatChoice, typer.Option("--format", help="text: file:line:col: level: message; github: workflow annotations.")] = FormatChoice("text"),
    level: Annotated[LevelChoice, typer.Option(help="Show findings of this level and above.")] = LevelChoice("info"),
    max_states: Annotated[int, typer.Option(help="Refuse games with more reachable states (an error).", min=1)] = DEFAULT_MAX_STATES,
) -> None:
    """Check SPECS: schema and references, determinism, unreachable states, the declared
    adversary class, winning initial states. Exit 0 if clean (warnings allowed), 1 on an error
    finding, 2 if a file cannot be read (docs/check.md)."""
    from gisynth.check import check_specs, exit_code, github_line, text_line

    results = check_specs(specs, max_states)
    render = github_line if output_format.value == "github" else text_line
    findings = [f for result in results for f in result.findings]
    for finding in findings:
        if finding.at_least(level.value):
            typer.echo(render(finding))
    code = exit_code(findings, unreadable=not all(r.readable for r in results))
    if code:
        raise typer.Exit(code)
