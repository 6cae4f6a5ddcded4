"""Triangle rasterization (GL 2.1 section 3.5.1) as llvmpipe does it, for all triangles at once.

* Vertices are snapped to a 1/256-pixel grid (llvmpipe's 8 subpixel bits) and coverage is decided
  with exact integer edge functions, sampled at pixel centers (x + 1/2, y + 1/2).
* A pixel center exactly on an edge belongs to the triangle when the edge is a *bottom* edge
  (horizontal, interior above) or a *left* edge (interior to its right): Mesa's rule in GL's
  y-up window coordinates (measured on Mesa 22.3 llvmpipe). Triangles sharing an edge cover each
  pixel along it exactly once.
* Attributes are interpolated perspective-correctly with the clip w of each vertex; window z is
  interpolated linearly in screen space.

Each row of a triangle's bounding box (clipped to the framebuffer and the scissor box) gets its
span of covered pixels from the three edge functions by exact integer division; triangles are
processed in chunks of bounded bounding-box area.
"""

from __future__ import annotations

import numpy as np

from fixedgl.lighting.kernels import fused_available
from fixedgl.raster.fragments import Fragments

SUBPIXEL = 256  # 8 bits of subpixel precision
CHUNK = 1 << 21  # candidate pixels tested at once
use_compiled = True  # False: coverage by numpy (the reference) even where numba is present


def snap(coords: np.ndarray) -> np.ndarray:
    """Window coordinates relative to pixel centers, on the 1/256 grid, as int64 (pixel x's
    center is at x * 256)."""
    return np.rint((coords - 0.5) * SUBPIXEL).astype(np.int64)


