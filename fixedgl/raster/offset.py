"""Polygon offset (GL 2.1 section 3.5.5): o = factor * m + units * r, added to the window z of a
polygon's fragments when GL_POLYGON_OFFSET_FILL / _LINE / _POINT is enabled for the mode the
polygon is rasterized in.

As llvmpipe computes it: m = max(|dz/dx|, |dz/dy|) of the triangle's plane through its three
window-space vertices, in float32; r is twice the depth buffer's resolution, 2 / (2^24 - 1)
(llvmpipe scales units by the buffer's "minimum resolvable difference" times 2; measured on Mesa
22.3: units 1 moves z by 2 of the 24-bit steps before float32 rounding). The offset z is the
float32 sum, clamped to [0, 1]. Filled triangles get it per fragment (in the rasterizer); the
edges and vertices of polygons in line and point mode get it per vertex, as Mesa's draw module
offsets them before drawing lines and points. Feedback vertices are offset too, by the factor
term only, as Mesa's; selection hits are not.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from fixedgl import constants as gl
from fixedgl.raster.state import DEPTH_MAX

if TYPE_CHECKING:
    from fixedgl.context import Context

RESOLUTION = 2.0 / DEPTH_MAX  # r: what one unit of glPolygonOffset's units moves z by
# The enable of each polygon mode.
MODE_ENABLES = {gl.GL_FILL: gl.GL_POLYGON_OFFSET_FILL, gl.GL_LINE: gl.GL_POLYGON_OFFSET_LINE,
                gl.GL_POINT: gl.GL_POLYGON_OFFSET_POINT}


@dataclass(frozen=True)
class PolygonOffset:
    factor: float
    units: float


def snapshot(ctx: Context, mode: int, feedback: bool = False) -> PolygonOffset | None:
    """The offset of polygons rasterized in ``mode`` (GL_FILL, GL_LINE or GL_POINT), or None:
    its enable is off, or it is zero. ``feedback``: for feedback vertices, where Mesa's units
    move nothing (its feedback runs through a draw module without a depth buffer: r = 0)."""
    polygon = ctx.polygon
    units = 0.0 if feedback else polygon.offset_units
    if not ctx.enabled[MODE_ENABLES[mode]] or (polygon.offset_factor == 0 and units == 0):
        return None
    return PolygonOffset(polygon.offset_factor, units)


def depth_offsets(state: PolygonOffset, window: np.ndarray) -> np.ndarray:
    """The offset o of each triangle (M, 3, >= 3 window x, y, z), (M,) float32."""
    p = window[:, :, :3].astype(np.float32)
    d01, d20 = p[:, 0] - p[:, 1], p[:, 2] - p[:, 0]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        inverse_area = np.float32(1.0) / (d01[:, 0] * d20[:, 1] - d01[:, 1] * d20[:, 0])
        dzdx = np.abs((d20[:, 2] * d01[:, 1] - d20[:, 1] * d01[:, 2]) * inverse_area)
        dzdy = np.abs((d20[:, 0] * d01[:, 2] - d20[:, 2] * d01[:, 0]) * inverse_area)
        slope = np.nan_to_num(np.maximum(dzdx, dzdy), nan=0.0, posinf=0.0)
        return np.float32(state.units * RESOLUTION) + slope * np.float32(state.factor)


def offset_z(z: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """Window z moved by ``offsets`` (the float32 sum), clamped to [0, 1], as float64."""
    with np.errstate(over="ignore", invalid="ignore"):
        moved = z.astype(np.float32) + offsets.astype(np.float32)
    return np.clip(moved, 0.0, 1.0).astype(np.float64)
