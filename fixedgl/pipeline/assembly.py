"""Primitive assembly: the vertices of a batch grouped into points, lines and triangles.

Polygons are decomposed into triangles the way Mesa's gallium draw module does with GL's
last-vertex provoking convention, so feedback streams agree token for token: each triangle's
last vertex is its provoking vertex (the one whose color flat shading uses), and for GL_POLYGON
that is the polygon's first vertex. ``edges`` marks which triangle edges are edges of the
original polygon (for glPolygonMode GL_LINE), combined with the vertices' edge flags.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fixedgl import constants as gl

POINT_MODES = (gl.GL_POINTS,)
LINE_MODES = (gl.GL_LINES, gl.GL_LINE_STRIP, gl.GL_LINE_LOOP)
POLYGON_MODES = (gl.GL_TRIANGLES, gl.GL_TRIANGLE_STRIP, gl.GL_TRIANGLE_FAN, gl.GL_QUADS,
                 gl.GL_QUAD_STRIP, gl.GL_POLYGON)


@dataclass
class Lines:
    segments: np.ndarray  # (L, 2) vertex indices; the second is the provoking vertex
    resets: np.ndarray  # (L,) bool: the segment starts a new stipple pattern (GL_LINE_RESET_TOKEN)


@dataclass
class Triangles:
    corners: np.ndarray  # (T, 3) vertex indices; the third is the provoking vertex
    edges: np.ndarray  # (T, 3) bool: edge i (corner i to corner i+1) lies on the polygon's boundary
    starts: np.ndarray  # (T,) bool: the first triangle of a polygon (restarts the line stipple)
    provoking: np.ndarray  # (T,) the vertex whose colors flat shading gives the triangle


def points(count: int) -> np.ndarray:
    return np.arange(count)


def lines(mode: int, count: int) -> Lines:
    if mode == gl.GL_LINES:
        n = count // 2
        segments = np.stack([np.arange(n) * 2, np.arange(n) * 2 + 1], axis=1)
        return Lines(segments, np.ones(n, dtype=bool))
    if count < 2:
        return Lines(np.zeros((0, 2), dtype=np.intp), np.zeros(0, dtype=bool))
    starts = np.arange(count - 1)
    segments = np.stack([starts, starts + 1], axis=1)
    if mode == gl.GL_LINE_LOOP:
        segments = np.concatenate([segments, [[count - 1, 0]]])
    resets = np.zeros(len(segments), dtype=bool)
    resets[0] = True
    return Lines(segments, resets)


def _triangles(rows: list[np.ndarray], edges: list[np.ndarray], per_polygon: int = 1,
               provoking: np.ndarray | None = None) -> Triangles:
    """``per_polygon``: triangles each polygon was split into (0: one polygon for the batch);
    ``provoking``: the provoking vertices when they are not the triangles' last corners."""
    if not rows or len(rows[0]) == 0:
        empty = np.zeros(0, dtype=np.intp)
        return Triangles(np.zeros((0, 3), dtype=np.intp), np.zeros((0, 3), dtype=bool),
                         np.zeros(0, dtype=bool), empty)
    corners = np.concatenate(rows).astype(np.intp)
    starts = np.zeros(len(corners), dtype=bool)
    starts[:: per_polygon or len(corners)] = True
    provoking = corners[:, 2] if provoking is None else provoking.astype(np.intp)
    return Triangles(corners, np.concatenate(edges).astype(bool), starts, provoking)


def triangles(mode: int, count: int, raster_order: bool = False) -> Triangles:
    """The triangles of a polygon-mode batch of ``count`` vertices (incomplete ones dropped).

    ``raster_order``: split quads along v0-v2, (v0, v1, v2), (v0, v2, v3), as Mesa's rasterizer
    does for draws that need no clipping (colors are not planar over a quad, so the split shows);
    otherwise along v1-v3, the order Mesa's feedback shows.
    """
    if mode == gl.GL_TRIANGLES:
        base = np.arange(count // 3) * 3
        corners = base[:, None] + [0, 1, 2]
        return _triangles([corners], [np.ones_like(corners, dtype=bool)])
    if mode == gl.GL_TRIANGLE_STRIP:
        i = np.arange(max(count - 2, 0))
        even = i % 2 == 0
        corners = np.where(even[:, None], np.stack([i, i + 1, i + 2], 1), np.stack([i + 1, i, i + 2], 1))
        return _triangles([corners], [np.ones_like(corners, dtype=bool)])
    if mode == gl.GL_TRIANGLE_FAN:
        i = np.arange(max(count - 2, 0))
        corners = np.stack([np.zeros_like(i), i + 1, i + 2], 1)
        return _triangles([corners], [np.ones_like(corners, dtype=bool)])
    if mode == gl.GL_QUADS:
        q = np.arange(count // 4) * 4
        if raster_order:
            first, second = np.stack([q, q + 1, q + 2], 1), np.stack([q, q + 2, q + 3], 1)
            edges = np.tile([[True, True, False], [False, True, True]], (len(q), 1))
        else:
            first, second = np.stack([q, q + 1, q + 3], 1), np.stack([q + 1, q + 2, q + 3], 1)
            edges = np.tile([[True, False, True], [True, True, False]], (len(q), 1))
        corners = np.stack([first, second], 1).reshape(-1, 3)
        return _triangles([corners], [edges], per_polygon=2, provoking=np.repeat(q + 3, 2))
    if mode == gl.GL_QUAD_STRIP:
        q = np.arange(max((count - 2) // 2, 0)) * 2
        first = np.stack([q + 2, q, q + 3], 1)
        second = np.stack([q, q + 1, q + 3], 1)
        corners = np.stack([first, second], 1).reshape(-1, 3)
        edges = np.tile([[True, False, True], [True, True, False]], (len(q), 1))
        return _triangles([corners], [edges], per_polygon=2)
    if mode == gl.GL_POLYGON:
        i = np.arange(max(count - 2, 0))
        corners = np.stack([i + 1, i + 2, np.zeros_like(i)], 1)  # vertex 0, the provoking one, last
        edges = np.zeros((len(i), 3), dtype=bool)
        edges[:, 0] = True
        if len(i):
            edges[0, 2] = True
            edges[-1, 1] = True
        return _triangles([corners], [edges], per_polygon=0)
    raise ValueError(f"not a polygon mode: {mode!r}")


def concatenate(parts: list[tuple[int, Triangles]]) -> Triangles:
    """The triangles of consecutive primitives drawn as one batch; each part's corners are offset
    by its primitive's first vertex."""
    if len(parts) == 1 and parts[0][0] == 0:
        return parts[0][1]
    return Triangles(np.concatenate([t.corners + first for first, t in parts]),
                     np.concatenate([t.edges for _, t in parts]),
                     np.concatenate([t.starts for _, t in parts]),
                     np.concatenate([t.provoking + first for first, t in parts]))
