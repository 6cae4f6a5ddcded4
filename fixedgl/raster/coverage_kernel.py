"""The covered pixels of triangles, compiled (numba): what :func:`fixedgl.raster.triangles._chunk`
computes with numpy, row by row in one pass instead of array by array.

The arithmetic is the numpy path's, operation for operation (exact integer edge functions with
floor division, then z = A (x + 1/2) + B (y + 1/2) + C in float64), so both give the same
fragments bit for bit; tests hold them to it. Imported (and compiled, or loaded from numba's
cache) on the first triangle drawn, only where numba is present.
"""

from __future__ import annotations

import numpy as np
from numba import njit

SUBPIXEL = 256


@njit(cache=True, nogil=True)
def covered(tris, px0, px1, py0, heights, edge_a, edge_b, edge_c, z_plane):  # pragma: no cover - compiled
    """Pixels (x, y), their triangle and window z, in triangle order and row by row.

    ``tris`` (K,) triangle indices; ``px0``/``px1``/``py0``/``heights`` (K,) their bounding boxes;
    ``edge_a/b/c`` (M, 3) the edge functions (fill rule folded in); ``z_plane`` (M, 3) z's plane."""
    rows = 0
    for k in range(len(tris)):
        rows += heights[k]
    lo_of = np.empty(rows, np.int64)
    hi_of = np.empty(rows, np.int64)
    total = 0
    row = 0
    for k in range(len(tris)):
        t = tris[k]
        for r in range(heights[k]):
            y = (py0[k] + r) * SUBPIXEL
            lo = px0[k]
            hi = px1[k]
            for e in range(3):
                a = edge_a[t, e]
                v = edge_b[t, e] * y + edge_c[t, e]
                if a > 0:
                    lo = max(lo, (-v) // (SUBPIXEL * a) + 1)
                elif a < 0:
                    hi = min(hi, -((-v) // (SUBPIXEL * -a)) - 1)
                elif v <= 0:
                    hi = lo - 1
            lo_of[row] = lo
            hi_of[row] = hi
            if hi >= lo:
                total += hi - lo + 1
            row += 1
    px = np.empty(total, np.intp)
    py = np.empty(total, np.intp)
    tri = np.empty(total, np.int64)
    z = np.empty(total, np.float64)
    n = 0
    row = 0
    for k in range(len(tris)):
        t = tris[k]
        for r in range(heights[k]):
            y = py0[k] + r
            for x in range(lo_of[row], hi_of[row] + 1):
                px[n] = x
                py[n] = y
                tri[n] = t
                z[n] = z_plane[t, 0] * (x + 0.5) + z_plane[t, 1] * (y + 0.5) + z_plane[t, 2]
                n += 1
            row += 1
    return px, py, tri, z
