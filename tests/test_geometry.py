"""Plane geometry: predicates against hand-made shapes and brute-force references."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from gisynth import geometry as geo

SQUARE = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])


def test_orientation_and_centroid():
    assert geo.signed_area(SQUARE) == 1.0
    assert geo.signed_area(SQUARE[::-1]) == -1.0
    assert geo.signed_area(geo.counter_clockwise(SQUARE[::-1])) == 1.0
    triangle = np.array([[0.0, 0.0], [3.0, 0.0], [0.0, 3.0]])
    assert np.allclose(geo.centroid(triangle), [1.0, 1.0])
    assert np.allclose(geo.centroid(triangle[::-1]), [1.0, 1.0])


@pytest.mark.parametrize(("polygon", "defect"), [
    ([[0, 0], [1, 1], [1, 0], [0, 1]], "edges 1 and 3 cross"),
    ([[0, 0], [1, 0], [1, 0], [0, 1]], "vertices 2 and 3 coincide"),
    ([[0, 0], [2, 0], [1, 0], [0, 1]], "edges 1 and 2 overlap"),
    ([[0, 0], [2, 0], [2, 2], [1, 0], [0, 2]], "edges 1 and 3 cross"),   # vertex 4 touches edge 1
])
def test_simplicity_defects(polygon, defect):
    assert geo.simplicity_defect(np.array(polygon, dtype=float)) == defect


def test_simple_polygons_pass():
    assert geo.simplicity_defect(SQUARE) is None
    assert geo.simplicity_defect(np.array([[0, 0], [2, 0], [1, 0.5], [2, 2], [0, 2]], dtype=float)) is None


def test_reflex_vertex():
    assert geo.reflex_vertex(SQUARE) is None
    assert geo.reflex_vertex(np.array([[0, 0], [1, 0], [2, 0], [2, 1]], dtype=float)) is None   # collinear is fine
    assert geo.reflex_vertex(np.array([[0, 0], [2, 0], [1, 0.5], [2, 2], [0, 2]], dtype=float)) == 2


def test_overlap_of_convex_polygons():
    assert not geo.convex_interiors_overlap(SQUARE, SQUARE + [1.0, 0.0])   # shared edge
    assert not geo.convex_interiors_overlap(SQUARE, SQUARE + [1.0, 1.0])   # shared corner
    assert not geo.convex_interiors_overlap(SQUARE, SQUARE + [3.0, 0.0])
    assert geo.convex_interiors_overlap(SQUARE, SQUARE + [0.9, 0.0])
    assert geo.convex_interiors_overlap(SQUARE, 0.1 + 0.5 * SQUARE)      # one inside the other


def test_inset_and_clearance():
    shrunk = geo.inset(SQUARE, 0.25)
    assert np.allclose(shrunk, [[0.25, 0.25], [0.75, 0.25], [0.75, 0.75], [0.25, 0.75]])
    assert geo.inset(SQUARE, 0.5).shape == (0, 2)          # nothing is 0.5 from every side
    assert geo.clearance(SQUARE, np.array([0.5, 0.2])) == pytest.approx(0.2)
    assert geo.clearance(SQUARE, np.array([1.5, 0.5])) == pytest.approx(-0.5)


def test_sample_convex_is_inside_and_uniform():
    triangle = np.array([[0.0, 0.0], [4.0, 0.0], [0.0, 2.0]])
    rng = np.random.default_rng(7)
    points = np.array([geo.sample_convex(triangle, rng) for _ in range(4000)])
    assert geo.contains(triangle, points).all()
    assert np.allclose(points.mean(axis=0), geo.centroid(triangle), atol=0.05)
    # Uniform: the sub-triangle of the corner (0, 0) cut at half the legs holds a quarter.
    corner = (points[:, 0] / 2 + points[:, 1]) < 1.0
    assert corner.mean() == pytest.approx(0.25, abs=0.03)


def test_crossings_counts_touching_once_and_gives_direction():
    a, b = np.array([0.0, 0.0]), np.array([1.0, 0.0])
    path = np.array([[0.5, -1.0], [0.5, 0.0], [0.5, 1.0], [0.2, 1.0], [0.2, -1.0], [3.0, -1.0], [3.0, 1.0]])
    steps, directions = geo.crossings(path, a, b)
    assert steps.tolist() == [0, 3]             # up through the sample on the line, then down; x=3 misses
    assert directions.tolist() == [1, -1]


def _orient(u, v, w) -> float:
    return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])


def _segments_cross(p, q, a, b) -> bool:
    """Reference: proper intersection of two segments in general position."""
    return (np.sign(_orient(p, q, a)) != np.sign(_orient(p, q, b))
            and np.sign(_orient(a, b, p)) != np.sign(_orient(a, b, q)))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(-3, 3), st.floats(-3, 3)), min_size=2, max_size=12),
       st.tuples(st.floats(-2, 2), st.floats(-2, 2), st.floats(-2, 2), st.floats(-2, 2)))
def test_crossings_match_brute_force(points, segment):
    path = np.array(points)
    a, b = np.array(segment[:2]), np.array(segment[2:])
    # General position only: touching cases follow the documented half-open convention instead.
    assume(np.hypot(*(b - a)) > 1e-3)
    assume(all(abs(_orient(a, b, p)) > 1e-6 for p in path))
    assume(all(abs(_orient(path[k], path[k + 1], e)) > 1e-6 for k in range(len(path) - 1) for e in (a, b)))
    expected = [k for k in range(len(path) - 1) if _segments_cross(path[k], path[k + 1], a, b)]
    assert geo.crossings(path, a, b)[0].tolist() == expected
