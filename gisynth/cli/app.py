"""The typer application and the one place where user errors become exit codes.

Each command lives in its own module of ``gisynth.cli`` and registers itself on ``app``.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

import typer
from rich.console import Console
from rich.markup import escape

from gisynth.errors import GisynthError

app = typer.Typer(
    name="gisynth",
    help="Symbolic planning and control with game theory and grammatical inference.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
console = Console(highlight=False)
err_console = Console(stderr=True, highlight=False)


@contextlib.contextmanager
def user_errors() -> Iterator[None]:
    """Turn a ``GisynthError`` into one line on stderr and its exit code; let bugs through."""
    try:
        yield
    except GisynthError as error:
        err_console.print(f"[bold red]error:[/] {escape(str(error))}", soft_wrap=True, emoji=False)
        raise typer.Exit(error.exit_code) from None


@app.callback()
def _root() -> None:
    """Symbolic planning and control with game theory and grammatical inference."""
