"""Flow-through and convergent vector fields for the room-to-room moves (sequential composition).

Stage: hybrid. Consumes a checked :class:`~gisynth.spec.world.World` and a move ``(i, j)``;
produces the :class:`MoveController` whose fields ``X_sigma`` drive the linearized point of the
unicycle (:mod:`gisynth.hybrid.unicycle`). After Conner, Rizzi and Choset (2003): a
*flow-through* field on room ``i`` leaves it through the door to ``j`` and nowhere else, and is
followed by a *convergent* field that centres the robot in ``j``.

Door frame: ``m`` the door's midpoint, ``t`` the unit tangent along it, ``n`` the unit normal out
of room ``i``; ``s = (q - m) . t`` and ``u = (q - m) . n`` (``u < 0`` inside room ``i``). With the
clearance ``c = offset + margin``, the door's half-width ``h``, the corridor half-width
``h_c = h - c``, the aim band ``h_a = h_c / 2`` and ``g = h_c - h_a``::

    e   = max(0, |s| - h_a)                        lateral distance outside the aim band
    X   = V (ds t + du n) / |(ds, du)|,  with
    ds  = -sign(s) e
    du  = (kappa + c) phi(e / g) + max(0, -c - u),   phi(x) = 1 - smoothstep(x) on [0, 1], 0 after

In room ``i`` this points at the target ``(clamp(s, h_a), -c + (kappa + c) phi(e/g))``: for a
point far to the side, a point of the corridor's mouth (the line ``u = -c``), which a straight
line reaches without leaving the convex room shrunk by ``c``; as the point comes into the band
the target slides through the door, and inside the band the field is exactly ``V n``. On the
mouth line outside the corridor (``e >= g``) the field is tangent to the line and points at the
corridor, so that line, like every other wall of the shrunk room, is not crossed: the room is
positively invariant except through the door. Inside the corridor ``du > 0`` keeps the point
moving out, with the lateral term centring it. Once ``u >= c`` the point is ``c`` deep in room
``j`` and the convergent field takes over::

    X = V (g_j - q) / max(|g_j - q|, rho),   rho = max(4 V / K, 2 epsilon)

a straight line to the centre ``g_j`` (inside the convex room shrunk by ``c``), slowing down
within ``rho``; ``rho >= 4V/K`` makes the linear regime of ``q'' = K (X - q')`` critically or
over-damped, so the point does not overshoot the centre. Post(sigma) is ``|q - g_j| < epsilon``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from gisynth.errors import GisynthError
from gisynth.spec.world import Door, World, door_frame


def _phi(x: float) -> float:
    """1 at 0, 0 from 1 on, C1 in between (one minus smoothstep)."""
    if x >= 1.0:
        return 0.0
    return 1.0 - x * x * (3.0 - 2.0 * x)


@dataclass(frozen=True)
class FlowThrough:
    """The flow-through field of room ``origin`` through ``door`` into room ``target``."""

    origin: str
    target: str
    door: str
    midpoint: tuple[float, float]
    tangent: tuple[float, float]
    normal: tuple[float, float]
    corridor: float      # h_c: half-width of the corridor the point stays in through the door
    aim: float           # h_a: half-width of the band in which the field is exactly V n
    clearance: float     # c
    lead: float          # kappa: how far beyond the door the target slides
    speed: float         # V

    def frame(self, qx: float, qy: float) -> tuple[float, float]:
        """Door-frame coordinates ``(s, u)`` of the point ``q``."""
        dx, dy = qx - self.midpoint[0], qy - self.midpoint[1]
        return (dx * self.tangent[0] + dy * self.tangent[1], dx * self.normal[0] + dy * self.normal[1])

    def __call__(self, qx: float, qy: float) -> tuple[float, float]:
        s, u = self.frame(qx, qy)
        e = max(0.0, abs(s) - self.aim)
        ds = -math.copysign(e, s)
        du = (self.lead + self.clearance) * _phi(e / (self.corridor - self.aim)) + max(0.0, -self.clearance - u)
        scale = self.speed / math.hypot(ds, du)   # du > 0 whenever ds == 0, so never 0/0
        return (scale * (ds * self.tangent[0] + du * self.normal[0]),
                scale * (ds * self.tangent[1] + du * self.normal[1]))

    def passed(self, qx: float, qy: float) -> bool:
        """Has the point gone ``c`` deep into the target room (time to switch to convergent)?"""
        return self.frame(qx, qy)[1] >= self.clearance


@dataclass(frozen=True)
class Convergent:
    """The convergent field of room ``room``: straight to its centre, slowing within ``radius``."""

    room: str
    centre: tuple[float, float]
    speed: float
    radius: float        # rho

    def __call__(self, qx: float, qy: float) -> tuple[float, float]:
        dx, dy = self.centre[0] - qx, self.centre[1] - qy
        scale = self.speed / max(math.hypot(dx, dy), self.radius)
        return scale * dx, scale * dy

    def distance(self, qx: float, qy: float) -> float:
        return math.hypot(self.centre[0] - qx, self.centre[1] - qy)


@dataclass(frozen=True)
class MoveController:
    """The control mode sigma = (i, j): flow-through, then convergent; Post is
    ``|q - centre_j| < epsilon``."""

    flow: FlowThrough
    converge: Convergent
    epsilon: float

    @property
    def origin(self) -> str:
        return self.flow.origin

    @property
    def target(self) -> str:
        return self.flow.target

    def post(self, qx: float, qy: float) -> bool:
        """Post(sigma): the point is within epsilon of the centre of the target room."""
        return self.converge.distance(qx, qy) < self.epsilon


def flow_through(world: World, door: Door, origin: str) -> FlowThrough:
    """The flow-through field of ``origin`` through ``door`` (into the room on its other side)."""
    robot = world.robot
    c = robot.clearance
    m, t, n = door_frame(door, world.room(origin))
    corridor = door.width / 2 - c     # > 0: compile_world checked the robot fits
    return FlowThrough(origin, door.other(origin), door.name, (float(m[0]), float(m[1])),
                       (float(t[0]), float(t[1])), (float(n[0]), float(n[1])),
                       corridor, corridor / 2, c, c, robot.speed)


def convergent(world: World, room: str) -> Convergent:
    """The convergent field centring the robot in ``room``."""
    robot = world.robot
    g = world.room(room).centre
    return Convergent(room, (float(g[0]), float(g[1])), robot.speed,
                      max(4 * robot.speed / robot.gain, 2 * robot.epsilon))


def move_controller(world: World, origin: str, target: str, door: str | None = None) -> MoveController:
    """The controller of the move ``(origin, target)`` through ``door`` (default: the first door
    between the rooms in spec order).

    Raises
    ------
    GisynthError
        If the rooms share no door, or ``door`` does not join them.
    """
    if door is None:
        between = world.doors_between(origin, target)
        if not between:
            raise GisynthError(f"rooms {origin} and {target} share no door")
        chosen = between[0]
    else:
        chosen = world.door(door)
        if set(chosen.rooms) != {origin, target} or origin == target:
            raise GisynthError(f"door {door} joins rooms {chosen.rooms[0]} and {chosen.rooms[1]}, "
                               f"not {origin} and {target}")
    return MoveController(flow_through(world, chosen, origin), convergent(world, target), world.robot.epsilon)
