"""Initial state of a fresh context, through every query entry point and return type."""

from __future__ import annotations

from typing import Any

from compat_tests.mesa import GLModule, SceneFunction, add_scene
from compat_tests.scenes.common import (
    FACES,
    GETTERS,
    LIGHT_MODEL_PNAMES,
    errors,
    light_state,
    material_state,
)

# Global state read with glGet{Float,Integer,Boolean,Double}v. GL_CURRENT_SECONDARY_COLOR is left
# out: PyOpenGL 3.1.10's size table lists it as 1 value (its _EXT alias overrides the core entry),
# so Mesa writes 4 values into a 1-value buffer and corrupts the heap.
STATE_PNAMES = (
    *LIGHT_MODEL_PNAMES,
    "GL_COLOR_MATERIAL_FACE", "GL_COLOR_MATERIAL_PARAMETER",
    "GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS",
    "GL_SHADE_MODEL", "GL_FRONT_FACE", "GL_CULL_FACE_MODE", "GL_MATRIX_MODE",
    "GL_MODELVIEW_STACK_DEPTH", "GL_PROJECTION_STACK_DEPTH", "GL_TEXTURE_STACK_DEPTH",
    "GL_ATTRIB_STACK_DEPTH",
    "GL_MAX_MODELVIEW_STACK_DEPTH", "GL_MAX_PROJECTION_STACK_DEPTH", "GL_MAX_TEXTURE_STACK_DEPTH",
    "GL_MAX_ATTRIB_STACK_DEPTH", "GL_MAX_LIGHTS", "GL_MAX_CLIP_PLANES",
    "GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_TEXTURE_MATRIX",
    "GL_TRANSPOSE_MODELVIEW_MATRIX", "GL_TRANSPOSE_PROJECTION_MATRIX", "GL_TRANSPOSE_TEXTURE_MATRIX",
)

# Capabilities: glIsEnabled, and glGetBooleanv/glGetIntegerv of the same enum.
CAPABILITIES = (
    "GL_LIGHTING", *(f"GL_LIGHT{i}" for i in range(8)), "GL_COLOR_MATERIAL", "GL_NORMALIZE",
    "GL_RESCALE_NORMAL", "GL_CULL_FACE", "GL_DITHER", "GL_MULTISAMPLE", "GL_DEPTH_TEST", "GL_BLEND",
    "GL_ALPHA_TEST", "GL_SCISSOR_TEST", "GL_STENCIL_TEST", "GL_FOG", "GL_TEXTURE_1D", "GL_TEXTURE_2D",
    "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T",
    "GL_TEXTURE_GEN_R", "GL_TEXTURE_GEN_Q", "GL_LINE_SMOOTH", "GL_POINT_SMOOTH",
    "GL_POLYGON_SMOOTH", "GL_LINE_STIPPLE", "GL_POLYGON_STIPPLE", "GL_POLYGON_OFFSET_FILL",
    "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT", "GL_COLOR_LOGIC_OP", "GL_INDEX_LOGIC_OP",
    "GL_AUTO_NORMAL", "GL_COLOR_SUM", "GL_POINT_SPRITE", "GL_VERTEX_PROGRAM_POINT_SIZE",
    "GL_VERTEX_PROGRAM_TWO_SIDE", "GL_SAMPLE_ALPHA_TO_COVERAGE", "GL_SAMPLE_ALPHA_TO_ONE",
    "GL_SAMPLE_COVERAGE", "GL_MAP1_VERTEX_3", "GL_MAP1_VERTEX_4", "GL_MAP2_VERTEX_3",
    "GL_MAP2_VERTEX_4", "GL_MAP1_NORMAL", "GL_MAP2_NORMAL", "GL_MAP1_COLOR_4", "GL_MAP2_COLOR_4",
    *(f"GL_CLIP_PLANE{i}" for i in range(6)),
)


def _light_defaults(index: int, integer: bool) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        return {"state": light_state(gl, index, integer), "errors": errors(gl)}

    return run


def _material_defaults(face: str, integer: bool) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        return {"state": material_state(gl, face, integer), "errors": errors(gl)}

    return run


def _state_default(pname: str, getter: str) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        return {"value": getattr(gl, getter)(getattr(gl, pname)), "errors": errors(gl)}

    return run


def _capability_default(cap: str) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        enum = getattr(gl, cap)
        return {"glIsEnabled": gl.glIsEnabled(enum), "glGetBooleanv": gl.glGetBooleanv(enum),
                "glGetIntegerv": gl.glGetIntegerv(enum), "errors": errors(gl)}

    return run


for _index in range(8):
    add_scene(f"default_light_fv-GL_LIGHT{_index}", _light_defaults(_index, integer=False))
    add_scene(f"default_light_iv-GL_LIGHT{_index}", _light_defaults(_index, integer=True))
for _face in FACES:
    add_scene(f"default_material_fv-{_face}", _material_defaults(_face, integer=False))
    add_scene(f"default_material_iv-{_face}", _material_defaults(_face, integer=True))
for _pname in STATE_PNAMES:
    for _getter in GETTERS:
        add_scene(f"default_state-{_getter}-{_pname}", _state_default(_pname, _getter))
for _cap in CAPABILITIES:
    add_scene(f"default_enable-{_cap}", _capability_default(_cap))
