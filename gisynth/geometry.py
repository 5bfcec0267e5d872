"""Plane geometry for the hybrid stage: polygons, segments, insets, crossings (numpy only).

Stage: a helper below every stage, like ``arrays``. Consumes vertex arrays; produces the
predicates and derived shapes that :mod:`gisynth.spec.world` validates with and that the
controllers and the execution checks use. A polygon is an ``(n, 2)`` float array; after :func:`counter_clockwise` its
vertices run counter-clockwise, so the interior lies to the left of every edge.
"""

from __future__ import annotations

import math
from typing import cast

import numpy as np

#: Relative tolerance of the geometric predicates (scaled by the size of the shapes compared).
TOLERANCE = 1e-9


def signed_area(polygon: np.ndarray) -> float:
    """Shoelace area: positive when the vertices run counter-clockwise.

    >>> signed_area(np.array([[0, 0], [2, 0], [0, 1]]))
    1.0
    """
    p = np.asarray(polygon, dtype=float)
    x, y = p[:, 0], p[:, 1]
    return float(0.5 * (np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y)))


def counter_clockwise(polygon: np.ndarray) -> np.ndarray:
    """The polygon with its vertices in counter-clockwise order (a new float array)."""
    p = np.array(polygon, dtype=float)
    return p[::-1].copy() if signed_area(p) < 0 else p


def centroid(polygon: np.ndarray) -> np.ndarray:
    """Area centroid of a simple polygon.

    >>> centroid(np.array([[0, 0], [2, 0], [2, 2], [0, 2]])).tolist()
    [1.0, 1.0]
    """
    p = np.asarray(polygon, dtype=float)
    q = np.roll(p, -1, axis=0)
    cross = p[:, 0] * q[:, 1] - q[:, 0] * p[:, 1]
    area = cross.sum() / 2.0
    cx = ((p[:, 0] + q[:, 0]) * cross).sum() / (6.0 * area)
    cy = ((p[:, 1] + q[:, 1]) * cross).sum() / (6.0 * area)
    return np.array([cx, cy])


def scale(polygon: np.ndarray) -> float:
    """A length scale of the shape (its bounding-box diagonal), for relative tolerances."""
    p = np.asarray(polygon, dtype=float).reshape(-1, 2)
    return float(max(np.hypot(*(p.max(axis=0) - p.min(axis=0))), 1.0))


def cross2(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """z-component of the cross product of 2-vectors (broadcasts over leading axes)."""
    z: np.ndarray = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return z


def _on_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray, tol: float) -> bool:
    """Is ``p`` on the closed segment ``ab`` (within distance ``tol``)?"""
    return point_segment_distance(p, a, b) <= tol


def point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    """Euclidean distance from point ``p`` to the closed segment ``ab``.

    >>> point_segment_distance(np.array([1.0, 1.0]), np.array([0.0, 0.0]), np.array([2.0, 0.0]))
    1.0
    """
    ab = b - a
    length2 = float(ab @ ab)
    s = 0.0 if length2 == 0.0 else min(1.0, max(0.0, float((p - a) @ ab) / length2))
    return float(np.hypot(*(p - (a + s * ab))))


def segments_touch(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, tol: float) -> bool:
    """Do the closed segments ``ab`` and ``cd`` intersect or come within ``tol`` of each other?"""
    d1 = float(cross2(b - a, c - a))
    d2 = float(cross2(b - a, d - a))
    d3 = float(cross2(d - c, a - c))
    d4 = float(cross2(d - c, b - c))
    if ((d1 > 0 > d2) or (d1 < 0 < d2)) and ((d3 > 0 > d4) or (d3 < 0 < d4)):
        return True
    return (_on_segment(c, a, b, tol) or _on_segment(d, a, b, tol)
            or _on_segment(a, c, d, tol) or _on_segment(b, c, d, tol))


def _strictly_convex(p: np.ndarray, tol: float) -> bool:
    """Every turn strictly the same way and the turns add up to one full turn (so the boundary
    winds once and cannot cross itself)."""
    edges = np.roll(p, -1, axis=0) - p
    following = np.roll(edges, -1, axis=0)
    turns = edges[:, 0] * following[:, 1] - edges[:, 1] * following[:, 0]
    lengths = np.hypot(edges[:, 0], edges[:, 1]) * np.hypot(following[:, 0], following[:, 1])
    if not ((turns > tol * lengths).all() or (turns < -tol * lengths).all()):
        return False
    angles = np.arctan2(turns, (edges * following).sum(axis=1))
    return bool(abs(abs(angles.sum()) - 2 * np.pi) < 1e-6)


