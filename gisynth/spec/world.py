"""World geometry of the hybrid agent: rooms as convex polygons, doors on shared walls.

Stage: spec (the loader checks a spec's world, so every command refuses one that simulate
would refuse). Consumes the ``world:`` section's ``WorldSpec`` and produces a
checked, frozen :class:`World` (numpy arrays, counter-clockwise rooms, wall pieces between the
doors) for the controllers of :mod:`gisynth.hybrid.fields` and the execution checks.

``WorldSpec`` (``spec.world_spec``) is shape only, ``spec.world_file`` reads it, and
:func:`compile_world` checks the geometry and raises
:class:`~gisynth.errors.SpecError` naming the spec path, e.g.
``world.doors.a: door a does not lie on the wall shared by rooms 1 and 2``.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gisynth import geometry as geo
from gisynth.arrays import readonly
from gisynth.errors import Location, SpecError, did_you_mean
from gisynth.spec.world_spec import RobotSpec, WorldSpec


@dataclass(frozen=True, eq=False)
class Room:
    """A checked room: counter-clockwise convex ``polygon`` ``(n, 2)`` and its ``centre``."""

    name: str
    polygon: np.ndarray
    centre: np.ndarray


@dataclass(frozen=True, eq=False)
class Door:
    """A checked door: ``ends`` ``(2, 2)`` on the wall shared by ``rooms``."""

    name: str
    rooms: tuple[str, str]
    ends: np.ndarray

    @property
    def midpoint(self) -> np.ndarray:
        mid: np.ndarray = self.ends.mean(axis=0)
        return mid

    @property
    def width(self) -> float:
        return float(np.hypot(*(self.ends[1] - self.ends[0])))

    def other(self, room: str) -> str:
        """The room on the other side of the door from ``room``."""
        return self.rooms[1] if room == self.rooms[0] else self.rooms[0]


@dataclass(frozen=True, eq=False)
class Wall:
    """A piece of room boundary that is not a door; ``rooms`` are the rooms it bounds."""

    ends: np.ndarray
    rooms: tuple[str, ...]


@dataclass(frozen=True, eq=False)
class World:
    """Rooms, doors and walls in spec order, plus the robot; built by :func:`compile_world`."""

    rooms: tuple[Room, ...]
    doors: tuple[Door, ...]
    walls: tuple[Wall, ...]
    robot: RobotSpec
    spec: WorldSpec
    _room_index: dict[str, int] = field(repr=False, default_factory=dict)
    _door_index: dict[str, int] = field(repr=False, default_factory=dict)
    _doors_by_room: dict[str, list[Door]] = field(repr=False, default_factory=dict)

    def __post_init__(self) -> None:
        self._room_index.update({r.name: i for i, r in enumerate(self.rooms)})
        self._door_index.update({d.name: i for i, d in enumerate(self.doors)})
        for door in self.doors:  # so that checking every move of a large agent stays linear
            for room in dict.fromkeys(door.rooms):
                self._doors_by_room.setdefault(room, []).append(door)

    @property
    def room_names(self) -> tuple[str, ...]:
        return tuple(r.name for r in self.rooms)

    @property
    def door_names(self) -> tuple[str, ...]:
        return tuple(d.name for d in self.doors)

    def has_room(self, name: str) -> bool:
        return name in self._room_index

    def has_door(self, name: str) -> bool:
        return name in self._door_index

    def room(self, name: str) -> Room:
        return self.rooms[self._room_index[name]]

    def door(self, name: str) -> Door:
        return self.doors[self._door_index[name]]

    def doors_between(self, a: str, b: str) -> tuple[Door, ...]:
        """The doors joining rooms ``a`` and ``b``, in spec order."""
        return tuple(d for d in self._doors_by_room.get(a, ()) if set(d.rooms) == {a, b} and a != b)

    def doors_of(self, room: str) -> tuple[Door, ...]:
        return tuple(self._doors_by_room.get(room, ()))

    def membership(self, points: np.ndarray) -> np.ndarray:
        """``(N, n_rooms)`` mask: which (closed) rooms contain each point."""
        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        tol = geo.TOLERANCE * self.size
        return np.stack([geo.contains(r.polygon, pts, tol) for r in self.rooms], axis=1)

    @functools.cached_property
    def size(self) -> float:
        return geo.scale(np.concatenate([r.polygon for r in self.rooms]))


def _readonly_floats(array: np.ndarray) -> np.ndarray:
    return readonly(np.array(array, dtype=float))


class PathErrors:
    """Builds ``SpecError``s at spec paths; ``locate`` (from the spec loader) may add file:line."""

    def __init__(self, locate: Callable[[str], Location] | None, source: Path | None):
        self.locate, self.source = locate, source

    def __call__(self, path: str, message: str, hint: str | None = None) -> SpecError:
        location = self.locate(path) if self.locate else Location(file=self.source, path=path)
        return SpecError(message, location, hint)


def _fmt(x: float) -> str:
    return f"{x:.3g}"


def compile_world(spec: WorldSpec, locate: Callable[[str], Location] | None = None,
                  source: Path | None = None, prefix: str = "world") -> World:
    """Check the geometry of ``spec`` and build the :class:`World`.

    Checks, in order: every room is a simple, convex polygon (the controllers need convex rooms)
    whose centre lies inside; no two rooms overlap; every door joins two different known rooms,
    has positive width and lies on the wall they share; no two doors overlap; the robot fits
    (doors wider than twice its clearance, doors away from corners, centres clear of walls).

    Parameters
    ----------
    spec : the validated ``world:`` section.
    locate : maps a spec path such as ``world.doors.a`` to a ``Location`` (file, line, column);
        the spec loader passes its own, otherwise errors name ``source`` and the path.
    source : the file the world came from, for error messages.
    prefix : the spec path of the world section.

    Raises
    ------
    SpecError
        At the first defect, e.g. ``world.doors.a: door a does not lie on the wall shared by
        rooms 1 and 2``.
    """
    error = PathErrors(locate, source)
    rooms: list[Room] = []
    for name, room in spec.rooms.items():
        path = f"{prefix}.rooms.{name}"
        raw = np.array(room.polygon, dtype=float)
        defect = geo.simplicity_defect(raw)
        if defect:
            raise error(f"{path}.polygon", f"room {name} is not a simple polygon: {defect}")
        polygon = geo.counter_clockwise(raw)
        reflex = geo.reflex_vertex(polygon)
        if reflex is not None:
            vertex = reflex if geo.signed_area(raw) > 0 else len(raw) - 1 - reflex
            raise error(f"{path}.polygon", f"room {name} is not convex at vertex {vertex + 1} "
                        f"{tuple(raw[vertex].tolist())} (the flow-through controllers need convex rooms; "
                        "split it into convex rooms joined by doors)")
        centre = geo.centroid(polygon) if room.centre is None else np.array(room.centre, dtype=float)
        if room.centre is not None and not geo.contains(polygon, centre)[0]:
            raise error(f"{path}.centre", f"the centre {tuple(centre.tolist())} of room {name} is not inside it")
        rooms.append(Room(name, _readonly_floats(polygon), _readonly_floats(centre)))

    # Only rooms whose bounding boxes overlap can overlap: the exact test runs on those pairs only,
    # in the same order, so a grid of n cells costs O(n) exact tests, not O(n^2).
    low = np.array([r.polygon.min(axis=0) for r in rooms])
    high = np.array([r.polygon.max(axis=0) for r in rooms])
    for i, a in enumerate(rooms):
        later = np.arange(i + 1, len(rooms))
        near = later[((np.minimum(high[i], high[later]) - np.maximum(low[i], low[later])) > 0).all(axis=1)]
        for j in near:
            b = rooms[int(j)]
            if geo.convex_interiors_overlap(a.polygon, b.polygon):
                raise error(f"{prefix}.rooms.{b.name}", f"rooms {a.name} and {b.name} overlap")

    by_name = {r.name: r for r in rooms}
    doors: list[Door] = []
    placed: dict[tuple[str, int], list[tuple[str, float, float]]] = {}   # (room, edge) -> doors on it
    for name, door in spec.doors.items():
        path = f"{prefix}.doors.{name}"
        for k, room_name in enumerate(door.between):
            if room_name not in by_name:
                raise error(f"{path}.between[{k}]", f"door {name}: unknown room {room_name!r}",
                            did_you_mean(room_name, by_name))
        a_name, b_name = door.between
        if a_name == b_name:
            raise error(f"{path}.between", f"door {name} joins room {a_name} to itself")
        ends = np.array(door.segment, dtype=float)
        tol = geo.TOLERANCE * geo.scale(np.concatenate([by_name[a_name].polygon, by_name[b_name].polygon]))
        if np.hypot(*(ends[1] - ends[0])) <= tol:
            raise error(f"{path}.segment", f"door {name} has zero width")
        for room_name in door.between:
            edge = _edge_holding(by_name[room_name].polygon, ends, tol)
            if edge is None:
                raise error(path, f"door {name} does not lie on the wall shared by rooms {a_name} and {b_name}")
            s0, s1 = sorted(_edge_parameters(by_name[room_name].polygon, edge, ends))
            for other, t0, t1 in placed.get((room_name, edge), []):
                if min(s1, t1) - max(s0, t0) > geo.TOLERANCE:
                    raise error(path, f"doors {other} and {name} overlap")
            placed.setdefault((room_name, edge), []).append((name, s0, s1))
        doors.append(Door(name, (a_name, b_name), _readonly_floats(ends)))

    _check_robot_fits(spec.robot, rooms, doors, spec, prefix, error)
    return World(tuple(rooms), tuple(doors), _walls(rooms, placed), spec.robot, spec)


def _edge_holding(polygon: np.ndarray, ends: np.ndarray, tol: float) -> int | None:
    """The index of the edge of ``polygon`` that contains both door ends, if any."""
    n = len(polygon)
    for k in range(n):
        a, b = polygon[k], polygon[(k + 1) % n]
        if all(geo.point_segment_distance(p, a, b) <= tol for p in ends):
            return k
    return None


def _edge_parameters(polygon: np.ndarray, edge: int, points: np.ndarray) -> list[float]:
    a, b = polygon[edge], polygon[(edge + 1) % len(polygon)]
    ab = b - a
    return [float(np.clip((p - a) @ ab / (ab @ ab), 0.0, 1.0)) for p in points]


def _walls(rooms: list[Room], placed: Mapping[tuple[str, int], list[tuple[str, float, float]]]) -> tuple[Wall, ...]:
    """Every room edge minus its doors, as wall pieces; a wall two rooms share appears once."""
    pieces: dict[tuple[float, ...], tuple[np.ndarray, list[str]]] = {}
    for room in rooms:
        n = len(room.polygon)
        for k in range(n):
            a, b = room.polygon[k], room.polygon[(k + 1) % n]
            cuts = sorted((s0, s1) for _, s0, s1 in placed.get((room.name, k), []))
            s = 0.0
            intervals = []
            for s0, s1 in cuts:
                if s0 > s:
                    intervals.append((s, s0))
                s = max(s, s1)
            if s < 1.0:
                intervals.append((s, 1.0))
            for s0, s1 in intervals:
                if s1 - s0 <= geo.TOLERANCE:
                    continue
                ends = np.array([a + s0 * (b - a), a + s1 * (b - a)])
                ordered = tuple(sorted(map(tuple, np.round(ends, 9).tolist())))
                key = tuple(x for p in ordered for x in p)
                if key in pieces:
                    pieces[key][1].append(room.name)
                else:
                    pieces[key] = (ends, [room.name])
    return tuple(Wall(_readonly_floats(ends), tuple(names)) for ends, names in pieces.values())


def _check_robot_fits(robot: RobotSpec, rooms: list[Room], doors: list[Door], spec: WorldSpec,
                      prefix: str, error: PathErrors) -> None:
    """The robot's clearance c must fit through each door and beside it, and at each centre.

    The flow-through field of a door keeps the linearized point inside a corridor of half-width
    ``width/2 - c`` that reaches ``c`` deep into both rooms; the corridor's corners must be at
    least ``c`` from every other wall of either room (see docs/hybrid.md).
    """
    c = robot.clearance
    by_name = {r.name: r for r in rooms}
    for room in rooms:
        room_clearance = geo.clearance(room.polygon, room.centre)
        needed = c + robot.epsilon
        if room_clearance < needed:
            where = "centre" if spec.rooms[room.name].centre is not None else ""
            raise error(f"{prefix}.rooms.{room.name}" + (f".{where}" if where else ""),
                        f"the centre of room {room.name} is {_fmt(room_clearance)} from a wall; the robot needs "
                        f"{_fmt(needed)} (offset + margin + epsilon)")
    for door in doors:
        half = door.width / 2 - c
        if half <= 0:
            raise error(f"{prefix}.doors.{door.name}",
                        f"door {door.name} is {_fmt(door.width)} wide; the robot needs a door wider than "
                        f"2 x (offset + margin) = {_fmt(2 * c)}")
        for room_name in door.rooms:
            room = by_name[room_name]
            m, t, outward = door_frame(door, room)
            n = -outward
            corners = np.array([m + s * half * t + depth * c * n for s in (-1, 1) for depth in (0.0, 1.0)])
            distances = geo.edge_distances(room.polygon, corners)
            own = _edge_holding(room.polygon, door.ends, geo.TOLERANCE * geo.scale(room.polygon))
            assert own is not None  # compile_world placed the door on a wall of each room it joins
            distances = np.delete(distances, own, axis=1)
            if distances.size and distances.min() < c - geo.TOLERANCE * geo.scale(room.polygon):
                raise error(f"{prefix}.doors.{door.name}",
                            f"door {door.name} is too close to a corner of room {room_name} for the robot "
                            f"(it needs {_fmt(c)} of clearance beside the door)")


def check_moves(world: World, moves: Iterable[tuple[str, str]], path: str = "agent",
                locate: Callable[[str], Location] | None = None, source: Path | None = None) -> None:
    """Every agent move ``(i, j)`` (from room ``i`` to room ``j``) needs a door in ``world``.

    Raises
    ------
    SpecError
        ``agent: move 1 -> 5: unknown room '5'`` or ``agent: move 1 -> 3 has no door in the
        world (doors of room 1: a, e)``.
    """
    error = PathErrors(locate, source)
    for i, j in moves:
        for room in (i, j):
            if not world.has_room(room):
                raise error(path, f"move {i} -> {j}: unknown room {room!r}", did_you_mean(room, world.room_names))
        if not world.doors_between(i, j):
            known = ", ".join(d.name for d in world.doors_of(i)) or "none"
            raise error(path, f"move {i} -> {j} has no door in the world (doors of room {i}: {known})")


def room_of(world: World, point: np.ndarray) -> str | None:
    """The room containing ``point`` (the first in spec order on a shared wall), or ``None``."""
    hits = np.nonzero(world.membership(point)[0])[0]
    return world.rooms[int(hits[0])].name if len(hits) else None


def door_frame(door: Door, origin_room: Room) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Midpoint ``m``, unit tangent ``t`` along the door and unit normal ``n`` pointing out of
    ``origin_room`` through the door."""
    t = (door.ends[1] - door.ends[0]) / door.width
    n = np.array([-t[1], t[0]])
    if n @ (origin_room.centre - door.midpoint) > 0:
        n = -n
    return door.midpoint, t, n
