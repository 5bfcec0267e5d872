"""The unicycle: feedback linearization gives q' = w, the velocity loop, the RK4 step."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.hybrid.unicycle import control_point, derivative, rk4_step, wheel_commands

finite = st.floats(-5, 5, allow_nan=False)


@settings(max_examples=100, deadline=None)
@given(finite, finite, st.floats(-10, 10), finite, finite, st.floats(0.01, 1.0))
def test_feedback_linearization_moves_the_point_at_w(x, y, theta, wx, wy, offset):
    # d/dt (x + l cos th, y + l sin th) = (x' - l sin th th', y' + l cos th th') must equal w.
    dx, dy, dtheta, _, _ = derivative((x, y, theta, wx, wy), lambda qx, qy: (0.0, 0.0), 1.0, offset)
    assert dx - offset * math.sin(theta) * dtheta == pytest.approx(wx, abs=1e-9)
    assert dy + offset * math.cos(theta) * dtheta == pytest.approx(wy, abs=1e-9)
    v, omega = wheel_commands(wx, wy, theta, offset)
    assert dx == pytest.approx(v * math.cos(theta), abs=1e-12)
    assert dtheta == pytest.approx(omega, abs=1e-12)


def test_velocity_loop_converges_with_rate_k():
    gain, dt, steps = 4.0, 0.01, 100
    state = (0.0, 0.0, 0.3, 0.0, 0.0)
    for _ in range(steps):
        state = rk4_step(state, dt, lambda qx, qy: (0.2, 0.0), gain, 0.05)
    # w' = K (X - w) from w = 0: w(t) = X (1 - exp(-K t)).
    assert state[3] == pytest.approx(0.2 * (1 - math.exp(-gain * steps * dt)), rel=1e-7)
    assert state[4] == pytest.approx(0.0, abs=1e-12)


def test_robot_turns_to_face_a_constant_field():
    state = (0.0, 0.0, 2.5, 0.0, 0.0)           # facing backwards-left
    for _ in range(3000):
        state = rk4_step(state, 0.02, lambda qx, qy: (0.1, 0.0), 10.0, 0.04)
    assert math.atan2(math.sin(state[2]), math.cos(state[2])) == pytest.approx(0.0, abs=1e-3)
    # The linearized point went straight along the field while the axle swung round behind it:
    # q(t) = q(0) + X (t - (1 - exp(-K t)) / K).
    qx0, qy0 = control_point(0.0, 0.0, 2.5, 0.04)
    qx, qy = control_point(state[0], state[1], state[2], 0.04)
    assert qy == pytest.approx(qy0, abs=1e-6)      # up to the RK4 error of the pose
    assert qx == pytest.approx(qx0 + 0.1 * (60.0 - 0.1), abs=1e-6)


def test_rk4_is_fourth_order():
    def field(qx: float, qy: float) -> tuple[float, float]:
        return -qy, qx                           # rotation: curved paths, varying heading

    def run(dt: float) -> tuple[float, ...]:
        state = (1.0, 0.0, 0.5, 0.0, 0.0)
        for _ in range(round(2.0 / dt)):
            state = rk4_step(state, dt, field, 3.0, 0.2)
        return state

    reference = run(0.0025)
    coarse, fine = run(0.04), run(0.02)
    error = [math.dist(s[:3], reference[:3]) for s in (coarse, fine)]
    assert 10 < error[0] / error[1] < 22          # 2^4 = 16
