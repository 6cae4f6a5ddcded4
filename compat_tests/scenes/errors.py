"""GL errors (REFERENCE.md section 1): which call records which error, and that it changes nothing.

Each scene makes the bad call, then reads the error flag and the state the call would have
changed. Queries that fail are only checked for their error: the values they return are not
defined (PyOpenGL hands back its untouched output buffer, fixedgl returns None). Mesa reads
arguments as float32 (the C API's GLfloat), so the boundary values below are exact in float32;
the scenes of values that float32 rounds onto a boundary are ``float32_boundary-*``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from compat_tests.mesa import GLModule, SceneFunction, add_scene
from compat_tests.scenes.common import (
    LIGHT_MODEL_PNAMES,
    MATRIX_MODES,
    MATRIX_PNAMES,
    STACK_DEPTH_PNAMES,
    enables,
    errors,
    get,
    light_state,
    materials,
    stack_depths,
)

Call = Callable[[GLModule], Any]
BAD_ENUM = 0x1234  # not an enum any of these entry points accepts


def _nothing(gl: GLModule) -> None:
    return None


def after(call: Call, read: Call) -> SceneFunction:
    """A scene: ``call``, then the errors and ``read``'s view of the state."""

    def run(gl: GLModule) -> Any:
        call(gl)
        return {"errors": errors(gl), "state": read(gl)}

    return run


def errors_only(*calls: Call) -> SceneFunction:
    """A scene: each call, and the errors after it (for failing queries, whose results are undefined)."""

    def run(gl: GLModule) -> Any:
        found = []
        for call in calls:
            call(gl)
            found.append(errors(gl))
        return found

    return run


def _lights(gl: GLModule) -> Any:
    return {"light0": light_state(gl, 0), "light7": light_state(gl, 7)}


def _model(gl: GLModule) -> Any:
    return {p: get(gl, p) for p in LIGHT_MODEL_PNAMES}


def _color_material(gl: GLModule) -> Any:
    return [get(gl, "GL_COLOR_MATERIAL_FACE", "glGetIntegerv"),
            get(gl, "GL_COLOR_MATERIAL_PARAMETER", "glGetIntegerv")]


# --- bad enums -------------------------------------------------------------------------------

BAD_LIGHTS: dict[str, Call] = {
    "GL_LIGHT0+8": lambda gl: gl.GL_LIGHT0 + 8,
    "GL_LIGHT0-1": lambda gl: gl.GL_LIGHT0 - 1,
    "zero": lambda gl: 0,
}
LIGHT_SETTERS: dict[str, Callable[[GLModule, Any], None]] = {
    "glLightfv": lambda gl, lt: gl.glLightfv(lt, gl.GL_DIFFUSE, (0.5, 0.25, 0.125, 1.0)),
    "glLightf": lambda gl, lt: gl.glLightf(lt, gl.GL_SPOT_EXPONENT, 3.0),
    "glLightiv": lambda gl, lt: gl.glLightiv(lt, gl.GL_SPOT_CUTOFF, (30,)),
    "glLighti": lambda gl, lt: gl.glLighti(lt, gl.GL_LINEAR_ATTENUATION, 2),
}
for _setter, _set in LIGHT_SETTERS.items():
    for _label, _light in BAD_LIGHTS.items():
        add_scene(f"error_bad_light-{_setter}-{_label}",
                  after(lambda gl, s=_set, lt=_light: s(gl, lt(gl)), _lights))


def _enum(name: str) -> Call:
    """The enum named ``name`` on the scene's gl module; "BAD_ENUM" for an unknown one."""
    return lambda gl: BAD_ENUM if name == "BAD_ENUM" else getattr(gl, name)


def _add_bad_light_pname(name: str) -> None:
    """Scenes passing ``name``, which is not a light parameter, to each glLight form."""
    pname = _enum(name)
    add_scene(f"error_bad_light_pname-glLightfv-{name}", after(
        lambda gl: gl.glLightfv(gl.GL_LIGHT0, pname(gl), (0.5, 0.5, 0.5, 0.5)), _lights))
    add_scene(f"error_bad_light_pname-glLightf-{name}", after(
        lambda gl: gl.glLightf(gl.GL_LIGHT0, pname(gl), 0.5), _lights))
    add_scene(f"error_bad_light_pname-glLighti-{name}", after(
        lambda gl: gl.glLighti(gl.GL_LIGHT0, pname(gl), 1), _lights))


