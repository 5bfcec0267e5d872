"""The unicycle (differential-drive robot) under input-output feedback linearization.

Stage: hybrid. Consumes a vector field ``X(q)`` on the plane (from :mod:`gisynth.hybrid.fields`)
and produces the continuous dynamics ``f_sigma`` of the hybrid agent (Sec. VI-A) and one RK4
step of it; :mod:`gisynth.hybrid.execution` integrates them.

Kinematics, state ``(x, y, theta)`` of the wheel axle::

    x' = v cos(theta),   y' = v sin(theta),   theta' = omega

The point ``q = (x + l cos theta, y + l sin theta)`` a distance ``l`` ahead of the axle has
``q' = M(theta) (v, omega)`` with ``M = [[cos, -l sin], [sin, l cos]]`` and ``det M = l != 0``,
so choosing ``(v, omega) = M^-1 w`` gives the fully actuated system ``q' = w`` (input-output
feedback linearization). The wheel-speed loops are modelled as a first-order velocity loop on
the linearized point, the paper's ``f_sigma = K (X_sigma - q')``::

    w' = K (X_sigma(q) - w)

The full state integrated is ``(x, y, theta, w_x, w_y)``; the unicycle equations themselves
are integrated, ``q`` is always computed from the pose.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

#: A vector field on the plane: ``(q_x, q_y) -> (X_x, X_y)``.
Field = Callable[[float, float], tuple[float, float]]
#: ``(x, y, theta, w_x, w_y)``.
State = tuple[float, float, float, float, float]


@dataclass(frozen=True)
class Pose:
    """Position of the wheel axle's midpoint and heading (radians)."""

    x: float
    y: float
    theta: float


def control_point(x: float, y: float, theta: float, offset: float) -> tuple[float, float]:
    """The feedback-linearized point ``q``, ``offset`` ahead of the axle.

    >>> control_point(1.0, 2.0, 0.0, 0.5)
    (1.5, 2.0)
    """
    return x + offset * math.cos(theta), y + offset * math.sin(theta)


def wheel_commands(wx: float, wy: float, theta: float, offset: float) -> tuple[float, float]:
    """``(v, omega) = M(theta)^-1 w``: forward speed and turn rate that move ``q`` at ``w``.

    >>> wheel_commands(0.0, 1.0, 0.0, 0.5)   # sideways at the point: turn on the spot
    (0.0, 2.0)
    """
    c, s = math.cos(theta), math.sin(theta)
    return c * wx + s * wy, (-s * wx + c * wy) / offset


def derivative(state: State, field: Field, gain: float, offset: float) -> State:
    """``f_sigma``: the time derivative of ``(x, y, theta, w_x, w_y)`` under field ``X_sigma``."""
    x, y, theta, wx, wy = state
    c, s = math.cos(theta), math.sin(theta)
    v = c * wx + s * wy
    omega = (-s * wx + c * wy) / offset
    fx, fy = field(x + offset * c, y + offset * s)
    return v * c, v * s, omega, gain * (fx - wx), gain * (fy - wy)


def rk4_step(state: State, dt: float, field: Field, gain: float, offset: float) -> State:
    """One classical Runge-Kutta step of length ``dt`` (the field is held fixed over the step:
    mode switches of the hybrid agent happen between steps)."""
    k1 = derivative(state, field, gain, offset)
    k2 = derivative(_axpy(state, k1, dt / 2), field, gain, offset)
    k3 = derivative(_axpy(state, k2, dt / 2), field, gain, offset)
    k4 = derivative(_axpy(state, k3, dt), field, gain, offset)
    x, y, theta, wx, wy = (s + dt / 6 * (a + 2 * b + 2 * c + d) for s, a, b, c, d in zip(state, k1, k2, k3, k4))
    return x, y, theta, wx, wy


def _axpy(state: State, slope: State, h: float) -> State:
    x, y, theta, wx, wy = (s + h * k for s, k in zip(state, slope))
    return x, y, theta, wx, wy
