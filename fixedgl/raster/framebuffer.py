"""The framebuffer: an RGBA8 color buffer, a 24-bit depth buffer, an 8-bit stencil buffer and a
16-bit accumulation buffer, as OSMesa's RGBA context with those sizes has them.

All are stored bottom row first (row ``y`` is window y), as GL addresses them. Depth values are
unsigned integers in [0, 2^24 - 1]: window z in [0, 1] times 2^24 - 1, rounded (llvmpipe's
Z24 conversion), so depth tests compare what Mesa compares. The accumulation buffer holds signed
normalized 16-bit components (v / 32767 for v in [-32767, 32767]), and :meth:`Framebuffer.accum`
does GL 2.1 section 4.2.4's operations with Mesa's float32 arithmetic and truncations, so results
agree with Mesa's to the bit. Out of [-1, 1], where GL leaves results undefined, components
saturate (Mesa's wrap around). The buffers are allocated on first use, so a context that never
draws costs nothing.
"""

from __future__ import annotations

import numpy as np

from fixedgl import constants as gl
from fixedgl.raster.state import DEPTH_MAX, STENCIL_MAX

ACCUM_ONE = np.float32(32767.0)  # the accumulation buffer's 1.0


def depth_to_int(z: np.ndarray | float) -> np.ndarray:
    """Window z in [0, 1] (clamped) to the integers the depth buffer holds."""
    return np.rint(np.clip(z, 0.0, 1.0) * DEPTH_MAX).astype(np.uint32)


def color_to_unorm8(values: np.ndarray) -> np.ndarray:
    """Colors in [0, 1] (clamped) to 8-bit components, rounded to nearest (even on ties)."""
    return np.rint(np.clip(values, 0.0, 1.0) * 255.0).astype(np.uint8)


Rect = tuple[int, int, int, int]  # x0, y0, x1, y1 (exclusive), already inside the buffer