def _add_bad_material_pname(name: str) -> None:
    """Scenes passing ``name``, which is not a material parameter, to glMaterialfv and glMaterialf."""
    pname = _enum(name)
    add_scene(f"error_bad_material_pname-glMaterialfv-{name}", after(
        lambda gl: gl.glMaterialfv(gl.GL_FRONT_AND_BACK, pname(gl), (0.5, 0.5, 0.5, 0.5)), materials))
    add_scene(f"error_bad_material_pname-glMaterialf-{name}", after(
        lambda gl: gl.glMaterialf(gl.GL_FRONT, pname(gl), 0.5), materials))


for _pname in ("GL_SHININESS", "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE", "GL_COLOR_INDEXES", "BAD_ENUM"):
    _add_bad_light_pname(_pname)
for _pname in ("GL_POSITION", "GL_SPOT_CUTOFF", "GL_SPOT_DIRECTION", "GL_LIGHT_MODEL_AMBIENT", "BAD_ENUM"):
    _add_bad_material_pname(_pname)
add_scene("error_bad_material_pname-glMaterialiv-GL_SPOT_EXPONENT", after(
    lambda gl: gl.glMaterialiv(gl.GL_BACK, gl.GL_SPOT_EXPONENT, (5, 5, 5, 5)), materials))

for _face in ("GL_LEFT", "GL_FRONT_LEFT", "GL_LIGHTING"):
    add_scene(f"error_bad_material_face-glMaterialfv-{_face}", after(
        lambda gl, f=_face: gl.glMaterialfv(getattr(gl, f), gl.GL_AMBIENT, (0.5, 0.5, 0.5, 0.5)),
        materials))
    add_scene(f"error_bad_material_face-glMaterialf-{_face}", after(
        lambda gl, f=_face: gl.glMaterialf(getattr(gl, f), gl.GL_SHININESS, 5.0), materials))
    add_scene(f"error_bad_material_face-glMateriali-{_face}", after(
        lambda gl, f=_face: gl.glMateriali(getattr(gl, f), gl.GL_SHININESS, 5), materials))

add_scene("error_query_bad_light", errors_only(
    lambda gl: gl.glGetLightfv(gl.GL_LIGHT0 + 8, gl.GL_AMBIENT),
    lambda gl: gl.glGetLightiv(gl.GL_LIGHT0 + 8, gl.GL_POSITION),
    lambda gl: gl.glGetLightfv(gl.GL_LIGHT0 - 1, gl.GL_SPOT_CUTOFF),
))
# Only pnames PyOpenGL knows an output size for: an unknown one raises KeyError inside PyOpenGL.
add_scene("error_query_bad_light_pname", errors_only(
    lambda gl: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SHININESS),
    lambda gl: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_EMISSION),
    lambda gl: gl.glGetLightiv(gl.GL_LIGHT0, gl.GL_COLOR_INDEXES),
))
add_scene("error_query_bad_material_face", errors_only(
    lambda gl: gl.glGetMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT),
    lambda gl: gl.glGetMaterialiv(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS),
    lambda gl: gl.glGetMaterialfv(gl.GL_LEFT, gl.GL_DIFFUSE),
))
add_scene("error_query_bad_material_pname", errors_only(
    lambda gl: gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_POSITION),
    lambda gl: gl.glGetMaterialiv(gl.GL_BACK, gl.GL_SPOT_CUTOFF),
    lambda gl: gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE),
))
add_scene("error_query_bad_capability", lambda gl: {
    "results": [gl.glIsEnabled(BAD_ENUM), gl.glIsEnabled(gl.GL_LIGHT0 + 8)], "errors": errors(gl)})

# Light model: unknown parameters and bad values.
for _label, _call in {
    "glLightModelfv-BAD_ENUM": lambda gl: gl.glLightModelfv(BAD_ENUM, (0.5, 0.5, 0.5, 0.5)),
    "glLightModelf-GL_AMBIENT": lambda gl: gl.glLightModelf(gl.GL_AMBIENT, 1.0),
    "glLightModeli-GL_SHININESS": lambda gl: gl.glLightModeli(gl.GL_SHININESS, 1),
    "glLightModeliv-BAD_ENUM": lambda gl: gl.glLightModeliv(BAD_ENUM, (1, 1, 1, 1)),
    "color_control-GL_FRONT": lambda gl: gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_FRONT),
    "color_control-zero": lambda gl: gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, 0),
    "color_control-float": lambda gl: gl.glLightModelf(gl.GL_LIGHT_MODEL_COLOR_CONTROL, 0.5),
}.items():
    add_scene(f"error_light_model-{_label}", after(_call, _model))

