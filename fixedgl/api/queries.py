"""glGet{Booleanv,Integerv,Floatv,Doublev} and glGetError.

``QUERIES`` maps each pname to a reader of the context and the rule for turning its values into
integers (GL 2.1 section 6.1.2, as Mesa 22.3 applies it). The table below holds the core state;
an area with state of its own (fog, stencil, pixel transfer, ...) keeps its rows beside its entry
points, in a ``QUERIES`` dict of the same shape, and is merged in at the end of this module.
Results come back as PyOpenGL returns them: a numpy scalar for one value, an array for several,
a 4x4 array for matrices (element [i][j] is column i, row j, i.e. GL's column-major memory).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl import extensions as ext
from fixedgl.api import accum, fog, framebuffer, hints, pixels, raster_pos, rasterization, stencil
from fixedgl.api.arrays import QUERIES as ARRAY_QUERIES
from fixedgl.api.buffers import QUERIES as BUFFER_QUERIES
from fixedgl.api.client_attrib import QUERIES as CLIENT_ATTRIB_QUERIES
from fixedgl.api.compressed_textures import QUERIES as COMPRESSED_TEXTURE_QUERIES
from fixedgl.api.current import QUERIES as CURRENT_QUERIES
from fixedgl.api.evaluators import QUERIES as EVALUATOR_QUERIES
from fixedgl.api.multitexture import QUERIES as MULTITEXTURE_QUERIES
from fixedgl.api.textures import QUERIES as TEXTURE_QUERIES
from fixedgl.api.viewport import MAX_VIEWPORT_DIMS
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum
from fixedgl.pipeline.state import MAX_LIST_NESTING, MAX_NAME_STACK_DEPTH
from fixedgl.raster.state import (
    COLOR_BITS,
    DEPTH_BITS,
    LINE_WIDTH_RANGE,
    MAX_ELEMENTS,
    MAX_TEXTURE_SIZE,
    POINT_SIZE_RANGE,
    SIZE_GRANULARITY,
    SUBPIXEL_BITS,
)
from fixedgl.state import (
    CAPABILITIES,
    MAX_ATTRIB_STACK_DEPTH,
    MAX_CLIP_PLANES,
    MAX_LIGHTS,
    MAX_MODELVIEW_STACK_DEPTH,
    MAX_PROJECTION_STACK_DEPTH,
    MAX_TEXTURE_STACK_DEPTH,
)

__all__ = ["glGetBooleanv", "glGetDoublev", "glGetError", "glGetFloatv", "glGetIntegerv"]

Reader = Callable[[Context], Any]
# Integer conversions by kind. "mapped": colors/normals/matrices (Mesa's FLOAT_TO_INT);
# "rounded": other floats; "exact": values that already are integers (enums, counts, booleans);
# "integer": integer state beyond float32's precision (masks, clear values), GLuint saturated.
TO_INT = {
    "mapped": convert.float_to_int_mapped,
    "rounded": convert.float_to_int_rounded,
    "exact": convert.float_to_int_truncated,
    "integer": convert.integer_to_int,
}


def _matrix(mode: int, transpose: bool = False) -> Reader:
    def read(ctx: Context) -> np.ndarray:
        m = ctx.stacks[mode].top
        return m if transpose else m.T  # GL memory order is column-major

    return read


QUERIES: dict[int, tuple[Reader, str]] = {
    gl.GL_CURRENT_COLOR: (lambda c: c.current.color, "mapped"),
    gl.GL_CURRENT_SECONDARY_COLOR: (lambda c: c.current.secondary_color, "mapped"),
    gl.GL_CURRENT_NORMAL: (lambda c: c.current.normal, "mapped"),
    gl.GL_CURRENT_TEXTURE_COORDS: (lambda c: c.current.texture_coords, "rounded"),
    gl.GL_LIGHT_MODEL_AMBIENT: (lambda c: c.lighting.model.ambient, "mapped"),
    gl.GL_LIGHT_MODEL_LOCAL_VIEWER: (lambda c: c.lighting.model.local_viewer, "exact"),
    gl.GL_LIGHT_MODEL_TWO_SIDE: (lambda c: c.lighting.model.two_side, "exact"),
    gl.GL_LIGHT_MODEL_COLOR_CONTROL: (lambda c: c.lighting.model.color_control, "exact"),
    ext.FIXEDGL_SPECULAR_MODEL: (lambda c: c.lighting.model.specular_model, "exact"),  # an extension
    gl.GL_COLOR_MATERIAL_FACE: (lambda c: c.lighting.color_material.face, "exact"),
    gl.GL_COLOR_MATERIAL_PARAMETER: (lambda c: c.lighting.color_material.mode, "exact"),
    gl.GL_SHADE_MODEL: (lambda c: c.lighting.shade_model, "exact"),
    gl.GL_FRONT_FACE: (lambda c: c.polygon.front_face, "exact"),
    gl.GL_CULL_FACE_MODE: (lambda c: c.polygon.cull_face_mode, "exact"),
    gl.GL_MATRIX_MODE: (lambda c: c.matrix_mode, "exact"),
    gl.GL_MODELVIEW_MATRIX: (_matrix(gl.GL_MODELVIEW), "mapped"),
    gl.GL_PROJECTION_MATRIX: (_matrix(gl.GL_PROJECTION), "mapped"),
    gl.GL_TEXTURE_MATRIX: (_matrix(gl.GL_TEXTURE), "mapped"),
    gl.GL_TRANSPOSE_MODELVIEW_MATRIX: (_matrix(gl.GL_MODELVIEW, True), "mapped"),
    gl.GL_TRANSPOSE_PROJECTION_MATRIX: (_matrix(gl.GL_PROJECTION, True), "mapped"),
    gl.GL_TRANSPOSE_TEXTURE_MATRIX: (_matrix(gl.GL_TEXTURE, True), "mapped"),
    gl.GL_MODELVIEW_STACK_DEPTH: (lambda c: c.stacks[gl.GL_MODELVIEW].depth, "exact"),
    gl.GL_PROJECTION_STACK_DEPTH: (lambda c: c.stacks[gl.GL_PROJECTION].depth, "exact"),
    gl.GL_TEXTURE_STACK_DEPTH: (lambda c: c.stacks[gl.GL_TEXTURE].depth, "exact"),
    gl.GL_ATTRIB_STACK_DEPTH: (lambda c: len(c.attrib_stack), "exact"),
    gl.GL_MAX_MODELVIEW_STACK_DEPTH: (lambda c: MAX_MODELVIEW_STACK_DEPTH, "exact"),
    gl.GL_MAX_PROJECTION_STACK_DEPTH: (lambda c: MAX_PROJECTION_STACK_DEPTH, "exact"),
    gl.GL_MAX_TEXTURE_STACK_DEPTH: (lambda c: MAX_TEXTURE_STACK_DEPTH, "exact"),
    gl.GL_MAX_ATTRIB_STACK_DEPTH: (lambda c: MAX_ATTRIB_STACK_DEPTH, "exact"),
    gl.GL_MAX_LIGHTS: (lambda c: MAX_LIGHTS, "exact"),
    gl.GL_MAX_CLIP_PLANES: (lambda c: MAX_CLIP_PLANES, "exact"),
    gl.GL_VIEWPORT: (lambda c: (c.viewport.x, c.viewport.y, c.viewport.width, c.viewport.height), "exact"),
    gl.GL_MAX_VIEWPORT_DIMS: (lambda c: MAX_VIEWPORT_DIMS, "exact"),
    gl.GL_DEPTH_RANGE: (lambda c: (c.viewport.near, c.viewport.far), "mapped"),
    gl.GL_RENDER_MODE: (lambda c: c.render_mode, "exact"),
    gl.GL_FEEDBACK_BUFFER_SIZE: (lambda c: c.feedback.size, "exact"),
    gl.GL_FEEDBACK_BUFFER_TYPE: (lambda c: c.feedback.type, "exact"),
    gl.GL_SELECTION_BUFFER_SIZE: (lambda c: c.selection.size, "exact"),
    gl.GL_NAME_STACK_DEPTH: (lambda c: len(c.selection.names), "exact"),
    gl.GL_MAX_NAME_STACK_DEPTH: (lambda c: MAX_NAME_STACK_DEPTH, "exact"),
    gl.GL_LIST_BASE: (lambda c: c.lists.base, "exact"),
    gl.GL_LIST_INDEX: (lambda c: c.lists.compiling_name, "exact"),
    gl.GL_LIST_MODE: (lambda c: c.lists.compiling.mode if c.lists.compiling else 0, "exact"),
    gl.GL_MAX_LIST_NESTING: (lambda c: MAX_LIST_NESTING, "exact"),
    gl.GL_EDGE_FLAG: (lambda c: c.current.edge_flag, "exact"),
    gl.GL_POLYGON_MODE: (lambda c: (c.polygon.front_mode, c.polygon.back_mode), "exact"),
    **{cap: ((lambda c, cap=cap: c.arrays.by_capability()[cap].enabled), "exact")
       for cap in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_COLOR_ARRAY, gl.GL_TEXTURE_COORD_ARRAY,
                   gl.GL_EDGE_FLAG_ARRAY)},
    # Rasterizer, framebuffer and texture state (fixedgl.raster.state).
    gl.GL_COLOR_CLEAR_VALUE: (lambda c: c.color_buffer.clear_color, "mapped"),
    gl.GL_COLOR_WRITEMASK: (lambda c: c.color_buffer.color_mask, "exact"),
    gl.GL_ALPHA_TEST_FUNC: (lambda c: c.color_buffer.alpha_func, "exact"),
    gl.GL_ALPHA_TEST_REF: (lambda c: c.color_buffer.alpha_ref, "mapped"),
    gl.GL_BLEND_COLOR: (lambda c: c.color_buffer.blend_color, "mapped"),
    gl.GL_DEPTH_CLEAR_VALUE: (lambda c: c.depth_buffer.clear, "mapped"),
    gl.GL_DEPTH_FUNC: (lambda c: c.depth_buffer.func, "exact"),
    gl.GL_DEPTH_WRITEMASK: (lambda c: c.depth_buffer.mask, "exact"),
    gl.GL_SCISSOR_BOX: (lambda c: c.scissor.box, "exact"),
    gl.GL_POINT_SIZE: (lambda c: c.point.size, "rounded"),
    gl.GL_POINT_SIZE_RANGE: (lambda c: POINT_SIZE_RANGE, "rounded"),
    gl.GL_POINT_SIZE_GRANULARITY: (lambda c: SIZE_GRANULARITY, "rounded"),
    gl.GL_ALIASED_POINT_SIZE_RANGE: (lambda c: POINT_SIZE_RANGE, "rounded"),
    gl.GL_LINE_WIDTH: (lambda c: c.line.width, "rounded"),
    gl.GL_LINE_WIDTH_RANGE: (lambda c: LINE_WIDTH_RANGE, "rounded"),
    gl.GL_LINE_WIDTH_GRANULARITY: (lambda c: SIZE_GRANULARITY, "rounded"),
    gl.GL_ALIASED_LINE_WIDTH_RANGE: (lambda c: LINE_WIDTH_RANGE, "rounded"),
    gl.GL_MAX_TEXTURE_SIZE: (lambda c: MAX_TEXTURE_SIZE, "exact"),
    **{pname: ((lambda c, field=field: getattr(c.pixel_store, field)), "exact")
       for pname, field in (framebuffer.PIXEL_STORE | framebuffer.PIXEL_STORE_FLAGS).items()},
    **{bits: ((lambda c: COLOR_BITS), "exact")
       for bits in (gl.GL_RED_BITS, gl.GL_GREEN_BITS, gl.GL_BLUE_BITS, gl.GL_ALPHA_BITS)},
    gl.GL_DEPTH_BITS: (lambda c: DEPTH_BITS, "exact"),
    gl.GL_DOUBLEBUFFER: (lambda c: c.double_buffered, "exact"),
    gl.GL_RGBA_MODE: (lambda c: True, "exact"),
    gl.GL_INDEX_MODE: (lambda c: False, "exact"),
    gl.GL_STEREO: (lambda c: False, "exact"),
    gl.GL_INDEX_BITS: (lambda c: 0, "exact"),
    gl.GL_SUBPIXEL_BITS: (lambda c: SUBPIXEL_BITS, "exact"),
    gl.GL_SMOOTH_POINT_SIZE_RANGE: (lambda c: POINT_SIZE_RANGE, "rounded"),
    gl.GL_SMOOTH_POINT_SIZE_GRANULARITY: (lambda c: SIZE_GRANULARITY, "rounded"),
    gl.GL_SMOOTH_LINE_WIDTH_RANGE: (lambda c: LINE_WIDTH_RANGE, "rounded"),
    gl.GL_SMOOTH_LINE_WIDTH_GRANULARITY: (lambda c: SIZE_GRANULARITY, "rounded"),
    gl.GL_MAX_ELEMENTS_VERTICES: (lambda c: MAX_ELEMENTS, "exact"),
    gl.GL_MAX_ELEMENTS_INDICES: (lambda c: MAX_ELEMENTS, "exact"),
} | {cap: ((lambda c, cap=cap: c.enabled[cap]), "exact") for cap in CAPABILITIES}

# The areas' own tables (each a dict pname -> (reader, integer rule), like the one above).
AREA_QUERIES: tuple[dict[int, tuple[Reader, str]], ...] = (
    EVALUATOR_QUERIES,
    ARRAY_QUERIES, BUFFER_QUERIES, CLIENT_ATTRIB_QUERIES, CURRENT_QUERIES, TEXTURE_QUERIES,
    MULTITEXTURE_QUERIES, COMPRESSED_TEXTURE_QUERIES,
    hints.QUERIES, fog.QUERIES, stencil.QUERIES, accum.QUERIES, framebuffer.QUERIES, rasterization.QUERIES,
    pixels.QUERIES, raster_pos.QUERIES)
for _table in AREA_QUERIES:
    QUERIES.update(_table)


def _read(ctx: Context, pname: int) -> tuple[np.ndarray, str]:
    entry = QUERIES.get(pname)
    if entry is None:
        raise invalid_enum(f"{pname!r} is not a state glGet knows")
    reader, int_kind = entry
    return np.asarray(reader(ctx), dtype=np.float64), int_kind


def _result(values: np.ndarray, dtype: type) -> Any:
    values = values.astype(dtype)
    return values.reshape(-1)[0] if values.size == 1 else values


@entry_point(listable=False)
def glGetFloatv(ctx: Context, pname: int) -> Any:
    values, _ = _read(ctx, pname)
    return _result(values, np.float32)


@entry_point(listable=False)
def glGetDoublev(ctx: Context, pname: int) -> Any:
    values, _ = _read(ctx, pname)
    return _result(values, np.float64)


@entry_point(listable=False)
def glGetIntegerv(ctx: Context, pname: int) -> Any:
    values, int_kind = _read(ctx, pname)
    return _result(TO_INT[int_kind](values), np.int32)


@entry_point(listable=False)
def glGetBooleanv(ctx: Context, pname: int) -> Any:
    values, _ = _read(ctx, pname)
    return _result(values != 0, np.uint8)


@entry_point(on_error=gl.GL_NO_ERROR, listable=False)
def glGetError(ctx: Context) -> int:
    """Return and clear the error flag (only meaningful with error checking off)."""
    return convert.named(ctx.errors.take(), ERROR_CODES)


ERROR_CODES = (gl.GL_NO_ERROR, gl.GL_INVALID_ENUM, gl.GL_INVALID_VALUE, gl.GL_INVALID_OPERATION,
               gl.GL_STACK_OVERFLOW, gl.GL_STACK_UNDERFLOW, gl.GL_OUT_OF_MEMORY)
