"""Executing a play on the hybrid agent: integrate the unicycle through each move and check that
every discrete transition is realized (Theorem "simulation", observed on one run).

Stage: hybrid. Consumes a :class:`~gisynth.spec.world.World` and the agent's moves with the
doors closed at each (a :class:`~gisynth.hybrid.play.Plan`); produces an :class:`Execution`:
the sampled trajectory, one :class:`Transition` per move (time, path length, violations).

For the move ``sigma = (i, j)`` the robot, in room ``i`` (Pre), runs the flow-through field of
the door to ``j``, then the convergent field of ``j``, until Post(sigma) holds (the linearized
point within epsilon of the centre of ``j``) or ``time_limit`` passes. The dynamics are
integrated with fixed-step RK4 (``dt`` = 0.02 s by default); modes switch between steps. The
checks, on both the axle's midpoint and the linearized point, sample by sample and step by step:
the robot stays inside the union of the rooms, crosses no wall and no closed door, goes through
the named door (net once, from ``i`` to ``j``) and through no other, and ends in room ``j``.
A play whose moves cannot be made (no door, door closed) is refused before anything is simulated.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gisynth import geometry as geo
from gisynth.errors import GisynthError
from gisynth.hybrid.fields import Convergent, FlowThrough, MoveController, move_controller
from gisynth.hybrid.play import Plan, check_play
from gisynth.hybrid.unicycle import Pose, State, rk4_step
from gisynth.spec.world import World, compile_world, door_frame
from gisynth.spec.world_spec import WorldSpec

#: Integration step (s): 1/5 of the velocity loop's time constant 1/K at the default gain.
DEFAULT_DT = 0.02
#: Time allowed for one move to reach Post (s).
DEFAULT_TIME_LIMIT = 120.0


@dataclass(frozen=True, eq=False)
class Trajectory:
    """The sampled run: times, axle pose, the room the axle is in (``""`` outside every room)
    and the index of the move being executed (the first sample belongs to move 0)."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    theta: np.ndarray
    room: np.ndarray
    move: np.ndarray

    def __len__(self) -> int:
        return len(self.t)

    def control_points(self, offset: float) -> np.ndarray:
        """``(N, 2)`` positions of the linearized point ``q``."""
        return np.stack([self.x + offset * np.cos(self.theta), self.y + offset * np.sin(self.theta)], axis=1)


@dataclass(frozen=True)
class Violation:
    """A way in which a move was not realized. ``kind`` is one of ``pre``, ``outside``,
    ``wall``, ``closed-door``, ``occupied`` (entered a room the environment holds),
    ``wrong-door``, ``wrong-room``, ``timeout``."""

    move: int
    time: float
    kind: str
    message: str


@dataclass(frozen=True)
class Transition:
    """One executed move ``origin -> target`` through ``door``."""

    index: int
    origin: str
    target: str
    door: str
    closed: tuple[str, ...]
    t_start: float
    t_end: float
    path_length: float
    reached: bool
    violations: tuple[Violation, ...]
    occupied: tuple[str, ...] = ()

    @property
    def duration(self) -> float:
        return self.t_end - self.t_start

    @property
    def realized(self) -> bool:
        """Post reached and nothing went wrong on the way."""
        return self.reached and not self.violations


@dataclass(frozen=True, eq=False)
class Execution:
    """The result of :func:`simulate_play`. ``transitions`` stops at the first move that is not
    realized (its successor would not start from Pre)."""

    world: World
    start_room: str
    moves: tuple[str, ...]
    closed: tuple[frozenset[str], ...]
    seed: int | None
    dt: float
    time_limit: float
    start_pose: Pose
    trajectory: Trajectory
    transitions: tuple[Transition, ...]
    dead_end: bool = False
    """The play ended because the environment could not move (its moves done, the task not)."""
    occupied: tuple[frozenset[str], ...] = ()
    """The rooms the environment occupies during each move (its obstacle's cell)."""
    unplaced: tuple[str, ...] = ()
    """Blocked resources with no place in the world: reported, not simulated."""

    @property
    def violations(self) -> tuple[Violation, ...]:
        return tuple(v for tr in self.transitions for v in tr.violations)

    @property
    def realized(self) -> bool:
        """Every move of the play was realized."""
        return len(self.transitions) == len(self.moves) and all(tr.realized for tr in self.transitions)