for _label, _call in {
    "face-GL_LEFT": lambda gl: gl.glColorMaterial(gl.GL_LEFT, gl.GL_AMBIENT),
    "face-GL_FRONT_LEFT": lambda gl: gl.glColorMaterial(gl.GL_FRONT_LEFT, gl.GL_DIFFUSE),
    "mode-GL_SHININESS": lambda gl: gl.glColorMaterial(gl.GL_FRONT, gl.GL_SHININESS),
    "mode-GL_POSITION": lambda gl: gl.glColorMaterial(gl.GL_BACK, gl.GL_POSITION),
    "mode-GL_COLOR_INDEXES": lambda gl: gl.glColorMaterial(gl.GL_BACK, gl.GL_COLOR_INDEXES),
    "mode-BAD_ENUM": lambda gl: gl.glColorMaterial(gl.GL_FRONT, BAD_ENUM),
}.items():
    add_scene(f"error_color_material-{_label}", after(_call, _color_material))

add_scene("error_shade_model", after(lambda gl: gl.glShadeModel(gl.GL_FRONT),
                                     lambda gl: get(gl, "GL_SHADE_MODEL", "glGetIntegerv")))
add_scene("error_front_face", after(lambda gl: gl.glFrontFace(gl.GL_FRONT),
                                    lambda gl: get(gl, "GL_FRONT_FACE", "glGetIntegerv")))
add_scene("error_cull_face", after(lambda gl: gl.glCullFace(gl.GL_CW),
                                   lambda gl: get(gl, "GL_CULL_FACE_MODE", "glGetIntegerv")))
for _label, _mode in {"BAD_ENUM": lambda gl: BAD_ENUM, "GL_LIGHTING": lambda gl: gl.GL_LIGHTING}.items():
    add_scene(f"error_matrix_mode-{_label}", after(lambda gl, m=_mode: gl.glMatrixMode(m(gl)),
                                                  lambda gl: get(gl, "GL_MATRIX_MODE", "glGetIntegerv")))
add_scene("error_enable_bad_enum", after(lambda gl: gl.glEnable(BAD_ENUM), enables))
add_scene("error_disable_bad_enum", after(lambda gl: gl.glDisable(BAD_ENUM), enables))
add_scene("error_enable_bad_light", after(lambda gl: gl.glEnable(gl.GL_LIGHT0 + 8), enables))
# Mesa has 8 clip planes (GL_MAX_CLIP_PLANES); the specification's minimum is 6.
for _plane in (5, 6, 7, 8):
    add_scene(f"enable_clip_plane-{_plane}", after(
        lambda gl, p=_plane: gl.glEnable(gl.GL_CLIP_PLANE0 + p),
        lambda gl, p=_plane: [gl.glIsEnabled(gl.GL_CLIP_PLANE0 + p), errors(gl)]))


# --- values out of range ---------------------------------------------------------------------

def _light_value(pname: str, prior: float, value: float, setter: str = "glLightf") -> SceneFunction:
    """Set ``pname`` of LIGHT1 to ``prior``, then to ``value``; the errors and the value read back."""

    def run(gl: GLModule) -> Any:
        light, enum = gl.GL_LIGHT1, getattr(gl, pname)
        gl.glLightf(light, enum, prior)
        setup_errors = errors(gl)
        if setter == "glLightf":
            gl.glLightf(light, enum, value)
        elif setter == "glLightfv":
            gl.glLightfv(light, enum, (value,))
        elif setter == "glLighti":
            gl.glLighti(light, enum, int(value))
        else:
            gl.glLightiv(light, enum, (int(value),))
        result = float(gl.glGetLightfv(light, enum))
        return {"setup_errors": setup_errors, "errors": errors(gl), "value": result,
                "sign": math.copysign(1.0, result)}

    return run


def _shininess(prior: float, value: float, setter: str = "glMaterialf") -> SceneFunction:
    def run(gl: GLModule) -> Any:
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, prior)
        setup_errors = errors(gl)
        if setter == "glMaterialf":
            gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, value)
        elif setter == "glMaterialfv":
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_SHININESS, (value,))
        elif setter == "glMateriali":
            gl.glMateriali(gl.GL_BACK, gl.GL_SHININESS, int(value))
        else:
            gl.glMaterialiv(gl.GL_FRONT, gl.GL_SHININESS, (int(value),))
        front = float(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS))
        back = float(gl.glGetMaterialfv(gl.GL_BACK, gl.GL_SHININESS))
        return {"setup_errors": setup_errors, "errors": errors(gl), "front": front, "back": back,
                "sign": [math.copysign(1.0, front), math.copysign(1.0, back)]}

    return run


