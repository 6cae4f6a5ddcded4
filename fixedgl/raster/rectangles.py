"""Pixel rectangles and bitmaps as fragments (GL 2.1 sections 3.6.4 and 3.7).

glDrawPixels, glCopyPixels and glBitmap produce fragments at the raster position; they go through
the same per-fragment operations as primitives (:func:`fixedgl.raster.stages.write_colored`:
alpha test, stencil and depth tests, blending, masks), cut to the scissor box here as the rasterizers
cut theirs. Image pixel (i, j) under zoom (zx, zy) covers the window rectangle from (x + zx i, y + zy j) to
(x + zx (i + 1), y + zy (j + 1)); the fragments are the pixels whose centers lie inside it.
Color images of glDrawPixels and bitmaps are textured (GL_TEXTURE_2D of unit 0) at the raster
position's texture coordinates, one texel for the whole rectangle, as Mesa does; depth images and
glCopyPixels' fragments are not (GL 2.1 textures them too; Mesa does not), and none are fogged
(nor by Mesa).
Stencil indices bypass the fragment operations: they are written through the stencil write mask.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from fixedgl.raster.fragments import Fragments, active_texture
from fixedgl.raster.framebuffer import Rect
from fixedgl.raster.rasterizer import Rasterizer
from fixedgl.raster.stages import write_colored
from fixedgl.raster.textures import apply_env, sample

if TYPE_CHECKING:
    from fixedgl.context import Context


def zoomed_span(origin: int, zoom: float, count: int, low: int, high: int) -> tuple[np.ndarray, np.ndarray]:
    """Window coordinates in [low, high) covered by ``count`` image pixels from ``origin`` under
    ``zoom``, and the image pixel each one shows."""
    if count == 0 or zoom == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    ends = (origin, origin + zoom * count)
    first = max(int(np.floor(min(ends))) - 1, low)
    last = min(int(np.ceil(max(ends))) + 1, high)
    window = np.arange(first, max(last, first), dtype=np.int64)
    source = np.floor((window + 0.5 - origin) / zoom).astype(np.int64)
    inside = (source >= 0) & (source < count)
    return window[inside], source[inside]


def _grid(region: Rect, x: int, y: int, width: int, height: int, zoom: tuple[float, float]
          ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Window x, y of every fragment (row by row, bottom first) and the image column and row each
    shows."""
    x0, y0, x1, y1 = region
    columns, sources_i = zoomed_span(x, zoom[0], width, x0, x1)
    rows, sources_j = zoomed_span(y, zoom[1], height, y0, y1)
    wx, wy = np.meshgrid(columns, rows)
    si, sj = np.meshgrid(sources_i, sources_j)
    return wx.reshape(-1), wy.reshape(-1), si.reshape(-1), sj.reshape(-1)


def _rasterizer(ctx: Context) -> Rasterizer | None:
    raster = ctx.raster
    return raster if isinstance(raster, Rasterizer) else None


def _textured(ctx: Context, colors: np.ndarray) -> np.ndarray:
    """``colors`` through the texture environment with the texel at the raster position's
    texture coordinates (unchanged when texturing is off)."""
    texture = active_texture(ctx)
    if texture is None:
        return colors
    s, t, _, q = ctx.raster_position.texture_coords
    q = q if q != 0 else 1.0
    texel = sample(texture, np.array([s / q]), np.array([t / q]), None)
    env = ctx.texture_units[0].env
    return apply_env(env.mode, texture.levels[texture.params.base_level].base_format, colors,
                     np.broadcast_to(texel, colors.shape), env.color)


def _write(ctx: Context, raster: Rasterizer, wx: np.ndarray, wy: np.ndarray, z: np.ndarray,
           colors: np.ndarray, textured: bool = True) -> None:
    if len(wx) == 0:
        return
    colors = np.ascontiguousarray(colors, dtype=np.float32)
    if textured:
        colors = _textured(ctx, colors)
    fragments = Fragments(wx, wy, z, np.zeros(len(wx), dtype=np.intp), weights=np.ones((len(wx), 1)))
    write_colored(ctx, raster.framebuffer, fragments, np.asarray(colors, dtype=np.float32))


def draw_colors(ctx: Context, x: int, y: int, z: float, rgba: np.ndarray,
                zoom: tuple[float, float], textured: bool = True) -> None:
    """Fragments of an (h, w, 4) RGBA image (rows bottom first) with its lower left corner at
    window (x, y), all at window depth ``z`` (``textured``: through the texture environment)."""
    raster = _rasterizer(ctx)
    if raster is None:
        return
    height, width = rgba.shape[:2]
    wx, wy, si, sj = _grid(raster.region(), x, y, width, height, zoom)
    _write(ctx, raster, wx, wy, np.full(len(wx), z), rgba[sj, si], textured)


def draw_depths(ctx: Context, x: int, y: int, depth: np.ndarray, color: tuple[float, ...],
                zoom: tuple[float, float], textured: bool = False) -> None:
    """Fragments of an (h, w) image of window depths in [0, 1], colored ``color``."""
    raster = _rasterizer(ctx)
    if raster is None:
        return
    height, width = depth.shape
    wx, wy, si, sj = _grid(raster.region(), x, y, width, height, zoom)
    colors = np.broadcast_to(np.clip(np.asarray(color, dtype=np.float32), 0.0, 1.0), (len(wx), 4))
    _write(ctx, raster, wx, wy, depth[sj, si], colors, textured)


def draw_stencils(ctx: Context, x: int, y: int, stencil: np.ndarray, zoom: tuple[float, float]) -> None:
    """Write an (h, w) image of stencil indices through the stencil write mask."""
    raster = _rasterizer(ctx)
    if raster is None:
        return
    height, width = stencil.shape
    wx, wy, si, sj = _grid(raster.region(), x, y, width, height, zoom)
    if len(wx) == 0:
        return
    buffer = raster.framebuffer.stencil
    bits = np.iinfo(buffer.dtype).max
    mask = ctx.stencil.write_mask & bits
    values = stencil[sj, si].astype(np.int64) & bits
    buffer[wy, wx] = ((buffer[wy, wx].astype(np.int64) & ~mask) | (values & mask)).astype(buffer.dtype)


def draw_bitmap(ctx: Context, x: int, y: int, bits: np.ndarray, color: tuple[float, ...], z: float) -> None:
    """Fragments where the (h, w) bitmap (rows bottom first) has a 1, colored ``color``."""
    raster = _rasterizer(ctx)
    if raster is None:
        return
    height, width = bits.shape
    wx, wy, si, sj = _grid(raster.region(), x, y, width, height, (1.0, 1.0))
    on = bits[sj, si] != 0
    wx, wy = wx[on], wy[on]
    colors = np.broadcast_to(np.clip(np.asarray(color, dtype=np.float32), 0.0, 1.0), (len(wx), 4))
    _write(ctx, raster, wx, wy, np.full(len(wx), z), colors)
