"""``gisynth simulate``: drive the unicycle robot through a play and check every move is realized."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from gisynth import limits
from gisynth.cli.app import app, as_option, console, err_console, progress, quiet, read_spec, user_errors
from gisynth.cli.outputs import finite, write_each
from gisynth.errors import GisynthError

if TYPE_CHECKING:
    from gisynth.hybrid.play import Plan
    from gisynth.spec.world import World

_DEFAULT_DT = 0.02          # gisynth.hybrid.execution.DEFAULT_DT (not imported here: fast --help)
_DEFAULT_TIME_LIMIT = 120.0


@app.command()
def simulate(
    spec: Annotated[Path | None, typer.Argument(help="Game spec (YAML, '-' for stdin) whose world and fastest winning play are used; "
                                                "default: the built-in door-robot game, unless --moves or --play is given.")] = None,
    play: Annotated[Path | None, typer.Option("--play", help="A 'gisynth solve --json' report whose play to execute.")] = None,
    moves: Annotated[str | None, typer.Option("--moves", help="The rooms entered, in order, e.g. 4,2,1,3.")] = None,
    closed: Annotated[str | None, typer.Option("--closed", help="With --moves: the doors closed at each move, e.g. "
                                               "ad,ae,ce,ef (one group per move or one for all; '-' for none; "
                                               "join longer door names with +). Default: all open.")] = None,
    start: Annotated[str | None, typer.Option("--start", help="The starting room (needed with --moves; with a SPEC, the play starts from a winning initial state in this room).")] = None,
    seed: Annotated[int, typer.Option(help="Seed of the random starting pose.", min=0)] = 0,
    dt: Annotated[float, typer.Option(help="RK4 step in seconds.", min=1e-5, callback=finite)] = _DEFAULT_DT,
    time_limit: Annotated[float, typer.Option(help="Seconds allowed per move to reach Post.", min=0.1, callback=finite)] = _DEFAULT_TIME_LIMIT,
    plot: Annotated[Path | None, typer.Option("--plot", help="Draw the apartment and the trajectory (PNG, SVG or PDF, as the extension says).")] = None,
    gif: Annotated[Path | None, typer.Option("--gif", help="Write an animated GIF (needs Pillow).")] = None,
    csv_out: Annotated[Path | None, typer.Option("--csv", help="Write the trajectory as CSV ('-' for stdout).")] = None,
    json_out: Annotated[Path | None, typer.Option("--json", help="Write the moves and trajectory as JSON ('-' for stdout).")] = None,
) -> None:
    """Refine a play onto the hybrid dynamics: a unicycle runs flow-through fields from room to room.

    Every move must be realized: the robot crosses the named door into the named room, passes no closed door, stays in the apartment and reaches the centre of the room within the time limit. Exits with 1 if a move is not realized.
    """
    from gisynth.files import write_atomic
    from gisynth.hybrid import simulate_plan
    from gisynth.report.figures import plot_format, require
    from gisynth.report.trajectory import (
        animate_execution,
        plot_execution,
        show_execution,
        trajectory_csv,
        trajectory_json,
        verdict,
    )

    with user_errors(), as_option("start_room", "--start"):
        plot_fmt = plot_format(plot) if plot is not None else None
        if gif is not None:
            require("matplotlib", "--gif")
            require("PIL", "--gif")
        if time_limit / dt > limits.MAX_STEPS_PER_MOVE:
            raise GisynthError(f"--time-limit {time_limit:g} / --dt {dt:g} allows {time_limit / dt:,.0f} steps per move, "
                               f"over the limit of {limits.MAX_STEPS_PER_MOVE:,}")
        with progress("reading the play") as advance:
            world, plan = _inputs(spec, play, moves, closed, start)
        with progress("driving the robot", total=len(plan.moves)) as advance:
            execution = simulate_plan(world, plan, seed, dt=dt, time_limit=time_limit,
                                      on_move=lambda k: advance(1, f"move {k + 1:,} of {len(plan.moves):,}"))
    write_each([
        (csv_out, lambda path: write_atomic(path, trajectory_csv(execution))),
        (json_out, lambda path: write_atomic(path, trajectory_json(execution))),
        (plot, lambda path: write_atomic(path, plot_execution(execution, fmt=plot_fmt or "png"))),
        (gif, lambda path: write_atomic(path, animate_execution(execution))),
    ])
    if not quiet() and "-" in (str(csv_out), str(json_out)):  # stdout carries the data: the verdict goes to stderr
        err_console.print(verdict(execution))
    elif not quiet():
        show_execution(console, execution)
    if not execution.realized:
        raise typer.Exit(1)


def _inputs(spec: Path | None, play: Path | None, moves: str | None, closed: str | None,
            start: str | None) -> tuple[World, Plan]:
    """The world and the plan the options ask for."""
    from gisynth import pipeline
    from gisynth.automata.model import build_model
    from gisynth.hybrid.play import Plan, load_play, parse_closed, parse_moves
    from gisynth.spec.world_file import default_door_world

    if play is not None and moves is not None:
        raise GisynthError("give either --play or --moves, not both")
    if closed is not None and moves is None:
        raise GisynthError("--closed goes with --moves (a --play names its closed doors itself)")
    if play is None and moves is None:  # the spec's own fastest winning play
        return pipeline.spec_plan(read_spec(spec), start)
    closed_doors_of = occupied_of = None
    if spec is not None:
        model = build_model(read_spec(spec))
        world = pipeline.world_of(model)
        blocked = pipeline.blocked_places_of(model, world)
        closed_doors_of, occupied_of = blocked.closed_doors, blocked.occupied_rooms
    else:
        world = default_door_world()
    if moves is not None:
        if start is None:
            raise GisynthError("--moves needs --start ROOM (the room the robot starts in)")
        rooms = parse_moves(moves)
        return world, Plan(start, rooms, parse_closed(closed, len(rooms), world))
    assert play is not None
    plan = load_play(play, world, closed_doors_of, occupied_of)
    if start is not None and start != plan.start_room:
        raise GisynthError(f"--start {start} contradicts the play, which starts in room {plan.start_room}")
    return world, plan