RANGE_CASES: dict[str, tuple[float, tuple[float, ...]]] = {
    # pname: (prior value, values to try)
    "GL_SPOT_EXPONENT": (7.0, (-1.0, -0.0, 0.0, 0.5, 64.0, 127.5, 128.0, 128.5, 129.0, 1e30)),
    "GL_SPOT_CUTOFF": (30.0, (-1.0, -0.0, 0.0, 0.5, 45.0, 89.5, 90.0, 90.0001, 91.0, 179.9, 180.0,
                              180.0001, 200.0, 360.0)),
    "GL_CONSTANT_ATTENUATION": (3.0, (-1.0, -1e-3, -0.0, 0.0, 2.5, 1e30)),
    "GL_LINEAR_ATTENUATION": (3.0, (-1.0, -1e-3, -0.0, 0.0, 2.5)),
    "GL_QUADRATIC_ATTENUATION": (3.0, (-1.0, -1e-3, -0.0, 0.0, 2.5)),
}
for _pname, (_prior, _values) in RANGE_CASES.items():
    for _value in _values:
        add_scene(f"error_range-glLightf-{_pname}-{_value!r}", _light_value(_pname, _prior, _value))
    for _value in (-1.0, 128.5, 200.0):
        add_scene(f"error_range-glLightfv-{_pname}-{_value!r}",
                  _light_value(_pname, _prior, _value, "glLightfv"))
    for _value in (-1.0, 0.0, 90.0, 91.0, 128.0, 129.0, 180.0, 181.0):
        add_scene(f"error_range-glLighti-{_pname}-{int(_value)}",
                  _light_value(_pname, _prior, _value, "glLighti"))
    for _value in (-1.0, 91.0, 129.0):
        add_scene(f"error_range-glLightiv-{_pname}-{int(_value)}",
                  _light_value(_pname, _prior, _value, "glLightiv"))

for _value in (-1.0, -0.0, 0.0, 0.5, 64.0, 127.5, 128.0, 128.5, 129.0, 1e30):
    add_scene(f"error_range-glMaterialf-GL_SHININESS-{_value!r}", _shininess(7.0, _value))
for _setter in ("glMaterialfv", "glMateriali", "glMaterialiv"):
    for _value in (-1.0, 0.0, 128.0, 129.0):
        add_scene(f"error_range-{_setter}-GL_SHININESS-{_value!r}", _shininess(7.0, _value, _setter))


# Values that round onto a range boundary as GLfloat, the type the C API (and so PyOpenGL) passes:
# Mesa validates the float32 value. The results are read back as floats and as integers.
FLOAT32_BOUNDARY_CASES: dict[str, tuple[str, float]] = {
    "spot_cutoff_90": ("GL_SPOT_CUTOFF", 90.000001),
    "spot_cutoff_180": ("GL_SPOT_CUTOFF", 180.00001),
    "spot_exponent_128": ("GL_SPOT_EXPONENT", 128.000001),
    "attenuation_negative_underflow": ("GL_LINEAR_ATTENUATION", -1e-46),
}
for _label, (_pname, _value) in FLOAT32_BOUNDARY_CASES.items():
    add_scene(f"float32_boundary-glLightf-{_label}", _light_value(_pname, RANGE_CASES[_pname][0], _value))
    add_scene(f"float32_boundary-glLightfv-{_label}",
              _light_value(_pname, RANGE_CASES[_pname][0], _value, "glLightfv"))
add_scene("float32_boundary-glMaterialf-shininess_128", _shininess(7.0, 128.000001))
add_scene("float32_boundary-glMaterialfv-shininess_128", _shininess(7.0, 128.000001, "glMaterialfv"))


# --- glBegin / glEnd -------------------------------------------------------------------------

def inside_begin_end(call: Call, read: Call, setup: Call = _nothing) -> SceneFunction:
    """``call`` between glBegin(GL_POINTS) and glEnd; the errors after glEnd and the state.

    The flag may only be read after glEnd: glGetError is itself not allowed in a primitive.
    """

    def run(gl: GLModule) -> Any:
        setup(gl)
        setup_errors = errors(gl)
        gl.glBegin(gl.GL_POINTS)
        returned = call(gl)
        gl.glEnd()
        result = {"setup_errors": setup_errors, "errors": errors(gl), "state": read(gl)}
        if returned is not None and not hasattr(returned, "shape"):  # scalar results only
            result["returned"] = returned
        return result

    return run


