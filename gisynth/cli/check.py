"""``gisynth check``: findings about specs, one line each (or one document), for CI and pre-commit."""

from __future__ import annotations

import sys
from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from gisynth.cli.app import STDIN, STDIN_NAME, app, quiet, user_errors
from gisynth.limits import DEFAULT_MAX_STATES


class FormatChoice(str, Enum):
    text = "text"
    github = "github"
    json = "json"
    sarif = "sarif"


class LevelChoice(str, Enum):
    info = "info"
    warning = "warning"
    error = "error"


@app.command()
def check(
    specs: Annotated[list[Path], typer.Argument(help="Spec files (YAML) to check; '-' reads one from stdin.")],
    output_format: Annotated[FormatChoice, typer.Option("--format", help="text: file:line:col: level: message; github: "
                                                        "workflow annotations; json: one document; sarif: SARIF 2.1.0 "
                                                        "for code scanning.")] = FormatChoice("text"),
    level: Annotated[LevelChoice, typer.Option(help="Show findings of this level and above.")] = LevelChoice("info"),
    max_states: Annotated[int, typer.Option(help="Refuse games with more reachable states (an error).", min=1)] = DEFAULT_MAX_STATES,
) -> None:
    """Check SPECS: schema and references, determinism, unreachable states, the declared
    adversary class, winning initial states. Exit 0 if clean (warnings allowed), 1 on an error
    finding, 2 if a file cannot be read (docs/check.md)."""
    from gisynth import __version__
    from gisynth.check import check_spec, exit_code, github_line, text_line
    from gisynth.report.findings import findings_json, findings_sarif
    from gisynth.spec.input_files import read_stream

    with user_errors():  # stdin that cannot be read at all (over the size limit, not UTF-8)
        stdin = read_stream(sys.stdin.buffer, Path(STDIN_NAME)) if any(str(p) == STDIN for p in specs) else ""
    results = [check_spec(STDIN_NAME, max_states, stdin) if str(p) == STDIN else check_spec(p, max_states)
               for p in specs]
    findings = [f for result in results for f in result.findings]
    shown = [f for f in findings if f.at_least(level.value)]
    if not quiet():
        if output_format.value == "json":
            typer.echo(findings_json(results, shown), nl=False)
        elif output_format.value == "sarif":
            typer.echo(findings_sarif(shown, __version__), nl=False)
        else:
            render = github_line if output_format.value == "github" else text_line
            for finding in shown:
                typer.echo(render(finding))
    code = exit_code(findings, unreadable=not all(r.readable for r in results))
    if code:
        raise typer.Exit(code)
