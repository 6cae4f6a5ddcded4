"""Line segment rasterization (GL 2.1 section 3.4, non-antialiased), as Mesa 22.3 llvmpipe does it.

llvmpipe draws a segment of width w (rounded to an integer, at least 1) as a parallelogram: for
an x-major segment (|dx| >= |dy|) the segment moved up and down by w/2, with vertical ends; for
a y-major one, moved left and right, with horizontal ends. The ends are first shifted by up to
half a pixel so that the first and last pixel columns (rows) follow GL's *diamond-exit* rule:
the start pixel is drawn when the segment starts inside its diamond |dx| + |dy| < 1/2 or
crosses it, the end pixel only when the segment leaves its diamond. The parallelogram is then
sampled at pixel centers with the same fill rule as triangles.

This module reproduces that construction (in llvmpipe's float32 arithmetic and y-down window
coordinates, on the 1/256 grid) and tests each candidate pixel against the four edges exactly,
so ties resolve as they do on Mesa. Candidates are the few pixels across the segment in each
column (row) it spans. Attributes are interpolated perspective-correctly along the major axis
(the pixel center's x for an x-major segment), as llvmpipe does.
"""

from __future__ import annotations

import numpy as np

from fixedgl.raster.fragments import Fragments
from fixedgl.raster.state import LINE_WIDTH_RANGE

SUBPIXEL = 256
F32 = np.float32


def line_pixels(width: float) -> int:
    """The width, in pixels, of a non-antialiased line of ``width``."""
    return int(min(max(np.rint(max(width, 1.0)), LINE_WIDTH_RANGE[0]), LINE_WIDTH_RANGE[1]))


def _snap(values: np.ndarray) -> np.ndarray:
    """llvmpipe's subpixel_snap(v - 1/2): float32, to the 1/256 grid, as int64."""
    return np.rint((values - F32(0.5)).astype(F32) * F32(SUBPIXEL)).astype(np.int64)


def _ge0(values: np.ndarray) -> np.ndarray:
    return values >= 0


def _frac(values: np.ndarray) -> np.ndarray:
    return (values - np.floor(values)).astype(F32)