def _light0(gl: GLModule) -> Any:
    return light_state(gl, 0)


def _modelview(gl: GLModule) -> Any:
    return {"matrix": get(gl, "GL_MODELVIEW_MATRIX"), "depths": stack_depths(gl)}


def _attrib_depth(gl: GLModule) -> Any:
    return {"depth": get(gl, "GL_ATTRIB_STACK_DEPTH", "glGetIntegerv"),
            "lighting": gl.glIsEnabled(gl.GL_LIGHTING)}


def _push_lighting(gl: GLModule) -> None:
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glEnable(gl.GL_LIGHTING)


def _push_translated(gl: GLModule) -> None:
    gl.glTranslatef(1.0, 2.0, 3.0)
    gl.glPushMatrix()
    gl.glScalef(2.0, 2.0, 2.0)


IDENTITY_ISH = (1.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 3.0, 0.0, 1.0, 1.0, 1.0, 1.0)
# Commands GL does not allow between glBegin and glEnd: (call, read, setup).
FORBIDDEN: dict[str, tuple[Call, Call, Call]] = {
    "glLightfv": (lambda gl: gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.5, 0.5, 0.5, 1.0)), _light0,
                  _nothing),
    "glLightf": (lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 45.0), _light0, _nothing),
    "glLightiv": (lambda gl: gl.glLightiv(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, (3,)), _light0, _nothing),
    "glLighti": (lambda gl: gl.glLighti(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 3), _light0, _nothing),
    "glLightf-bad_light": (lambda gl: gl.glLightf(gl.GL_LIGHT0 + 8, gl.GL_SPOT_CUTOFF, 45.0), _light0,
                           _nothing),
    "glLightModelfv": (lambda gl: gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.5, 0.5, 0.5, 1.0)), _model,
                       _nothing),
    "glLightModelf": (lambda gl: gl.glLightModelf(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0), _model, _nothing),
    "glLightModeli": (lambda gl: gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1), _model, _nothing),
    "glLightModeliv": (lambda gl: gl.glLightModeliv(gl.GL_LIGHT_MODEL_COLOR_CONTROL,
                                                    (gl.GL_SEPARATE_SPECULAR_COLOR,)), _model, _nothing),
    "glColorMaterial": (lambda gl: gl.glColorMaterial(gl.GL_FRONT, gl.GL_EMISSION), _color_material,
                        _nothing),
    "glShadeModel": (lambda gl: gl.glShadeModel(gl.GL_FLAT),
                     lambda gl: get(gl, "GL_SHADE_MODEL", "glGetIntegerv"), _nothing),
    "glEnable": (lambda gl: gl.glEnable(gl.GL_LIGHTING), enables, _nothing),
    "glDisable": (lambda gl: gl.glDisable(gl.GL_DITHER), enables, _nothing),
    "glFrontFace": (lambda gl: gl.glFrontFace(gl.GL_CW),
                    lambda gl: get(gl, "GL_FRONT_FACE", "glGetIntegerv"), _nothing),
    "glCullFace": (lambda gl: gl.glCullFace(gl.GL_FRONT),
                   lambda gl: get(gl, "GL_CULL_FACE_MODE", "glGetIntegerv"), _nothing),
    "glMatrixMode": (lambda gl: gl.glMatrixMode(gl.GL_PROJECTION),
                     lambda gl: get(gl, "GL_MATRIX_MODE", "glGetIntegerv"), _nothing),
    "glLoadIdentity": (lambda gl: gl.glLoadIdentity(), _modelview, _push_translated),
    "glPushMatrix": (lambda gl: gl.glPushMatrix(), _modelview, _nothing),
    "glPopMatrix": (lambda gl: gl.glPopMatrix(), _modelview, _push_translated),
    "glTranslatef": (lambda gl: gl.glTranslatef(1.0, 2.0, 3.0), _modelview, _nothing),
    "glRotatef": (lambda gl: gl.glRotatef(90.0, 0.0, 0.0, 1.0), _modelview, _nothing),
    "glScalef": (lambda gl: gl.glScalef(2.0, 3.0, 4.0), _modelview, _nothing),
    "glLoadMatrixf": (lambda gl: gl.glLoadMatrixf(IDENTITY_ISH), _modelview, _nothing),
    "glMultMatrixf": (lambda gl: gl.glMultMatrixf(IDENTITY_ISH), _modelview, _nothing),
    "glFrustum": (lambda gl: gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0), _modelview, _nothing),
    "glOrtho": (lambda gl: gl.glOrtho(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0), _modelview, _nothing),
    "glPushAttrib": (lambda gl: gl.glPushAttrib(gl.GL_LIGHTING_BIT), _attrib_depth, _nothing),
    "glPopAttrib": (lambda gl: gl.glPopAttrib(), _attrib_depth, _push_lighting),
    "glGetLightfv": (lambda gl: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT), _nothing, _nothing),
    "glGetLightiv": (lambda gl: gl.glGetLightiv(gl.GL_LIGHT0, gl.GL_POSITION), _nothing, _nothing),
    "glGetMaterialfv": (lambda gl: gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT), _nothing, _nothing),
    "glGetMaterialiv": (lambda gl: gl.glGetMaterialiv(gl.GL_BACK, gl.GL_SHININESS), _nothing, _nothing),
    "glGetFloatv": (lambda gl: gl.glGetFloatv(gl.GL_CURRENT_COLOR), _nothing, _nothing),
    "glGetIntegerv": (lambda gl: gl.glGetIntegerv(gl.GL_MAX_LIGHTS), _nothing, _nothing),
    "glGetBooleanv": (lambda gl: gl.glGetBooleanv(gl.GL_LIGHTING), _nothing, _nothing),
    "glGetDoublev": (lambda gl: gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), _nothing, _nothing),
    "glIsEnabled": (lambda gl: gl.glIsEnabled(gl.GL_DITHER), _nothing, _nothing),
    # glGetError is forbidden too: it returns GL_NO_ERROR and records GL_INVALID_OPERATION.
    "glGetError": (lambda gl: gl.glGetError(), _nothing, _nothing),
    "glBegin": (lambda gl: gl.glBegin(gl.GL_LINES), _nothing, _nothing),
}
for _name, (_call, _read, _setup) in FORBIDDEN.items():
    add_scene(f"error_inside_begin_end-{_name}", inside_begin_end(_call, _read, _setup))


