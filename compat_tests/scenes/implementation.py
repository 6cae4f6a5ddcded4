"""Implementation-dependent values and framebuffer sizes (GL 2.1 tables 6.46-6.49), and GL_LIST_BIT.

A legacy program reads these to size its buffers (GL_MAX_TEXTURE_SIZE, GL_MAX_TEXTURE_UNITS,
GL_MAX_EVAL_ORDER ...) or to decide what to draw (GL_STENCIL_BITS, GL_ACCUM_RED_BITS,
GL_RGBA_MODE); each must give Mesa's value through every getter. The Mesa context is the one the
runner makes (24-bit depth, 8-bit stencil, 16-bit accumulation, single-buffered, no multisample).
"""

from __future__ import annotations

from typing import Any

from compat_tests.mesa import GLModule, add_scene
from compat_tests.scenes.common import GETTERS, errors, get

LIMITS = (
    "GL_MAX_LIGHTS", "GL_MAX_CLIP_PLANES", "GL_MAX_MODELVIEW_STACK_DEPTH",
    "GL_MAX_PROJECTION_STACK_DEPTH", "GL_MAX_TEXTURE_STACK_DEPTH", "GL_SUBPIXEL_BITS",
    "GL_MAX_3D_TEXTURE_SIZE", "GL_MAX_TEXTURE_SIZE", "GL_MAX_CUBE_MAP_TEXTURE_SIZE",
    "GL_MAX_TEXTURE_LOD_BIAS", "GL_MAX_PIXEL_MAP_TABLE", "GL_MAX_NAME_STACK_DEPTH",
    "GL_MAX_LIST_NESTING", "GL_MAX_EVAL_ORDER", "GL_MAX_VIEWPORT_DIMS", "GL_MAX_ATTRIB_STACK_DEPTH",
    "GL_MAX_CLIENT_ATTRIB_STACK_DEPTH", "GL_MAX_ELEMENTS_INDICES", "GL_MAX_ELEMENTS_VERTICES",
    "GL_MAX_TEXTURE_UNITS", "GL_ALIASED_POINT_SIZE_RANGE", "GL_SMOOTH_POINT_SIZE_RANGE",
    "GL_SMOOTH_POINT_SIZE_GRANULARITY", "GL_ALIASED_LINE_WIDTH_RANGE", "GL_SMOOTH_LINE_WIDTH_RANGE",
    "GL_SMOOTH_LINE_WIDTH_GRANULARITY", "GL_POINT_SIZE_RANGE", "GL_POINT_SIZE_GRANULARITY",
    "GL_LINE_WIDTH_RANGE", "GL_LINE_WIDTH_GRANULARITY", "GL_SAMPLE_BUFFERS", "GL_SAMPLES",
    "GL_NUM_COMPRESSED_TEXTURE_FORMATS",
)
FRAMEBUFFER = (
    "GL_RGBA_MODE", "GL_INDEX_MODE", "GL_DOUBLEBUFFER", "GL_STEREO", "GL_AUX_BUFFERS",
    "GL_RED_BITS", "GL_GREEN_BITS", "GL_BLUE_BITS", "GL_ALPHA_BITS", "GL_INDEX_BITS",
    "GL_DEPTH_BITS", "GL_STENCIL_BITS", "GL_ACCUM_RED_BITS", "GL_ACCUM_GREEN_BITS",
    "GL_ACCUM_BLUE_BITS", "GL_ACCUM_ALPHA_BITS",
)


def _values(names: tuple[str, ...], getter: str) -> Any:
    def run(gl: GLModule) -> Any:
        values = {}
        for name in names:
            values[name] = get(gl, name, getter)
            values[name + " errors"] = errors(gl)
        return values

    return run


def list_bit(gl: GLModule) -> Any:
    """GL_LIST_BIT saves and restores the list base (and nothing else)."""
    gl.glListBase(7)
    gl.glPushAttrib(gl.GL_LIST_BIT)
    gl.glListBase(300)
    gl.glShadeModel(gl.GL_FLAT)
    inside = get(gl, "GL_LIST_BASE", "glGetIntegerv")
    gl.glPopAttrib()
    return {"inside": inside, "after": get(gl, "GL_LIST_BASE", "glGetIntegerv"),
            "shade model": get(gl, "GL_SHADE_MODEL", "glGetIntegerv"), "errors": errors(gl)}


def list_bit_all_attrib_bits(gl: GLModule) -> Any:
    """GL_ALL_ATTRIB_BITS includes the list base."""
    gl.glListBase(11)
    gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    gl.glListBase(12)
    gl.glPopAttrib()
    return {"after": get(gl, "GL_LIST_BASE", "glGetIntegerv"), "errors": errors(gl)}


for _getter in GETTERS:
    add_scene(f"implementation_limits_{_getter}", _values(LIMITS, _getter))
    add_scene(f"implementation_framebuffer_{_getter}", _values(FRAMEBUFFER, _getter))
add_scene("attrib_list_bit", list_bit)
add_scene("attrib_list_bit_all", list_bit_all_attrib_bits)
