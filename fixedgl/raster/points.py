"""Point rasterization (GL 2.1 section 3.4, non-antialiased): squares of whole pixels.

A point of size s at window (x, y) covers the pixels whose centers lie in the square
(x - s/2, x + s/2] x (y - s/2, y + s/2]. For an integer size this is exactly GL's rule (odd s:
centered on the pixel containing the point; even s: on the nearest pixel corner), and it is what
Mesa 22.3 llvmpipe produces, ties included. The size is rounded to an integer, as GL specifies
for non-antialiased points, and clamped to [1, 255]. Every fragment carries the point's z,
color and texture coordinates.
"""

from __future__ import annotations

import numpy as np

from fixedgl.raster.fragments import Fragments
from fixedgl.raster.state import POINT_SIZE_RANGE

SUBPIXEL = 256


def point_pixels(size: float) -> int:
    """The side, in pixels, of a non-antialiased point of ``size``."""
    return int(min(max(np.floor(size + 0.5), POINT_SIZE_RANGE[0]), POINT_SIZE_RANGE[1]))


def rasterize(window: np.ndarray, size: float, region: tuple[int, int, int, int]) -> Fragments | None:
    """Fragments of the points ``window`` (M, 1, 4) inside ``region`` (x0, y0, x1, y1)."""
    x0r, y0r, x1r, y1r = region
    side = point_pixels(size)
    finite = np.flatnonzero(np.isfinite(window[:, 0, :3]).all(axis=1))
    if len(finite) == 0 or x1r <= x0r or y1r <= y0r:
        return None
    # Snapped to the 1/256 grid, so that ties are decided on exact values.
    x = np.rint(window[finite, 0, 0] * SUBPIXEL) / SUBPIXEL
    y = np.rint(window[finite, 0, 1] * SUBPIXEL) / SUBPIXEL
    half = side / 2.0
    first_x = (np.floor(x - half - 0.5) + 1).astype(np.int64)
    first_y = (np.floor(y - half - 0.5) + 1).astype(np.int64)
    offsets = np.arange(side * side)
    px = (first_x[:, None] + offsets % side).reshape(-1)
    py = (first_y[:, None] + offsets // side).reshape(-1)
    prim = np.repeat(finite, side * side)
    keep = np.flatnonzero((px >= x0r) & (px < x1r) & (py >= y0r) & (py < y1r))
    if len(keep) == 0:
        return None
    prim = prim[keep]
    return Fragments(px[keep].astype(np.intp), py[keep].astype(np.intp), window[prim, 0, 2], prim,
                     np.ones((len(keep), 1)))
