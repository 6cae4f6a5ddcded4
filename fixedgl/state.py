"""The GL state records that lighting reads, with the specification's defaults in one place.

Each block is an immutable record (values as float64 tuples). An entry point replaces a record
instead of editing it, so ``glPushAttrib`` saves references, the evaluator reads a consistent
snapshot, and records can serve directly as cache keys. Defaults are GL 2.1 Table 2.10 / 6.x.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import NamedTuple

from fixedgl import constants as gl
from fixedgl import extensions as ext

Vec3 = tuple[float, float, float]
Vec4 = tuple[float, float, float, float]

MAX_LIGHTS = 8
MAX_CLIP_PLANES = 8  # Mesa 22.3's value
MAX_SHININESS = 128.0
MAX_SPOT_EXPONENT = 128.0
MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 32
MAX_TEXTURE_STACK_DEPTH = 10
MAX_TEXTURE_UNITS = 8  # fixed-function units (GL_MAX_TEXTURE_UNITS), as Mesa llvmpipe reports
MAX_ATTRIB_STACK_DEPTH = 16

BLACK: Vec4 = (0.0, 0.0, 0.0, 1.0)
WHITE: Vec4 = (1.0, 1.0, 1.0, 1.0)


@dataclass(frozen=True)
class LightState:
    """One light source. ``position`` and ``spot_direction`` are in eye coordinates."""

    ambient: Vec4 = BLACK
    diffuse: Vec4 = BLACK
    specular: Vec4 = BLACK
    position: Vec4 = (0.0, 0.0, 1.0, 0.0)
    spot_direction: Vec3 = (0.0, 0.0, -1.0)
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0
    constant_attenuation: float = 1.0
    linear_attenuation: float = 0.0
    quadratic_attenuation: float = 0.0
    # fixedgl extensions (fixedgl.extensions): the falloff and its radius; GL's by default.
    attenuation_model: int = ext.FIXEDGL_ATTENUATION_GL
    attenuation_radius: float = ext.DEFAULT_ATTENUATION_RADIUS

    @property
    def directional(self) -> bool:
        return self.position[3] == 0.0

    @property
    def is_spot(self) -> bool:
        return self.spot_cutoff != 180.0

    @property
    def attenuation(self) -> Vec3:
        return (self.constant_attenuation, self.linear_attenuation, self.quadratic_attenuation)


def default_light(index: int) -> LightState:
    """LIGHT0 is white; the other lights have black diffuse and specular."""
    return LightState(diffuse=WHITE, specular=WHITE) if index == 0 else LightState()


@dataclass(frozen=True)
class MaterialState:
    """The material of one face."""

    ambient: Vec4 = (0.2, 0.2, 0.2, 1.0)
    diffuse: Vec4 = (0.8, 0.8, 0.8, 1.0)
    specular: Vec4 = BLACK
    emission: Vec4 = BLACK
    shininess: float = 0.0
    color_indexes: Vec3 = (0.0, 1.0, 1.0)


@dataclass(frozen=True)
class LightModelState:
    ambient: Vec4 = (0.2, 0.2, 0.2, 1.0)
    local_viewer: bool = False
    two_side: bool = False
    color_control: int = gl.GL_SINGLE_COLOR
    specular_model: int = ext.FIXEDGL_BLINN_PHONG  # a fixedgl extension (fixedgl.extensions)

    @property
    def separate_specular(self) -> bool:
        return self.color_control == gl.GL_SEPARATE_SPECULAR_COLOR

    @property
    def phong(self) -> bool:
        return self.specular_model == ext.FIXEDGL_PHONG


# Material terms ``glColorMaterial`` can make follow the current color, by mode.
COLOR_MATERIAL_TERMS: dict[int, tuple[str, ...]] = {
    gl.GL_AMBIENT: ("ambient",),
    gl.GL_DIFFUSE: ("diffuse",),
    gl.GL_SPECULAR: ("specular",),
    gl.GL_EMISSION: ("emission",),
    gl.GL_AMBIENT_AND_DIFFUSE: ("ambient", "diffuse"),
}
FACES: dict[int, tuple[str, ...]] = {
    gl.GL_FRONT: ("front",),
    gl.GL_BACK: ("back",),
    gl.GL_FRONT_AND_BACK: ("front", "back"),
}


@dataclass(frozen=True)
class ColorMaterialState:
    face: int = gl.GL_FRONT_AND_BACK
    mode: int = gl.GL_AMBIENT_AND_DIFFUSE

    def tracked(self, face: str) -> tuple[str, ...]:
        """The material terms of ``face`` ("front"/"back") that follow the current color."""
        return COLOR_MATERIAL_TERMS[self.mode] if face in FACES[self.face] else ()


class CurrentState(NamedTuple):
    """Current vertex attributes (GL_CURRENT_BIT). A named tuple: glVertex records one per vertex,
    and glColor / glNormal replace it, so it must be cheap to make (``_replace``)."""

    color: Vec4 = WHITE
    secondary_color: Vec4 = BLACK
    normal: Vec3 = (0.0, 0.0, 1.0)
    texture_coords: Vec4 = (0.0, 0.0, 0.0, 1.0)
    edge_flag: bool = True
    # The current texture coordinates of units 1, 2, ... (glMultiTexCoord); unit 0's are above.
    other_texture_coords: tuple[Vec4, ...] = ((0.0, 0.0, 0.0, 1.0),) * (MAX_TEXTURE_UNITS - 1)
    fog_coord: float = 0.0
    index: float = 1.0

    # ``_replace`` for the attributes set per vertex, at a fraction of its cost.
    def with_color(self, color: Vec4) -> CurrentState:
        return tuple.__new__(CurrentState, (color, *self[1:]))

    def with_normal(self, normal: Vec3) -> CurrentState:
        return tuple.__new__(CurrentState, (*self[:2], normal, *self[3:]))

    def with_texture_coords(self, coords: Vec4) -> CurrentState:
        return tuple.__new__(CurrentState, (*self[:3], coords, *self[4:]))


# Capabilities glEnable accepts and their initial values. Those not listed here are GL_INVALID_ENUM.
CAPABILITIES: dict[int, bool] = {
    cap: False
    for cap in (
        gl.GL_LIGHTING, gl.GL_COLOR_MATERIAL, gl.GL_NORMALIZE, gl.GL_RESCALE_NORMAL,
        gl.GL_CULL_FACE, gl.GL_DEPTH_TEST, gl.GL_BLEND, gl.GL_ALPHA_TEST, gl.GL_SCISSOR_TEST,
        gl.GL_STENCIL_TEST, gl.GL_FOG, gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_3D,
        gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R,
        gl.GL_TEXTURE_GEN_Q, gl.GL_LINE_SMOOTH, gl.GL_POINT_SMOOTH, gl.GL_POLYGON_SMOOTH,
        gl.GL_LINE_STIPPLE, gl.GL_POLYGON_STIPPLE, gl.GL_POLYGON_OFFSET_FILL,
        gl.GL_POLYGON_OFFSET_LINE, gl.GL_POLYGON_OFFSET_POINT, gl.GL_COLOR_LOGIC_OP,
        gl.GL_INDEX_LOGIC_OP, gl.GL_AUTO_NORMAL, gl.GL_COLOR_SUM, gl.GL_POINT_SPRITE,
        gl.GL_VERTEX_PROGRAM_POINT_SIZE, gl.GL_VERTEX_PROGRAM_TWO_SIDE,
        gl.GL_SAMPLE_ALPHA_TO_COVERAGE, gl.GL_SAMPLE_ALPHA_TO_ONE, gl.GL_SAMPLE_COVERAGE,
        # The evaluators' maps (GL_MAP1_* and GL_MAP2_*: every glMap target).
        *(getattr(gl, f"GL_MAP{n}_{target}") for n in (1, 2) for target in (
            "VERTEX_3", "VERTEX_4", "INDEX", "COLOR_4", "NORMAL", "TEXTURE_COORD_1", "TEXTURE_COORD_2",
            "TEXTURE_COORD_3", "TEXTURE_COORD_4")),
        *(gl.GL_LIGHT0 + i for i in range(MAX_LIGHTS)),
        *(gl.GL_CLIP_PLANE0 + i for i in range(MAX_CLIP_PLANES)),
        gl.GL_RASTERIZER_DISCARD,
    )
} | {gl.GL_DITHER: True, gl.GL_MULTISAMPLE: True}
# GL 3.0's enable, which Mesa's compatibility contexts accept: primitives go through the vertex
# pipeline (and into feedback or selection) but nothing reaches the framebuffer, nor do glClear,
# glAccum and the pixel rectangles. No glPushAttrib bit saves it (Mesa 22.3 does not).
UNSAVED_CAPABILITIES = frozenset({gl.GL_RASTERIZER_DISCARD})

LIGHTING_CAPABILITIES = frozenset(
    {gl.GL_LIGHTING, gl.GL_COLOR_MATERIAL, *(gl.GL_LIGHT0 + i for i in range(MAX_LIGHTS))}
)
TRANSFORM_CAPABILITIES = frozenset(
    {gl.GL_NORMALIZE, gl.GL_RESCALE_NORMAL, *(gl.GL_CLIP_PLANE0 + i for i in range(MAX_CLIP_PLANES))}
)
# The enables the per-vertex lighting result reads (the others only matter after it); changing
# one bumps the context's version.
LIGHTING_INPUT_CAPABILITIES = tuple(sorted(LIGHTING_CAPABILITIES | {gl.GL_NORMALIZE, gl.GL_RESCALE_NORMAL}))
POLYGON_CAPABILITIES = frozenset(
    {gl.GL_CULL_FACE, gl.GL_POLYGON_SMOOTH, gl.GL_POLYGON_STIPPLE, gl.GL_POLYGON_OFFSET_FILL,
     gl.GL_POLYGON_OFFSET_LINE, gl.GL_POLYGON_OFFSET_POINT}
)


@dataclass(frozen=True)
class PolygonState:
    """GL_POLYGON_BIT but its enables: winding, culling, polygon modes and glPolygonOffset's."""

    front_face: int = gl.GL_CCW
    cull_face_mode: int = gl.GL_BACK
    front_mode: int = gl.GL_FILL
    back_mode: int = gl.GL_FILL
    offset_factor: float = 0.0
    offset_units: float = 0.0


@dataclass(frozen=True)
class LightingState:
    """Everything the lighting equation reads, as one snapshot.

    Immutable like the records inside it: a change replaces ``ctx.lighting`` as a whole, which is
    the one place the context's version (:attr:`fixedgl.context.Context.version`) is bumped for it.
    """

    lights: tuple[LightState, ...] = field(
        default_factory=lambda: tuple(default_light(i) for i in range(MAX_LIGHTS)))
    front: MaterialState = field(default_factory=MaterialState)
    back: MaterialState = field(default_factory=MaterialState)
    model: LightModelState = field(default_factory=LightModelState)
    color_material: ColorMaterialState = field(default_factory=ColorMaterialState)
    shade_model: int = gl.GL_SMOOTH

    def with_light(self, index: int, **changes: object) -> LightingState:
        """This state with light ``index`` changed."""
        lights = list(self.lights)
        lights[index] = replace(lights[index], **changes)
        return replace(self, lights=tuple(lights))
