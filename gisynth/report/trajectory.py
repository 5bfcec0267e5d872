"""Reports of an executed play on the hybrid agent: CSV, JSON, a rich summary, PNG and GIF.

Stage: ``Execution`` (gisynth.hybrid.execution) -> text / bytes / terminal output. Text output
formats every float with six decimals, so the same seed gives byte-identical files. matplotlib
(Agg, no pyplot state) and Pillow are imported inside the drawing functions only.
"""

from __future__ import annotations

import io
import json
import math
import re
from typing import Any

from rich.console import Console
from rich.table import Table

from gisynth.errors import GisynthError, install_hint
from gisynth.hybrid.execution import Execution
from gisynth.spec.world import World

REPORT_VERSION = 1
_OPEN, _CLOSED, _CHANGING = "#2ca02c", "#d62728", "#ff7f0e"
_OCCUPIED = "#f4a6a6"
_TITLE_CHARS = 44  # characters a title line: fits a map panel at its font size
_ROOM_COLOURS = ("#dbe9f6", "#fde9d9", "#e2f0d9", "#ece1f5", "#fff2cc", "#ddebf7", "#f8cbad", "#e7e6e6")


def _r(value: float) -> float:
    return round(float(value), 6) + 0.0     # + 0.0 turns -0.0 into 0.0


def trajectory_csv(execution: Execution) -> str:
    """One row per sample: ``t,x,y,theta,room,move`` (axle pose; move is the 0-based index)."""
    tr = execution.trajectory
    lines = ["t,x,y,theta,room,move"]
    lines += [f"{t:.6f},{x:.6f},{y:.6f},{th:.6f},{room},{move}"
              for t, x, y, th, room, move in zip(tr.t.tolist(), tr.x.tolist(), tr.y.tolist(),
                                                 tr.theta.tolist(), tr.room.tolist(), tr.move.tolist())]
    return "\n".join(lines).replace("-0.000000", "0.000000") + "\n"


def execution_document(execution: Execution) -> dict[str, Any]:
    """The JSON document without the trajectory columns."""
    ex = execution
    return {
        "version": REPORT_VERSION,
        "start_room": ex.start_room,
        "start_pose": {"x": _r(ex.start_pose.x), "y": _r(ex.start_pose.y), "theta": _r(ex.start_pose.theta)},
        "seed": ex.seed,
        "dt": ex.dt,
        "time_limit": ex.time_limit,
        "robot": ex.world.robot.model_dump(),
        "realized": ex.realized,
        "dead_end": ex.dead_end,
        "moves": [{"to": m, "closed": sorted(c), "occupied": sorted(o)} for m, c, o in zip(ex.moves, ex.closed, ex.occupied)],
        "unplaced": list(ex.unplaced),
        "transitions": [
            {"index": tr.index, "from": tr.origin, "to": tr.target, "door": tr.door, "closed": list(tr.closed),
             "t_start": _r(tr.t_start), "t_end": _r(tr.t_end), "duration": _r(tr.duration),
             "path_length": _r(tr.path_length), "reached_post": tr.reached, "realized": tr.realized,
             "violations": [{"time": _r(v.time), "kind": v.kind, "message": v.message} for v in tr.violations]}
            for tr in ex.transitions
        ],
    }


def trajectory_json(execution: Execution) -> str:
    """The summary (indented) and the trajectory as one compact array per column."""
    tr = execution.trajectory
    body = json.dumps(execution_document(execution), indent=2, ensure_ascii=False)
    columns = {"t": [_r(v) for v in tr.t], "x": [_r(v) for v in tr.x], "y": [_r(v) for v in tr.y],
               "theta": [_r(v) for v in tr.theta], "room": tr.room.tolist(), "move": tr.move.tolist()}
    rows = ",\n".join(f"    {json.dumps(k)}: {json.dumps(v, separators=(',', ':'))}" for k, v in columns.items())
    return body[:-2] + ',\n  "trajectory": {\n' + rows + "\n  }\n}\n"