class Framebuffer:
    """Color and depth of a ``width`` x ``height`` window."""

    def __init__(self, width: int, height: int) -> None:
        self.width, self.height = int(width), int(height)
        self._color: np.ndarray | None = None
        self._depth: np.ndarray | None = None
        self._stencil: np.ndarray | None = None
        self._accum: np.ndarray | None = None

    @property
    def color(self) -> np.ndarray:
        """(height, width, 4) uint8, bottom row first."""
        if self._color is None:
            self._color = np.zeros((self.height, self.width, 4), dtype=np.uint8)
        return self._color

    @property
    def depth(self) -> np.ndarray:
        """(height, width) uint32 in [0, 2^24 - 1], bottom row first (initially cleared to 1.0)."""
        if self._depth is None:
            self._depth = np.full((self.height, self.width), DEPTH_MAX, dtype=np.uint32)
        return self._depth

    @property
    def stencil(self) -> np.ndarray:
        """(height, width) uint8, bottom row first (initially 0)."""
        if self._stencil is None:
            self._stencil = np.zeros((self.height, self.width), dtype=np.uint8)
        return self._stencil

    @property
    def accumulation(self) -> np.ndarray:
        """(height, width, 4) int16 signed normalized components, bottom row first (initially 0)."""
        if self._accum is None:
            self._accum = np.zeros((self.height, self.width, 4), dtype=np.int16)
        return self._accum

    def rect(self, box: tuple[int, int, int, int] | None) -> Rect:
        """The part of the window inside ``box`` (x, y, width, height; None: the whole window)."""
        if box is None:
            return 0, 0, self.width, self.height
        x, y, w, h = box
        x0, y0 = min(max(x, 0), self.width), min(max(y, 0), self.height)
        x1, y1 = min(max(x + w, 0), self.width), min(max(y + h, 0), self.height)
        return x0, y0, max(x1, x0), max(y1, y0)

    def clear_color(self, rgba: tuple[float, float, float, float], mask: tuple[bool, ...],
                    region: Rect) -> None:
        x0, y0, x1, y1 = region
        value = color_to_unorm8(np.asarray(rgba))
        channels = [c for c in range(4) if mask[c]]
        if channels and x1 > x0 and y1 > y0:
            self.color[y0:y1, x0:x1, channels] = value[channels]

    def clear_depth(self, depth: float, region: Rect) -> None:
        x0, y0, x1, y1 = region
        if x1 > x0 and y1 > y0:
            self.depth[y0:y1, x0:x1] = depth_to_int(depth)

    def clear_stencil(self, value: int, write_mask: int, region: Rect) -> None:
        """Set the stencil bits ``write_mask`` selects to those of ``value``, inside ``region``."""
        x0, y0, x1, y1 = region
        mask = write_mask & STENCIL_MAX
        if mask and x1 > x0 and y1 > y0:
            block = self.stencil[y0:y1, x0:x1]
            block[...] = (block & (STENCIL_MAX & ~mask)) | (value & mask)

    def clear_accum(self, rgba: tuple[float, float, float, float], region: Rect) -> None:
        """Fill ``region`` with ``rgba`` (in [-1, 1]), converted as Mesa's FLOAT_TO_SHORT does."""
        x0, y0, x1, y1 = region
        scaled = np.trunc(np.float32(65535.0) * np.asarray(rgba, dtype=np.float32)).astype(np.int64)
        value = np.fix((scaled - 1) / 2).astype(np.int16)  # C's division truncates towards zero
        if x1 > x0 and y1 > y0:
            self.accumulation[y0:y1, x0:x1] = value

    def accum(self, op: int, value: float, region: Rect, color_mask: tuple[bool, ...],
              read_color: bool, write_color: bool) -> None:
        """glAccum's ``op`` with ``value`` over ``region``. GL_ACCUM and GL_LOAD read the color
        buffer only when ``read_color`` (a read buffer is selected); GL_RETURN writes the channels
        of ``color_mask`` only when ``write_color`` (a draw buffer is selected)."""
        x0, y0, x1, y1 = region
        if x1 <= x0 or y1 <= y0:
            return
        accum = self.accumulation[y0:y1, x0:x1]
        scale = np.float32(value)
        if op in (gl.GL_ACCUM, gl.GL_LOAD):
            if not read_color or (op == gl.GL_ACCUM and scale == 0):
                return
            color = self.color[y0:y1, x0:x1].astype(np.float32) / np.float32(255.0)
            added = np.trunc(color * (scale * ACCUM_ONE))
            total = added if op == gl.GL_LOAD else accum + added
        elif op == gl.GL_ADD:
            total = accum + np.trunc(scale * ACCUM_ONE)
        elif op == gl.GL_MULT:
            total = np.trunc(accum.astype(np.float32) * scale)
        else:  # GL_RETURN
            if write_color:
                rgba = accum.astype(np.float32) * (scale / ACCUM_ONE)
                values = np.rint(np.clip(rgba, 0, 1) * np.float32(255.0)).astype(np.uint8)
                channels = [c for c in range(4) if color_mask[c]]
                self.color[y0:y1, x0:x1, channels] = values[..., channels]
            return
        accum[...] = np.clip(total, -32767, 32767).astype(np.int16)

    def _read(self, plane: np.ndarray, x: int, y: int, width: int, height: int, fill: float) -> np.ndarray:
        """The (height, width, ...) block at (x, y); pixels outside the window read as ``fill``."""
        out = np.full((height, width, *plane.shape[2:]), fill, dtype=plane.dtype)
        x0, y0, x1, y1 = self.rect((x, y, width, height))
        if x1 > x0 and y1 > y0:
            out[y0 - y:y1 - y, x0 - x:x1 - x] = plane[y0:y1, x0:x1]
        return out

    def read_color(self, x: int, y: int, width: int, height: int) -> np.ndarray:
        """(height, width, 4) uint8, bottom row first."""
        return self._read(self.color, x, y, width, height, 0)

    def read_depth24(self, x: int, y: int, width: int, height: int) -> np.ndarray:
        """(height, width) uint32 stored depth values, bottom row first."""
        return self._read(self.depth, x, y, width, height, 0)

    def read_stencil(self, x: int, y: int, width: int, height: int) -> np.ndarray:
        """(height, width) uint8 stencil indices, bottom row first."""
        return self._read(self.stencil, x, y, width, height, 0)

    def read_depth(self, x: int, y: int, width: int, height: int) -> np.ndarray:
        """(height, width) float64 window z in [0, 1], bottom row first."""
        return self.read_depth24(x, y, width, height).astype(np.float64) / DEPTH_MAX

    def image(self) -> np.ndarray:
        """The color buffer as an image: (height, width, 4) uint8, top row first."""
        return np.ascontiguousarray(self.color[::-1])
