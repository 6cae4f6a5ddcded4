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
STENCIL_BITS = 8
STENCIL_MAX = (1 << STENCIL_BITS) - 1
ACCUM_BITS = 16  # per component, signed normalized (Mesa's RGBA_SNORM16 accumulation buffer)
COLOR_BITS = 8
MAX_TEXTURE_SIZE = 16384
MAX_TEXTURE_LEVELS = 15  # log2(16384) + 1
MAX_3D_TEXTURE_SIZE = 2048
MAX_3D_TEXTURE_LEVELS = 12  # log2(2048) + 1
MAX_CUBE_MAP_TEXTURE_SIZE = 16384
MAX_TEXTURE_LOD_BIAS = 16.0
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
    blend_src_rgb: int = gl.GL_ONE
    blend_dst_rgb: int = gl.GL_ZERO
    blend_src_alpha: int = gl.GL_ONE
    blend_dst_alpha: int = gl.GL_ZERO
    blend_equation_rgb: int = gl.GL_FUNC_ADD
    blend_equation_alpha: int = gl.GL_FUNC_ADD
    blend_color: Vec4 = (0.0, 0.0, 0.0, 0.0)
    logic_op: int = gl.GL_COPY
    draw_buffer: int = gl.GL_FRONT  # GL_BACK in a double-buffered context
    # Color index state, kept and queried as Mesa's RGBA contexts do: the write mask as a GLint
    # (all ones: -1), the clear index truncated to an integer.
    index_mask: int = -1
    index_clear: int = 0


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
    """GL_POINT_BIT: the size and glPointParameter's (GL 2.1 table 6.11)."""

    size: float = 1.0
    size_min: float = 0.0
    size_max: float = POINT_SIZE_RANGE[1]
    fade_threshold: float = 1.0
    distance_attenuation: tuple[float, float, float] = (1.0, 0.0, 0.0)
    sprite_coord_origin: int = gl.GL_UPPER_LEFT


@dataclass(frozen=True)
class LineState:
    """GL_LINE_BIT: the width and glLineStipple's repeat factor and 16-bit pattern."""

    width: float = 1.0
    stipple_repeat: int = 1
    stipple_pattern: int = 0xFFFF


@dataclass(frozen=True)
class TextureEnvState:
    """The texture environment of one texture unit (GL_TEXTURE_BIT), GL 2.1 table 6.20:
    the mode and color, the GL_COMBINE functions, sources, operands and scales, and the unit's
    level-of-detail bias (GL_TEXTURE_FILTER_CONTROL)."""

    mode: int = gl.GL_MODULATE
    color: Vec4 = (0.0, 0.0, 0.0, 0.0)
    combine_rgb: int = gl.GL_MODULATE
    combine_alpha: int = gl.GL_MODULATE
    source_rgb: tuple[int, int, int] = (gl.GL_TEXTURE, gl.GL_PREVIOUS, gl.GL_CONSTANT)
    source_alpha: tuple[int, int, int] = (gl.GL_TEXTURE, gl.GL_PREVIOUS, gl.GL_CONSTANT)
    operand_rgb: tuple[int, int, int] = (gl.GL_SRC_COLOR, gl.GL_SRC_COLOR, gl.GL_SRC_ALPHA)
    operand_alpha: tuple[int, int, int] = (gl.GL_SRC_ALPHA, gl.GL_SRC_ALPHA, gl.GL_SRC_ALPHA)
    rgb_scale: float = 1.0
    alpha_scale: float = 1.0
    lod_bias: float = 0.0


@dataclass(frozen=True)
class TexGenCoord:
    """Texture coordinate generation for one of s, t, r, q (GL 2.1 table 6.19); the eye plane is
    stored as GL specifies it, already multiplied by the inverse modelview of its glTexGen."""

    mode: int = gl.GL_EYE_LINEAR
    object_plane: Vec4 = (0.0, 0.0, 0.0, 0.0)
    eye_plane: Vec4 = (0.0, 0.0, 0.0, 0.0)


def _default_texgen() -> tuple[TexGenCoord, TexGenCoord, TexGenCoord, TexGenCoord]:
    """s's planes are (1, 0, 0, 0), t's (0, 1, 0, 0), r's and q's zero."""
    s_plane, t_plane = (1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0)
    return (TexGenCoord(object_plane=s_plane, eye_plane=s_plane),
            TexGenCoord(object_plane=t_plane, eye_plane=t_plane), TexGenCoord(), TexGenCoord())


