"""Clipping against the view volume and the user clip planes (GL 2.1 section 2.12).

The pipeline decides from the vertices' outcodes, for all primitives at once, which are wholly
inside (untouched) and which wholly outside one plane (dropped); only primitives that cross a
plane come here, one by one.
New vertices interpolate every attribute of the row linearly in clip space. Planes are taken
in Mesa's order (right, left, top, bottom, near, far, then user planes), so clipped polygons
come out with the same vertices in the same order.
"""

from __future__ import annotations

import numpy as np

from fixedgl.pipeline.vertices import CLIP, EYE, VIEW_VOLUME, plane_distances


def _distances(rows: np.ndarray, user_planes: list[np.ndarray]) -> np.ndarray:
    return plane_distances(rows[..., CLIP], rows[..., EYE], user_planes)


def _interpolate(a: np.ndarray, b: np.ndarray, da: float, db: float) -> np.ndarray:
    t = da / (da - db)
    return a + t * (b - a)


def clip_polygon(rows: np.ndarray, user_planes: list[np.ndarray],
                 edges: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Sutherland-Hodgman on a convex polygon's (n, ROW_WIDTH) vertices, plane by plane.

    ``edges[i]`` says whether edge i (vertex i to i+1) is a boundary edge (drawn in line mode);
    the result carries the same for the clipped polygon. As in Mesa, an edge running along a
    view-volume plane is not drawn and one along a user clip plane is.
    """
    polygon, flags = list(rows), list(edges)
    view_planes = len(VIEW_VOLUME)
    for plane in range(view_planes + len(user_planes)):
        if len(polygon) < 3:
            break
        d = _distances(np.array(polygon), user_planes)[:, plane]
        if np.all(d >= 0):
            continue
        clipped, clipped_flags = [], []
        for i in range(len(polygon)):
            j = (i + 1) % len(polygon)
            if d[i] >= 0:
                clipped.append(polygon[i])
                clipped_flags.append(flags[i])
            if (d[i] >= 0) != (d[j] >= 0):
                inner, outer = (i, j) if d[i] >= 0 else (j, i)
                clipped.append(_interpolate(polygon[inner], polygon[outer], d[inner], d[outer]))
                leaving = d[i] >= 0  # the new vertex starts an edge along the plane
                clipped_flags.append(plane >= view_planes if leaving else flags[i])
        polygon, flags = clipped, clipped_flags
    if len(polygon) < 3:
        return np.zeros((0, rows.shape[1])), np.zeros(0, dtype=bool)
    return np.array(polygon), np.array(flags, dtype=bool)


def clip_line(rows: np.ndarray, user_planes: list[np.ndarray]) -> np.ndarray | None:
    """The (2, ROW_WIDTH) segment clipped to all planes, or None when nothing is left."""
    d = _distances(rows, user_planes)
    t0, t1 = 0.0, 1.0
    for plane in range(d.shape[1]):
        d0, d1 = d[0, plane], d[1, plane]
        if d0 < 0 and d1 < 0:
            return None
        if d0 < 0:
            t0 = max(t0, d0 / (d0 - d1))
        elif d1 < 0:
            t1 = min(t1, d0 / (d0 - d1))
    if t0 >= t1:  # nothing, or a single point, is left
        return None
    a, b = rows
    return np.array([a + t0 * (b - a) if t0 > 0 else a, a + t1 * (b - a) if t1 < 1 else b])
