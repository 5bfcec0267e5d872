"""``gisynth schema``: write the JSON Schema of the spec language (for editors and CI)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from gisynth.cli.app import app, user_errors
from gisynth.errors import GisynthError


@app.command()
def schema(
    output: Annotated[Path, typer.Option("--output", "-o", help="Where to write the schema ('-' for stdout).")] = Path("-"),
    plan: Annotated[bool, typer.Option("--plan", help="The schema of sweep plans instead (docs/sweep.schema.json).")] = False,
    control: Annotated[bool, typer.Option("--control", help="The schema of gisynth control's messages instead (docs/control.schema.json).")] = False,
) -> None:
    """Write the JSON Schema of gisynth specs (regenerate docs/spec.schema.json with -o)."""
    from gisynth.check.schema import spec_schema_json
    from gisynth.files import write_atomic

    with user_errors():
        if plan and control:
            raise GisynthError("give --plan or --control, not both")
        if control:
            from gisynth.control.protocol import control_schema_json

            write_atomic(output, control_schema_json())
            return
        if plan:
            from gisynth.sweep.plan import plan_schema_json

            write_atomic(output, plan_schema_json())
            return
        write_atomic(output, spec_schema_json())
