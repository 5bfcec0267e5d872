"""Plays to execute: the agent's moves with the doors closed at each, from a solver report or
from explicit lists, and the check that refuses an impossible move before anything is simulated.

Stage: hybrid. Consumes the JSON report of ``gisynth solve --json`` (or ``--moves``/``--closed``
option text) and a :class:`~gisynth.spec.world.World`; produces a :class:`Plan` for
:func:`gisynth.hybrid.execution.simulate_plan`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gisynth.errors import Location, SpecError, did_you_mean
from gisynth.spec.source import read_json
from gisynth.spec.world import World

#: Maps an environment state name (e.g. ``ad``) to the names of the doors it keeps closed.
ClosedDoorsOf = Callable[[str], Iterable[str]]


class PlayError(SpecError):
    """A play that cannot be executed in the world: an unknown room or door, a move between
    rooms with no door, a move through a door that is closed at the time, or into a room the
    environment occupies."""


@dataclass(frozen=True)
class Plan:
    """The agent's moves (each the room entered) with the doors closed at the time of each.

    ``where`` names each move for error messages (``moves[2]`` or ``play[4]``), ``source`` the
    file it came from.
    """

    start_room: str
    moves: tuple[str, ...]
    closed: tuple[frozenset[str], ...]
    where: tuple[str, ...] = ()
    source: Path | None = None
    dead_end: bool = False
    """The play ends because the environment cannot move, not with the task done."""
    occupied: tuple[frozenset[str], ...] = ()
    """The rooms the environment occupies at the time of each move (a moving obstacle's cell)."""
    unplaced: tuple[str, ...] = ()
    """Resources the environment blocks that have no place in the world (reported, not simulated)."""

    def __post_init__(self) -> None:
        if not self.where:
            object.__setattr__(self, "where", tuple(f"moves[{k}]" for k in range(len(self.moves))))
        if not self.occupied:
            object.__setattr__(self, "occupied", tuple(frozenset() for _ in self.moves))


def _error(path: str, message: str, source: Path | None, hint: str | None = None) -> PlayError:
    return PlayError(message, Location(file=source, path=path), hint)


def check_play(world: World, start_room: str, moves: Sequence[str], closed: Sequence[Iterable[str]],
               where: Sequence[str] | None = None, source: Path | None = None,
               occupied: Sequence[Iterable[str]] | None = None) -> tuple[str, ...]:
    """Refuse a play that cannot be executed; return the door each move goes through.

    A move ``i -> j`` goes through the first door between ``i`` and ``j`` (in spec order) that
    is not closed at the time of the move.

    Raises
    ------
    PlayError
        e.g. ``moves[1]: move 4 -> 2 goes through closed door f (closed: a, f)``.
    """
    where = tuple(where) if where else tuple(f"moves[{k}]" for k in range(len(moves)))
    closed = [frozenset(c) for c in closed]
    if len(closed) != len(moves):
        raise _error("closed", f"closed doors are given for {len(closed)} moves, but the play has {len(moves)} moves", source)
    if not world.has_room(start_room):
        raise _error("start", f"unknown room {start_room!r}", source, did_you_mean(start_room, world.room_names))
    doors: list[str] = []
    here = start_room
    for k, (target, shut) in enumerate(zip(moves, closed)):
        path = where[k]
        if not world.has_room(target):
            raise _error(path, f"unknown room {target!r}", source, did_you_mean(target, world.room_names))
        for name in sorted(shut):
            if not world.has_door(name):
                raise _error(path, f"unknown door {name!r} among the closed doors", source,
                             did_you_mean(name, world.door_names))
        if target == here:
            raise _error(path, f"move {here} -> {target} does not leave room {here}", source)
        if occupied is not None and target in set(occupied[k]):
            raise _error(path, f"move {here} -> {target} enters room {target}, occupied by the environment", source)
        between = world.doors_between(here, target)
        if not between:
            raise _error(path, f"move {here} -> {target}: rooms {here} and {target} share no door", source)
        open_doors = [d.name for d in between if d.name not in shut]
        if not open_doors:
            shown = ", ".join(sorted(shut))
            what = (f"goes through closed door {between[0].name}" if len(between) == 1 else
                    "finds every door between the rooms closed (" + ", ".join(d.name for d in between) + ")")
            raise _error(path, f"move {here} -> {target} {what} (closed: {shown})", source)
        doors.append(open_doors[0])
        here = target
    return tuple(doors)


def letters_as_doors(world: World) -> ClosedDoorsOf:
    """The door game's naming: an environment state names its closed doors letter by letter
    (``ad`` keeps doors a and d closed). Needs every door name of the world to be one character.

    >>> from gisynth.spec.world_file import default_door_world
    >>> sorted(letters_as_doors(default_door_world())("ad"))
    ['a', 'd']
    """
    if not all(len(name) == 1 for name in world.door_names):
        raise PlayError("the world's doors are not named by single letters, so environment states cannot be read "
                        "as door lists; pass closed_doors_of to map each environment state to its closed doors")

    def closed_doors(state: str) -> frozenset[str]:
        unknown = [ch for ch in state if not world.has_door(ch)]
        if unknown:
            raise ValueError(f"{unknown[0]!r} is not a door")
        return frozenset(state)

    return closed_doors


def plan_from_report(report: Any, world: World, closed_doors_of: ClosedDoorsOf | None = None,
                     source: Path | None = None, occupied_of: ClosedDoorsOf | None = None) -> Plan:
    """The agent's part of a play from the ``gisynth solve --json`` report.

    The report has ``start`` (a state ``{"agent", "environment", ...}``) and ``play``, a list of
    ``{"player", "action", "state"}``; player 1 is the agent, whose state is the room it is in,
    and the doors closed at the time of an agent move are those of the environment state just
    before it; ``occupied_of`` (optional) names the rooms an environment state occupies.

    Raises
    ------
    PlayError
        If the report is not of that shape or names unknown rooms or doors.
    """
    closed_doors_of = closed_doors_of or letters_as_doors(world)
    if not isinstance(report, Mapping):
        raise _error("", "a play report is a JSON object with 'start' and 'play'", source)
    if report.get("play") is None or report.get("start") is None:
        missing = "play" if report.get("play") is None else "start"
        raise _error(missing, f"the report has no {missing!r} (write it with gisynth solve --json; "
                     "a game without a winning play has none)", source)
    start, steps = report["start"], report["play"]
    if not isinstance(steps, list):
        raise _error("play", "'play' must be a list of moves", source)

    def state_field(state: Any, path: str, key: str) -> str:
        if not isinstance(state, Mapping) or key not in state:
            raise _error(path, f"a state needs {key!r}", source)
        return str(state[key])

    def closed_of(state: Any, path: str) -> frozenset[str]:
        env = state_field(state, path, "environment")
        try:
            return frozenset(closed_doors_of(env))
        except (ValueError, KeyError) as exc:
            raise _error(f"{path}.environment", f"environment state {env!r} does not name closed doors: {exc}",
                         source) from None

    def occupied_by(state: Any, path: str) -> frozenset[str]:
        if occupied_of is None:
            return frozenset()
        env = state_field(state, path, "environment")
        try:
            return frozenset(occupied_of(env))
        except (ValueError, KeyError) as exc:
            raise _error(f"{path}.environment", f"environment state {env!r}: {exc}", source) from None

    start_room = state_field(start, "start", "agent")
    current = closed_of(start, "start")
    held = occupied_by(start, "start")
    moves: list[str] = []
    closed: list[frozenset[str]] = []
    occupied: list[frozenset[str]] = []
    where: list[str] = []
    for k, step in enumerate(steps):
        path = f"play[{k}]"
        if not isinstance(step, Mapping) or "player" not in step:
            raise _error(path, "a move needs 'player', 'action' and 'state'", source)
        state = step.get("state")
        if str(step["player"]) not in ("1", "2"):
            raise _error(f"{path}.player", f"unknown player {step['player']!r} (1 is the agent, 2 the environment)",
                         source)
        if str(step["player"]) == "1":
            room = state_field(state, f"{path}.state", "agent") if state is not None else str(step.get("action"))
            moves.append(room)
            closed.append(current)
            occupied.append(held)
            where.append(path)
        if state is not None:
            current = closed_of(state, f"{path}.state")
            held = occupied_by(state, f"{path}.state")
    return Plan(start_room, tuple(moves), tuple(closed), tuple(where), source,
                dead_end=report.get("play_end") == "dead-end", occupied=tuple(occupied))


def load_play(path: Path | str, world: World, closed_doors_of: ClosedDoorsOf | None = None,
              occupied_of: ClosedDoorsOf | None = None) -> Plan:
    """Read a ``gisynth solve --json`` report from ``path`` and take its play."""
    path = Path(path)
    return plan_from_report(read_json(path, "play file", PlayError), world, closed_doors_of, path, occupied_of)


def parse_moves(text: str) -> tuple[str, ...]:
    """``"4,2,1,3"`` -> ``('4', '2', '1', '3')`` (the rooms entered, in order).

    >>> parse_moves(" 4, 2,1 ,3 ")
    ('4', '2', '1', '3')
    """
    moves = tuple(part.strip() for part in text.split(","))
    if not text.strip() or any(not m for m in moves):
        raise PlayError(f"--moves {text!r}: write the rooms entered, separated by commas (e.g. 4,2,1,3)")
    return moves


def parse_closed(text: str | None, n_moves: int, world: World) -> tuple[frozenset[str], ...]:
    """The ``--closed`` option: one group of closed doors per move, separated by commas.

    A group is a string of one-letter door names (``ad``), or names joined by ``+`` (``d1+d2``);
    ``-`` or an empty group means no door is closed. A single group applies to every move;
    ``None`` means all doors are open.

    >>> from gisynth.spec.world_file import default_door_world
    >>> [sorted(g) for g in parse_closed("ad,ae,-", 3, default_door_world())]
    [['a', 'd'], ['a', 'e'], []]
    """
    if text is None:
        return tuple(frozenset() for _ in range(n_moves))
    groups = [part.strip() for part in text.split(",")]
    if len(groups) == 1:
        groups = groups * n_moves
    if len(groups) != n_moves:
        raise PlayError(f"--closed {text!r} gives {len(groups)} groups of closed doors for {n_moves} moves "
                        "(give one per move, or one for all)")
    result = []
    for k, group in enumerate(groups):
        if group in ("", "-"):
            names: list[str] = []
        elif "+" in group or world.has_door(group):
            names = [n.strip() for n in group.split("+")]
        else:
            names = list(group)
        for name in names:
            if not world.has_door(name):
                raise PlayError(f"--closed {text!r}: group {k + 1} names unknown door {name!r}",
                                hint=did_you_mean(name, world.door_names))
        result.append(frozenset(names))
    return tuple(result)
