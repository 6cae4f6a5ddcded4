"""The state records the rasterizer reads, with the specification's defaults (GL 2.1 tables 6.x).

Like :mod:`fixedgl.state`, each block is an immutable record that an entry point replaces, so
``glPushAttrib`` saves references. Limits are Mesa 22.3 llvmpipe's.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from fixedgl import constants as gl

Vec4 = tuple[float, float, float, float]

DEPTH_BITS = 24
DEPTH_MAX = (1 << DEPTH_BITS) - 1
COLOR_BITS = 8
MAX_TEXTURE_SIZE = 16384
MAX_TEXTURE_LEVELS = 15  # log2(16384) + 1
POINT_SIZE_RANGE = (1.0, 255.0)
LINE_WIDTH_RANGE = (1.0, 255.0)
SIZE_GRANULARITY = 0.1
SUBPIXEL_BITS = 8  # llvmpipe snaps window coordinates to 1/256 pixel
MAX_ELEMENTS = 3000  # GL_MAX_ELEMENTS_VERTICES/INDICES: a hint for glDrawRangeElements, Mesa's value


@dataclass(frozen=True)
class ColorBufferState:
    """GL_COLOR_BUFFER_BIT: clear color, color mask, alpha test and blending."""

    clear_color: Vec4 = (0.0, 0.0, 0.0, 0.0)
    alpha_func: int = gl.GL_ALWAYS
    alpha_ref: float = 0.0
    color_mask: tuple[bool, bool, bool, bool] = (True, True, True, True)
    blend_src: int = gl.GL_ONE
    blend_dst: int = gl.GL_ZERO
    blend_color: Vec4 = (0.0, 0.0, 0.0, 0.0)


@dataclass(frozen=True)
class DepthBufferState:
    """GL_DEPTH_BUFFER_BIT: depth function, write mask and clear value."""

    func: int = gl.GL_LESS
    mask: bool = True
    clear: float = 1.0


@dataclass(frozen=True)
class ScissorState:
    """GL_SCISSOR_BIT (the enable lives in ``ctx.enabled``): the box, x, y, width, height."""

    box: tuple[int, int, int, int] = (0, 0, 0, 0)


@dataclass(frozen=True)
class PointState:
    """GL_POINT_BIT."""

    size: float = 1.0


@dataclass(frozen=True)
class LineState:
    """GL_LINE_BIT."""

    width: float = 1.0


@dataclass(frozen=True)
class TextureEnvState:
    """The texture environment of the (single) texture unit (GL_TEXTURE_BIT)."""

    mode: int = gl.GL_MODULATE
    color: Vec4 = (0.0, 0.0, 0.0, 0.0)


@dataclass(frozen=True)
class PixelStoreState:
    """glPixelStore's pack and unpack modes (client state)."""

    pack_alignment: int = 4
    unpack_alignment: int = 4
    pack_row_length: int = 0
    unpack_row_length: int = 0
    pack_skip_rows: int = 0
    unpack_skip_rows: int = 0
    pack_skip_pixels: int = 0
    unpack_skip_pixels: int = 0


@dataclass(frozen=True)
class TextureBindings:
    """Which texture object is bound to each target (0: the default texture) (GL_TEXTURE_BIT)."""

    bound: tuple[tuple[int, int], ...] = field(default_factory=lambda: tuple(
        (target, 0) for target in TEXTURE_TARGETS))

    def name(self, target: int) -> int:
        return dict(self.bound)[int(target)]

    def with_binding(self, target: int, name: int) -> TextureBindings:
        return TextureBindings(tuple((t, name if t == target else n) for t, n in self.bound))


TEXTURE_TARGETS = (gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_3D, gl.GL_TEXTURE_CUBE_MAP)
TARGET_BINDINGS = {
    gl.GL_TEXTURE_1D: gl.GL_TEXTURE_BINDING_1D,
    gl.GL_TEXTURE_2D: gl.GL_TEXTURE_BINDING_2D,
    gl.GL_TEXTURE_3D: gl.GL_TEXTURE_BINDING_3D,
    gl.GL_TEXTURE_CUBE_MAP: gl.GL_TEXTURE_BINDING_CUBE_MAP,
}