def _first_error_inside(gl: GLModule) -> Any:
    """The first error in a primitive is kept; glGetError inside the primitive neither reads nor
    replaces it."""
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 200.0)  # allowed here, but out of range
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 45.0)  # forbidden here
    inside = gl.glGetError()
    gl.glEnd()
    return {"inside": inside, "errors": errors(gl),
            "cutoff": gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF)}


add_scene("error_inside_begin_end-first_error_kept", _first_error_inside)


def _materials_and_current(gl: GLModule) -> Any:
    return {"materials": materials(gl), "color": get(gl, "GL_CURRENT_COLOR"),
            "normal": get(gl, "GL_CURRENT_NORMAL")}


# Commands GL allows between glBegin and glEnd (no vertex follows them here).
ALLOWED: dict[str, Call] = {
    "glMaterialfv": lambda gl: gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.25, 0.5, 0.75, 1.0)),
    "glMaterialfv-GL_AMBIENT_AND_DIFFUSE": lambda gl: gl.glMaterialfv(
        gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.25, 0.5, 0.75, 0.5)),
    "glMaterialf": lambda gl: gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0),
    "glMaterialiv": lambda gl: gl.glMaterialiv(gl.GL_FRONT, gl.GL_SHININESS, (30,)),
    "glMateriali": lambda gl: gl.glMateriali(gl.GL_BACK, gl.GL_SHININESS, 40),
    "glNormal3f": lambda gl: gl.glNormal3f(0.0, 1.0, 0.0),
    "glNormal3b": lambda gl: gl.glNormal3b(127, 0, -128),
    "glColor4f": lambda gl: gl.glColor4f(0.25, 0.5, 0.75, 0.5),
    "glColor3ub": lambda gl: gl.glColor3ub(255, 0, 51),
    # Still errors of their own kind, recorded and reported after glEnd.
    "glMaterialf-out_of_range": lambda gl: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 129.0),
    "glMaterialfv-bad_pname": lambda gl: gl.glMaterialfv(gl.GL_FRONT, gl.GL_POSITION, (1.0, 1.0, 1.0, 1.0)),
    "glMaterialfv-bad_face": lambda gl: gl.glMaterialfv(gl.GL_LEFT, gl.GL_AMBIENT, (1.0, 1.0, 1.0, 1.0)),
}
for _name, _call in ALLOWED.items():
    add_scene(f"allowed_inside_begin_end-{_name}", inside_begin_end(_call, _materials_and_current))