def summary_table(execution: Execution) -> Table:
    """Time and path length per move, whether Post was reached, and any violation."""
    table = Table(title="Moves of the hybrid agent", show_lines=False)
    for column, justify in (("#", "right"), ("move", "left"), ("door", "left"), ("closed", "left"),
                            ("time (s)", "right"), ("path (m)", "right"), ("Post", "left"), ("violations", "left")):
        table.add_column(column, justify="right" if justify == "right" else "left")
    # A room the environment occupies (an obstacle's cell) is shown with the closed doors.
    for tr in execution.transitions:
        blocked = list(tr.closed) + [f"obstacle in {room}" for room in tr.occupied]
        table.add_row(str(tr.index + 1), f"{tr.origin} -> {tr.target}", tr.door, ", ".join(blocked) or "-",
                      f"{tr.duration:.2f}", f"{tr.path_length:.3f}",
                      "[green]reached[/]" if tr.reached else "[red]not reached[/]",
                      "[red]" + "; ".join(v.message for v in tr.violations) + "[/]" if tr.violations else "none")
    for k in range(len(execution.transitions), len(execution.moves)):
        table.add_row(str(k + 1), f"-> {execution.moves[k]}", "", ", ".join(sorted(execution.closed[k])) or "-",
                      "", "", "[yellow]not run[/]", "an earlier move was not realized")
    return table


def show_execution(console: Console, execution: Execution) -> None:
    """Print the start, the summary table and the verdict."""
    ex = execution
    pose = ex.start_pose
    console.print(f"start: room {ex.start_room}, pose x={pose.x:.3f} m, y={pose.y:.3f} m, theta={pose.theta:.3f} rad "
                  f"(seed {ex.seed}); RK4 dt={ex.dt:g} s, {len(ex.trajectory):,} samples")
    console.print(summary_table(ex))
    if ex.unplaced:
        console.print(f"[yellow]not simulated[/]: blocked resource{'s' if len(ex.unplaced) > 1 else ''} with no place "
                      f"in the world (neither a door nor a room): {', '.join(ex.unplaced)}")
    console.print(verdict(ex))


def verdict(execution: Execution) -> str:
    """The report's last line (rich markup): realized or not, the moves run, time and path."""
    ex = execution
    total = sum(tr.duration for tr in ex.transitions)
    length = sum(tr.path_length for tr in ex.transitions)
    said = "[green]every move realized[/]" if ex.realized else "[red]the play was not realized[/]"
    if ex.realized and ex.dead_end:
        said = "[yellow]every move realized, then the play ended in a dead end[/] (the environment cannot move)"
    return f"{said}: {len(ex.transitions):,} of {len(ex.moves):,} moves, {total:,.2f} s, {length:,.3f} m"


# ----------------------------------------------------------------------------------------- drawing

def _door_states(execution: Execution) -> dict[str, str]:
    """Per door over the whole play: open, closed or changing."""
    states = {}
    for door in execution.world.door_names:
        shut = {door in c for c in execution.closed} or {False}
        states[door] = "changing" if len(shut) == 2 else ("closed" if shut == {True} else "open")
    return states


def _draw_world(ax: Any, world: World, door_colour: dict[str, str], label_rooms: bool = True,
                occupied: frozenset[str] = frozenset()) -> Any:
    """The rooms, walls and doors on ``ax``; returns the doors' collection (one segment per door,
    in ``world.doors`` order). Collections, not an artist per wall: a grid map has thousands."""
    from matplotlib.collections import LineCollection, PolyCollection

    # A moving obstacle's cell at this move is hatched.
    colours = [_OCCUPIED if room.name in occupied else _ROOM_COLOURS[k % len(_ROOM_COLOURS)] for k, room in enumerate(world.rooms)]
    ax.add_collection(PolyCollection([room.polygon for room in world.rooms], facecolors=colours, edgecolors="none", zorder=0))
    held = [room.polygon for room in world.rooms if room.name in occupied]
    if held:
        ax.add_collection(PolyCollection(held, facecolors="none", edgecolors=_CLOSED, hatch="xx", linewidths=0, zorder=0))
    for room in world.rooms:
        if label_rooms and (len(world.rooms) <= 16 or len(room.name) <= 2):  # a grid: its named cells only
            ax.text(*room.centre, room.name, ha="center", va="center", fontsize=11, color="#555555", zorder=1)
    ax.add_collection(LineCollection([wall.ends for wall in world.walls], colors="black", linewidths=2.0,
                                     capstyle="butt", zorder=2))
    doors = LineCollection([door.ends for door in world.doors], capstyle="butt", zorder=3)
    _colour_doors(doors, [door_colour[door.name] for door in world.doors])
    ax.add_collection(doors)
    if len(world.doors) <= 8:  # a grid world has a door per shared edge: labels would hide it
        for door in world.doors:
            m = door.midpoint
            ax.text(m[0], m[1], f" {door.name}", fontsize=8, color=door_colour[door.name], zorder=4, ha="left", va="bottom")
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_xticks([])  # hidden, but the layout would still place them
    ax.set_yticks([])
    pad = 0.03 * world.size
    every = [r.polygon for r in world.rooms]
    xs = [p[:, 0] for p in every]
    ys = [p[:, 1] for p in every]
    ax.set_xlim(min(x.min() for x in xs) - pad, max(x.max() for x in xs) + pad)
    ax.set_ylim(min(y.min() for y in ys) - pad, max(y.max() for y in ys) + pad)
    return doors