def random_start_pose(world: World, room: str, rng: np.random.Generator) -> Pose:
    """A pose drawn from ``rng``: the linearized point uniform in the room shrunk by the
    clearance c, the heading uniform. The axle is then inside the room, ``margin`` clear of it."""
    offset = world.robot.offset
    shrunk = geo.inset(world.room(room).polygon, world.robot.clearance)
    q = geo.sample_convex(shrunk, rng)
    theta = float(rng.uniform(-math.pi, math.pi))
    return Pose(float(q[0] - offset * math.cos(theta)), float(q[1] - offset * math.sin(theta)), theta)


def simulate_play(world: World | WorldSpec, start_room: str, moves: Sequence[str],
                  closed_doors_per_move: Sequence[Iterable[str]], seed: int | None = 0, *,
                  dt: float = DEFAULT_DT, time_limit: float = DEFAULT_TIME_LIMIT,
                  start_pose: Pose | None = None, where: Sequence[str] | None = None,
                  source: Path | None = None, dead_end: bool = False,
                  occupied: Sequence[Iterable[str]] | None = None, unplaced: Sequence[str] = (),
                  on_move: Callable[[int], None] | None = None) -> Execution:
    """Drive the unicycle through the agent's ``moves`` (each the room entered) from a random
    pose in ``start_room`` and check that every move is realized.

    Parameters
    ----------
    world : the world (a ``WorldSpec`` is compiled first).
    start_room : the room the robot starts in.
    moves : the rooms entered, in order.
    closed_doors_per_move : the doors closed at the time of each move (closed doors are walls).
    seed : seeds ``numpy.random.default_rng`` for the starting pose; the same seed gives the
        same trajectory, bit for bit.
    dt : RK4 step (s). time_limit : time allowed per move to reach Post (s).
    start_pose : overrides the random starting pose.
    where, source : how the moves are named in error messages (see ``Plan``).
    dead_end : the play ends in a dead end (``Plan.dead_end``), reported with the execution.
    occupied : the rooms the environment occupies at each move (a moving obstacle's cell): the
        robot may not enter them. unplaced : blocked resources with no place in the world,
        carried into the result so reports name them.
    on_move : called with the move's 0-based index after each move is integrated (the CLI's
        progress; a long play takes seconds per move).

    Raises
    ------
    PlayError
        Before simulating anything, if a move has no door or only closed ones, or enters an
        occupied room.
    """
    if isinstance(world, WorldSpec):
        world = compile_world(world)
    moves = tuple(str(m) for m in moves)
    closed = tuple(frozenset(c) for c in closed_doors_per_move)
    held = tuple(frozenset(o) for o in occupied) if occupied else tuple(frozenset() for _ in moves)
    doors = check_play(world, start_room, moves, closed, where, source, held)
    if dt <= 0 or time_limit <= 0:
        raise GisynthError(f"dt ({dt:g}) and time_limit ({time_limit:g}) must be positive")
    pose = start_pose or random_start_pose(world, start_room, np.random.default_rng(seed))

    robot = world.robot
    offset, gain = robot.offset, robot.gain
    state: State = (pose.x, pose.y, pose.theta, 0.0, 0.0)     # starts at rest
    ts, xs, ys, ths, ms = [0.0], [pose.x], [pose.y], [pose.theta], [0]
    max_steps = int(math.ceil(time_limit / dt))
    transitions: list[Transition] = []
    here = start_room
    for k, (target, door) in enumerate(zip(moves, doors)):
        controller = move_controller(world, here, target, door)
        first = len(ts) - 1
        state, reached = _run(controller, state, dt, max_steps, gain, offset, k, ts, xs, ys, ths, ms)
        # Checked against the play's move (here -> target through door), not the controller's.
        transition = _check(world, here, target, door, k, closed[k], reached, time_limit,
                            np.array(ts[first:]), np.array(xs[first:]), np.array(ys[first:]), np.array(ths[first:]),
                            held[k])
        transitions.append(transition)
        if on_move is not None:
            on_move(k)
        here = target
        if not transition.realized:
            break

    t, x, y, theta = (np.array(a) for a in (ts, xs, ys, ths))
    theta = np.arctan2(np.sin(theta), np.cos(theta))
    trajectory = Trajectory(t, x, y, theta, _rooms(world, np.stack([x, y], axis=1)), np.array(ms))
    for array in (trajectory.t, trajectory.x, trajectory.y, trajectory.theta, trajectory.room, trajectory.move):
        array.setflags(write=False)
    return Execution(world, start_room, moves, closed, seed, dt, time_limit, pose, trajectory, tuple(transitions),
                     dead_end, held, tuple(unplaced))