def simplicity_defect(polygon: np.ndarray) -> str | None:
    """Why ``polygon`` is not a simple polygon with positive area, or ``None`` if it is.

    Checks repeated vertices, zero area and every pair of edges: adjacent edges may only share
    their common vertex, other edges may not touch at all.

    >>> simplicity_defect(np.array([[0, 0], [1, 1], [1, 0], [0, 1]]))
    'edges 1 and 3 cross'
    """
    p = np.asarray(polygon, dtype=float)
    n = len(p)
    tol = TOLERANCE * scale(p)
    for i in range(n):
        if np.hypot(*(p[i] - p[(i + 1) % n])) <= tol:
            return f"vertices {i + 1} and {(i + 1) % n + 1} coincide"
    if _strictly_convex(p, tol) and abs(signed_area(p)) > tol * scale(p):
        return None  # turning one way, once around: simple, without the pairwise test
    for i in range(n):
        a, b = p[i], p[(i + 1) % n]
        for j in range(i + 1, n):
            c, d = p[j], p[(j + 1) % n]
            if j == i + 1 or (i == 0 and j == n - 1):
                # Adjacent edges share one vertex; they must not fold back onto each other.
                shared, u, v = (b, a, d) if j == i + 1 else (a, b, c)
                if abs(float(cross2(u - shared, v - shared))) <= tol * scale(p) and \
                        float((u - shared) @ (v - shared)) > 0:
                    return f"edges {i + 1} and {j + 1} overlap"
                continue
            if segments_touch(a, b, c, d, tol):
                return f"edges {i + 1} and {j + 1} cross"
    if abs(signed_area(p)) <= tol * scale(p):
        return "it has zero area"
    return None


def reflex_vertex(polygon: np.ndarray) -> int | None:
    """Index of the first reflex vertex of a counter-clockwise simple polygon, or ``None`` if
    it is convex (collinear vertices are allowed).

    >>> reflex_vertex(np.array([[0, 0], [2, 0], [1, 0.5], [2, 2], [0, 2]]))
    2
    """
    p = np.asarray(polygon, dtype=float)
    tol = TOLERANCE * scale(p) ** 2
    prev, nxt = np.roll(p, 1, axis=0), np.roll(p, -1, axis=0)
    turns = cross2(p - prev, nxt - p)
    bad = np.nonzero(turns < -tol)[0]
    return int(bad[0]) if len(bad) else None