def _colour_doors(doors: Any, colours: list[str]) -> None:
    """Each door's colour, width (closed ones thick) and style (changing ones dashed)."""
    doors.set_colors(colours)
    doors.set_linewidths([4.0 if c == _CLOSED else 1.5 for c in colours])
    doors.set_linestyles(["--" if c == _CHANGING else "-" for c in colours])


def _title(text: str, width: int = _TITLE_CHARS) -> str:
    """``text`` wrapped at commas to ``width`` characters a line, so no title is wider than its map."""
    lines = [""]
    for part in re.split(r"(?<=,) ", text):
        if lines[-1] and len(lines[-1]) + 1 + len(part) > width:
            lines.append(part)
        else:
            lines[-1] = f"{lines[-1]} {part}".lstrip()
    return "\n".join(lines)


def execution_figure(execution: Execution) -> Any:
    """The matplotlib figure of :func:`plot_execution`: an overview of the whole trajectory
    (coloured by move; doors green if open throughout, red if closed throughout, dashed orange if
    they changed; the legend below it), then one panel per move with the doors as they were."""
    from matplotlib import colormaps
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    ex, tr = execution, execution.trajectory
    world = ex.world
    panels = 1 + len(ex.transitions)
    columns = min(panels, max(3, math.ceil(math.sqrt(panels))))
    rows = (panels + columns - 1) // columns
    side = 4.2 if columns <= 3 else 3.2  # inches a panel: many moves, smaller maps
    fig = Figure(figsize=(side * columns, (side - 0.1) * rows), dpi=100, layout="constrained")
    FigureCanvasAgg(fig)
    colours = colormaps["viridis"]
    n = max(len(ex.moves), 1)

    def move_colour(k: int) -> Any:
        return colours(0.1 + 0.75 * k / max(n - 1, 1))

    overview = fig.add_subplot(rows, columns, 1)
    states = _door_states(ex)
    _draw_world(overview, world, {d: {"open": _OPEN, "closed": _CLOSED, "changing": _CHANGING}[s] for d, s in states.items()})
    for transition in ex.transitions:
        mask = tr.move == transition.index
        overview.plot(tr.x[mask], tr.y[mask], color=move_colour(transition.index), linewidth=1.4, zorder=5,
                      gid=f"move {transition.index + 1}")
    overview.plot(tr.x[0], tr.y[0], "o", color="black", markersize=5, zorder=6)
    overview.plot(tr.x[-1], tr.y[-1], "s", color="black", markersize=5, zorder=6)
    verdict = "realized" if ex.realized else "NOT realized"
    shown_moves = ", ".join(ex.moves[:8]) + (f", ... ({len(ex.moves):,} moves)" if len(ex.moves) > 8 else "")
    overview.set_title(_title(f"start {ex.start_room}, moves {shown_moves}: {verdict}"), fontsize=9)
    overview.legend(handles=[Line2D([], [], color=_OPEN, lw=1.5, label="open"),
                             Line2D([], [], color=_CLOSED, lw=4, label="closed"),
                             Line2D([], [], color=_CHANGING, lw=1.5, ls="--", label="changed")],
                    loc="upper center", bbox_to_anchor=(0.5, 0.0), ncols=3, fontsize=7, frameon=False)

    for p, transition in enumerate(ex.transitions, start=2):
        ax = fig.add_subplot(rows, columns, p)
        closed = set(transition.closed)
        _draw_world(ax, world, {d: (_CLOSED if d in closed else _OPEN) for d in world.door_names},
                    occupied=frozenset(transition.occupied))
        before = tr.move < transition.index
        now = tr.move == transition.index
        ax.plot(tr.x[before], tr.y[before], color="#999999", linewidth=0.8, zorder=5)
        ax.plot(tr.x[now], tr.y[now], color=move_colour(transition.index), linewidth=1.6, zorder=6,
                gid=f"move {transition.index + 1}")
        idx = now.nonzero()[0]
        if len(idx):
            ax.plot(tr.x[idx[-1]], tr.y[idx[-1]], "s", color="black", markersize=4, zorder=7)
        status = "" if transition.realized else " (NOT realized)"
        obstacle = f", obstacle {','.join(transition.occupied)}" if transition.occupied else ""
        ax.set_title(_title(f"{transition.index + 1}: {transition.origin} -> {transition.target} via {transition.door}, "
                            f"closed {','.join(transition.closed) or '-'}{obstacle}, {transition.duration:.1f} s{status}"),
                     fontsize=8)
    return fig


