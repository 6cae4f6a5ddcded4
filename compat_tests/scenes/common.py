"""Helpers scenes share: GL parameter names and readers of whole state blocks.

Constants are named as strings and looked up on the ``gl`` module a scene receives, so scene
modules import neither ``OpenGL`` nor ``fixedgl``. None of these helpers may be called between
glBegin and glEnd (they query state).
"""

from __future__ import annotations

from typing import Any

from compat_tests.mesa import GLModule

LIGHT_PNAMES = (
    "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION",
    "GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION",
    "GL_QUADRATIC_ATTENUATION",
)
MATERIAL_PNAMES = ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_SHININESS",
                   "GL_COLOR_INDEXES")
MATERIAL_COLOR_PNAMES = ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION")
LIGHT_MODEL_PNAMES = ("GL_LIGHT_MODEL_AMBIENT", "GL_LIGHT_MODEL_LOCAL_VIEWER",
                      "GL_LIGHT_MODEL_TWO_SIDE", "GL_LIGHT_MODEL_COLOR_CONTROL")
GETTERS = ("glGetFloatv", "glGetIntegerv", "glGetBooleanv", "glGetDoublev")
FACES = ("GL_FRONT", "GL_BACK")
MATRIX_MODES = ("GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE")
STACK_DEPTH_PNAMES = {"GL_MODELVIEW": "GL_MODELVIEW_STACK_DEPTH",
                      "GL_PROJECTION": "GL_PROJECTION_STACK_DEPTH",
                      "GL_TEXTURE": "GL_TEXTURE_STACK_DEPTH"}
MATRIX_PNAMES = {"GL_MODELVIEW": "GL_MODELVIEW_MATRIX", "GL_PROJECTION": "GL_PROJECTION_MATRIX",
                 "GL_TEXTURE": "GL_TEXTURE_MATRIX"}
# Capabilities whose enable state the lighting, enable and transform attribute groups cover.
LIGHTING_ENABLES = ("GL_LIGHTING", "GL_COLOR_MATERIAL", *(f"GL_LIGHT{i}" for i in range(8)))
OTHER_ENABLES = ("GL_NORMALIZE", "GL_RESCALE_NORMAL", "GL_CULL_FACE", "GL_DITHER", "GL_DEPTH_TEST",
                 "GL_BLEND")

ERROR_NAMES = ("GL_NO_ERROR", "GL_INVALID_ENUM", "GL_INVALID_VALUE", "GL_INVALID_OPERATION",
               "GL_STACK_OVERFLOW", "GL_STACK_UNDERFLOW", "GL_OUT_OF_MEMORY")


def errors(gl: GLModule, limit: int = 8) -> list[str]:
    """Read the error flag until it is clear: the recorded errors, by name (Mesa keeps one)."""
    names = {int(getattr(gl, name)): name for name in ERROR_NAMES}
    found: list[str] = []
    for _ in range(limit):
        code = int(gl.glGetError())
        if code == 0:
            break
        found.append(names.get(code, hex(code)))
    return found


def light(gl: GLModule, index: int) -> Any:
    return gl.GL_LIGHT0 + index


def light_state(gl: GLModule, index: int, integer: bool = False) -> dict[str, Any]:
    """Every parameter of light ``index``, via glGetLightfv (or glGetLightiv)."""
    get = gl.glGetLightiv if integer else gl.glGetLightfv
    return {p: get(light(gl, index), getattr(gl, p)) for p in LIGHT_PNAMES}


def material_state(gl: GLModule, face: str, integer: bool = False) -> dict[str, Any]:
    """Every parameter of the ``face`` material, via glGetMaterialfv (or glGetMaterialiv)."""
    get = gl.glGetMaterialiv if integer else gl.glGetMaterialfv
    return {p: get(getattr(gl, face), getattr(gl, p)) for p in MATERIAL_PNAMES}


def materials(gl: GLModule) -> dict[str, Any]:
    return {face: material_state(gl, face) for face in FACES}


def get(gl: GLModule, pname: str, getter: str = "glGetFloatv") -> Any:
    return getattr(gl, getter)(getattr(gl, pname))


def enables(gl: GLModule, caps: tuple[str, ...] = LIGHTING_ENABLES + OTHER_ENABLES) -> dict[str, Any]:
    return {cap: gl.glIsEnabled(getattr(gl, cap)) for cap in caps}


def lighting_state(gl: GLModule) -> dict[str, Any]:
    """The whole GL_LIGHTING_BIT group (as floats) plus the lighting enables."""
    return {
        "lights": [light_state(gl, i) for i in range(8)],
        "materials": materials(gl),
        "model": {p: get(gl, p) for p in LIGHT_MODEL_PNAMES},
        "color_material": [get(gl, "GL_COLOR_MATERIAL_FACE", "glGetIntegerv"),
                           get(gl, "GL_COLOR_MATERIAL_PARAMETER", "glGetIntegerv")],
        "shade_model": get(gl, "GL_SHADE_MODEL", "glGetIntegerv"),
        "enables": enables(gl, LIGHTING_ENABLES),
    }


def current_state(gl: GLModule) -> dict[str, Any]:
    return {"color": get(gl, "GL_CURRENT_COLOR"), "normal": get(gl, "GL_CURRENT_NORMAL")}


def stack_depths(gl: GLModule) -> dict[str, Any]:
    return {mode: get(gl, pname, "glGetIntegerv") for mode, pname in STACK_DEPTH_PNAMES.items()}


def matrices(gl: GLModule) -> dict[str, Any]:
    return {mode: get(gl, pname) for mode, pname in MATRIX_PNAMES.items()}
