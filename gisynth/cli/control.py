"""``gisynth control``: the learning agent online, over JSON lines on stdin/stdout or TCP."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer

from gisynth.cli.app import app, err_console, read_spec, user_errors
from gisynth.cli.learn import ClassChoice
from gisynth.cli.solve import BackendChoice, BackendOption, explicit_only
from gisynth.errors import GisynthError, Location, diagnostic, in_file
from gisynth.limits import DEFAULT_MAX_CLIENTS, DEFAULT_MAX_LINE_BYTES, DEFAULT_MAX_RATE, DEFAULT_MAX_STATES, MAX_LINE_BYTES


def _address(value: str, token_file: Path | None) -> tuple[str, int]:
    from gisynth.control.auth import is_loopback

    host, sep, port = value.rpartition(":")
    if not sep or not host or not port.isdigit() or int(port) > 65535:
        raise GisynthError(f"--listen {value!r} is not HOST:PORT", hint="e.g. 127.0.0.1:7000; port 0 picks a free one")
    host = host.strip("[]")
    if token_file is None and not is_loopback(host):
        raise GisynthError(f"--listen {value}: {host} is not a loopback address, and without --token-file anyone "
                           "who reaches it could teach the controller", hint="give --token-file, or listen on 127.0.0.1")
    return host, int(port)


def _warn(message: str) -> None:
    err_console.print(diagnostic("warning", message, Location()), markup=False, highlight=False, soft_wrap=True)


@app.command()
def control(
    ctx: typer.Context,
    spec: Annotated[Path | None, typer.Argument(help="Game spec (YAML) with an adversary class; default: the built-in door-robot Opposite game.")] = None,
    seed: Annotated[int, typer.Option(help="Seed of the agent's tie-breaks: the stream of learn --agent learning --seed.", min=0)] = 0,
    model: Annotated[Path | None, typer.Option(help="The learned model (JSON): loaded at start-up if it exists, rewritten after every update.")] = None,
    listen: Annotated[str | None, typer.Option(help="Serve TCP clients at HOST:PORT instead of stdin/stdout (port 0: any free port).")] = None,
    max_clients: Annotated[int, typer.Option(help="TCP clients served at a time; one more gets an error line and is closed.", min=1)] = DEFAULT_MAX_CLIENTS,
    max_line_bytes: Annotated[int, typer.Option(help="Longest request line; a longer one gets an error reply.", min=64, max=MAX_LINE_BYTES)] = DEFAULT_MAX_LINE_BYTES,
    token_file: Annotated[Path | None, typer.Option(help="The shared secret TCP clients must give in their first line, a hello (read at start).")] = None,
    max_rate: Annotated[int, typer.Option(help="Requests a second per TCP client; a faster client waits.", min=1)] = DEFAULT_MAX_RATE,
    max_states: Annotated[int, typer.Option(help="Refuse games with more reachable states.", min=1)] = DEFAULT_MAX_STATES,
    language_class: Annotated[ClassChoice | None, typer.Option("--class", help="The class the agent assumes (overrides adversary.class).")] = None,
    k: Annotated[int | None, typer.Option("--k", help="The k the agent assumes (overrides adversary.k).", min=1, max=12)] = None,
    tier: Annotated[str | None, typer.Option(help="The tier of a tsl class, comma-separated (overrides adversary.tier).")] = None,
    backend: BackendOption = BackendChoice.auto,
) -> None:
    """Play the learning agent online: one JSON request per line in, one reply per line out (docs/control.md)."""
    from gisynth.control.auth import greet, read_token
    from gisynth.control.controller import Controller, Play
    from gisynth.control.lines import bounded_lines
    from gisynth.control.protocol import respond
    from gisynth.control.server import ControlServer
    from gisynth.learn.model_file import save_model

    if listen is None:
        for option in ("max_clients", "token_file", "max_rate"):
            given = ctx.get_parameter_source(option)
            if given is not None and given.name != "DEFAULT":
                _warn(f"--{option.replace('_', '-')} has no effect without --listen")
    with user_errors():
        explicit_only("control", backend)
        address = _address(listen, token_file) if listen is not None else None
        token = read_token(token_file) if token_file is not None and listen is not None else None
        loaded = read_spec(spec)
    with user_errors(), in_file(loaded.source.file):
        tiers = tuple(t.strip() for t in tier.split(",") if t.strip()) if tier is not None else None
        controller = Controller(loaded, seed, model, language_class.value if language_class else None, k, tiers,
                                max_states)
        if model is not None and not controller.resumed:  # fail now, not at the first thing learned
            save_model(model, controller.hypothesis, controller.switching, loaded.name)
    if address is not None:
        with user_errors():
            try:
                server = ControlServer(address, controller, max_clients, max_line_bytes, token, max_rate, _warn)
            except OSError as error:
                raise GisynthError(f"cannot listen on {listen}: {error.strerror or error}") from None
        server.serve(lambda host, port: err_console.print(f"gisynth: listening on {host}:{port}", markup=False,
                                                          highlight=False, soft_wrap=True))
        return
    play = Play()
    out = sys.stdout.buffer
    try:
        for index, line in enumerate(bounded_lines(sys.stdin.buffer, max_line_bytes)):
            welcome = greet(line, None)[0] if index == 0 else None
            out.write(welcome or respond(controller, play, line, max_line_bytes))
            out.flush()
    except BrokenPipeError:  # the client stopped reading: nothing more to say to it
        sys.stdout = None
    except KeyboardInterrupt:
        raise typer.Exit(130) from None
