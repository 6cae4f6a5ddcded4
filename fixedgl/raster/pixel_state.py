"""State records of the raster position and of pixel rectangles, with the specification's defaults
(GL 2.1 tables 6.5 and 6.17-6.19).

Like the other state modules, each block is an immutable record an entry point replaces, so
glPushAttrib saves references: the raster position belongs to GL_CURRENT_BIT, pixel transfer,
the pixel maps and the zoom to GL_PIXEL_MODE_BIT.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from fixedgl import constants as gl

Vec4 = tuple[float, float, float, float]

MAX_PIXEL_MAP_TABLE = 256  # Mesa 22.3's value

# The ten pixel maps and the glGet pname of each one's size. Index-to-index maps (S_TO_S,
# I_TO_I) hold integers; index-to-color maps (I_TO_*) need a power-of-two size.
PIXEL_MAP_SIZES: dict[int, int] = {
    gl.GL_PIXEL_MAP_I_TO_I: gl.GL_PIXEL_MAP_I_TO_I_SIZE,
    gl.GL_PIXEL_MAP_S_TO_S: gl.GL_PIXEL_MAP_S_TO_S_SIZE,
    gl.GL_PIXEL_MAP_I_TO_R: gl.GL_PIXEL_MAP_I_TO_R_SIZE,
    gl.GL_PIXEL_MAP_I_TO_G: gl.GL_PIXEL_MAP_I_TO_G_SIZE,
    gl.GL_PIXEL_MAP_I_TO_B: gl.GL_PIXEL_MAP_I_TO_B_SIZE,
    gl.GL_PIXEL_MAP_I_TO_A: gl.GL_PIXEL_MAP_I_TO_A_SIZE,
    gl.GL_PIXEL_MAP_R_TO_R: gl.GL_PIXEL_MAP_R_TO_R_SIZE,
    gl.GL_PIXEL_MAP_G_TO_G: gl.GL_PIXEL_MAP_G_TO_G_SIZE,
    gl.GL_PIXEL_MAP_B_TO_B: gl.GL_PIXEL_MAP_B_TO_B_SIZE,
    gl.GL_PIXEL_MAP_A_TO_A: gl.GL_PIXEL_MAP_A_TO_A_SIZE,
}
INDEX_MAPS = frozenset({gl.GL_PIXEL_MAP_I_TO_I, gl.GL_PIXEL_MAP_S_TO_S})
# Maps whose size must be a power of two: those looked up by an index (Mesa's S_TO_S..I_TO_A).
POWER_OF_TWO_MAPS = frozenset({gl.GL_PIXEL_MAP_I_TO_I, gl.GL_PIXEL_MAP_S_TO_S, gl.GL_PIXEL_MAP_I_TO_R,
                               gl.GL_PIXEL_MAP_I_TO_G, gl.GL_PIXEL_MAP_I_TO_B, gl.GL_PIXEL_MAP_I_TO_A})
COLOR_TO_COLOR_MAPS = (gl.GL_PIXEL_MAP_R_TO_R, gl.GL_PIXEL_MAP_G_TO_G, gl.GL_PIXEL_MAP_B_TO_B,
                       gl.GL_PIXEL_MAP_A_TO_A)
INDEX_TO_COLOR_MAPS = (gl.GL_PIXEL_MAP_I_TO_R, gl.GL_PIXEL_MAP_I_TO_G, gl.GL_PIXEL_MAP_I_TO_B,
                       gl.GL_PIXEL_MAP_I_TO_A)


@dataclass(frozen=True)
class RasterPositionState:
    """The current raster position (part of GL_CURRENT_BIT): window coordinates and clip w, the
    eye distance (or fog coordinate), the colors, index and texture coordinates it carries."""

    position: Vec4 = (0.0, 0.0, 0.0, 1.0)
    distance: float = 0.0
    color: Vec4 = (1.0, 1.0, 1.0, 1.0)
    secondary_color: Vec4 = (1.0, 1.0, 1.0, 1.0)
    index: float = 1.0
    texture_coords: Vec4 = (0.0, 0.0, 0.0, 1.0)
    valid: bool = True


@dataclass(frozen=True)
class PixelTransferState:
    """glPixelTransfer and glPixelZoom (GL_PIXEL_MODE_BIT). ``scale``/``bias`` are R, G, B, A."""

    map_color: bool = False
    map_stencil: bool = False
    index_shift: int = 0
    index_offset: int = 0
    scale: Vec4 = (1.0, 1.0, 1.0, 1.0)
    bias: Vec4 = (0.0, 0.0, 0.0, 0.0)
    depth_scale: float = 1.0
    depth_bias: float = 0.0
    zoom_x: float = 1.0
    zoom_y: float = 1.0

    @property
    def color_identity(self) -> bool:
        """Whether color transfer leaves colors as they are (no scale, bias or map)."""
        return (self.scale == (1.0, 1.0, 1.0, 1.0) and self.bias == (0.0, 0.0, 0.0, 0.0)
                and not self.map_color)


@dataclass(frozen=True)
class PixelMapState:
    """The contents of the ten pixel maps (GL_PIXEL_MODE_BIT); each starts as one entry, 0."""

    maps: tuple[tuple[int, tuple[float, ...]], ...] = field(
        default_factory=lambda: tuple((name, (0.0,)) for name in PIXEL_MAP_SIZES))

    def get(self, name: int) -> tuple[float, ...]:
        return dict(self.maps)[int(name)]

    def with_map(self, name: int, values: tuple[float, ...]) -> PixelMapState:
        return replace(self, maps=tuple((n, values if n == name else v) for n, v in self.maps))
