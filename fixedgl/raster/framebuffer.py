"""The framebuffer: an RGBA8 color buffer and a 24-bit depth buffer, as OSMesa's RGBA context
with 24 depth bits has them.

Both are stored bottom row first (row ``y`` is window y), as GL addresses them. Depth values are
unsigned integers in [0, 2^24 - 1]: window z in [0, 1] times 2^24 - 1, rounded (llvmpipe's
Z24 conversion), so depth tests compare what Mesa compares. The buffers are allocated on first
use, so a context that never draws costs nothing.
"""

from __future__ import annotations

import numpy as np

from fixedgl.raster.state import DEPTH_MAX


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

    def read_depth(self, x: int, y: int, width: int, height: int) -> np.ndarray:
        """(height, width) float64 window z in [0, 1], bottom row first."""
        return self.read_depth24(x, y, width, height).astype(np.float64) / DEPTH_MAX

    def image(self) -> np.ndarray:
        """The color buffer as an image: (height, width, 4) uint8, top row first."""
        return np.ascontiguousarray(self.color[::-1])