@dataclass(frozen=True)
class TextureUnitState:
    """The server state of one texture unit but its enables (which live in ``ctx.enabled``, keyed
    ``(unit, capability)``) and its texture matrix stack: bindings, environment, coordinate
    generation. All of it is GL_TEXTURE_BIT's."""

    bindings: TextureBindings = field(default_factory=lambda: TextureBindings())
    env: TextureEnvState = field(default_factory=TextureEnvState)
    texgen: tuple[TexGenCoord, TexGenCoord, TexGenCoord, TexGenCoord] = field(default_factory=_default_texgen)
    coord_replace: bool = False  # GL_COORD_REPLACE of GL_POINT_SPRITE (GL_POINT_BIT's)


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
    pack_swap_bytes: bool = False
    unpack_swap_bytes: bool = False
    pack_lsb_first: bool = False
    unpack_lsb_first: bool = False
    # 3D images (GL 1.2): kept and queried; 3D uploads read consecutive images.
    pack_image_height: int = 0
    unpack_image_height: int = 0
    pack_skip_images: int = 0
    unpack_skip_images: int = 0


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
# The enables each texture unit has of its own; ``ctx.enabled`` keys them ``(unit, capability)``
# and answers the bare capability for the active unit.
TEXTURE_UNIT_CAPABILITIES = frozenset({
    gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_3D, gl.GL_TEXTURE_CUBE_MAP,
    gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R, gl.GL_TEXTURE_GEN_Q})


# --- per-fragment state of their own attribute groups ----------------------------------------------

@dataclass(frozen=True)
class HintState:
    """GL_HINT_BIT: every glHint target's mode, by target (all GL_DONT_CARE initially)."""

    modes: tuple[tuple[int, int], ...] = field(default_factory=lambda: tuple(
        (target, gl.GL_DONT_CARE) for target in HINT_TARGETS))

    def mode(self, target: int) -> int:
        return dict(self.modes)[int(target)]

    def with_mode(self, target: int, mode: int) -> HintState:
        return HintState(tuple((t, mode if t == target else m) for t, m in self.modes))


HINT_TARGETS = (
    gl.GL_PERSPECTIVE_CORRECTION_HINT, gl.GL_POINT_SMOOTH_HINT, gl.GL_LINE_SMOOTH_HINT,
    gl.GL_POLYGON_SMOOTH_HINT, gl.GL_FOG_HINT, gl.GL_GENERATE_MIPMAP_HINT, gl.GL_TEXTURE_COMPRESSION_HINT,
    gl.GL_FRAGMENT_SHADER_DERIVATIVE_HINT,
)


@dataclass(frozen=True)
class FogState:
    """GL_FOG_BIT (the enable lives in ``ctx.enabled``). The color is stored clamped to [0, 1],
    as a fixed-point color buffer uses it and Mesa reports it."""

    mode: int = gl.GL_EXP
    density: float = 1.0
    start: float = 0.0
    end: float = 1.0
    index: float = 0.0
    color: Vec4 = (0.0, 0.0, 0.0, 0.0)
    coord_src: int = gl.GL_FRAGMENT_DEPTH


@dataclass(frozen=True)
class StencilState:
    """GL_STENCIL_BUFFER_BIT (the enable lives in ``ctx.enabled``): the front face's function,
    reference, masks and operations, the back face's (``back_*``, GL 2.0's separate stencil), and
    the clear value. ``ref`` and ``clear`` are kept as given (queries clamp the reference to the
    buffer's range); the masks are GLuint."""

    func: int = gl.GL_ALWAYS
    ref: int = 0
    value_mask: int = STENCIL_MAX
    fail: int = gl.GL_KEEP
    depth_fail: int = gl.GL_KEEP
    depth_pass: int = gl.GL_KEEP
    write_mask: int = STENCIL_MAX
    back_func: int = gl.GL_ALWAYS
    back_ref: int = 0
    back_value_mask: int = STENCIL_MAX
    back_fail: int = gl.GL_KEEP
    back_depth_fail: int = gl.GL_KEEP
    back_depth_pass: int = gl.GL_KEEP
    back_write_mask: int = STENCIL_MAX
    clear: int = 0


@dataclass(frozen=True)
class AccumState:
    """GL_ACCUM_BUFFER_BIT: the clear value, clamped to [-1, 1]."""

    clear: Vec4 = (0.0, 0.0, 0.0, 0.0)


@dataclass(frozen=True)
class MultisampleState:
    """GL_MULTISAMPLE_BIT (the enables live in ``ctx.enabled``): glSampleCoverage's value and invert."""

    coverage_value: float = 1.0
    coverage_invert: bool = False


@dataclass(frozen=True)
class PolygonStippleState:
    """GL_POLYGON_STIPPLE_BIT: the 32 x 32 pattern, one 32-bit row per entry, bottom row first;
    bit 31 of a row is its leftmost pixel (the first bit of its first byte, as glPolygonStipple
    unpacks it with GL_UNPACK_LSB_FIRST false). All ones initially."""

    rows: tuple[int, ...] = (0xFFFFFFFF,) * 32
