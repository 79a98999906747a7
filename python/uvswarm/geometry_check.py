"""Fast geometric checks for scenario validation (no O(n²) Python loops).

* :func:`first_edge_crossing` — the first pair of non-adjacent polygon edges that cross
  properly, found through a uniform grid over the edges' bounding boxes (numpy, ~O(n) for
  ordinary polygons; a 20,000-vertex polygon used to take > 60 s with the pairwise loop).
* :func:`first_disc_overlap` — the first pair of discs (drone bodies) that overlap, found with
  the C++ :class:`uvswarm._core.SpatialGrid` (a 6,000-drone scenario took 25 s pairwise).

Both return the lexicographically first offending pair, i.e. exactly what the pairwise loops
they replace reported, so messages do not change.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

__all__ = ["first_disc_overlap", "first_edge_crossing", "proper_crossing"]

#: Budget of (edge, cell) registrations per edge before the grid is coarsened.
_CELLS_PER_EDGE = 8


def proper_crossing(a: np.ndarray, b: np.ndarray, p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Segments a-b and p-q cross at a single interior point (strict orientation test, the
    rule of :func:`uvswarm.scenario_check` for simple polygons). Arrays of shape (k, 2)."""

    def orient(u, v, w):
        return (v[:, 0] - u[:, 0]) * (w[:, 1] - u[:, 1]) - (v[:, 1] - u[:, 1]) * (w[:, 0] - u[:, 0])

    d1, d2 = orient(p, q, a), orient(p, q, b)
    d3, d4 = orient(a, b, p), orient(a, b, q)
    return (d1 * d2 < 0) & (d3 * d4 < 0)


def _cells(lo: np.ndarray, hi: np.ndarray, origin: np.ndarray, h: float):
    c0 = np.floor((lo - origin) / h).astype(np.int64)
    c1 = np.floor((hi - origin) / h).astype(np.int64)
    return c0, c1, (c1[:, 0] - c0[:, 0] + 1) * (c1[:, 1] - c0[:, 1] + 1)


def _candidate_pairs(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Pairs (i < j) of boxes sharing a grid cell (a superset of the overlapping boxes)."""
    n = len(lo)
    origin = lo.min(axis=0)
    span = float(np.max(hi.max(axis=0) - origin))
    if not span > 0.0:
        return np.zeros((0, 2), dtype=np.int64)  # all boxes are one point: nothing can cross
    # Cell = the typical edge extent (2-4 edges per cell along an ordinary boundary), at least
    # span / 4n so that cell indices stay small; coarsened while long edges' boxes would
    # register too many cells.
    ext = (hi - lo).max(axis=1)
    h = max(float(np.median(ext)), span / (4.0 * n))
    while True:
        c0, c1, count = _cells(lo, hi, origin, h)
        if count.sum() <= _CELLS_PER_EDGE * n or h >= span:
            break
        h *= 2.0
    # One row per (edge, cell) registration.
    edge = np.repeat(np.arange(n), count)
    first = np.repeat(np.cumsum(count) - count, count)
    k = np.arange(len(edge)) - first
    w = (c1[:, 1] - c0[:, 1] + 1)[edge]
    cx = c0[edge, 0] + k // w
    cy = c0[edge, 1] + k % w
    order = np.lexsort((edge, cy, cx))
    cx, cy, edge = cx[order], cy[order], edge[order]
    pairs = []
    for d in range(1, len(edge)):
        same = (cx[d:] == cx[:-d]) & (cy[d:] == cy[:-d])
        if not same.any():
            break  # runs are contiguous: no run is longer than d
        pairs.append(np.stack([edge[:-d][same], edge[d:][same]], axis=1))
    if not pairs:
        return np.zeros((0, 2), dtype=np.int64)
    pr = np.concatenate(pairs)
    pr = np.sort(pr, axis=1)
    return np.unique(pr, axis=0)


def first_edge_crossing(vertices: Sequence[tuple[float, float]]) -> tuple[int, int] | None:
    """The first (a, b), a < b, of non-adjacent edges (edge k joins vertex k and k+1 mod n)
    that cross properly, or None for a simple polygon."""
    v = np.asarray(vertices, dtype=float).reshape(-1, 2)
    n = len(v)
    if n < 4:
        return None
    a, b = v, np.roll(v, -1, axis=0)
    pr = _candidate_pairs(np.minimum(a, b), np.maximum(a, b))
    i, j = pr[:, 0], pr[:, 1]
    keep = (j - i >= 2) & ~((i == 0) & (j == n - 1))
    i, j = i[keep], j[keep]
    hit = proper_crossing(a[i], b[i], a[j], b[j])
    if not hit.any():
        return None
    i, j = i[hit], j[hit]
    k = np.lexsort((j, i))[0]
    return int(i[k]), int(j[k])


def first_disc_overlap(centres_m: np.ndarray, radii_m: np.ndarray) -> tuple[int, int] | None:
    """The first (i, j), i < j, with |c_i − c_j| < r_i + r_j, or None. Uses a uniform grid of
    cell 2·max(r): any overlapping pair lies in neighbouring cells."""
    from . import _core

    c = np.asarray(centres_m, dtype=float).reshape(-1, 2)
    r = np.asarray(radii_m, dtype=float).reshape(-1)
    if len(c) < 2:
        return None
    cell = 2.0 * float(r.max())
    grid = _core.SpatialGrid(cell)
    grid.build(c)
    best: tuple[int, int] | None = None
    for i in range(len(c)):
        if best is not None and i >= best[0]:
            break
        for j in grid.query((float(c[i, 0]), float(c[i, 1])), cell, i):
            if j > i and float(np.hypot(*(c[i] - c[j]))) < r[i] + r[j]:
                if best is None or (i, j) < best:
                    best = (i, j)
                break  # query results ascend in j: the first hit is the smallest j
    return best
