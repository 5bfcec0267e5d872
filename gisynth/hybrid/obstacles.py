"""Where the environment's blocked resources are in the hybrid world: doors, occupied rooms, or
nowhere.

Stage: the environment's ``Semiautomaton`` + ``World`` -> ``BlockedPlaces``. A resource an
environment state blocks is a closed door when the world has a door of that name, an occupied
room when ``places`` maps it to a room (a grid cell held by a moving obstacle; in a hand-written
world, a resource named as a room), and otherwise has no place: it is listed in ``unplaced`` so
``simulate`` reports it instead of dropping it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.spec.world import World


@dataclass(frozen=True)
class BlockedPlaces:
    """Per environment state: the doors it keeps closed and the rooms it occupies."""

    doors: Mapping[str, frozenset[str]]
    rooms: Mapping[str, frozenset[str]]
    unplaced: tuple[str, ...]

    def closed_doors(self, state: str) -> frozenset[str]:
        if state not in self.doors:
            raise ValueError(f"{state!r} is not an environment state of the spec")
        return self.doors[state]

    def occupied_rooms(self, state: str) -> frozenset[str]:
        if state not in self.rooms:
            raise ValueError(f"{state!r} is not an environment state of the spec")
        return self.rooms[state]


def blocked_places(environment: Semiautomaton, world: World, places: Mapping[str, str] | None = None) -> BlockedPlaces:
    """Sort every resource ``environment``'s states block into doors, rooms and unplaced.

    ``places`` maps a resource to the room it stands for; by default a resource named as a room
    is that room.
    """
    places = {name: name for name in world.room_names} if places is None else places
    doors, rooms, unplaced = {}, {}, set()
    for state, held in zip(environment.states, environment.blocks):
        doors[state] = frozenset(r for r in held if world.has_door(r))
        rooms[state] = frozenset(places[r] for r in held if r in places and not world.has_door(r))
        unplaced |= {r for r in held if not world.has_door(r) and r not in places}
    return BlockedPlaces(doors, rooms, tuple(sorted(unplaced)))
