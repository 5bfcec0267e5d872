"""The typer application and the conventions every command inherits.

Each command lives in its own module of ``gisynth.cli`` and registers itself on ``app``; the
module is imported when its command is first looked up (``COMMANDS``), so that a process pays only
for its own command's options and imports. The conventions live here and only here, so a new
command gets them by using these helpers:

* ``user_errors``: a ``GisynthError`` becomes one line ``file:line:col: error: message`` on
  stderr and its exit code (2 bad input, 1 a negative answer); bugs keep their traceback.
* ``console``: stdout, never wrapped or cut when it is not a terminal (CI logs, pipes).
* ``--quiet``: no report on stdout and no progress on stderr; files are still written and the
  exit code still answers.
* ``read_spec``: a spec argument that is a file, ``-`` (stdin) or absent (the built-in game).
* ``progress``: a rich bar or spinner on stderr, shown only on a terminal and without --quiet.
* ``-h``/``--help``, ``--version``/``-V``, ``--install-completion``/``--show-completion``.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import importlib
import inspect
import re
import sys
from collections.abc import Callable, Iterator, MutableMapping
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer
from rich.console import Console
from typer._click import exceptions as click  # typer vendors click; its usage errors are these
from typer._click.core import Command
from typer.core import TyperGroup, TyperOption

from gisynth.errors import PROGRAM, GisynthError, Location, diagnostic

if TYPE_CHECKING:
    from gisynth.spec.models import Spec

# pydantic's wording of an option's bad value (typer validates with it), said as gisynth says it.
_PYDANTIC_WORDING = ((re.compile(r"^Value error, "), ""), (re.compile(r"^Input should"), "should"),
                     (re.compile(r", unable to parse string as an? \w+$"), ""))


def usage_diagnostic(error: click.ClickException) -> str:
    """The one line of an option or argument error (``--games 0``, ``--agent foo``, a missing
    argument), in the format of every other error: ``gisynth: error: --games: should be ...``."""
    message = error.format_message()
    if isinstance(error, click.BadParameter) and not isinstance(error, click.MissingParameter) and error.param:
        message = error.message
        for pattern, said in _PYDANTIC_WORDING:
            message = pattern.sub(said, message)
        name = error.param.opts[0] if error.param.param_type_name == "option" else error.param.name
        message = f"{name}: {message}"
    context = getattr(error, "ctx", None)
    message = " ".join(message.split())  # click lists a missing option's choices one a line
    return diagnostic("error", message.rstrip("."), Location(),
                      f"{context.command_path} -h lists the options" if context is not None else None)


# Each command's module, in the order of the work (and of the README's table).
COMMANDS = {name: f"gisynth.cli.{name}" for name in
            ("solve", "view", "learn", "sweep", "infer", "simulate", "export", "control", "check", "schema")}


def _flag_type(option: TyperOption, ctx: Any) -> str | None:
    """An option's type column in --help: none for a flag (typer says ``<bool>`` of ``--quiet``)."""
    return None if option.is_flag and option.metavar is None else _typed(option, ctx)


_typed = TyperOption.display_type_rich
TyperOption.display_type_rich = _flag_type  # type: ignore[method-assign, assignment]  # typer's help hook, replaced


class _Commands(MutableMapping[str, Command]):
    """The root group's commands by name, in ``COMMANDS`` order: each is built from its module when
    it is first looked up (run, completed or listed by --help), as typer builds a registered one."""

    def __init__(self, built: MutableMapping[str, Command]):
        self._built = built

    def __getitem__(self, name: str) -> Command:
        if name not in self._built and name in COMMANDS:
            importlib.import_module(COMMANDS[name])  # registers the command on ``app``
            for info in app.registered_commands:
                if info.callback is not None and (info.name or typer.main.get_command_name(info.callback.__name__)) == name:
                    self._built[name] = typer.main.get_command_from_info(
                        info, pretty_exceptions_short=app.pretty_exceptions_short, rich_markup_mode=app.rich_markup_mode)
            for group in app.registered_groups:  # export's subcommands
                if group.typer_instance is not None and group.typer_instance.info.name == name:
                    self._built[name] = typer.main.get_group_from_info(
                        group, pretty_exceptions_short=app.pretty_exceptions_short,
                        rich_markup_mode=app.rich_markup_mode, suggest_commands=app.suggest_commands)
        return self._built[name]

    def __setitem__(self, name: str, command: Command) -> None:
        self._built[name] = command

    def __delitem__(self, name: str) -> None:
        del self._built[name]

    def __iter__(self) -> Iterator[str]:
        return iter(dict.fromkeys([*COMMANDS, *self._built]))

    def __len__(self) -> int:
        return len(set(COMMANDS) | set(self._built))


