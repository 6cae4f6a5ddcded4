"""Polygon stipple (GL 2.1 section 3.5.6): a filled polygon's fragment at window (x, y) is kept
only where bit (x mod 32, y mod 32) of the 32 x 32 pattern is set (row 0 the bottom one, bit 31
of a row its leftmost pixel: :class:`fixedgl.raster.state.PolygonStippleState`). Lines and points,
including the edges and vertices of polygons in GL_LINE / GL_POINT mode, are not stippled."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from fixedgl import constants as gl

if TYPE_CHECKING:
    from fixedgl.context import Context
    from fixedgl.raster.fragments import Fragments


def snapshot(ctx: Context) -> np.ndarray | None:
    """The pattern's rows as uint32 when GL_POLYGON_STIPPLE is on, else None."""
    if not ctx.enabled[gl.GL_POLYGON_STIPPLE]:
        return None
    return np.array(ctx.polygon_stipple.rows, dtype=np.uint32)


def kept(rows: np.ndarray, fragments: Fragments) -> np.ndarray:
    """The indices of the fragments the pattern keeps."""
    bits = (rows[fragments.y & 31] >> (31 - (fragments.x & 31)).astype(np.uint32)) & 1
    return np.flatnonzero(bits)