def simulate_plan(world: World | WorldSpec, plan: Plan, seed: int | None = 0, *, dt: float = DEFAULT_DT,
                  time_limit: float = DEFAULT_TIME_LIMIT, start_pose: Pose | None = None,
                  on_move: Callable[[int], None] | None = None) -> Execution:
    """:func:`simulate_play` on a :class:`~gisynth.hybrid.play.Plan` (errors name its moves)."""
    return simulate_play(world, plan.start_room, plan.moves, plan.closed, seed, dt=dt, time_limit=time_limit,
                         start_pose=start_pose, where=plan.where, source=plan.source, dead_end=plan.dead_end,
                         occupied=plan.occupied, unplaced=plan.unplaced, on_move=on_move)


def _run(controller: MoveController, state: State, dt: float, max_steps: int, gain: float, offset: float,
         k: int, ts: list[float], xs: list[float], ys: list[float], ths: list[float], ms: list[int]) -> tuple[State, bool]:
    """Integrate one move: flow-through until the point is ``c`` past the door, then convergent
    until Post. Appends the samples; returns the last state and whether Post was reached."""
    flow, converge = controller.flow, controller.converge
    field: FlowThrough | Convergent = flow
    n0 = len(ts) - 1
    for step in range(max_steps + 1):
        x, y, theta = state[0], state[1], state[2]
        qx, qy = x + offset * math.cos(theta), y + offset * math.sin(theta)
        if field is flow and flow.passed(qx, qy):
            field = converge
        if field is converge and controller.post(qx, qy):
            return state, True
        if step == max_steps:
            return state, False
        state = rk4_step(state, dt, field, gain, offset)
        ts.append((n0 + step + 1) * dt)     # k * dt, not a running sum: exact and reproducible
        xs.append(state[0])
        ys.append(state[1])
        ths.append(state[2])
        ms.append(k)
    raise AssertionError("unreachable")


def _rooms(world: World, points: np.ndarray) -> np.ndarray:
    """The room of each point (``""`` outside); on a shared wall, the room of the previous sample."""
    inside = world.membership(points)
    names = np.array(world.room_names, dtype=object)
    labels = np.full(len(points), "", dtype=object)
    previous = -1
    for i, row in enumerate(inside):
        if row.sum() == 1:
            previous = int(np.argmax(row))
        elif row.sum() > 1:
            previous = previous if previous >= 0 and row[previous] else int(np.argmax(row))
        else:
            previous = -1
        labels[i] = names[previous] if previous >= 0 else ""
    return labels.astype(str)


