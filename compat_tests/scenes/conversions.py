"""Integer and scalar forms of the setters, and the conversions glGet*iv and friends apply.

Setting: integer *colors* map to [-1, 1] (GL 2.1 Table 2.9); other integer parameters
(positions, spot parameters, shininess) convert directly; the scalar forms of vector parameters
(``glLightf(GL_POSITION, 3.0)``) set the first component and zero the others, as Mesa does.
Reading: colors, normals and matrices map back to the full integer range; positions, spot
parameters and attenuations truncate; shininess and color indexes round.

Scenes whose values are exact in float32 test the conversion rules; the ``float32_*`` scenes test
values that only agree if the state is held as float32, as Mesa holds it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from compat_tests.mesa import GLModule, SceneFunction, add_scene
from compat_tests.scenes.common import (
    GETTERS,
    LIGHT_MODEL_PNAMES,
    MATERIAL_COLOR_PNAMES,
    errors,
    get,
    light_state,
    material_state,
)

Call = Callable[[GLModule], Any]
INT_EXTREMES = (2**31 - 1, 2**30, 0, -(2**31))
# Exactly representable in float32, so the integer readback does not depend on precision.
EXACT_COLOR = (0.25, 0.5, -0.5, 1.0)


def then_read(call: Call, read: Call) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        call(gl)
        return {"errors": errors(gl), "state": read(gl)}

    return run


def _light1(integer: bool = False) -> Call:
    return lambda gl: light_state(gl, 1, integer)


def _material(face: str, integer: bool = False) -> Call:
    return lambda gl: material_state(gl, face, integer)


def _model(getter: str) -> Call:
    return lambda gl: {p: get(gl, p, getter) for p in LIGHT_MODEL_PNAMES}


def _current(getter: str) -> Call:
    return lambda gl: {"color": get(gl, "GL_CURRENT_COLOR", getter),
                       "normal": get(gl, "GL_CURRENT_NORMAL", getter)}


# --- integer setters -------------------------------------------------------------------------

def _light_iv_colors(gl: GLModule) -> None:
    for pname in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR"):
        gl.glLightiv(gl.GL_LIGHT1, getattr(gl, pname), INT_EXTREMES)


def _light_iv_geometry(gl: GLModule) -> None:
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_POSITION, (1, -2, 3, 1))
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (1, 2, -3))
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, (10,))
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, (45,))
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_CONSTANT_ATTENUATION, (2,))
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, (3,))
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_QUADRATIC_ATTENUATION, (4,))


def _lighti_scalars(gl: GLModule) -> None:
    gl.glLighti(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 12)
    gl.glLighti(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 60)
    gl.glLighti(gl.GL_LIGHT1, gl.GL_QUADRATIC_ATTENUATION, 7)


add_scene("light_iv_colors", then_read(_light_iv_colors, _light1()))
add_scene("light_iv_colors_read_iv", then_read(_light_iv_colors, _light1(integer=True)))
add_scene("light_iv_geometry", then_read(_light_iv_geometry, _light1()))
add_scene("light_iv_geometry_read_iv", then_read(_light_iv_geometry, _light1(integer=True)))
add_scene("lighti_scalars", then_read(_lighti_scalars, _light1()))

# Scalar forms of vector parameters: the first component is set, the others become 0.
SCALAR_VECTOR_LIGHT = {
    "glLightf-GL_POSITION": lambda gl: gl.glLightf(gl.GL_LIGHT1, gl.GL_POSITION, 3.0),
    "glLightf-GL_SPOT_DIRECTION": lambda gl: gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, 2.0),
    "glLightf-GL_DIFFUSE": lambda gl: gl.glLightf(gl.GL_LIGHT1, gl.GL_DIFFUSE, 0.5),
    "glLighti-GL_POSITION": lambda gl: gl.glLighti(gl.GL_LIGHT1, gl.GL_POSITION, 3),
    "glLighti-GL_SPOT_DIRECTION": lambda gl: gl.glLighti(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, -2),
    "glLighti-GL_AMBIENT": lambda gl: gl.glLighti(gl.GL_LIGHT1, gl.GL_AMBIENT, 2**30),
}
for _label, _call in SCALAR_VECTOR_LIGHT.items():
    add_scene(f"scalar_vector_pname-{_label}", then_read(_call, _light1()))

SCALAR_VECTOR_MODEL = {
    "glLightModelf-GL_LIGHT_MODEL_AMBIENT": lambda gl: gl.glLightModelf(gl.GL_LIGHT_MODEL_AMBIENT, 0.5),
    "glLightModeli-GL_LIGHT_MODEL_AMBIENT": lambda gl: gl.glLightModeli(gl.GL_LIGHT_MODEL_AMBIENT, 2**30),
}
for _label, _call in SCALAR_VECTOR_MODEL.items():
    add_scene(f"scalar_vector_pname-{_label}", then_read(_call, _model("glGetFloatv")))


def _light_model_set(gl: GLModule) -> None:
    gl.glLightModeliv(gl.GL_LIGHT_MODEL_AMBIENT, INT_EXTREMES)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 5)
    gl.glLightModelf(gl.GL_LIGHT_MODEL_TWO_SIDE, 0.5)
    gl.glLightModeliv(gl.GL_LIGHT_MODEL_COLOR_CONTROL, (gl.GL_SEPARATE_SPECULAR_COLOR,))


def _light_model_set_float(gl: GLModule) -> None:
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, EXACT_COLOR)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, (-1.0,))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glLightModelf(gl.GL_LIGHT_MODEL_COLOR_CONTROL, float(gl.GL_SEPARATE_SPECULAR_COLOR))


def _light_model_back_to_defaults(gl: GLModule) -> None:
    _light_model_set_float(gl)
    gl.glLightModelf(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 0.0)
    gl.glLightModeliv(gl.GL_LIGHT_MODEL_TWO_SIDE, (0,))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SINGLE_COLOR)


for _getter in GETTERS:
    add_scene(f"light_model_integer_forms-{_getter}", then_read(_light_model_set, _model(_getter)))
    add_scene(f"light_model_float_forms-{_getter}", then_read(_light_model_set_float, _model(_getter)))
add_scene("light_model_back_to_defaults", then_read(_light_model_back_to_defaults, _model("glGetIntegerv")))


def _material_iv(gl: GLModule) -> None:
    for pname in MATERIAL_COLOR_PNAMES:
        gl.glMaterialiv(gl.GL_FRONT, getattr(gl, pname), INT_EXTREMES)
    gl.glMaterialiv(gl.GL_FRONT, gl.GL_SHININESS, (50,))
    gl.glMaterialiv(gl.GL_FRONT, gl.GL_COLOR_INDEXES, (1, 2, 3))
    gl.glMaterialiv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (2**30, 0, 2**31 - 1, 2**30))
    gl.glMateriali(gl.GL_BACK, gl.GL_SHININESS, 60)


def _both_materials(integer: bool) -> Call:
    return lambda gl: {"front": material_state(gl, "GL_FRONT", integer),
                       "back": material_state(gl, "GL_BACK", integer)}


add_scene("material_iv", then_read(_material_iv, _both_materials(False)))
add_scene("material_iv_read_iv", then_read(_material_iv, _both_materials(True)))
add_scene("material_ambient_and_diffuse_fv", then_read(
    lambda gl: gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, EXACT_COLOR),
    _both_materials(False)))


# --- current normal and color in every type --------------------------------------------------

NORMALS: dict[str, Call] = {
    "glNormal3b": lambda gl: gl.glNormal3b(127, -128, 0),
    "glNormal3bv": lambda gl: gl.glNormal3bv((-1, 1, 64)),
    "glNormal3s": lambda gl: gl.glNormal3s(32767, -32768, 1),
    "glNormal3sv": lambda gl: gl.glNormal3sv((0, -1, 16384)),
    "glNormal3i": lambda gl: gl.glNormal3i(2**31 - 1, -(2**31), 0),
    "glNormal3iv": lambda gl: gl.glNormal3iv((2**30, -(2**30), 1)),
    "glNormal3f": lambda gl: gl.glNormal3f(0.5, -0.25, 2.0),
    "glNormal3fv": lambda gl: gl.glNormal3fv((0.0, -1.0, 0.0)),
    "glNormal3d": lambda gl: gl.glNormal3d(3.0, 4.0, 0.0),
    "glNormal3dv": lambda gl: gl.glNormal3dv((0.125, 0.0, -8.0)),
    # NaN and infinite normals are stored as given and raise no error.
    "glNormal3f-nan_inf": lambda gl: gl.glNormal3f(float("nan"), float("inf"), float("-inf")),
}
COLORS: dict[str, Call] = {
    "glColor3b": lambda gl: gl.glColor3b(127, -128, 0),
    "glColor4b": lambda gl: gl.glColor4b(-1, 64, 0, 127),
    "glColor3ub": lambda gl: gl.glColor3ub(255, 128, 0),
    "glColor4ub": lambda gl: gl.glColor4ub(0, 51, 255, 128),
    "glColor3ubv": lambda gl: gl.glColor3ubv((1, 2, 3)),
    "glColor3s": lambda gl: gl.glColor3s(32767, -32768, 0),
    "glColor4s": lambda gl: gl.glColor4s(0, 16384, -1, 32767),
    "glColor3us": lambda gl: gl.glColor3us(65535, 32768, 0),
    "glColor4us": lambda gl: gl.glColor4us(0, 65535, 1, 32768),
    "glColor3i": lambda gl: gl.glColor3i(2**31 - 1, -(2**31), 0),
    "glColor4i": lambda gl: gl.glColor4i(0, 2**30, -1, 2**31 - 1),
    "glColor3ui": lambda gl: gl.glColor3ui(2**32 - 1, 2**31, 0),
    "glColor4ui": lambda gl: gl.glColor4ui(0, 2**32 - 1, 1, 2**31),
    "glColor3f": lambda gl: gl.glColor3f(0.25, -0.5, 2.0),
    "glColor4f": lambda gl: gl.glColor4f(0.25, 0.5, 0.75, -1.0),
    "glColor4fv": lambda gl: gl.glColor4fv((0.0, 1.0, 0.5, 0.25)),
    "glColor3d": lambda gl: gl.glColor3d(0.5, 1.5, -0.25),
    "glColor4dv": lambda gl: gl.glColor4dv((1.0, 0.0, 0.25, 0.5)),
}
for _name, _call in (NORMALS | COLORS).items():
    add_scene(f"current-{_name}", then_read(_call, _current("glGetFloatv")))
for _name in ("glNormal3f", "glNormal3fv", "glNormal3dv", "glColor3f", "glColor4f", "glColor4fv",
              "glColor3d", "glColor4dv"):
    add_scene(f"current_read_iv-{_name}", then_read((NORMALS | COLORS)[_name], _current("glGetIntegerv")))
for _name in ("glNormal3b", "glNormal3i", "glColor3b", "glColor3ub", "glColor3i", "glColor4ui"):
    add_scene(f"float32_current_read_iv-{_name}",
              then_read((NORMALS | COLORS)[_name], _current("glGetIntegerv")))
for _getter in ("glGetBooleanv", "glGetDoublev"):
    add_scene(f"current_read-{_getter}", then_read(COLORS["glColor4f"], _current(_getter)))


# --- query conversions -----------------------------------------------------------------------

def _shininess_rounding(value: float) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, value)
        return {"errors": errors(gl), "iv": gl.glGetMaterialiv(gl.GL_FRONT, gl.GL_SHININESS),
                "fv": gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS)}

    return run


for _value in (0.25, 0.5, 0.75, 49.5, 50.25, 50.5, 127.5, 128.0):
    add_scene(f"query_rounding-shininess-{_value!r}", _shininess_rounding(_value))


def _light_truncation(gl: GLModule) -> None:
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (1.75, -1.75, 2.5, -0.5))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (0.5, -1.5, 2.875))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 10.875)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 45.75)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_CONSTANT_ATTENUATION, 2.875)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 0.5)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_QUADRATIC_ATTENUATION, 1.5)
    for pname in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR"):
        gl.glLightfv(gl.GL_LIGHT1, getattr(gl, pname), EXACT_COLOR)


add_scene("query_truncation-light_iv", then_read(_light_truncation, _light1(integer=True)))
add_scene("query_truncation-light_fv", then_read(_light_truncation, _light1()))


def _material_exact(gl: GLModule) -> None:
    for pname in MATERIAL_COLOR_PNAMES:
        gl.glMaterialfv(gl.GL_FRONT, getattr(gl, pname), EXACT_COLOR)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_COLOR_INDEXES, (1.5, 2.5, -0.5))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 2.5)


add_scene("query_conversion-material_iv", then_read(_material_exact, _material("GL_FRONT", integer=True)))
add_scene("query_conversion-material_fv", then_read(_material_exact, _material("GL_FRONT")))


def _matrices(getter: str) -> Call:
    return lambda gl: {p: get(gl, p, getter) for p in (
        "GL_MODELVIEW_MATRIX", "GL_TRANSPOSE_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX",
        "GL_TEXTURE_MATRIX")}


def _exact_matrices(gl: GLModule) -> None:
    gl.glScalef(0.5, 0.25, -1.0)
    gl.glTranslatef(0.5, -0.25, 0.125)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadMatrixf((0.0, 0.5, 0.0, 0.0, -0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.75, -0.125,
                      0.0, 0.0, 0.0, 1.0))
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glScalef(0.0, 0.5, 1.0)


for _getter in GETTERS:
    add_scene(f"query_conversion-matrices-{_getter}", then_read(_exact_matrices, _matrices(_getter)))
add_scene("float32_query_conversion-rotated_matrix_iv", then_read(
    lambda gl: gl.glRotatef(90.0, 0.0, 0.0, 1.0), _matrices("glGetIntegerv")),
    mesa_divergence="float32 residue, fixedgl is exact by design: Mesa builds glRotatef(90) in float32, "
                    "cos = -4.37e-8, which glGetIntegerv maps to -93; fixedgl composes in float64 "
                    "(cos = 6e-17, mapped to 0)")


def _model_exact(gl: GLModule) -> None:
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.25, 0.5, 0.75, 0.0))


for _getter in GETTERS:
    add_scene(f"query_conversion-light_model-{_getter}", then_read(_model_exact, _model(_getter)))


def _light_float32(gl: GLModule) -> None:
    # 0.99999999 and 2.99999999 are 1.0 and 3.0 in float32: Mesa's truncation gives 1 and 3.
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (0.99999999, 2.99999999, -0.99999999, 1.0))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 44.999999)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 2.49999999)


add_scene("float32_query_truncation", then_read(_light_float32, lambda gl: {
    "light": light_state(gl, 1, integer=True),
    "shininess": gl.glGetMaterialiv(gl.GL_FRONT, gl.GL_SHININESS)}))
add_scene("float32_query_conversion-light_iv_colors", then_read(
    lambda gl: gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.1, 0.2, 0.3, 0.4)), _light1(integer=True)))