def edge_frames(polygon: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For a counter-clockwise convex polygon: a point on each edge line and its inward unit
    normal, so that ``(x - point) @ normal`` is the signed distance of ``x`` inside edge ``i``."""
    p = np.asarray(polygon, dtype=float)
    d = np.roll(p, -1, axis=0) - p
    normals = np.stack([-d[:, 1], d[:, 0]], axis=1) / np.hypot(d[:, 0], d[:, 1])[:, None]
    return p, normals


def edge_distances(polygon: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Signed distances ``(len(points), n_edges)`` of points to the edge lines of a
    counter-clockwise convex polygon, positive inside. The minimum over the edges is the
    clearance of an inside point from the polygon's boundary."""
    origins, normals = edge_frames(polygon)
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    distances: np.ndarray = np.einsum("pek,ek->pe", pts[:, None, :] - origins[None, :, :], normals)
    return distances


def contains(polygon: np.ndarray, points: np.ndarray, tol: float = 0.0) -> np.ndarray:
    """Boolean mask: which points lie in the closed convex polygon (grown by ``tol``)."""
    # an array: the distances are [points, edges] (numpy's stubs allow a scalar for any axis)
    return cast(np.ndarray, (edge_distances(polygon, points) >= -tol).all(axis=1))


def clearance(polygon: np.ndarray, point: np.ndarray) -> float:
    """Distance from a point inside a convex polygon to its boundary (negative outside)."""
    return float(edge_distances(polygon, point).min())


def convex_interiors_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Do two convex polygons share interior points? (Separating axis theorem: they do not iff
    some edge normal of either separates them, touching along an edge allowed.)

    >>> square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]])
    >>> convex_interiors_overlap(square, square + [1, 0]), convex_interiors_overlap(square, square + 0.5)
    (False, True)
    """
    tol = TOLERANCE * max(scale(a), scale(b))
    for poly in (a, b):
        _, normals = edge_frames(poly)
        for n in normals:
            pa, pb = a @ n, b @ n
            if pa.max() <= pb.min() + tol or pb.max() <= pa.min() + tol:
                return False
    return True


def inset(polygon: np.ndarray, distance: float) -> np.ndarray:
    """The convex polygon shrunk by ``distance`` (the points at least that far from every edge
    line), by clipping with each inward-shifted edge half-plane (Sutherland-Hodgman). Returns an
    ``(m, 2)`` array, empty when nothing is left.

    >>> inset(np.array([[0, 0], [4, 0], [4, 2], [0, 2]]), 0.5).tolist()
    [[0.5, 0.5], [3.5, 0.5], [3.5, 1.5], [0.5, 1.5]]
    """
    origins, normals = edge_frames(polygon)
    shape = [np.asarray(v, dtype=float) for v in polygon]
    for origin, normal in zip(origins, normals):
        if not shape:
            break
        offset = float(origin @ normal) + distance
        clipped: list[np.ndarray] = []
        for k, cur in enumerate(shape):
            prev = shape[k - 1]
            dc, dp = float(cur @ normal) - offset, float(prev @ normal) - offset
            if dc >= 0:
                if dp < 0:
                    clipped.append(prev + (cur - prev) * (dp / (dp - dc)))
                clipped.append(cur)
            elif dp >= 0:
                clipped.append(prev + (cur - prev) * (dp / (dp - dc)))
        shape = clipped
    # Rotate so the result starts at the image of the first vertex region (stable output).
    out = np.array(shape, dtype=float).reshape(-1, 2)
    if len(out) >= 3 and abs(signed_area(out)) > TOLERANCE * scale(polygon) ** 2:
        first = int(np.argmin(np.hypot(*(out - np.asarray(polygon, dtype=float)[0]).T)))
        return np.roll(out, -first, axis=0)
    return np.zeros((0, 2))


def sample_convex(polygon: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """A point drawn uniformly from a convex polygon (fan triangulation, area-weighted, then
    uniform barycentric coordinates); consumes exactly three draws of ``rng``."""
    p = np.asarray(polygon, dtype=float)
    a, b, c = p[0], p[1:-1], p[2:]
    areas = np.abs(cross2(b - a, c - a)) / 2.0
    u, r1, r2 = rng.random(3)
    k = min(int(np.searchsorted(np.cumsum(areas) / areas.sum(), u, side="right")), len(areas) - 1)
    s = math.sqrt(r1)
    point: np.ndarray = (1 - s) * a + s * (1 - r2) * b[k] + s * r2 * c[k]
    return point


def crossings(path: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where a polyline ``path`` ``(N, 2)`` crosses the closed segment ``ab``.

    A step ``k -> k+1`` crosses when its ends lie on different sides of the line ``ab`` (a point
    on the line counts as the left side, so a path that touches the line at a sample is counted
    once, not twice) and the line is met within the segment. Returns the step indices and the
    direction of each crossing: ``+1`` from right to left of ``a -> b``, ``-1`` the other way.

    >>> crossings(np.array([[0.5, -1.0], [0.5, 1.0], [2.0, 1.0], [2.0, -1.0]]), np.array([0.0, 0.0]), np.array([1.0, 0.0]))
    (array([0]), array([1]))
    """
    pts = np.asarray(path, dtype=float)
    if len(pts) < 2:
        return np.zeros(0, dtype=int), np.zeros(0, dtype=int)
    ab = b - a
    side = cross2(ab, pts - a)
    left = side >= 0
    steps = np.nonzero(left[:-1] != left[1:])[0]
    if len(steps) == 0:
        return steps, steps
    d0, d1 = side[steps], side[steps + 1]
    frac = d0 / (d0 - d1)
    hit = pts[steps] + frac[:, None] * (pts[steps + 1] - pts[steps])
    along = ((hit - a) @ ab) / float(ab @ ab)
    inside = (along >= 0.0) & (along <= 1.0)
    steps = steps[inside]
    return steps, np.where(left[steps + 1], 1, -1)
