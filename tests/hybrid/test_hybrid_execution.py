"""Executing plays on the unicycle: every move realized, the Opposite play end to end, and the
checks catching what goes wrong (with controllers deliberately miswired)."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from gisynth import geometry as geo
from gisynth.errors import SpecError
from gisynth.hybrid import execution
from gisynth.hybrid.execution import random_start_pose, simulate_play
from gisynth.hybrid.fields import Convergent, MoveController, move_controller
from gisynth.hybrid.play import PlayError
from gisynth.hybrid.unicycle import Pose
from gisynth.spec.world import compile_world
from gisynth.spec.world_file import default_door_world, world_spec_from_data

WORLD = default_door_world()
OFFSET = WORLD.robot.offset
OPPOSITE = dict(start_room="1", moves=["4", "2", "1", "3"],
                closed_doors_per_move=[set("ad"), set("ae"), set("ce"), set("ef")])


def _inside_union(points: np.ndarray) -> bool:
    return bool(WORLD.membership(points).any(axis=1).all())


def _room_sequence(rooms: np.ndarray) -> list[str]:
    return [room for room, _ in itertools.groupby(rooms.tolist())]


@pytest.mark.parametrize(("origin", "target"), list(itertools.permutations(WORLD.room_names, 2)))
def test_every_move_is_realized_from_random_poses(origin, target):
    centre = WORLD.room(target).centre
    for seed in range(5):
        ex = simulate_play(WORLD, origin, [target], [set()], seed=seed)
        assert ex.realized, ex.violations
        (tr,) = ex.transitions
        assert tr.door == WORLD.doors_between(origin, target)[0].name and tr.reached and not tr.violations
        traj = ex.trajectory
        q = traj.control_points(OFFSET)
        assert np.hypot(*(q[-1] - centre)) < WORLD.robot.epsilon           # Post(sigma)
        assert _room_sequence(traj.room) == [origin, target]
        assert _inside_union(np.stack([traj.x, traj.y], axis=1)) and _inside_union(q)
        assert 0 < tr.duration < 60 and tr.path_length > 0


def test_the_opposite_play_is_realized_end_to_end():
    ex = simulate_play(WORLD, seed=3, **OPPOSITE)
    assert ex.realized
    assert [tr.door for tr in ex.transitions] == ["e", "f", "a", "b"]
    assert [tr.closed for tr in ex.transitions] == [("a", "d"), ("a", "e"), ("c", "e"), ("e", "f")]
    traj = ex.trajectory
    assert _room_sequence(traj.room) == ["1", "4", "2", "1", "3"]
    axle = np.stack([traj.x, traj.y], axis=1)
    assert _inside_union(axle) and _inside_union(traj.control_points(OFFSET))
    # Times chain up and are multiples of dt; the path lengths add up to the trajectory's.
    starts = [tr.t_start for tr in ex.transitions]
    ends = [tr.t_end for tr in ex.transitions]
    assert starts[0] == 0.0 and starts[1:] == ends[:-1] and ends[-1] == traj.t[-1]
    assert np.allclose(np.diff(traj.t), ex.dt)
    assert sum(tr.path_length for tr in ex.transitions) == pytest.approx(np.hypot(*np.diff(axle, axis=0).T).sum())
    assert traj.move.tolist() == sorted(traj.move.tolist()) and set(traj.move.tolist()) == {0, 1, 2, 3}


def test_same_seed_same_trajectory_other_seed_other_start():
    a = simulate_play(WORLD, seed=11, **OPPOSITE)
    b = simulate_play(WORLD, seed=11, **OPPOSITE)
    c = simulate_play(WORLD, seed=12, **OPPOSITE)
    for column in ("t", "x", "y", "theta"):
        assert np.array_equal(getattr(a.trajectory, column), getattr(b.trajectory, column))
    assert a.start_pose == b.start_pose != c.start_pose


def test_halving_dt_changes_little():
    coarse = simulate_play(WORLD, seed=5, **OPPOSITE)
    fine = simulate_play(WORLD, seed=5, dt=0.01, **OPPOSITE)
    assert fine.realized
    for a, b in zip(coarse.transitions, fine.transitions):
        assert a.duration == pytest.approx(b.duration, abs=0.05)
        assert a.path_length == pytest.approx(b.path_length, rel=1e-3)


def test_random_start_poses_are_inside_the_room():
    rng = np.random.default_rng(0)
    for room in WORLD.rooms:
        for _ in range(50):
            pose = random_start_pose(WORLD, room.name, rng)
            q = np.array([pose.x + OFFSET * math.cos(pose.theta), pose.y + OFFSET * math.sin(pose.theta)])
            assert geo.clearance(room.polygon, q) >= WORLD.robot.clearance - 1e-12
            assert geo.clearance(room.polygon, np.array([pose.x, pose.y])) >= WORLD.robot.margin - 1e-12


def test_a_move_through_a_closed_door_is_refused_before_simulating(monkeypatch):
    def never(*args, **kwargs):
        raise AssertionError("simulated a play that should have been refused")

    monkeypatch.setattr(execution, "_run", never)
    with pytest.raises(PlayError, match=r"^moves\[3\]: move 1 -> 3 goes through closed door b \(closed: b, f\)$"):
        simulate_play(WORLD, "1", ["4", "2", "1", "3"], [set("ad"), set("ae"), set("ce"), set("bf")])
    with pytest.raises(PlayError, match=r"^moves\[0\]: move 1 -> 1 does not leave room 1$"):
        simulate_play(WORLD, "1", ["1"], [set()])


def _miswired(monkeypatch, door: str | None = None, centre: tuple[float, float] | None = None) -> None:
    """Make execution build a controller through another ``door``, or converging to ``centre``."""
    def wrong(world, origin, target, chosen=None):
        controller = move_controller(world, origin, target, chosen)
        if door is not None:
            controller = move_controller(world, origin, world.door(door).other(origin), door)
        if centre is not None:
            controller = MoveController(controller.flow, Convergent(target, centre, world.robot.speed, 0.06),
                                        controller.epsilon)
        return controller

    monkeypatch.setattr(execution, "move_controller", wrong)


def test_going_through_the_wrong_door_is_caught(monkeypatch):
    _miswired(monkeypatch, door="e")       # asked for 1 -> 2 through a, drives 1 -> 4 through e
    ex = simulate_play(WORLD, "1", ["2", "3"], [set(), set()], seed=0)
    assert not ex.realized and len(ex.transitions) == 1   # the second move is not run
    assert not ex.transitions[0].reached                 # the robot is in room 4, not at Post(1 -> 2)
    kinds = {v.kind for v in ex.violations}
    assert kinds == {"wrong-door", "wrong-room"}
    messages = [v.message for v in ex.violations]
    assert any(m.startswith("the axle went through door e instead of door a at t=") for m in messages)
    assert "the control point ended outside room 2" in messages


def test_passing_a_closed_door_is_caught(monkeypatch):
    _miswired(monkeypatch, door="e")
    ex = simulate_play(WORLD, "1", ["2"], [set("e")], seed=0)
    assert any(v.kind == "closed-door" and v.message.startswith("the control point passed closed door e at t=")
               for v in ex.violations)


def test_walls_and_leaving_the_apartment_are_caught(monkeypatch):
    _miswired(monkeypatch, centre=(1.5, -0.5))     # converge to a point below the apartment
    ex = simulate_play(WORLD, "4", ["1"], [set()], seed=0, time_limit=40.0)
    kinds = {v.kind for v in ex.violations}
    assert {"wall", "outside", "wrong-room"} <= kinds
    assert any(v.message.startswith("the axle crossed a wall of room 1 at t=") for v in ex.violations)
    assert any(v.message.startswith("the control point left the apartment at t=") for v in ex.violations)


def test_timeout_and_pre_are_reported():
    ex = simulate_play(WORLD, "1", ["4", "2"], [set(), set()], seed=0, time_limit=1.0)
    (tr,) = ex.transitions
    assert not tr.reached and tr.duration == pytest.approx(1.0)
    assert [v.message for v in tr.violations] == [
        "Post(1 -> 4) not reached: the robot was not within 0.03 of the centre of room 4 after 1 s"]
    outside = Pose(1.5, 0.87, 0.0)                  # in room 4, but the play starts in room 1
    ex = simulate_play(WORLD, "1", ["2"], [set()], start_pose=outside)
    assert "the axle was not in room 1 when the move began" in [v.message for v in ex.violations]


def _hull(points: np.ndarray) -> np.ndarray:
    """Convex hull, counter-clockwise (monotone chain)."""
    pts = sorted(map(tuple, points))

    def half(seq):
        out: list = []
        for p in seq:
            while len(out) >= 2 and geo.cross2(np.subtract(out[-1], out[-2]), np.subtract(p, out[-2])) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    return np.array(half(pts) + half(pts[::-1]))


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(st.lists(st.tuples(st.floats(-1.5, 1.5), st.floats(-1.5, 1.5)), min_size=5, max_size=9),
       st.floats(0.1, 0.9), st.floats(0.1, 0.9), st.floats(0.0, 1.0), st.floats(0.25, 0.6), st.integers(0, 3))
def test_moves_are_realized_in_random_convex_worlds(points, s1, s2, door_at, door_width, seed):
    """A random convex polygon cut by a chord into two convex rooms with a door on the chord:
    whenever compile_world accepts it (the robot fits), both moves are realized."""
    hull = _hull(np.array(points))
    assume(len(hull) >= 4 and geo.signed_area(hull) > 1.0)
    n = len(hull)
    i, j = 0, n // 2
    p = hull[i] + s1 * (hull[i + 1] - hull[i])
    q = hull[j] + s2 * (hull[(j + 1) % n] - hull[j])
    room_a = np.array([p, *hull[i + 1:j + 1], q])
    room_b = np.array([q, *hull[j + 1:], *hull[:i + 1], p])
    chord = np.hypot(*(q - p))
    assume(door_width < chord)
    start = door_at * (chord - door_width) / chord
    ends = [p + start * (q - p), p + (start + door_width / chord) * (q - p)]
    data = {"rooms": {"A": room_a.tolist(), "B": room_b.tolist()},
            "doors": {"d": {"between": ["A", "B"], "segment": [e.tolist() for e in ends]}}}
    try:
        world = compile_world(world_spec_from_data(data))
    except SpecError:
        assume(False)
    for origin, target in (("A", "B"), ("B", "A")):
        ex = simulate_play(world, origin, [target], [set()], seed=seed)
        assert ex.realized, (data, ex.violations)