def _begin_end_sequence(*steps: str) -> SceneFunction:
    """Run glBegin/glEnd steps ("begin", "begin_bad", "end"), reading errors after each
    step taken outside a primitive, and finally check that a light call works (not inside)."""

    def run(gl: GLModule) -> Any:
        inside = False
        log: list[Any] = []
        for step in steps:
            if step == "end":
                gl.glEnd()
                inside = False
            elif step == "begin":
                gl.glBegin(gl.GL_TRIANGLES)
                inside = True
            elif step == "begin_bad":
                gl.glBegin(BAD_ENUM)
            elif step == "begin_bad_15":
                gl.glBegin(15)
            elif step == "begin_lighting":
                gl.glBegin(gl.GL_LIGHTING)
            if not inside:
                log.append(errors(gl))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 45.0)
        return {"log": log, "after": errors(gl), "cutoff": gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF)}

    return run


add_scene("error_end_without_begin", _begin_end_sequence("end"))
add_scene("error_end_twice", _begin_end_sequence("begin", "end", "end"))
add_scene("error_begin_bad_mode", _begin_end_sequence("begin_bad"))
add_scene("error_begin_bad_mode_15", _begin_end_sequence("begin_bad_15"))
add_scene("error_begin_bad_mode_lighting", _begin_end_sequence("begin_lighting"))
add_scene("error_begin_bad_mode_then_end", _begin_end_sequence("begin_bad", "end"))


# --- stacks ----------------------------------------------------------------------------------

MAX_DEPTH_PNAMES = {"GL_MODELVIEW": "GL_MAX_MODELVIEW_STACK_DEPTH",
                    "GL_PROJECTION": "GL_MAX_PROJECTION_STACK_DEPTH",
                    "GL_TEXTURE": "GL_MAX_TEXTURE_STACK_DEPTH"}


def _matrix_overflow(mode: str) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        gl.glMatrixMode(getattr(gl, mode))
        gl.glTranslatef(1.0, 2.0, 3.0)
        limit = int(get(gl, MAX_DEPTH_PNAMES[mode], "glGetIntegerv"))
        for _ in range(limit - 1):
            gl.glPushMatrix()
        filled = {"errors": errors(gl), "depth": get(gl, STACK_DEPTH_PNAMES[mode], "glGetIntegerv")}
        gl.glPushMatrix()
        return {"max": limit, "filled": filled, "errors": errors(gl),
                "depth": get(gl, STACK_DEPTH_PNAMES[mode], "glGetIntegerv"),
                "top": get(gl, MATRIX_PNAMES[mode])}

    return run


def _matrix_underflow(mode: str) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        gl.glMatrixMode(getattr(gl, mode))
        gl.glTranslatef(1.0, 2.0, 3.0)
        gl.glPushMatrix()
        gl.glScalef(2.0, 2.0, 2.0)
        gl.glPopMatrix()
        first = {"errors": errors(gl), "top": get(gl, MATRIX_PNAMES[mode])}
        gl.glPopMatrix()
        return {"first": first, "errors": errors(gl), "top": get(gl, MATRIX_PNAMES[mode]),
                "depth": get(gl, STACK_DEPTH_PNAMES[mode], "glGetIntegerv")}

    return run


for _mode in MATRIX_MODES:
    add_scene(f"error_matrix_stack_overflow-{_mode}", _matrix_overflow(_mode))
    add_scene(f"error_matrix_stack_underflow-{_mode}", _matrix_underflow(_mode))


def _attrib_overflow(gl: GLModule) -> Any:
    limit = int(get(gl, "GL_MAX_ATTRIB_STACK_DEPTH", "glGetIntegerv"))
    for _ in range(limit):
        gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    filled = {"errors": errors(gl), "depth": get(gl, "GL_ATTRIB_STACK_DEPTH", "glGetIntegerv")}
    gl.glPushAttrib(gl.GL_CURRENT_BIT)
    overflow = {"errors": errors(gl), "depth": get(gl, "GL_ATTRIB_STACK_DEPTH", "glGetIntegerv")}
    for _ in range(limit):
        gl.glPopAttrib()
    emptied = {"errors": errors(gl), "depth": get(gl, "GL_ATTRIB_STACK_DEPTH", "glGetIntegerv")}
    gl.glPopAttrib()
    return {"max": limit, "filled": filled, "overflow": overflow, "emptied": emptied,
            "underflow": errors(gl), "depth": get(gl, "GL_ATTRIB_STACK_DEPTH", "glGetIntegerv")}