def _edge_coefficients(x: np.ndarray, y: np.ndarray, a: int, b: int
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Edge a->b as E(P) = A*Px + B*Py + C (> 0 inside a counter-clockwise triangle), the
    fill-rule bias folded into C."""
    dx, dy = x[:, b] - x[:, a], y[:, b] - y[:, a]
    inclusive = (dy < 0) | ((dy == 0) & (dx > 0))
    return -dy, dx, dy * x[:, a] - dx * y[:, a] + inclusive


def rasterize(window: np.ndarray, region: tuple[int, int, int, int], height: int,
              derivatives: bool = False) -> list[Fragments]:
    """Fragments of the triangles ``window`` (M, 3, 4: x, y, z, clip w) inside ``region``
    (x0, y0, x1, y1) of a framebuffer ``height`` pixels high, in triangle order, as a list of
    chunks. ``derivatives``: also give each fragment the weights the texture's level of detail
    is computed from."""
    x0r, y0r, x1r, y1r = region
    if len(window) == 0 or x1r <= x0r or y1r <= y0r:
        return []
    finite = np.isfinite(window[:, :, :3]).all(axis=(1, 2))
    sx, sy = snap(np.where(finite[:, None], window[:, :, 0], 0.0)), \
        snap(np.where(finite[:, None], window[:, :, 1], 0.0))
    area = (sx[:, 1] - sx[:, 0]) * (sy[:, 2] - sy[:, 0]) - (sy[:, 1] - sy[:, 0]) * (sx[:, 2] - sx[:, 0])
    # Orient every triangle counter-clockwise for the coverage test.
    clockwise = area < 0
    order = np.where(clockwise[:, None], [0, 2, 1], [0, 1, 2])
    ox, oy = np.take_along_axis(sx, order, 1), np.take_along_axis(sy, order, 1)
    edges = [_edge_coefficients(ox, oy, a, b) for a, b in ((0, 1), (1, 2), (2, 0))]
    # Bounding boxes in pixels (pixel p's center is at p * 256), clipped to the region.
    px0 = np.maximum(-((-sx.min(axis=1)) // SUBPIXEL), x0r)
    px1 = np.minimum(sx.max(axis=1) // SUBPIXEL, x1r - 1)
    py0 = np.maximum(-((-sy.min(axis=1)) // SUBPIXEL), y0r)
    py1 = np.minimum(sy.max(axis=1) // SUBPIXEL, y1r - 1)
    widths = np.maximum(px1 - px0 + 1, 0)
    heights = np.maximum(py1 - py0 + 1, 0)
    counts = np.where(finite & (area != 0), widths * heights, 0)
    live = np.flatnonzero(counts)
    if len(live) == 0:
        return []
    planes = _interpolation_planes(window)
    chunks = []
    cumulative = np.cumsum(counts[live])
    start = 0
    while start < len(live):
        base = cumulative[start - 1] if start else 0
        stop = max(int(np.searchsorted(cumulative, base + CHUNK, side="right")), start + 1)
        tris = live[start:stop]
        chunk = _chunk(tris, px0[tris], px1[tris], py0[tris], heights[tris], edges, planes, window,
                       height, derivatives)
        if chunk is not None:
            chunks.append(chunk)
        start = stop
    return chunks


def _interpolation_planes(window: np.ndarray) -> np.ndarray:
    """(M, 3, 3) coefficients (A, B, C) of each barycentric coordinate as a function of the
    pixel-center position, from the unsnapped float coordinates."""
    x, y = window[:, :, 0], window[:, :, 1]
    planes = np.zeros((len(window), 3, 3))
    with np.errstate(divide="ignore", invalid="ignore"):
        for i in range(3):
            a, b = (i + 1) % 3, (i + 2) % 3
            dx, dy = x[:, b] - x[:, a], y[:, b] - y[:, a]
            coeff_a, coeff_b = -dy, dx
            coeff_c = dy * x[:, a] - dx * y[:, a]
            at_vertex = coeff_a * x[:, i] + coeff_b * y[:, i] + coeff_c
            planes[:, i, 0] = coeff_a / at_vertex
            planes[:, i, 1] = coeff_b / at_vertex
            planes[:, i, 2] = coeff_c / at_vertex
    # Degenerate in float (but not on the snapped grid): the centroid's weights.
    bad = ~np.isfinite(planes).all(axis=(1, 2))
    planes[bad] = 0.0
    planes[bad, :, 2] = 1.0 / 3.0
    return planes


def _spans(rows_tri: np.ndarray, py: np.ndarray, lo: np.ndarray, hi: np.ndarray,
           edges: list[tuple[np.ndarray, np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray]:
    """The first and last covered pixel of each row: each edge A*X + B*Y + C > 0 (X = 256 px)
    bounds px from one side, exactly, by integer floor division."""
    y = py * SUBPIXEL
    for a_all, b_all, c_all in edges:
        a = a_all[rows_tri]
        v = b_all[rows_tri] * y + c_all[rows_tri]
        scale = SUBPIXEL * np.where(a == 0, 1, np.abs(a))
        lo = np.where(a > 0, np.maximum(lo, (-v) // scale + 1), lo)
        hi = np.where(a < 0, np.minimum(hi, -((-v) // scale) - 1), hi)
        hi = np.where((a == 0) & (v <= 0), lo - 1, hi)
    return lo, hi


def _covered_numpy(tris: np.ndarray, px0: np.ndarray, px1: np.ndarray, py0: np.ndarray,
                   heights: np.ndarray, edges: list[tuple[np.ndarray, np.ndarray, np.ndarray]],
                   z_plane: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Pixels (x, y), triangle and window z: one span per row of each triangle's bounding box,
    then its pixels (the reference of :mod:`fixedgl.raster.coverage_kernel`)."""
    row_owner = np.repeat(np.arange(len(tris)), heights)
    row_y = py0[row_owner] + np.arange(len(row_owner)) - np.repeat(np.cumsum(heights) - heights, heights)
    rows_tri = tris[row_owner]
    lo, hi = _spans(rows_tri, row_y, px0[row_owner], px1[row_owner], edges)
    lengths = np.maximum(hi - lo + 1, 0)
    total = int(lengths.sum())
    within = np.arange(total) - np.repeat(np.cumsum(lengths) - lengths, lengths)
    px = np.repeat(lo, lengths) + within
    py = np.repeat(row_y, lengths)
    tri = np.repeat(rows_tri, lengths)
    plane = z_plane[tri]
    z = plane[:, 0] * (px + 0.5) + plane[:, 1] * (py + 0.5) + plane[:, 2]
    return px, py, tri, z


def _covered(tris: np.ndarray, px0: np.ndarray, px1: np.ndarray, py0: np.ndarray, heights: np.ndarray,
             edges: list[tuple[np.ndarray, np.ndarray, np.ndarray]],
             z_plane: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The compiled coverage where numba is present (the same fragments), else numpy's."""
    if not (use_compiled and fused_available()):
        return _covered_numpy(tris, px0, px1, py0, heights, edges, z_plane)
    from fixedgl.raster.coverage_kernel import covered

    a, b, c = (np.ascontiguousarray(np.stack(column, axis=1)) for column in zip(*edges))
    return covered(tris.astype(np.int64), px0.astype(np.int64), px1.astype(np.int64),
                   py0.astype(np.int64), heights.astype(np.int64), a, b, c, z_plane)


def _chunk(tris: np.ndarray, px0: np.ndarray, px1: np.ndarray, py0: np.ndarray, heights: np.ndarray,
           edges: list[tuple[np.ndarray, np.ndarray, np.ndarray]], planes: np.ndarray,
           window: np.ndarray, height: int, derivatives: bool) -> Fragments | None:
    # Window z from its plane (linear in screen space); the vertex weights only when needed.
    z_plane = np.einsum("mic,mi->mc", planes, window[:, :, 2])
    px, py, tri, z = _covered(tris, px0, px1, py0, heights, edges, z_plane)
    if len(px) == 0:
        return None
    inverse_w = 1.0 / window[:, :, 3]

    def weigher(x: np.ndarray, y: np.ndarray, prim: np.ndarray) -> np.ndarray:
        plane = planes[prim]
        linear = plane[:, :, 0] * x[:, None] + plane[:, :, 1] * y[:, None] + plane[:, :, 2]
        perspective = linear * inverse_w[prim]
        with np.errstate(divide="ignore", invalid="ignore"):
            perspective /= perspective.sum(axis=1, keepdims=True)
        return perspective

    fragments = Fragments(px.astype(np.intp), py.astype(np.intp), z, tri, weigher=weigher,
                          quad_height=height if derivatives else None)
    return fragments
