"""Flow-through and convergent fields: exit only through the door, converge to the centre."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from gisynth import geometry as geo
from gisynth.errors import GisynthError
from gisynth.hybrid.fields import move_controller
from gisynth.spec.world_file import default_door_world

WORLD = default_door_world()
MOVES = list(itertools.permutations(WORLD.room_names, 2))
C = WORLD.robot.clearance
V = WORLD.robot.speed


def _boundary_points(polygon: np.ndarray, per_edge: int = 60) -> tuple[np.ndarray, np.ndarray]:
    """Points along each edge of a convex CCW polygon and the inward normal there."""
    points, normals = [], []
    origins, inward = geo.edge_frames(polygon)
    for k, n in enumerate(inward):
        a, b = polygon[k], polygon[(k + 1) % len(polygon)]
        for s in np.linspace(0.0, 1.0, per_edge):
            points.append(a + s * (b - a))
            normals.append(n)
    return np.array(points), np.array(normals)


@pytest.mark.parametrize(("origin", "target"), MOVES)
def test_flow_through_leaves_the_shrunk_room_only_through_the_corridor(origin, target):
    controller = move_controller(WORLD, origin, target)
    flow = controller.flow
    shrunk = geo.inset(WORLD.room(origin).polygon, C)
    points, inward = _boundary_points(shrunk)
    for p, n in zip(points, inward):
        X = np.array(flow(*p))
        assert np.hypot(*X) == pytest.approx(V)
        s, _ = flow.frame(*p)
        if abs(s) >= flow.corridor:            # outside the door's corridor: never outward
            assert X @ n >= -1e-9, (p, X, n)


@pytest.mark.parametrize(("origin", "target"), MOVES)
def test_flow_through_is_normal_to_the_door_in_the_aim_band(origin, target):
    flow = move_controller(WORLD, origin, target).flow
    m, t, n = (np.array(v) for v in (flow.midpoint, flow.tangent, flow.normal))
    for s in np.linspace(-flow.aim, flow.aim, 7):
        for u in (-3 * C, -C, 0.0, C):
            assert np.allclose(flow(*(m + s * t + u * n)), V * n)
    # The normal points out of the origin room, into the target room.
    assert geo.contains(WORLD.room(origin).polygon, m - 0.01 * n)[0]
    assert geo.contains(WORLD.room(target).polygon, m + 0.01 * n)[0]


@pytest.mark.parametrize(("origin", "target"), MOVES)
def test_integral_curves_exit_through_the_door(origin, target):
    """Streamlines of X (Euler, no robot dynamics) from a grid of the shrunk room reach the
    switching line u = c having crossed the door line only inside the corridor."""
    flow = move_controller(WORLD, origin, target).flow
    shrunk = geo.inset(WORLD.room(origin).polygon, C)
    lo, hi = shrunk.min(axis=0), shrunk.max(axis=0)
    grid = np.array([(x, y) for x in np.linspace(lo[0], hi[0], 9) for y in np.linspace(lo[1], hi[1], 9)])
    starts = grid[geo.contains(shrunk, grid)]
    assert len(starts) >= 10
    h = 0.005
    for q in starts:
        q = q.copy()
        for _ in range(4000):
            s, u = flow.frame(*q)
            in_corridor = abs(s) <= flow.corridor + 1e-6 and u >= -C - 1e-6
            assert in_corridor or geo.clearance(shrunk, q) >= -1e-6, q
            if flow.passed(*q):
                break
            q += h * np.array(flow(*q)) / V
        else:
            pytest.fail(f"the streamline from {q} did not pass the door")


def test_convergent_field_points_at_the_centre_and_slows_down():
    converge = move_controller(WORLD, "1", "4").converge
    g = np.array(converge.centre)
    assert np.allclose(g, WORLD.room("4").centre)
    far = g + np.array([0.3, 0.1])
    X = np.array(converge(*far))
    assert np.hypot(*X) == pytest.approx(V)
    assert np.allclose(X / np.hypot(*X), (g - far) / np.hypot(*(g - far)))
    near = g + np.array([0.01, 0.0])
    assert np.hypot(*converge(*near)) == pytest.approx(V * 0.01 / converge.radius)
    # rho >= 4 V / K: the linearized closed loop q'' = K (V/rho (g - q) - q') is not underdamped.
    K = WORLD.robot.gain
    assert K * K >= 4 * K * V / converge.radius - 1e-12
    assert converge(*g) == (0.0, 0.0)


def test_post_is_the_epsilon_ball_around_the_centre():
    controller = move_controller(WORLD, "2", "3")
    g = np.array(controller.converge.centre)
    eps = WORLD.robot.epsilon
    assert controller.post(*(g + [0.99 * eps, 0.0]))
    assert not controller.post(*(g + [0.0, 1.01 * eps]))


def test_controller_refuses_moves_without_a_door():
    with pytest.raises(GisynthError, match=r"^rooms 1 and 1 share no door$"):
        move_controller(WORLD, "1", "1")
    with pytest.raises(GisynthError, match=r"^door a joins rooms 1 and 2, not 1 and 3$"):
        move_controller(WORLD, "1", "3", "a")
    assert move_controller(WORLD, "2", "1", "a").flow.door == "a"
    assert math.isclose(move_controller(WORLD, "2", "1").flow.corridor, WORLD.door("a").width / 2 - C)