class _OneLineErrors(TyperGroup):
    """Click's usage errors (a bad option value, an unknown option, a missing argument) as the
    one line every gisynth error is, instead of a boxed framework message; exit code 2. The
    commands are listed in ``COMMANDS`` order and built when first looked up."""

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self.commands = _Commands(self.commands)

    def get_command(self, ctx: typer.Context, name: str) -> Any:  # type: ignore[override]
        """A command whose listed description is its first paragraph as one text: typer's rich
        help keeps the docstring's line breaks there, which cut sentences at the source's width."""
        command = super().get_command(ctx, name)
        if command is not None and command.short_help is None and command.help:
            command.short_help = " ".join(inspect.cleandoc(command.help).split("\n\n")[0].split())
        return command

    def main(self, args: Any = None, prog_name: str | None = None, complete_var: str | None = None,  # type: ignore[override]
             standalone_mode: bool = True, **kwargs: Any) -> Any:
        run = functools.partial(super().main, args=args, prog_name=prog_name, complete_var=complete_var,
                                standalone_mode=False, **kwargs)
        if not standalone_mode:
            return run()
        try:
            code = run()
        except click.NoArgsIsHelpError as error:  # typer has printed the help
            sys.exit(error.exit_code)
        except click.ClickException as error:
            err_console.print(usage_diagnostic(error), markup=False, emoji=False)
            sys.exit(error.exit_code)
        except typer.Abort:
            sys.exit(1)
        sys.exit(code if isinstance(code, int) else 0)


app = typer.Typer(
    name="gisynth",
    cls=_OneLineErrors,
    help="Symbolic planning and control with game theory and grammatical inference.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
)
console = Console(highlight=False, soft_wrap=True)
err_console = Console(stderr=True, highlight=False, soft_wrap=True)

# Wide enough that no table column of a report is ever cut; tables only take the room they need.
PIPE_WIDTH = 100_000
STDIN = "-"
STDIN_NAME = "<stdin>"  # how messages name a spec read from stdin


@contextlib.contextmanager
def user_errors() -> Iterator[None]:
    """Turn a ``GisynthError`` into one line on stderr and its exit code; let bugs through."""
    try:
        yield
    except GisynthError as error:
        err_console.print(error.diagnostic(), markup=False, emoji=False)
        raise typer.Exit(error.exit_code) from None


@contextlib.contextmanager
def as_option(parameter: str, option: str) -> Iterator[None]:
    """An error the library locates at its ``parameter`` (``start``), named as the option that
    set it (``--from``), as an option error is."""
    try:
        yield
    except GisynthError as error:
        if error.location.path == parameter and error.location.file is None:
            error.location = dataclasses.replace(error.location, path=option)
            error.args = (str(error),)
        raise


def quiet() -> bool:
    """Whether ``--quiet`` was given (stdout carries no report, stderr no progress)."""
    return console.quiet


def read_spec(spec: Path | None) -> Spec:
    """Load a spec argument: a file, ``-`` for stdin, or None for the built-in door game."""
    from gisynth import pipeline
    from gisynth.spec.input_files import read_stream
    from gisynth.spec.load import load_spec, loads_spec

    if spec is None:
        return load_spec(pipeline.builtin_spec_path())
    if str(spec) == STDIN:
        return loads_spec(read_stream(sys.stdin.buffer, Path(STDIN_NAME)), STDIN_NAME)
    return load_spec(spec)


@contextlib.contextmanager
def progress(description: str, total: int | None = None) -> Iterator[Callable[..., None]]:
    """A progress bar (``total`` steps) or a spinner (no total) on stderr while the block runs.

    Yields ``advance(steps=1, description=None)``, the callback to hand to the pipeline. Nothing
    is drawn when stderr is not a terminal or with ``--quiet``, so logs and pipes stay clean.
    """
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    shown = err_console.is_terminal and not quiet()
    columns = ([SpinnerColumn(), TextColumn("{task.description}")]
               + ([BarColumn(), MofNCompleteColumn()] if total is not None else []) + [TimeElapsedColumn()])
    with Progress(*columns, console=err_console, transient=True, disable=not shown) as bar:
        task = bar.add_task(description, total=total)

        def advance(steps: int = 1, description: str | None = None) -> None:
            bar.update(task, advance=steps, description=description)

        yield advance


def _version(value: bool) -> None:
    if value:
        from gisynth import __version__

        typer.echo(f"gisynth {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    quiet_option: Annotated[bool, typer.Option("--quiet", "-q", help="No report on stdout and no progress bars; "
                                               "files are still written and the exit code still answers.")] = False,
    version: Annotated[bool, typer.Option("--version", "-V", help="Print the version and exit.", callback=_version,
                                          is_eager=True)] = False,
) -> None:
    """Symbolic planning and control with game theory and grammatical inference."""
    console.quiet = quiet_option
    # A terminal's width is the user's; a pipe or a log has no width, so nothing is cut or wrapped.
    console.width = None if console.is_terminal else PIPE_WIDTH  # type: ignore[assignment]  # typed int; None is rich's own default (detect)