def _check(world: World, origin: str, target: str, door_name: str, k: int, closed: frozenset[str], reached: bool,
           time_limit: float, t: np.ndarray, x: np.ndarray, y: np.ndarray, theta: np.ndarray,
           occupied: frozenset[str] = frozenset()) -> Transition:
    """The violations of the move ``origin -> target`` through ``door_name``, on the axle's
    midpoint and on the linearized point."""
    offset = world.robot.offset
    door = world.door(door_name)
    _, _, n_out = door_frame(door, world.room(origin))
    along = door.ends[1] - door.ends[0]
    # crossings() reports +1 for right-to-left of ends[0] -> ends[1]; left is +90 degrees.
    into_target = 1 if np.array([-along[1], along[0]]) @ n_out > 0 else -1
    axle = np.stack([x, y], axis=1)
    points = {"axle": axle, "control point": axle + offset * np.stack([np.cos(theta), np.sin(theta)], axis=1)}
    violations: list[Violation] = []

    def add(index: int | None, kind: str, message: str) -> None:
        time = float(t[index]) if index is not None else float(t[-1])
        violations.append(Violation(k, time, kind, message))

    for label, pts in points.items():
        inside = world.membership(pts)
        origin_column = world.room_names.index(origin)
        target_column = world.room_names.index(target)
        if not inside[0, origin_column]:
            add(0, "pre", f"the {label} was not in room {origin} when the move began")
        out = np.nonzero(~inside.any(axis=1))[0]
        if len(out):
            i = int(out[0])
            add(i, "outside", f"the {label} left the apartment at t={t[i]:.2f} s ({pts[i, 0]:.3f}, {pts[i, 1]:.3f})")
        for wall in world.walls:
            steps, _ = geo.crossings(pts, wall.ends[0], wall.ends[1])
            if len(steps):
                i = int(steps[0]) + 1
                rooms = " and ".join(wall.rooms)
                add(i, "wall", f"the {label} crossed a wall of room{'s' if len(wall.rooms) > 1 else ''} "
                    f"{rooms} at t={t[i]:.2f} s ({pts[i, 0]:.3f}, {pts[i, 1]:.3f})")
        for other in world.doors:
            steps, directions = geo.crossings(pts, other.ends[0], other.ends[1])
            if not len(steps):
                continue
            i = int(steps[0]) + 1
            if other.name in closed:
                add(i, "closed-door", f"the {label} passed closed door {other.name} at t={t[i]:.2f} s")
            elif other.name != door_name:
                add(i, "wrong-door", f"the {label} went through door {other.name} instead of door {door_name} "
                    f"at t={t[i]:.2f} s")
            elif int(directions.sum()) * into_target != 1:
                add(i, "wrong-door", f"the {label} crossed door {door_name} {len(steps)} times without "
                    f"ending up on the side of room {target}")
        for room in sorted(occupied - {origin}):  # sharing the start cell is no entering (Q0 may)
            entered = np.flatnonzero(inside[:, world.room_names.index(room)])
            if len(entered):
                i = int(entered[0])
                add(i, "occupied", f"the {label} entered room {room}, occupied by the environment, at t={t[i]:.2f} s")
        if reached and not inside[-1, target_column]:
            add(None, "wrong-room", f"the {label} ended outside room {target}")
    if not reached:
        add(None, "timeout", f"Post({origin} -> {target}) not reached: the robot was not within "
            f"{world.robot.epsilon:g} of the centre of room {target} after {time_limit:g} s")
    # Post(sigma) of the play's move, whatever the controller believed it was driving to.
    q_end = points["control point"][-1]
    post = reached and float(np.hypot(*(q_end - world.room(target).centre))) < world.robot.epsilon
    steps = np.hypot(np.diff(x), np.diff(y))
    return Transition(k, origin, target, door_name, tuple(sorted(closed)), float(t[0]), float(t[-1]),
                      float(steps.sum()), post, tuple(violations), tuple(sorted(occupied)))