def _attrib_underflow(gl: GLModule) -> Any:
    gl.glEnable(gl.GL_LIGHTING)
    gl.glPopAttrib()
    return {"errors": errors(gl), "depth": get(gl, "GL_ATTRIB_STACK_DEPTH", "glGetIntegerv"),
            "lighting": gl.glIsEnabled(gl.GL_LIGHTING)}


add_scene("error_attrib_stack_overflow", _attrib_overflow)
add_scene("error_attrib_stack_underflow", _attrib_underflow)


# --- glFrustum / glOrtho ---------------------------------------------------------------------

def _projection_call(function: str, args: tuple[float, ...]) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glScalef(2.0, 2.0, 2.0)
        getattr(gl, function)(*args)
        return {"errors": errors(gl), "matrix": get(gl, "GL_PROJECTION_MATRIX")}

    return run


FRUSTUM_CASES = {
    "near_zero": (-1.0, 1.0, -1.0, 1.0, 0.0, 10.0),
    "near_negative": (-1.0, 1.0, -1.0, 1.0, -1.0, 10.0),
    "far_zero": (-1.0, 1.0, -1.0, 1.0, 1.0, 0.0),
    "far_negative": (-1.0, 1.0, -1.0, 1.0, 1.0, -10.0),
    "near_equals_far": (-1.0, 1.0, -1.0, 1.0, 2.0, 2.0),
    "left_equals_right": (1.0, 1.0, -1.0, 1.0, 1.0, 10.0),
    "bottom_equals_top": (-1.0, 1.0, 2.0, 2.0, 1.0, 10.0),
    "valid": (-1.0, 2.0, -0.5, 1.5, 1.0, 10.0),
    "valid_far_before_near": (-1.0, 1.0, -1.0, 1.0, 10.0, 1.0),
    "valid_left_greater": (1.0, -1.0, 1.0, -1.0, 1.0, 10.0),
}
ORTHO_CASES = {
    "left_equals_right": (1.0, 1.0, -1.0, 1.0, 1.0, 10.0),
    "bottom_equals_top": (-1.0, 1.0, 2.0, 2.0, 1.0, 10.0),
    "near_equals_far": (-1.0, 1.0, -1.0, 1.0, 2.0, 2.0),
    "valid": (-1.0, 3.0, -2.0, 2.0, 1.0, 10.0),
    "valid_negative_near": (-1.0, 1.0, -1.0, 1.0, -5.0, 5.0),
    "valid_zero_near": (-1.0, 1.0, -1.0, 1.0, 0.0, 5.0),
}
for _label, _args in FRUSTUM_CASES.items():
    add_scene(f"frustum-{_label}", _projection_call("glFrustum", _args))
for _label, _args in ORTHO_CASES.items():
    add_scene(f"ortho-{_label}", _projection_call("glOrtho", _args))


# --- the error flag --------------------------------------------------------------------------

def _sequence(*calls: Call) -> SceneFunction:
    """Several failing and succeeding calls, then the flag: only the first error is kept."""

    def run(gl: GLModule) -> Any:
        for call in calls:
            call(gl)
        return {"errors": errors(gl), "again": int(gl.glGetError())}

    return run


add_scene("error_flag_keeps_first-value_enum_underflow", _sequence(
    lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 200.0),
    lambda gl: gl.glLightfv(gl.GL_LIGHT0 + 8, gl.GL_AMBIENT, (1.0, 1.0, 1.0, 1.0)),
    lambda gl: gl.glPopMatrix(),
))
add_scene("error_flag_keeps_first-underflow_value", _sequence(
    lambda gl: gl.glPopAttrib(),
    lambda gl: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, -1.0),
))
add_scene("error_flag_keeps_first-through_valid_calls", _sequence(
    lambda gl: gl.glShadeModel(BAD_ENUM),
    lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 45.0),
    lambda gl: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF),
    lambda gl: gl.glEnd(),
))
add_scene("error_flag_clear", _sequence(lambda gl: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 45.0)))
add_scene("error_rotate_zero_axis", after(lambda gl: gl.glRotatef(30.0, 0.0, 0.0, 0.0),
                                          lambda gl: get(gl, "GL_MODELVIEW_MATRIX")))