def _parallelograms(x1: np.ndarray, y1: np.ndarray, x2: np.ndarray, y2: np.ndarray, width: int
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Corner coordinates (M, 4) in fixed point, y down, for segments v1 -> v2 (float32 window
    coordinates, y down); and which are x-major."""
    dx, dy = (x1 - x2).astype(F32), (y1 - y2).astype(F32)
    x1diff, y1diff = (x1 - np.floor(x1) - F32(0.5)).astype(F32), (y1 - np.floor(y1) - F32(0.5)).astype(F32)
    x2diff, y2diff = (x2 - np.floor(x2) - F32(0.5)).astype(F32), (y2 - np.floor(y2) - F32(0.5)).astype(F32)
    half_width = width * SUBPIXEL // 2
    x_major = np.abs(dx) >= np.abs(dy)
    zero = np.zeros_like(dx)
    with np.errstate(divide="ignore", invalid="ignore"):
        dydx = np.where(dx != 0, dy / np.where(dx != 0, dx, 1), 0).astype(F32)
        dxdy = np.where(dy != 0, dx / np.where(dy != 0, dy, 1), 0).astype(F32)

    # --- x-major -------------------------------------------------------------------------
    y2d = np.where((y2diff == F32(-0.5)) & (dy < 0), F32(0.5), y2diff)
    inside1 = np.abs(x1diff) + np.abs(y1diff) < F32(0.5)
    inside2 = np.abs(x2diff) + np.abs(y2d) < F32(0.5)
    hit1 = (_frac(y1) + x1diff * dydx).astype(F32)
    hit2 = (_frac(y2) + x2diff * dydx).astype(F32)
    start = np.select([inside1, _ge0(x1diff) == _ge0(-dx), _ge0(-y1diff) != _ge0(dy)],
                      [True, False, True], default=(hit1 < 1) & (hit1 > 0))
    end = np.select([inside2, _ge0(x2diff) != _ge0(-dx), _ge0(-y2d) == _ge0(dy)],
                    [False, False, True], default=(hit2 < 1) & (hit2 > 0))
    rightward = dx < 0  # v2 to the right of v1: v1 and v2 swap roles
    will_start = np.where(rightward, x1diff <= 0, x1diff > 0)
    will_end = np.where(rightward, x2diff > 0, x2diff <= 0)
    shift_start = np.where(will_start != start, np.where(rightward, -x1diff - F32(0.5), -x1diff + F32(0.5)),
                           zero).astype(F32)
    shift_end = np.where(will_end != end, np.where(rightward, -x2diff - F32(0.5), -x2diff + F32(0.5)),
                         zero).astype(F32)
    # After the swap, "v1" is the original end for rightward segments.
    ax = np.where(rightward, x2 + shift_end, x1 + shift_start).astype(F32)
    ay = np.where(rightward, y2 + shift_end * dydx, y1 + shift_start * dydx).astype(F32)
    bx = np.where(rightward, x1 + shift_start, x2 + shift_end).astype(F32)
    by = np.where(rightward, y1 + shift_start * dydx, y2 + shift_end * dydx).astype(F32)
    sax, say, sbx, sby = _snap(ax), _snap(ay), _snap(bx), _snap(by)
    xm_x = np.stack([sax, sbx, sbx, sax], axis=1)
    xm_y = np.stack([say - half_width, sby - half_width, sby + half_width, say + half_width], axis=1)

    # --- y-major -------------------------------------------------------------------------
    x2d = np.where((x2diff == F32(-0.5)) & (dx < 0), F32(0.5), x2diff)
    inside2 = np.abs(x2d) + np.abs(y2diff) < F32(0.5)
    hit1 = (_frac(x1) + y1diff * dxdy).astype(F32)
    hit2 = (_frac(x2) + y2diff * dxdy).astype(F32)
    start = np.select([inside1, _ge0(-y1diff) == _ge0(dy), _ge0(x1diff) != _ge0(-dx)],
                      [True, False, True], default=(hit1 < 1) & (hit1 > 0))
    end = np.select([inside2, _ge0(-y2diff) != _ge0(dy), _ge0(x2d) == _ge0(-dx)],
                    [False, False, True], default=(hit2 < 1) & (hit2 >= 0))
    upward = dy > 0  # (y down) v2 above v1: swap; GL's bottom-left fill convention
    will_start = np.where(upward, y1diff >= 0, y1diff < 0)
    will_end = np.where(upward, y2diff < 0, y2diff >= 0)
    shift_start = np.where(will_start != start, np.where(upward, -y1diff + F32(0.5), -y1diff - F32(0.5)),
                           zero).astype(F32)
    shift_end = np.where(will_end != end, np.where(upward, -y2diff + F32(0.5), -y2diff - F32(0.5)),
                         zero).astype(F32)
    ax = np.where(upward, x2 + shift_end * dxdy, x1 + shift_start * dxdy).astype(F32)
    ay = np.where(upward, y2 + shift_end, y1 + shift_start).astype(F32)
    bx = np.where(upward, x1 + shift_start * dxdy, x2 + shift_end * dxdy).astype(F32)
    by = np.where(upward, y1 + shift_start, y2 + shift_end).astype(F32)
    sax, say, sbx, sby = _snap(ax), _snap(ay), _snap(bx), _snap(by)
    ym_x = np.stack([sax - half_width, sbx - half_width, sbx + half_width, sax + half_width], axis=1)
    ym_y = np.stack([say, sby, sby, say], axis=1)

    major = x_major[:, None]
    return np.where(major, xm_x, ym_x), np.where(major, xm_y, ym_y), x_major


def _inside(cx: np.ndarray, cy: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    """Whether fixed-point sample (px, py) is inside the parallelogram with corners (cx, cy)
    (y down), with llvmpipe's bottom-left fill convention."""
    inside = np.ones(len(px), dtype=bool)
    for i in range(4):
        j = (i + 1) % 4
        dcdx, dcdy = cy[:, i] - cy[:, j], cx[:, i] - cx[:, j]
        bias = (dcdx < 0) | ((dcdx == 0) & (dcdy < 0))
        value = dcdx * (cx[:, i] - px) - dcdy * (cy[:, i] - py) + bias
        inside &= value > 0
    return inside


def rasterize(window: np.ndarray, width: float, region: tuple[int, int, int, int],
              height: int) -> Fragments | None:
    """Fragments of the segments ``window`` (M, 2, 4) inside ``region`` (x0, y0, x1, y1) of a
    framebuffer ``height`` pixels high."""
    x0r, y0r, x1r, y1r = region
    pixels_wide = line_pixels(width)
    finite = np.isfinite(window[:, :, :3]).all(axis=(1, 2))
    coords = np.where(finite[:, None, None], window[:, :, :2], 0.0).astype(F32)
    x1, x2 = coords[:, 0, 0], coords[:, 1, 0]
    y1, y2 = (F32(height) - coords[:, 0, 1]).astype(F32), (F32(height) - coords[:, 1, 1]).astype(F32)
    segments = np.flatnonzero(finite & ((x1 != x2) | (y1 != y2)))
    if len(segments) == 0 or x1r <= x0r or y1r <= y0r:
        return None
    cx, cy, x_major = _parallelograms(x1[segments], y1[segments], x2[segments], y2[segments], pixels_wide)
    # Candidates: along the major axis every pixel the corners span; across it, the pixels
    # within (w / 2 + 2) of the segment.
    major = np.where(x_major[:, None], cx, cy)
    first = -((-major.min(axis=1)) // SUBPIXEL)
    last = major.max(axis=1) // SUBPIXEL
    counts = np.maximum(last - first + 1, 0)
    owner = np.repeat(np.arange(len(segments)), counts)
    cell = first[owner] + np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
    span = pixels_wide + 4
    owner = np.repeat(owner, span)
    cell = np.repeat(cell, span)
    # The segment's minor coordinate at the cell (linear along the parallelogram's mid line).
    mid_major0 = np.where(x_major, cx[:, 0], cy[:, 0]).astype(np.float64)
    mid_major1 = np.where(x_major, cx[:, 1], cy[:, 1]).astype(np.float64)
    mid_minor0 = np.where(x_major, (cy[:, 0] + cy[:, 3]) / 2, (cx[:, 0] + cx[:, 3]) / 2)
    mid_minor1 = np.where(x_major, (cy[:, 1] + cy[:, 2]) / 2, (cx[:, 1] + cx[:, 2]) / 2)
    length = mid_major1 - mid_major0
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = np.where(length != 0, (mid_minor1 - mid_minor0) / np.where(length != 0, length, 1), 0.0)
    at = mid_minor0[owner] + (cell * SUBPIXEL - mid_major0[owner]) * slope[owner]
    across = np.tile(np.arange(span), len(cell) // span)
    minor = np.floor(at / SUBPIXEL).astype(np.int64) - (span // 2) + across
    is_x = x_major[owner]
    px, py = np.where(is_x, cell, minor), np.where(is_x, minor, cell)  # y down
    keep = _inside(cx[owner], cy[owner], px * SUBPIXEL, py * SUBPIXEL)
    px, gl_y, owner = px[keep], height - 1 - py[keep], owner[keep]
    inside = np.flatnonzero((px >= x0r) & (px < x1r) & (gl_y >= y0r) & (gl_y < y1r))
    if len(inside) == 0:
        return None
    px, gl_y, prim = px[inside], gl_y[inside], segments[owner[inside]]
    # Interpolation parameter along the major axis only (llvmpipe's "wide lines formula"),
    # from the unshifted endpoints.
    major_x = x_major[owner[inside]]
    start = np.where(major_x, window[prim, 0, 0], window[prim, 0, 1])
    delta = np.where(major_x, window[prim, 1, 0], window[prim, 1, 1]) - start
    t = (np.where(major_x, px + 0.5, gl_y + 0.5) - start) / delta
    w0, w1 = window[prim, 0, 3], window[prim, 1, 3]
    q0, q1 = (1.0 - t) / w0, t / w1
    weights = np.stack([q0, q1], axis=1) / (q0 + q1)[:, None]
    z = (1.0 - t) * window[prim, 0, 2] + t * window[prim, 1, 2]
    return Fragments(px.astype(np.intp), gl_y.astype(np.intp), z, prim, weights)