def plot_execution(execution: Execution, fmt: str = "png") -> bytes:
    """PNG (or ``fmt``: svg, pdf) bytes of :func:`execution_figure`."""
    from gisynth.report.figures import figure_bytes

    return figure_bytes(execution_figure(execution), fmt)


def animate_execution(execution: Execution, fps: int = 12, max_frames: int = 180) -> bytes:
    """GIF bytes: the robot (body, heading, linearized point) moving through the apartment, the
    doors as they are at each move.

    Raises
    ------
    GisynthError
        If Pillow is not installed.
    """
    try:
        from PIL import Image
    except ImportError:
        raise GisynthError("--gif needs Pillow; the PNG, CSV and JSON outputs do not", hint=install_hint("plot")) from None
    import numpy as np
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Circle

    ex, tr = execution, execution.trajectory
    world, offset = ex.world, ex.world.robot.offset
    fig = Figure(figsize=(4.8, 4.4), dpi=80)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    doors = _draw_world(ax, world, {d: _OPEN for d in world.door_names})
    (path,) = ax.plot([], [], color="#1f77b4", linewidth=1.2, zorder=5)
    body = Circle((tr.x[0], tr.y[0]), radius=max(offset * 0.9, 0.005 * world.size), facecolor="#444444",
                  edgecolor="black", alpha=0.8, zorder=6)
    ax.add_patch(body)
    (heading,) = ax.plot([], [], color="white", linewidth=1.5, zorder=7)
    (point,) = ax.plot([], [], "o", color="#ff7f0e", markersize=3, zorder=8)
    title = ax.set_title(" ", fontsize=9)
    fig.tight_layout()
    # Blitting: draw the static apartment once, then only the moving artists and the doors
    # (drawn every frame, as their colours change with the move).
    dynamic = [doors, path, body, heading, point, title]
    for artist in dynamic:
        artist.set_animated(True)
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)

    origins = (ex.start_room, *ex.moves)

    def render(i: int) -> Any:
        k = int(tr.move[i])
        closed = ex.closed[k] if k < len(ex.closed) else frozenset()
        _colour_doors(doors, [_CLOSED if name in closed else _OPEN for name in world.door_names])
        path.set_data(tr.x[: i + 1], tr.y[: i + 1])
        body.center = (tr.x[i], tr.y[i])
        qx, qy = tr.x[i] + offset * np.cos(tr.theta[i]), tr.y[i] + offset * np.sin(tr.theta[i])
        heading.set_data([tr.x[i], qx], [tr.y[i], qy])
        point.set_data([qx], [qy])
        move = f"{origins[k]} -> {ex.moves[k]}" if k < len(ex.moves) else ""
        title.set_text(f"t = {tr.t[i]:5.1f} s   move {k + 1}: {move}   closed: {','.join(sorted(closed)) or '-'}")
        canvas.restore_region(background)
        for artist in dynamic:
            ax.draw_artist(artist)
        return Image.fromarray(np.asarray(canvas.buffer_rgba())[..., :3].copy())

    # One palette for every frame, taken from the last (which shows the whole path): consistent
    # colours, no dithering noise, and much faster than quantizing each frame on its own.
    palette = render(len(tr) - 1).quantize(colors=64)
    frames_at = np.unique(np.linspace(0, len(tr) - 1, min(max_frames, len(tr))).round().astype(int))
    images = [render(i).quantize(palette=palette, dither=Image.Dither.NONE) for i in frames_at.tolist()]
    buffer = io.BytesIO()
    images[0].save(buffer, format="GIF", save_all=True, append_images=images[1:], duration=int(1000 / fps), loop=0)
    return buffer.getvalue()
