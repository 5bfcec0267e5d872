"""The ``world:`` section of a spec: rooms, doors and the robot, as frozen pydantic models
(shape only; ``spec.world`` checks the geometry and builds the arrays).

Stage: spec. The top-level spec model embeds ``WorldSpec``.
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    model_validator,
)

from gisynth import limits
from gisynth.spec.names import Name
from gisynth.spec.scalars import NUMBERS_ONLY

# Bounded so that the geometry's products of coordinates cannot overflow (docs/spec.md, "Errors");
# numbers only, as the schema says (spec.scalars).
Coordinate = Annotated[float, Field(ge=-limits.MAX_COORDINATE, le=limits.MAX_COORDINATE, allow_inf_nan=False), NUMBERS_ONLY]
Size = Annotated[float, Field(gt=0, le=limits.MAX_COORDINATE, allow_inf_nan=False), NUMBERS_ONLY]
Point = tuple[Coordinate, Coordinate]


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class RoomSpec(_Frozen):
    """A room: a convex polygon (vertices in either order) and an optional centre, the point
    the convergent controller drives to (default: the polygon's area centroid).

    Compact form: the vertex list alone, ``1: [[0, 0], [3, 0], [2.1, 0.52], [0.9, 0.52]]``.
    """

    polygon: tuple[Point, ...] = Field(min_length=3, max_length=limits.MAX_ROOM_VERTICES)
    centre: Point | None = None

    @model_validator(mode="before")
    @classmethod
    def _compact(cls, value: Any) -> Any:
        return {"polygon": value} if isinstance(value, (list, tuple)) else value


class DoorSpec(_Frozen):
    """A door: the two rooms it joins and the segment of their shared wall it occupies."""

    between: tuple[Name, Name]
    segment: tuple[Point, Point]


class RobotSpec(_Frozen):
    """The unicycle and its controller gains (SI units: metres, seconds).

    ``offset`` is the distance l of the feedback-linearized point ahead of the axle, ``speed``
    the magnitude of the flow-through fields, ``gain`` K of the velocity loop
    ``f = K (X - q')``, ``epsilon`` the radius of Post (the ball around a room's centre), and
    ``margin`` the extra clearance kept from walls beyond ``offset``. The defaults are those of
    a Khepera II sized robot (radius 3.5 cm).
    """

    offset: Size = 0.04
    speed: Size = 0.1
    gain: Size = 10.0
    epsilon: Size = 0.03
    margin: Size = 0.03

    @property
    def clearance(self) -> float:
        """c = offset + margin: how far the linearized point stays from walls, which keeps the
        whole axle-to-point bar (length ``offset``) at least ``margin`` away from them."""
        return self.offset + self.margin


class WorldSpec(_Frozen):
    """The ``world:`` section of a spec."""

    rooms: dict[Name, RoomSpec] = Field(min_length=1, max_length=limits.MAX_WORLD_ROOMS)
    doors: dict[Name, DoorSpec] = Field(default_factory=dict)
    robot: RobotSpec = RobotSpec()
