"""Texturing state against Mesa: texture units, coordinate generation, the environment, texture
parameters; their defaults, setters, errors, attribute groups and display-list behaviour.

Scenes read the state of every unit (switching the active unit, then switching back), so a
change that leaks into another unit shows. Values set are exact in float32.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from compat_tests.mesa import GLModule, SceneFunction, add_scene
from compat_tests.scenes.common import errors, get

Call = Callable[[GLModule], Any]
BAD_ENUM = 0x1234
UNITS = 8
UNIT_ENABLES = ("GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP",
                "GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T", "GL_TEXTURE_GEN_R", "GL_TEXTURE_GEN_Q")
BINDINGS = ("GL_TEXTURE_BINDING_1D", "GL_TEXTURE_BINDING_2D", "GL_TEXTURE_BINDING_3D",
            "GL_TEXTURE_BINDING_CUBE_MAP")
TARGETS = ("GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP")
ENV_PNAMES = ("GL_TEXTURE_ENV_MODE", "GL_TEXTURE_ENV_COLOR", "GL_COMBINE_RGB", "GL_COMBINE_ALPHA",
              "GL_SOURCE0_RGB", "GL_SOURCE1_RGB", "GL_SOURCE2_RGB", "GL_SOURCE0_ALPHA",
              "GL_SOURCE1_ALPHA", "GL_SOURCE2_ALPHA", "GL_OPERAND0_RGB", "GL_OPERAND1_RGB",
              "GL_OPERAND2_RGB", "GL_OPERAND0_ALPHA", "GL_OPERAND1_ALPHA", "GL_OPERAND2_ALPHA",
              "GL_RGB_SCALE", "GL_ALPHA_SCALE")
COORDS = ("GL_S", "GL_T", "GL_R", "GL_Q")
TEXGEN_PNAMES = ("GL_TEXTURE_GEN_MODE", "GL_OBJECT_PLANE", "GL_EYE_PLANE")
PARAM_PNAMES = ("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER", "GL_TEXTURE_WRAP_S",
                "GL_TEXTURE_WRAP_T", "GL_TEXTURE_WRAP_R", "GL_TEXTURE_BORDER_COLOR", "GL_TEXTURE_PRIORITY",
                "GL_TEXTURE_RESIDENT", "GL_TEXTURE_MIN_LOD", "GL_TEXTURE_MAX_LOD", "GL_TEXTURE_BASE_LEVEL",
                "GL_TEXTURE_MAX_LEVEL", "GL_TEXTURE_LOD_BIAS", "GL_DEPTH_TEXTURE_MODE",
                "GL_TEXTURE_COMPARE_MODE", "GL_TEXTURE_COMPARE_FUNC", "GL_GENERATE_MIPMAP")
LIMITS = ("GL_MAX_TEXTURE_UNITS", "GL_MAX_TEXTURE_COORDS", "GL_MAX_TEXTURE_SIZE", "GL_MAX_3D_TEXTURE_SIZE",
          "GL_MAX_CUBE_MAP_TEXTURE_SIZE", "GL_MAX_TEXTURE_LOD_BIAS", "GL_MAX_TEXTURE_STACK_DEPTH")


def _e(gl: GLModule, name: str) -> Any:
    return getattr(gl, name)


def unit_state(gl: GLModule, unit: int) -> dict[str, Any]:
    """Everything glActiveTexture(GL_TEXTUREunit) selects, read through every query form."""
    active = int(gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE))
    gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
    state = {
        "enables": {cap: gl.glIsEnabled(_e(gl, cap)) for cap in UNIT_ENABLES},
        "enables_get": [get(gl, cap, "glGetIntegerv") for cap in UNIT_ENABLES],
        "bindings": [get(gl, b, "glGetIntegerv") for b in BINDINGS],
        "env_f": {p: gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, _e(gl, p)) for p in ENV_PNAMES},
        "env_i": {p: gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, _e(gl, p)) for p in ENV_PNAMES},
        "lod_bias": [gl.glGetTexEnvfv(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS),
                     gl.glGetTexEnviv(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS)],
        "texgen": {f"{c}-{p}": [getter(_e(gl, c), _e(gl, p))
                                for getter in (gl.glGetTexGenfv, gl.glGetTexGeniv, gl.glGetTexGendv)]
                   for c in COORDS for p in TEXGEN_PNAMES},
        "matrix": get(gl, "GL_TEXTURE_MATRIX"),
        "stack_depth": get(gl, "GL_TEXTURE_STACK_DEPTH", "glGetIntegerv"),
        "texcoords": get(gl, "GL_CURRENT_TEXTURE_COORDS"),
        "texcoords_i": get(gl, "GL_CURRENT_TEXTURE_COORDS", "glGetIntegerv"),
    }
    gl.glActiveTexture(active)
    return state


def transpose_matrix(gl: GLModule) -> Any:
    """GL_TRANSPOSE_TEXTURE_MATRIX of unit 2 (Mesa answers with unit 0's matrix)."""
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(1.0, 2.0, 3.0)
    gl.glActiveTexture(gl.GL_TEXTURE2)
    gl.glScalef(2.0, 4.0, 8.0)
    return {"transpose": get(gl, "GL_TRANSPOSE_TEXTURE_MATRIX"), "matrix": get(gl, "GL_TEXTURE_MATRIX")}


add_scene("texture_state-transpose_matrix", transpose_matrix, mesa_divergence=(
    "Mesa 22.3's get table reads GL_TRANSPOSE_TEXTURE_MATRIX from TextureMatrixStack[0] whatever the "
    "active unit (GL_TEXTURE_MATRIX is right)"))


def transpose_matrix_unit0(gl: GLModule) -> Any:
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(1.0, 2.0, 3.0)
    return {"transpose": get(gl, "GL_TRANSPOSE_TEXTURE_MATRIX"), "matrix": get(gl, "GL_TEXTURE_MATRIX")}


add_scene("texture_state-transpose_matrix_unit0", transpose_matrix_unit0)


def all_units(gl: GLModule) -> dict[str, Any]:
    return {
        "active": get(gl, "GL_ACTIVE_TEXTURE", "glGetIntegerv"),
        "client_active": get(gl, "GL_CLIENT_ACTIVE_TEXTURE", "glGetIntegerv"),
        "units": [unit_state(gl, unit) for unit in range(UNITS)],
    }


def some_units(gl: GLModule) -> dict[str, Any]:
    """The active unit and units 0, 1 and 7 (cheaper than :func:`all_units`)."""
    return {
        "active": get(gl, "GL_ACTIVE_TEXTURE", "glGetIntegerv"),
        "client_active": get(gl, "GL_CLIENT_ACTIVE_TEXTURE", "glGetIntegerv"),
        "units": {unit: unit_state(gl, unit) for unit in (0, 1, 7)},
    }


def parameters(gl: GLModule, target: str) -> dict[str, Any]:
    """Every parameter of the texture bound to ``target`` on the active unit, as floats and ints."""
    t = _e(gl, target)
    return {p: [gl.glGetTexParameterfv(t, _e(gl, p)), gl.glGetTexParameteriv(t, _e(gl, p))]
            for p in PARAM_PNAMES}


def all_parameters(gl: GLModule) -> dict[str, Any]:
    return {target: parameters(gl, target) for target in TARGETS}


def defaults(gl: GLModule) -> Any:
    return {"limits": {name: get(gl, name, "glGetIntegerv") for name in LIMITS},
            "lod_bias_limit": get(gl, "GL_MAX_TEXTURE_LOD_BIAS"),
            "units": all_units(gl), "parameters": all_parameters(gl),
            "coord_replace": [gl.glGetTexEnviv(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE)]}


add_scene("texture_state-defaults", defaults)


# --- setters -------------------------------------------------------------------------------------

def set_unit_state(gl: GLModule, unit: int) -> None:
    """Change every per-unit state of ``unit`` (exact float32 values), with glTexGen planes under a
    non-identity modelview."""
    gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_Q)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 5 + unit)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 20 + unit)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.5, 0.25, 0.125, 1.0))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, gl.GL_INTERPOLATE)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_ALPHA, gl.GL_SUBTRACT)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_RGB, gl.GL_PRIMARY_COLOR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE1_RGB, gl.GL_TEXTURE1)
    gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_SOURCE2_ALPHA, gl.GL_PREVIOUS)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_OPERAND0_RGB, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_OPERAND2_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE, 4.0)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_ALPHA_SCALE, 2)
    gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, -2.75)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    gl.glTexGenf(gl.GL_R, gl.GL_TEXTURE_GEN_MODE, gl.GL_NORMAL_MAP)
    gl.glTexGeniv(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, (gl.GL_REFLECTION_MAP,))
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (1.5, -2.0, 0.25, 3.0))
    gl.glTexGendv(gl.GL_Q, gl.GL_OBJECT_PLANE, (0.5, 0.5, 0.5, 0.5))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPushMatrix()
    gl.glTranslatef(1.0, 2.0, 4.0)
    gl.glScalef(2.0, 2.0, 0.5)
    gl.glTexGenfv(gl.GL_T, gl.GL_EYE_PLANE, (1.0, 0.5, 0.25, 2.0))
    gl.glTexGeniv(gl.GL_Q, gl.GL_EYE_PLANE, (1, 2, 3, 4))
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.5, float(unit), 0.0)
    gl.glPushMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glMultiTexCoord4f(gl.GL_TEXTURE0 + unit, 0.5, 0.25, float(unit), 2.0)


def setters(gl: GLModule) -> Any:
    set_unit_state(gl, 3)
    gl.glMultiTexCoord2i(gl.GL_TEXTURE5, 7, -3)
    gl.glMultiTexCoord1dv(gl.GL_TEXTURE6, (1.5,))
    gl.glMultiTexCoord3sv(gl.GL_TEXTURE7, (1, 2, 3))
    gl.glTexCoord2f(0.75, 0.125)
    gl.glClientActiveTexture(gl.GL_TEXTURE6)
    return {"errors": errors(gl), "units": all_units(gl)}


add_scene("texture_state-setters", setters)


def parameter_setters(gl: GLModule) -> Any:
    gl.glActiveTexture(gl.GL_TEXTURE2)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 3)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_R, gl.GL_CLAMP_TO_EDGE)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY, 0.25)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_LOD, -2.5)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LOD, 7.5)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BASE_LEVEL, 2)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LEVEL, 9)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_LOD_BIAS, 1.5)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_DEPTH_TEXTURE_MODE, gl.GL_INTENSITY)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_MODE, gl.GL_COMPARE_R_TO_TEXTURE)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_FUNC, gl.GL_GREATER)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
    gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.5, 1.5, -0.5, 0.25))
    gl.glBindTexture(gl.GL_TEXTURE_3D, 4)
    gl.glTexParameteriv(gl.GL_TEXTURE_3D, gl.GL_DEPTH_TEXTURE_MODE, (gl.GL_ALPHA,))
    gl.glTexParameterf(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_PRIORITY, 2.0)
    first = {"errors": errors(gl), "unit2": all_parameters(gl)}
    gl.glActiveTexture(gl.GL_TEXTURE0)
    return {**first, "unit0": all_parameters(gl)}


add_scene("texture_state-parameters", parameter_setters)


def priorities(gl: GLModule) -> Any:
    names = [int(n) for n in gl.glGenTextures(3)]
    for name in names[:2]:
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPrioritizeTextures(3, names, (0.25, 2.0, 0.5))
    out: dict[str, Any] = {"errors": errors(gl)}
    for name in names[:2]:
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        out[f"priority{name - names[0]}"] = gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY)
    resident = gl.glAreTexturesResident(names[:2])
    out["resident"] = [int(v) for v in resident]
    out["resident_errors"] = errors(gl)
    gl.glAreTexturesResident(names)  # the third name was never bound: not a texture
    out["unbound_errors"] = errors(gl)
    gl.glAreTexturesResident([0])
    out["zero_errors"] = errors(gl)
    gl.glPrioritizeTextures(-1, names, (0.5, 0.5, 0.5))
    out["negative_errors"] = errors(gl)
    return out


add_scene("texture_state-priorities", priorities)


def unit_limits(gl: GLModule) -> Any:
    """Texture matrix stacks are per unit: overflow on one leaves the others alone."""
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glMatrixMode(gl.GL_TEXTURE)
    found = []
    for _ in range(10):
        gl.glPushMatrix()
        found.append(errors(gl))
    gl.glActiveTexture(gl.GL_TEXTURE2)
    gl.glPopMatrix()
    found.append(errors(gl))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    return {"errors": found, "units": some_units(gl)}


add_scene("texture_state-matrix_stacks", unit_limits)


# --- errors --------------------------------------------------------------------------------------

def _after(call: Call, read: Call = some_units) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        call(gl)
        return {"errors": errors(gl), "state": read(gl)}

    return run


BAD_CALLS: dict[str, Call] = {
    "glActiveTexture-unit8": lambda gl: gl.glActiveTexture(gl.GL_TEXTURE0 + 8),
    "glActiveTexture-bad": lambda gl: gl.glActiveTexture(BAD_ENUM),
    "glClientActiveTexture-unit8": lambda gl: gl.glClientActiveTexture(gl.GL_TEXTURE0 + 8),
    "glMultiTexCoord2f-unit8": lambda gl: gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + 8, 1.0, 2.0),
    "glMultiTexCoord2f-bad": lambda gl: gl.glMultiTexCoord2f(BAD_ENUM, 1.0, 2.0),
    "glTexGeni-bad_coord": lambda gl: gl.glTexGeni(BAD_ENUM, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR),
    "glTexGeni-bad_pname": lambda gl: gl.glTexGeni(gl.GL_S, BAD_ENUM, gl.GL_OBJECT_LINEAR),
    "glTexGeni-bad_mode": lambda gl: gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, BAD_ENUM),
    "glTexGeni-r_sphere": lambda gl: gl.glTexGeni(gl.GL_R, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP),
    "glTexGeni-q_sphere": lambda gl: gl.glTexGeni(gl.GL_Q, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP),
    "glTexGeni-q_reflection": lambda gl: gl.glTexGeni(gl.GL_Q, gl.GL_TEXTURE_GEN_MODE, gl.GL_REFLECTION_MAP),
    "glTexGeni-q_normal": lambda gl: gl.glTexGeni(gl.GL_Q, gl.GL_TEXTURE_GEN_MODE, gl.GL_NORMAL_MAP),
    "glTexGenf-plane": lambda gl: gl.glTexGenf(gl.GL_S, gl.GL_OBJECT_PLANE, 1.0),
    "glTexGenfv-bad_pname": lambda gl: gl.glTexGenfv(gl.GL_T, BAD_ENUM, (1.0, 2.0, 3.0, 4.0)),
    "glTexEnvi-bad_target": lambda gl: gl.glTexEnvi(BAD_ENUM, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE),
    "glTexEnvi-bad_pname": lambda gl: gl.glTexEnvi(gl.GL_TEXTURE_ENV, BAD_ENUM, gl.GL_REPLACE),
    "glTexEnvi-bad_mode": lambda gl: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, BAD_ENUM),
    "glTexEnvi-bad_combine": lambda gl: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, gl.GL_DECAL),
    "glTexEnvi-dot3_alpha": lambda gl: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_ALPHA, gl.GL_DOT3_RGB),
    "glTexEnvi-bad_source": lambda gl: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_RGB, gl.GL_TEXTURE_2D),
    "glTexEnvi-source_unit8": lambda gl: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE1_ALPHA,
                                                       gl.GL_TEXTURE0 + 8),
    "glTexEnvi-alpha_operand_color": lambda gl: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_OPERAND0_ALPHA,
                                                              gl.GL_SRC_COLOR),
    "glTexEnvi-bad_operand": lambda gl: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_OPERAND1_RGB, gl.GL_ONE),
    "glTexEnvf-scale3": lambda gl: gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE, 3.0),
    "glTexEnvf-scale0.5": lambda gl: gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_ALPHA_SCALE, 0.5),
    "glTexEnvf-filter_pname": lambda gl: gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_ENV_MODE,
                                                       1.0),
    "glTexEnvi-coord_replace2": lambda gl: gl.glTexEnvi(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE, 2),
    "glTexParameteri-bad_compare_mode": lambda gl: gl.glTexParameteri(
        gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_MODE, gl.GL_LESS),
    "glTexParameteri-bad_compare_func": lambda gl: gl.glTexParameteri(
        gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_FUNC, gl.GL_REPLACE),
    "glTexParameteri-bad_depth_mode": lambda gl: gl.glTexParameteri(
        gl.GL_TEXTURE_2D, gl.GL_DEPTH_TEXTURE_MODE, gl.GL_RGBA),
    "glTexParameteri-negative_base": lambda gl: gl.glTexParameteri(
        gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BASE_LEVEL, -1),
    "glTexParameteri-negative_max": lambda gl: gl.glTexParameteri(
        gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LEVEL, -1),
    "glTexParameteri-resident": lambda gl: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_RESIDENT, 1),
    "glTexParameteri-bad_target": lambda gl: gl.glTexParameteri(BAD_ENUM, gl.GL_TEXTURE_MIN_FILTER,
                                                                 gl.GL_LINEAR),
    "glTexParameteri-proxy_target": lambda gl: gl.glTexParameteri(gl.GL_PROXY_TEXTURE_2D,
                                                                   gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR),
}
for _name, _call in BAD_CALLS.items():
    add_scene(f"texture_state-error-{_name}", _after(_call))


def _inside_begin(call: Call) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        gl.glBegin(gl.GL_POINTS)
        call(gl)
        gl.glEnd()
        return {"errors": errors(gl), "state": some_units(gl)}

    return run


INSIDE_BEGIN: dict[str, Call] = {
    "glActiveTexture": lambda gl: gl.glActiveTexture(gl.GL_TEXTURE1),
    "glTexGeni": lambda gl: gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR),
    "glTexEnvi": lambda gl: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE),
    "glTexParameteri": lambda gl: gl.glTexParameteri(
        gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR),
    "glMultiTexCoord2f": lambda gl: gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.5, 0.25),  # allowed
}
for _name, _call in INSIDE_BEGIN.items():
    add_scene(f"texture_state-inside_begin-{_name}", _inside_begin(_call))


# --- attribute groups ----------------------------------------------------------------------------

def _push_pop(bits: tuple[str, ...]) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        set_unit_state(gl, 1)
        gl.glActiveTexture(gl.GL_TEXTURE2)
        mask = 0
        for bit in bits:
            mask |= _e(gl, bit)
        gl.glPushAttrib(mask)
        set_unit_state(gl, 0)
        set_unit_state(gl, 1)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE, 1)
        gl.glPopAttrib()
        return {"errors": errors(gl), "units": all_units(gl),
                "coord_replace": gl.glGetTexEnviv(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE)}

    return run


for _bits in (("GL_TEXTURE_BIT",), ("GL_ENABLE_BIT",), ("GL_TRANSFORM_BIT",), ("GL_POINT_BIT",),
              ("GL_TEXTURE_BIT", "GL_ENABLE_BIT"),
              ("GL_TEXTURE_BIT", "GL_ENABLE_BIT", "GL_TRANSFORM_BIT", "GL_POINT_BIT", "GL_LIGHTING_BIT")):
    add_scene(f"texture_state-push_pop-{'+'.join(_bits)}", _push_pop(_bits))


def bound_parameters_restored(gl: GLModule) -> Any:
    """GL_TEXTURE_BIT restores the parameters of the objects bound on every unit."""
    gl.glActiveTexture(gl.GL_TEXTURE3)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 9)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    gl.glActiveTexture(gl.GL_TEXTURE3)
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_COMPARE_FUNC, gl.GL_NEVER)
    gl.glPopAttrib()
    gl.glActiveTexture(gl.GL_TEXTURE3)
    return {"errors": errors(gl), "cube": parameters(gl, "GL_TEXTURE_CUBE_MAP")}


add_scene("texture_state-push_pop-bound_parameters", bound_parameters_restored)


# --- display lists -------------------------------------------------------------------------------

def display_list(gl: GLModule) -> Any:
    """Texture unit commands are compiled (glClientActiveTexture is not) and run at glCallList."""
    gl.glNewList(1, gl.GL_COMPILE)
    set_unit_state(gl, 2)
    gl.glClientActiveTexture(gl.GL_TEXTURE4)  # client state: executes at once
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_MODE, gl.GL_COMPARE_R_TO_TEXTURE)
    gl.glEndList()
    before = all_units(gl)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glCallList(1)
    return {"errors": errors(gl), "before": before, "after": all_units(gl),
            "parameters": parameters(gl, "GL_TEXTURE_2D")}


add_scene("texture_state-display_list", display_list)


# --- texture images: level parameters, proxies, cube-map faces -----------------------------------

LEVEL_PNAMES = ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_DEPTH", "GL_TEXTURE_INTERNAL_FORMAT",
                "GL_TEXTURE_BORDER", "GL_TEXTURE_COMPRESSED", "GL_TEXTURE_RED_SIZE", "GL_TEXTURE_GREEN_SIZE",
                "GL_TEXTURE_BLUE_SIZE", "GL_TEXTURE_ALPHA_SIZE", "GL_TEXTURE_LUMINANCE_SIZE",
                "GL_TEXTURE_INTENSITY_SIZE", "GL_TEXTURE_DEPTH_SIZE")
INTERNAL_FORMATS = (
    "GL_ALPHA", "GL_ALPHA4", "GL_ALPHA8", "GL_ALPHA12", "GL_ALPHA16", "GL_LUMINANCE", "GL_LUMINANCE4",
    "GL_LUMINANCE8", "GL_LUMINANCE12", "GL_LUMINANCE16", "GL_LUMINANCE_ALPHA", "GL_LUMINANCE4_ALPHA4",
    "GL_LUMINANCE6_ALPHA2", "GL_LUMINANCE8_ALPHA8", "GL_LUMINANCE12_ALPHA4", "GL_LUMINANCE12_ALPHA12",
    "GL_LUMINANCE16_ALPHA16", "GL_INTENSITY", "GL_INTENSITY4", "GL_INTENSITY8", "GL_INTENSITY12",
    "GL_INTENSITY16", "GL_RGB", "GL_R3_G3_B2", "GL_RGB4", "GL_RGB5", "GL_RGB8", "GL_RGB10", "GL_RGB12",
    "GL_RGB16", "GL_RGBA", "GL_RGBA2", "GL_RGBA4", "GL_RGB5_A1", "GL_RGBA8", "GL_RGB10_A2", "GL_RGBA12",
    "GL_RGBA16", 1, 2, 3, 4)


def level_state(gl: GLModule, target: str, level: int = 0) -> dict[str, Any]:
    t = _e(gl, target)
    return {p: [getter(t, level, _e(gl, p)) for getter in (gl.glGetTexLevelParameteriv,
                                                           gl.glGetTexLevelParameterfv)]
            for p in LEVEL_PNAMES}


def internal_formats(gl: GLModule) -> Any:
    out = {}
    for name in INTERNAL_FORMATS:
        internal = name if isinstance(name, int) else _e(gl, name)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 2, 4, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, None)
        out[str(name)] = {"errors": errors(gl), "level": level_state(gl, "GL_TEXTURE_2D")}
    out["undefined_level"] = level_state(gl, "GL_TEXTURE_2D", 3)
    return out


add_scene("texture_state-level_parameters", internal_formats)


def proxies(gl: GLModule) -> Any:
    out: dict[str, Any] = {"default": level_state(gl, "GL_PROXY_TEXTURE_2D")}
    gl.glTexImage2D(gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGB8, 64, 32, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, None)
    out["fits"] = {"errors": errors(gl), "level": level_state(gl, "GL_PROXY_TEXTURE_2D")}
    gl.glTexImage2D(gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA, 1 << 15, 4, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, None)
    out["too_large"] = {"errors": errors(gl), "level": level_state(gl, "GL_PROXY_TEXTURE_2D")}
    gl.glTexImage2D(gl.GL_PROXY_TEXTURE_2D, 2, gl.GL_RGBA, 8, 8, 1, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, None)
    out["border"] = {"errors": errors(gl), "level": level_state(gl, "GL_PROXY_TEXTURE_2D", 2)}
    gl.glTexImage2D(gl.GL_PROXY_TEXTURE_CUBE_MAP, 0, gl.GL_RGBA, 8, 4, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, None)
    out["cube_not_square"] = {"errors": errors(gl), "level": level_state(gl, "GL_PROXY_TEXTURE_CUBE_MAP")}
    gl.glTexImage2D(gl.GL_PROXY_TEXTURE_CUBE_MAP, 1, gl.GL_LUMINANCE, 8, 8, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, None)
    out["cube"] = {"errors": errors(gl), "level": level_state(gl, "GL_PROXY_TEXTURE_CUBE_MAP", 1)}
    out["texture_2d_untouched"] = level_state(gl, "GL_TEXTURE_2D")
    return out


add_scene("texture_state-proxies", proxies)


def cube_faces(gl: GLModule) -> Any:
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 4)
    gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 1, gl.GL_RGB5_A1, 4, 4, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, None)
    out = {"errors": errors(gl), "face": level_state(gl, "GL_TEXTURE_CUBE_MAP_NEGATIVE_Y", 1),
           "other_face": level_state(gl, "GL_TEXTURE_CUBE_MAP_POSITIVE_X", 1)}
    gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0, gl.GL_RGBA, 4, 2, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, None)
    out["not_square"] = errors(gl)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    out["unit0_face"] = level_state(gl, "GL_TEXTURE_CUBE_MAP_NEGATIVE_Y", 1)
    return out


add_scene("texture_state-cube_faces", cube_faces)

LEVEL_ERRORS: dict[str, Call] = {
    "bad_target": lambda gl: gl.glGetTexLevelParameteriv(BAD_ENUM, 0, gl.GL_TEXTURE_WIDTH),
    "cube_map_target": lambda gl: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_CUBE_MAP, 0, gl.GL_TEXTURE_WIDTH),
    "negative_level": lambda gl: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, -1, gl.GL_TEXTURE_WIDTH),
    "level15": lambda gl: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 15, gl.GL_TEXTURE_WIDTH),
    "compressed_size": lambda gl: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0,
                                                               gl.GL_TEXTURE_COMPRESSED_IMAGE_SIZE),
    "teximage_bad_target": lambda gl: gl.glTexImage2D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA,
                                                       gl.GL_UNSIGNED_BYTE, None),
    "teximage_negative": lambda gl: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, -2, 2, 0, gl.GL_RGBA,
                                                     gl.GL_UNSIGNED_BYTE, None),
    "teximage_border2": lambda gl: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 2, gl.GL_RGBA,
                                                    gl.GL_UNSIGNED_BYTE, None),
    "teximage_bad_internal": lambda gl: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, 5, 2, 2, 0, gl.GL_RGBA,
                                                         gl.GL_UNSIGNED_BYTE, None),
    "teximage_too_large": lambda gl: gl.glTexImage2D(gl.GL_TEXTURE_2D, 1, gl.GL_RGBA, 8193, 2, 0, gl.GL_RGBA,
                                                      gl.GL_UNSIGNED_BYTE, None),
    "teximage_border_too_small": lambda gl: gl.glTexImage2D(gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA, 1, 4, 1,
                                                             gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None),
}
add_scene("texture_state-image_errors", lambda gl: {
    name: [call(gl), errors(gl), level_state(gl, "GL_TEXTURE_2D"), level_state(gl, "GL_PROXY_TEXTURE_2D")][1:]
    for name, call in LEVEL_ERRORS.items()})


# --- texture images: 1D, 3D, sub-images, copies, read-back ---------------------------------------

PIXELS = [10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160,
          170, 180, 190, 200, 210, 220, 230, 240, 250, 5, 15, 25, 35, 45, 55, 65]  # 8 RGBA ubyte groups
READ_FORMATS = ("GL_RGBA", "GL_RGB", "GL_BGRA", "GL_BGR", "GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA",
                "GL_LUMINANCE", "GL_LUMINANCE_ALPHA")
READ_TYPES = ("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_FLOAT")
WIDE_TYPES = ("GL_UNSIGNED_INT", "GL_INT")  # exact for RGBA8 textures; see texture_state-images_int32


def _pixels(gl: GLModule, count: int = 8) -> Any:
    """``count`` RGBA groups of GL_UNSIGNED_BYTE, as a numpy array (as PyOpenGL users pass them)."""
    return np.array(PIXELS[:count * 4], dtype=np.uint8)


def read_back(gl: GLModule, target: str, level: int = 0, wide: bool = False,
              formats: tuple[str, ...] = READ_FORMATS) -> dict[str, Any]:
    """The image through every format and type glGetTexImage takes (``wide``: with the 32-bit
    integer types)."""
    out = {}
    for f in formats:
        for t in READ_TYPES + WIDE_TYPES * wide:
            data = gl.glGetTexImage(_e(gl, target), level, _e(gl, f), _e(gl, t), outputType=None)
            out[f"{f}-{t}"] = data
    out["bytes"] = list(gl.glGetTexImage(_e(gl, target), level, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))
    return out


def images_1d_3d(gl: GLModule) -> Any:
    out: dict[str, Any] = {}
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _pixels(gl))
    out["1d_rgba8_wide"] = read_back(gl, "GL_TEXTURE_1D", wide=True, formats=READ_FORMATS[:8])
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 1, gl.GL_RGB4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _pixels(gl, 4))
    out["1d"] = {"errors": errors(gl), "level0": level_state(gl, "GL_TEXTURE_1D"),
                 "level1": level_state(gl, "GL_TEXTURE_1D", 1), "image": read_back(gl, "GL_TEXTURE_1D"),
                 "image1": read_back(gl, "GL_TEXTURE_1D", 1)}
    gl.glTexSubImage1D(gl.GL_TEXTURE_1D, 0, 5, 3, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _pixels(gl, 3))
    out["1d_sub"] = {"errors": errors(gl), "image": read_back(gl, "GL_TEXTURE_1D")}
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_LUMINANCE_ALPHA, 2, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    _pixels(gl))
    out["3d"] = {"errors": errors(gl), "level": level_state(gl, "GL_TEXTURE_3D"),
                 "image": read_back(gl, "GL_TEXTURE_3D")}
    gl.glTexSubImage3D(gl.GL_TEXTURE_3D, 0, 1, 0, 1, 1, 2, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _pixels(gl, 2))
    out["3d_sub"] = {"errors": errors(gl), "image": read_back(gl, "GL_TEXTURE_3D")}
    gl.glTexImage3D(gl.GL_PROXY_TEXTURE_3D, 0, gl.GL_RGBA, 4096, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    None)
    out["3d_proxy_too_large"] = {"errors": errors(gl), "level": level_state(gl, "GL_PROXY_TEXTURE_3D")}
    gl.glTexImage3D(gl.GL_PROXY_TEXTURE_3D, 0, gl.GL_RGBA, 2048, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    None)
    out["3d_proxy"] = {"errors": errors(gl), "level": level_state(gl, "GL_PROXY_TEXTURE_3D")}
    gl.glTexImage1D(gl.GL_PROXY_TEXTURE_1D, 0, gl.GL_ALPHA8, 6, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    out["1d_proxy"] = {"errors": errors(gl), "level": level_state(gl, "GL_PROXY_TEXTURE_1D")}
    return out


add_scene("texture_state-images_1d_3d", images_1d_3d)


def images_2d(gl: GLModule) -> Any:
    out: dict[str, Any] = {}
    for internal in ("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_ALPHA",
                     "GL_RGBA4", "GL_RGB5_A1", "GL_R3_G3_B2", "GL_RGBA16"):
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, _e(gl, internal), 4, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        _pixels(gl))
        out[internal] = {"errors": errors(gl), "image": read_back(gl, "GL_TEXTURE_2D")}
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 2, 1, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, _pixels(gl, 1))
    out["sub"] = {"errors": errors(gl), "image": read_back(gl, "GL_TEXTURE_2D")}
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 2)
    gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    _pixels(gl, 4))
    gl.glTexSubImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, 0, 1, 1, 1, gl.GL_RGBA, gl.GL_FLOAT,
                       (0.5, 0.25, 1.0, 1.0))
    out["cube_face"] = {"errors": errors(gl), "image": read_back(gl, "GL_TEXTURE_CUBE_MAP_POSITIVE_Y")}
    return out


add_scene("texture_state-images_2d", images_2d)


def _draw_framebuffer(gl: GLModule) -> None:
    """A framebuffer with four different quadrants (scissored clears)."""
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    quadrants = ((0, 0, (1.0, 0.0, 0.0, 1.0)), (2, 0, (0.0, 1.0, 0.0, 0.5)), (0, 2, (0.0, 0.0, 1.0, 0.25)))
    for x, y, rgba in quadrants:
        gl.glScissor(x, y, 2, 2)
        gl.glClearColor(*rgba)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)


def copies(gl: GLModule) -> Any:
    _draw_framebuffer(gl)
    out: dict[str, Any] = {}
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 3, 2, 0)
    out["2d"] = {"errors": errors(gl), "level": level_state(gl, "GL_TEXTURE_2D"),
                 "image": read_back(gl, "GL_TEXTURE_2D")}
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 0, 2, 2, 2, 2)
    out["2d_sub"] = {"errors": errors(gl), "image": read_back(gl, "GL_TEXTURE_2D")}
    gl.glCopyTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_LUMINANCE, 0, 2, 4, 0)
    out["1d"] = {"errors": errors(gl), "level": level_state(gl, "GL_TEXTURE_1D"),
                 "image": read_back(gl, "GL_TEXTURE_1D")}
    gl.glCopyTexSubImage1D(gl.GL_TEXTURE_1D, 0, 1, 2, 0, 2)
    out["1d_sub"] = {"errors": errors(gl), "image": read_back(gl, "GL_TEXTURE_1D")}
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 2, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _pixels(gl))
    gl.glCopyTexSubImage3D(gl.GL_TEXTURE_3D, 0, 0, 0, 1, 1, 1, 2, 2)
    out["3d_sub"] = {"errors": errors(gl), "image": read_back(gl, "GL_TEXTURE_3D")}
    gl.glCopyTexImage2D(gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 0, gl.GL_RGB, 0, 0, 2, 2, 0)
    out["cube"] = {"errors": errors(gl), "level": level_state(gl, "GL_TEXTURE_CUBE_MAP_NEGATIVE_X")}
    return out


add_scene("texture_state-copies", copies)

IMAGE_ERRORS: dict[str, Call] = {
    "teximage1d_bad_target": lambda gl: gl.glTexImage1D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 0, gl.GL_RGBA,
                                                         gl.GL_UNSIGNED_BYTE, None),
    "teximage3d_level12": lambda gl: gl.glTexImage3D(gl.GL_TEXTURE_3D, 12, gl.GL_RGBA, 1, 1, 1, 0, gl.GL_RGBA,
                                                      gl.GL_UNSIGNED_BYTE, None),
    "teximage3d_too_large": lambda gl: gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 4096, 1, 1, 0,
                                                        gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None),
    "teximage3d_negative_depth": lambda gl: gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 1, 1, -1, 0,
                                                             gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None),
    "teximage2d_bitmap_type": lambda gl: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA,
                                                          gl.GL_BITMAP, None),
    "subimage_no_level": lambda gl: gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 3, 0, 0, 1, 1, gl.GL_RGBA,
                                                        gl.GL_UNSIGNED_BYTE, (1, 2, 3, 4)),
    "subimage_outside": lambda gl: gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 3, 0, 2, 1, gl.GL_RGBA,
                                                       gl.GL_UNSIGNED_BYTE, (1, 2, 3, 4, 5, 6, 7, 8)),
    "subimage_negative_offset": lambda gl: gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, -1, 0, 1, 1, gl.GL_RGBA,
                                                               gl.GL_UNSIGNED_BYTE, (1, 2, 3, 4)),
    "subimage_proxy": lambda gl: gl.glTexSubImage2D(gl.GL_PROXY_TEXTURE_2D, 0, 0, 0, 1, 1, gl.GL_RGBA,
                                                     gl.GL_UNSIGNED_BYTE, (1, 2, 3, 4)),
    "subimage1d_outside": lambda gl: gl.glTexSubImage1D(gl.GL_TEXTURE_1D, 0, 0, 1, gl.GL_RGBA,
                                                         gl.GL_UNSIGNED_BYTE, (1, 2, 3, 4)),
    "copy_bad_target": lambda gl: gl.glCopyTexImage2D(gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA, 0, 0, 2, 2, 0),
    "copy_bad_internal": lambda gl: gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, 7, 0, 0, 2, 2, 0),
    "copy_border2": lambda gl: gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 0, 0, 2, 2, 2),
    "copy_sub_no_level": lambda gl: gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 2, 0, 0, 0, 0, 1, 1),
    "copy_sub_outside": lambda gl: gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 3, 1, 0, 0, 2, 1),
    "copy_sub3d_slice": lambda gl: gl.glCopyTexSubImage3D(gl.GL_TEXTURE_3D, 0, 0, 0, 2, 0, 0, 1, 1),
    "getteximage_cube": lambda gl: gl.glGetTexImage(gl.GL_TEXTURE_CUBE_MAP, 0, gl.GL_RGBA, gl.GL_FLOAT),
    "getteximage_proxy": lambda gl: gl.glGetTexImage(gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_FLOAT),
    "getteximage_level": lambda gl: gl.glGetTexImage(gl.GL_TEXTURE_2D, 15, gl.GL_RGBA, gl.GL_FLOAT),
    "getteximage_depth": lambda gl: gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT),
}


def image_errors(gl: GLModule) -> Any:
    out = {}
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _pixels(gl, 4))
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _pixels(gl, 1))
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 1, 1, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    _pixels(gl, 2))
    for name, call in IMAGE_ERRORS.items():
        call(gl)
        out[name] = {"errors": errors(gl), "2d": level_state(gl, "GL_TEXTURE_2D"),
                     "image": list(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))}
    return out


add_scene("texture_state-image_call_errors", image_errors)


def images_int32(gl: GLModule) -> Any:
    """Luminance reads and non-RGBA8 textures as 32-bit integers (Mesa converts through float32)."""
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB4, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _pixels(gl))
    rgb4 = read_back(gl, "GL_TEXTURE_1D", wide=True)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _pixels(gl))
    luminance = read_back(gl, "GL_TEXTURE_1D", wide=True, formats=("GL_LUMINANCE", "GL_LUMINANCE_ALPHA"))
    return {"rgb4": rgb4, "luminance": luminance}


add_scene("texture_state-images_int32", images_int32)


# --- compressed textures -------------------------------------------------------------------------

DXT1 = 0x83F0  # GL_COMPRESSED_RGB_S3TC_DXT1_EXT
DXT5 = 0x83F3
LEVEL_PNAMES_COMPRESSED = (*LEVEL_PNAMES, "GL_TEXTURE_COMPRESSED_IMAGE_SIZE")


def compressed_level(gl: GLModule, target: str = "GL_TEXTURE_2D", level: int = 0) -> dict[str, Any]:
    t = _e(gl, target)
    return {p: gl.glGetTexLevelParameteriv(t, level, _e(gl, p)) for p in LEVEL_PNAMES_COMPRESSED}


def _blocks(count: int, start: int = 0) -> Any:
    return (np.arange(count, dtype=np.int64) + start).astype(np.uint8)


def compressed_blocks(gl: GLModule, size: int) -> list[int]:
    out = np.zeros(size, dtype=np.uint8)
    gl.glGetCompressedTexImage(gl.GL_TEXTURE_2D, 0, out)
    return [int(v) for v in out]


def compressed(gl: GLModule) -> Any:
    out: dict[str, Any] = {"formats": [get(gl, "GL_NUM_COMPRESSED_TEXTURE_FORMATS", "glGetIntegerv"),
                                       get(gl, "GL_COMPRESSED_TEXTURE_FORMATS", "glGetIntegerv")]}
    for internal, width, height, size in ((0x86B0, 8, 4, 16), (0x86B1, 4, 4, 16), (DXT1, 5, 3, 16),
                                          (0x83F1, 4, 4, 8), (0x83F2, 4, 8, 32), (DXT5, 4, 4, 16),
                                          (0x9274, 4, 4, 8), (0x9278, 4, 4, 16), (0x9270, 4, 4, 8),
                                          (0x9272, 4, 4, 16), (0x9271, 4, 4, 8), (0x9273, 4, 4, 16),
                                          (0x9276, 4, 4, 8)):
        gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, internal, width, height, 0, _blocks(size))
        out[hex(internal)] = {"errors": errors(gl), "level": compressed_level(gl),
                              "blocks": compressed_blocks(gl, size)}
    gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, DXT1, 8, 8, 0, _blocks(32))
    gl.glCompressedTexSubImage2D(gl.GL_TEXTURE_2D, 0, 4, 4, 4, 4, DXT1, _blocks(8, 200))
    out["sub"] = {"errors": errors(gl), "blocks": compressed_blocks(gl, 32)}
    gl.glCompressedTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 4, 8, 4, DXT1, _blocks(16, 100))
    out["sub_row"] = {"errors": errors(gl), "blocks": compressed_blocks(gl, 32)}
    gl.glCompressedTexImage2D(gl.GL_PROXY_TEXTURE_2D, 0, DXT5, 16, 16, 0, _blocks(256))
    out["proxy"] = {"errors": errors(gl), "level": level_state(gl, "GL_PROXY_TEXTURE_2D")}
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 3)
    gl.glCompressedTexImage2D(gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 1, DXT5, 4, 4, 0, _blocks(16))
    out["cube"] = {"errors": errors(gl), "level": compressed_level(gl, "GL_TEXTURE_CUBE_MAP_NEGATIVE_Z", 1)}
    return out


add_scene("texture_state-compressed", compressed)

COMPRESSED_ERRORS: dict[str, Call] = {
    "size": lambda gl: gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, DXT1, 4, 4, 0, _blocks(7)),
    "uncompressed_format": lambda gl: gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0,
                                                                 _blocks(64)),
    "generic_format": lambda gl: gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_COMPRESSED_RGB, 4, 4, 0,
                                                            _blocks(8)),
    "border": lambda gl: gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, DXT1, 4, 4, 1, _blocks(8)),
    "negative": lambda gl: gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, DXT1, -4, 4, 0, _blocks(8)),
    "level": lambda gl: gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 15, DXT1, 1, 1, 0, _blocks(8)),
    "1d": lambda gl: gl.glCompressedTexImage1D(gl.GL_TEXTURE_1D, 0, DXT1, 4, 0, _blocks(8)),
    "3d": lambda gl: gl.glCompressedTexImage3D(gl.GL_TEXTURE_3D, 0, DXT1, 4, 4, 1, 0, _blocks(8)),
    "2d_on_1d_target": lambda gl: gl.glCompressedTexImage2D(gl.GL_TEXTURE_1D, 0, DXT1, 4, 4, 0, _blocks(8)),
    "sub_misaligned": lambda gl: gl.glCompressedTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 0, 4, 4, DXT1,
                                                               _blocks(8)),
    "sub_other_format": lambda gl: gl.glCompressedTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 4, 4, DXT5,
                                                                 _blocks(16)),
    "sub_size": lambda gl: gl.glCompressedTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 4, 4, DXT1, _blocks(9)),
    "sub_outside": lambda gl: gl.glCompressedTexSubImage2D(gl.GL_TEXTURE_2D, 0, 4, 4, 8, 4, DXT1,
                                                            _blocks(16)),
    "sub_rgba": lambda gl: gl.glCompressedTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 4, 4, gl.GL_RGBA,
                                                         _blocks(64)),
    "sub_1d": lambda gl: gl.glCompressedTexSubImage1D(gl.GL_TEXTURE_1D, 0, 0, 4, DXT1, _blocks(8)),
    "get_uncompressed": lambda gl: gl.glGetCompressedTexImage(gl.GL_TEXTURE_1D, 0, np.zeros(64, np.uint8)),
    "get_level": lambda gl: gl.glGetCompressedTexImage(gl.GL_TEXTURE_2D, -1, np.zeros(64, np.uint8)),
    "size_of_uncompressed": lambda gl: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_1D, 0,
                                                                    gl.GL_TEXTURE_COMPRESSED_IMAGE_SIZE),
}


def compressed_errors(gl: GLModule) -> Any:
    gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, DXT1, 8, 8, 0, _blocks(32))
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _pixels(gl, 2))
    out = {}
    for name, call in COMPRESSED_ERRORS.items():
        call(gl)
        out[name] = {"errors": errors(gl), "level": compressed_level(gl), "blocks": compressed_blocks(gl, 32)}
    return out


add_scene("texture_state-compressed_errors", compressed_errors)


def compressed_read_back(gl: GLModule) -> Any:
    """glGetTexImage of S3TC textures decodes them (both orders of the endpoint colors)."""
    rng = np.random.default_rng(7)
    out = {}
    for internal, width, height, size in ((DXT1, 8, 4, 16), (0x83F1, 4, 8, 16), (0x83F2, 6, 5, 64),
                                          (DXT5, 8, 8, 64)):
        data = rng.integers(0, 256, size, dtype=np.uint8)
        gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, internal, width, height, 0, data)
        out[hex(internal)] = {"errors": errors(gl), "image": read_back(gl, "GL_TEXTURE_2D",
                                                                         formats=("GL_RGBA", "GL_LUMINANCE"))}
    return out


add_scene("texture_state-compressed_read_back", compressed_read_back)


# --- texture coordinate generation through feedback ------------------------------------------------

TEXGEN_TRIANGLE = (((-0.5, -0.4, -2.0), (0.2, 0.3, 0.9)), ((0.6, -0.3, -1.5), (-0.4, 0.1, 0.8)),
                   ((0.1, 0.7, -2.5), (0.0, -0.6, 0.7)), ((-0.2, 0.2, -1.0), (0.9, 0.2, 0.1)))


def _texgen_feedback(setup: Callable[[GLModule], None]) -> SceneFunction:
    """Feedback of a strip with normals under a modelview, unit 0 textured (Mesa transforms texture
    coordinates only for an enabled, complete unit) and ``setup``'s texture generation."""
    from compat_tests.scenes.capture import feedback

    def draw(gl: GLModule) -> None:
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for k, (position, normal) in enumerate(TEXGEN_TRIANGLE):
            gl.glNormal3f(*normal)
            gl.glTexCoord4f(0.25 * k, 0.5, -0.25 * k, 1.0)
            gl.glVertex3f(*position)
        gl.glEnd()

    def run(gl: GLModule) -> Any:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 0.5, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        _pixels(gl, 1))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glRotatef(30.0, 0.3, 1.0, 0.2)
        gl.glTranslatef(0.1, -0.2, 0.3)
        setup(gl)
        gl.glScalef(1.0, 1.5, 0.75)
        return {"errors": errors(gl), "capture": feedback(gl, draw, "GL_4D_COLOR_TEXTURE")}

    return run


def _gen(coords: str, mode: str) -> Callable[[GLModule], None]:
    def setup(gl: GLModule) -> None:
        for c in coords:
            gl.glTexGeni(_e(gl, f"GL_{c}"), gl.GL_TEXTURE_GEN_MODE, _e(gl, mode))
            gl.glEnable(_e(gl, f"GL_TEXTURE_GEN_{c}"))

    return setup


def _planes(gl: GLModule) -> None:
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (1.0, 2.0, -0.5, 0.25))
    gl.glTexGenfv(gl.GL_T, gl.GL_OBJECT_PLANE, (0.0, -1.0, 0.5, 1.0))
    gl.glTexGenfv(gl.GL_R, gl.GL_EYE_PLANE, (0.5, 0.25, 1.0, -0.5))
    gl.glTexGenfv(gl.GL_Q, gl.GL_EYE_PLANE, (0.0, 0.5, 0.25, 2.0))
    _gen("ST", "GL_OBJECT_LINEAR")(gl)
    _gen("RQ", "GL_EYE_LINEAR")(gl)


def _with(*steps: Callable[[GLModule], None]) -> Callable[[GLModule], None]:
    def setup(gl: GLModule) -> None:
        for step in steps:
            step(gl)

    return setup


def _texture_matrix(gl: GLModule) -> None:
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.5, 0.25, 0.0)
    gl.glScalef(2.0, 0.5, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)


def _other_unit(gl: GLModule) -> None:
    """Generation enabled on unit 1 only: unit 0's coordinates are the vertices' own."""
    gl.glActiveTexture(gl.GL_TEXTURE1)
    _gen("STRQ", "GL_OBJECT_LINEAR")(gl)
    gl.glActiveTexture(gl.GL_TEXTURE0)


TEXGEN_SCENES: dict[str, Callable[[GLModule], None]] = {
    "default_planes": _with(_gen("ST", "GL_OBJECT_LINEAR"), _gen("RQ", "GL_EYE_LINEAR")),
    "planes": _planes,
    "planes_texture_matrix": _with(_planes, _texture_matrix),
    "sphere_map": _gen("ST", "GL_SPHERE_MAP"),
    "sphere_map_normalize": _with(_gen("ST", "GL_SPHERE_MAP"), lambda gl: gl.glEnable(gl.GL_NORMALIZE)),
    "reflection_map": _with(_gen("STR", "GL_REFLECTION_MAP"), lambda gl: gl.glEnable(gl.GL_NORMALIZE)),
    "normal_map": _gen("STR", "GL_NORMAL_MAP"),
    "normal_map_rescale": _with(_gen("STR", "GL_NORMAL_MAP"), lambda gl: gl.glEnable(gl.GL_RESCALE_NORMAL)),
    "s_only": _gen("S", "GL_EYE_LINEAR"),
    "other_unit": _other_unit,
}


def _register_texgen_scenes() -> None:
    from compat_tests.scenes.capture import compare_captures

    for name, setup in TEXGEN_SCENES.items():
        add_scene(f"texture_state-texgen_feedback-{name}", _texgen_feedback(setup), width=100, height=100,
                  compare=compare_captures)


_register_texgen_scenes()


# --- GL_COMBINE drawn (unit 0) -----------------------------------------------------------------------

def _combine_pixels(settings: tuple[tuple[str, str | float], ...],
                    internal: str = "GL_RGBA") -> SceneFunction:
    """A textured quad over the 4x4 framebuffer (a 2x2 NEAREST texture, a constant primary color)
    with the GL_COMBINE ``settings`` (pname, value): the pixels read back."""

    def run(gl: GLModule) -> Any:
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, _e(gl, internal), 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        np.array([255, 128, 0, 255, 32, 64, 200, 128, 0, 255, 96, 0, 160, 160, 160, 64],
                                 dtype=np.uint8))
        for pname in ("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER"):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, _e(gl, pname), gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.25, 0.5, 0.75, 0.5))
        for pname, value in settings:
            if isinstance(value, float):
                gl.glTexEnvf(gl.GL_TEXTURE_ENV, _e(gl, pname), value)
            else:
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, _e(gl, pname), _e(gl, value))
        gl.glColor4f(0.75, 0.25, 0.5, 1.0)
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(2.0 * s - 1.0, 2.0 * t - 1.0)
        gl.glEnd()
        pixels = gl.glReadPixels(0, 0, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        return {"errors": errors(gl), "pixels": list(pixels)}

    return run


COMBINE_SCENES: dict[str, tuple[tuple[str, str | float], ...]] = {
    "default_modulate": (),
    "replace_texture": (("GL_COMBINE_RGB", "GL_REPLACE"), ("GL_COMBINE_ALPHA", "GL_REPLACE")),
    "add_constant": (("GL_COMBINE_RGB", "GL_ADD"), ("GL_SOURCE1_RGB", "GL_CONSTANT"),
                     ("GL_COMBINE_ALPHA", "GL_ADD"), ("GL_SOURCE1_ALPHA", "GL_CONSTANT")),
    "add_signed_scaled": (("GL_COMBINE_RGB", "GL_ADD_SIGNED"), ("GL_RGB_SCALE", 2.0),
                          ("GL_COMBINE_ALPHA", "GL_ADD_SIGNED"), ("GL_ALPHA_SCALE", 4.0)),
    "interpolate": (("GL_COMBINE_RGB", "GL_INTERPOLATE"), ("GL_SOURCE2_RGB", "GL_TEXTURE"),
                    ("GL_OPERAND2_RGB", "GL_SRC_ALPHA"), ("GL_SOURCE1_RGB", "GL_CONSTANT")),
    "subtract_operands": (("GL_COMBINE_RGB", "GL_SUBTRACT"), ("GL_OPERAND0_RGB", "GL_ONE_MINUS_SRC_COLOR"),
                          ("GL_OPERAND1_RGB", "GL_SRC_ALPHA"), ("GL_COMBINE_ALPHA", "GL_SUBTRACT"),
                          ("GL_OPERAND0_ALPHA", "GL_ONE_MINUS_SRC_ALPHA")),
    "dot3_rgb": (("GL_COMBINE_RGB", "GL_DOT3_RGB"), ("GL_SOURCE1_RGB", "GL_CONSTANT")),
    "dot3_rgba": (("GL_COMBINE_RGB", "GL_DOT3_RGBA"), ("GL_SOURCE1_RGB", "GL_PRIMARY_COLOR")),
    "texture0_source": (("GL_COMBINE_RGB", "GL_MODULATE"), ("GL_SOURCE0_RGB", "GL_TEXTURE0"),
                        ("GL_SOURCE1_RGB", "GL_PREVIOUS"), ("GL_SOURCE0_ALPHA", "GL_CONSTANT")),
}
for _name, _settings in COMBINE_SCENES.items():
    add_scene(f"texture_state-combine-{_name}", _combine_pixels(_settings))
add_scene("texture_state-combine-luminance_alpha", _combine_pixels(COMBINE_SCENES["add_constant"],
                                                                   "GL_LUMINANCE_ALPHA"))


# --- depth textures ------------------------------------------------------------------------------------

DEPTH_READ_TYPES = ("GL_FLOAT", "GL_UNSIGNED_INT", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_BYTE")
DEPTH_LEVEL_PNAMES = ("GL_TEXTURE_INTERNAL_FORMAT", "GL_TEXTURE_DEPTH_SIZE", "GL_TEXTURE_RED_SIZE",
                      "GL_TEXTURE_LUMINANCE_SIZE", "GL_TEXTURE_WIDTH")


def depth_state(gl: GLModule, target: str = "GL_TEXTURE_2D") -> dict[str, Any]:
    t = _e(gl, target)
    return {"level": {p: gl.glGetTexLevelParameteriv(t, 0, _e(gl, p)) for p in DEPTH_LEVEL_PNAMES},
            "image": {ty: gl.glGetTexImage(t, 0, gl.GL_DEPTH_COMPONENT, _e(gl, ty), outputType=None)
                      for ty in DEPTH_READ_TYPES}}


def depth_textures(gl: GLModule) -> Any:
    out: dict[str, Any] = {}
    depths = np.array([0.0, 0.1, 0.25, 0.5, 0.7, 0.99, 1.0, 0.3333], dtype=np.float32)
    for internal in ("GL_DEPTH_COMPONENT", "GL_DEPTH_COMPONENT16", "GL_DEPTH_COMPONENT24",
                     "GL_DEPTH_COMPONENT32"):
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, _e(gl, internal), 4, 2, 0, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT,
                        depths)
        out[internal] = {"errors": errors(gl), **depth_state(gl)}
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, 2, 2, 0, gl.GL_DEPTH_COMPONENT,
                    gl.GL_UNSIGNED_SHORT, np.array([0, 1, 30000, 65535], dtype=np.uint16))
    out["unsized_ushort"] = {"errors": errors(gl), **depth_state(gl)}
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT,
                       np.array([0.75], dtype=np.float32))
    out["sub"] = {"errors": errors(gl), **depth_state(gl)}
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_DEPTH_COMPONENT24, 4, 0, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT,
                    depths[:4])
    out["1d"] = {"errors": errors(gl), **depth_state(gl, "GL_TEXTURE_1D")}
    gl.glTexImage2D(gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT16, 8, 8, 0, gl.GL_DEPTH_COMPONENT,
                    gl.GL_FLOAT, None)
    out["proxy"] = {"errors": errors(gl), "level": {p: gl.glGetTexLevelParameteriv(
        gl.GL_PROXY_TEXTURE_2D, 0, _e(gl, p)) for p in DEPTH_LEVEL_PNAMES}}
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_MODE, gl.GL_COMPARE_R_TO_TEXTURE)
    out["compare"] = {"errors": errors(gl), "parameters": parameters(gl, "GL_TEXTURE_2D")}
    return out


add_scene("texture_state-depth_textures", depth_textures)


def _depth_copies(first: float, second: float) -> SceneFunction:
    """glCopyTex(Sub)Image2D of depth textures from a depth buffer cleared to ``first``, with a
    2 x 2 corner cleared to ``second``."""

    def run(gl: GLModule) -> Any:
        gl.glClearDepth(first)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(0, 0, 2, 2)
        gl.glClearDepth(second)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        gl.glDisable(gl.GL_SCISSOR_TEST)
        out: dict[str, Any] = {}
        gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, 1, 1, 3, 2, 0)
        out["copy"] = {"errors": errors(gl), **depth_state(gl)}
        gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 0, 0, 0, 1, 2)
        out["copy_sub"] = {"errors": errors(gl), **depth_state(gl)}
        gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT16, 0, 0, 4, 4, 0)
        out["copy16"] = {"errors": errors(gl), **depth_state(gl)}
        return out

    return run


add_scene("texture_state-depth_copies", _depth_copies(0.375, 0.625))
add_scene("texture_state-depth_copies_rounding", _depth_copies(0.375, 0.8125))

DEPTH_ERRORS: dict[str, Call] = {
    "depth_internal_rgba_data": lambda gl: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, 2, 2,
                                                            0, gl.GL_RGBA, gl.GL_FLOAT, None),
    "rgba_internal_depth_data": lambda gl: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0,
                                                            gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, None),
    "depth_3d": lambda gl: gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_DEPTH_COMPONENT, 2, 2, 2, 0,
                                            gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, None),
    "sub_color_into_depth": lambda gl: gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 1, 1, gl.GL_RED,
                                                           gl.GL_FLOAT, np.array([0.5], dtype=np.float32)),
    "read_depth_as_rgba": lambda gl: gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_FLOAT),
    "read_color_as_depth": lambda gl: gl.glGetTexImage(gl.GL_TEXTURE_1D, 0, gl.GL_DEPTH_COMPONENT,
                                                        gl.GL_FLOAT),
}


def depth_errors(gl: GLModule) -> Any:
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT24, 2, 2, 0, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT,
                    np.array([0.0, 0.25, 0.5, 1.0], dtype=np.float32))
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _pixels(gl, 2))
    out = {}
    for name, call in DEPTH_ERRORS.items():
        call(gl)
        out[name] = {"errors": errors(gl), **depth_state(gl)}
    return out


add_scene("texture_state-depth_errors", depth_errors)


# --- packed types and pixel transfer in texture images ---------------------------------------------

PACKED_READS = (("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5"), ("GL_RGBA", "GL_UNSIGNED_SHORT_4_4_4_4_REV"),
                ("GL_BGRA", "GL_UNSIGNED_INT_8_8_8_8_REV"), ("GL_RGBA", "GL_UNSIGNED_INT_10_10_10_2"),
                ("GL_RGB", "GL_UNSIGNED_BYTE_3_3_2"), ("GL_BGRA", "GL_UNSIGNED_SHORT_1_5_5_5_REV"))


def packed_and_transfer(gl: GLModule) -> Any:
    out: dict[str, Any] = {}
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_SHORT_5_6_5,
                    np.array([0xF800, 0x07E0, 0x001F, 0x8410], dtype=np.uint16))
    out["565"] = {"errors": errors(gl), "image": read_back(gl, "GL_TEXTURE_2D", formats=("GL_RGBA",))}
    for internal in ("GL_RGBA", "GL_RGB5_A1"):
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, _e(gl, internal), 4, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        _pixels(gl))
        out[f"packed_reads_{internal}"] = {
            f"{f}-{t}": gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, _e(gl, f), _e(gl, t), outputType=None)
            for f, t in PACKED_READS}
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.25)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _pixels(gl))
    out["transfer"] = {"errors": errors(gl), "image": read_back(gl, "GL_TEXTURE_2D", formats=("GL_RGBA",))}
    gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.0)
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 0.5)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT24, 2, 1, 0, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT,
                    np.array([0.5, 1.0], dtype=np.float32))
    out["depth_transfer"] = {"errors": errors(gl), **depth_state(gl)}
    return out


add_scene("texture_state-packed_and_transfer", packed_and_transfer)


def copy_with_transfer(gl: GLModule) -> Any:
    """glCopyTexImage2D applies the pixel transfer operations to the colors it reads."""
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.25)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 0, 0, 2, 2, 0)
    return {"errors": errors(gl), "image": read_back(gl, "GL_TEXTURE_2D", formats=("GL_RGBA",))}


add_scene("texture_state-copy_with_transfer", copy_with_transfer, mesa_divergence=(
    "Mesa 22.3 (llvmpipe) glCopyTexImage2D with pixel transfer operations: the second row of the "
    "copy reads as black (only the bias is left); the spec and fixedgl copy the cleared color"))

FORMAT_TYPE_ERRORS: dict[str, Call] = {
    "packed_wrong_format": lambda gl: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA,
                                                       gl.GL_UNSIGNED_SHORT_5_6_5, None),
    "bitmap": lambda gl: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_BITMAP,
                                          None),
    "depth_packed": lambda gl: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, 2, 2, 0,
                                                gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_SHORT_5_6_5, None),
    "sub_packed_wrong_format": lambda gl: gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 1, 1, gl.GL_BGRA,
                                                              gl.GL_UNSIGNED_BYTE_3_3_2, bytes(4)),
    "get_packed_wrong_format": lambda gl: gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGB,
                                                            gl.GL_UNSIGNED_SHORT_4_4_4_4),
}


def format_type_errors(gl: GLModule) -> Any:
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _pixels(gl, 4))
    out = {}
    for name, call in FORMAT_TYPE_ERRORS.items():
        call(gl)
        out[name] = {"errors": errors(gl), "level": level_state(gl, "GL_TEXTURE_2D"),
                     "image": list(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))}
    return out


add_scene("texture_state-format_type_errors", format_type_errors)


def images_in_lists(gl: GLModule) -> Any:
    """glTex(Sub)Image* in a display list keep their data as unpacked when compiled (the unpack
    modes of that moment), and the pixel transfer of the moment they run."""
    data = np.arange(60, dtype=np.uint8) * 4
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 5)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 1)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 3, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 2, 1, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, data[30:])
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data[8:])
    gl.glEndList()
    before = level_state(gl, "GL_TEXTURE_2D")
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 0)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)
    gl.glPixelTransferf(gl.GL_BLUE_SCALE, 0.5)
    gl.glCallList(1)
    return {"errors": errors(gl), "before": before, "level": level_state(gl, "GL_TEXTURE_2D"),
            "image": read_back(gl, "GL_TEXTURE_2D", formats=("GL_RGBA",)),
            "image_1d": read_back(gl, "GL_TEXTURE_1D", formats=("GL_RGBA",))}


add_scene("texture_state-images_in_lists", images_in_lists)


# --- which levels and targets unit 0 draws --------------------------------------------------------

LEVEL_COLORS = ((255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (255, 255, 0, 255),
                (0, 255, 255, 255), (255, 0, 255, 255))


def _mipmapped(gl: GLModule, first: int = 0, size: int = 16) -> None:
    """A 2D texture whose levels ``first``.. are solid colors (level k: LEVEL_COLORS[k])."""
    level, width = first, size
    while width >= 1:
        data = np.tile(np.array(LEVEL_COLORS[level], dtype=np.uint8), width * width)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, width, width, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        data)
        level, width = level + 1, width // 2


def _drawn_quad(setup: Callable[[GLModule], None]) -> SceneFunction:
    """The 4x4 framebuffer covered by a quad textured over [0, 1]^2 after ``setup``: its pixels."""

    def run(gl: GLModule) -> Any:
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        setup(gl)
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(2.0 * s - 1.0, 2.0 * t - 1.0)
        gl.glEnd()
        pixels = gl.glReadPixels(0, 0, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        return {"errors": errors(gl), "pixels": list(pixels)}

    return run


def _param(name: str, value: float | str) -> Callable[[GLModule], None]:
    def setup(gl: GLModule) -> None:
        if isinstance(value, str):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, _e(gl, name), _e(gl, value))
        else:
            gl.glTexParameterf(gl.GL_TEXTURE_2D, _e(gl, name), value)

    return setup


def _one_level(gl: GLModule) -> None:
    """Only level 0 of a texture with the default (mipmap) minification filter."""
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _pixels(gl, 4))
    gl.glEnable(gl.GL_TEXTURE_2D)


def _mipmaps(first: int = 0, filter: str = "GL_NEAREST_MIPMAP_NEAREST") -> Callable[[GLModule], None]:
    def setup(gl: GLModule) -> None:
        _mipmapped(gl, first)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, _e(gl, filter))
        gl.glEnable(gl.GL_TEXTURE_2D)

    return setup


def _texture_1d(also: str | None = None) -> Callable[[GLModule], None]:
    def setup(gl: GLModule) -> None:
        gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        _pixels(gl, 4))
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_BORDER)
        gl.glEnable(gl.GL_TEXTURE_1D)
        if also == "GL_TEXTURE_2D":
            _one_level(gl)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        elif also == "GL_TEXTURE_3D":
            gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 1, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                            _pixels(gl, 1))
            gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
            gl.glEnable(gl.GL_TEXTURE_3D)

    return setup


DRAWN_SCENES: dict[str, Callable[[GLModule], None]] = {
    "one_level_mipmap_filter": _one_level,
    "one_level_max_level_0": _with(_one_level, _param("GL_TEXTURE_MAX_LEVEL", 0.0)),
    "mipmaps": _mipmaps(),
    "mipmaps_linear": _mipmaps(filter="GL_LINEAR_MIPMAP_LINEAR"),
    "base_level_1": _with(_mipmaps(1), _param("GL_TEXTURE_BASE_LEVEL", 1.0)),
    "base_level_missing": _with(_mipmaps(), _param("GL_TEXTURE_BASE_LEVEL", 9.0)),
    "max_level_1": _with(_mipmaps(), _param("GL_TEXTURE_MAX_LEVEL", 1.0)),
    "base_above_max": _with(_mipmaps(), _param("GL_TEXTURE_BASE_LEVEL", 2.0),
                            _param("GL_TEXTURE_MAX_LEVEL", 1.0)),
    "min_lod_3": _with(_mipmaps(), _param("GL_TEXTURE_MIN_LOD", 3.0)),
    "max_lod_1": _with(_mipmaps(), _param("GL_TEXTURE_MAX_LOD", 1.0)),
    "lod_bias_param": _with(_mipmaps(), _param("GL_TEXTURE_LOD_BIAS", -1.0)),
    "lod_bias_env": _with(_mipmaps(), lambda gl: gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL,
                                                              gl.GL_TEXTURE_LOD_BIAS, 1.0)),
    "texture_1d": _texture_1d(),
    "texture_2d_over_1d": _texture_1d("GL_TEXTURE_2D"),
    "unit_1_only": _with(lambda gl: gl.glActiveTexture(gl.GL_TEXTURE1), _one_level,
                         lambda gl: gl.glActiveTexture(gl.GL_TEXTURE0)),
}
for _name, _setup in DRAWN_SCENES.items():
    add_scene(f"texture_state-drawn-{_name}", _drawn_quad(_setup))
add_scene("texture_state-drawn-texture_3d_over_1d", _drawn_quad(_texture_1d("GL_TEXTURE_3D")))


def generated_mipmaps(gl: GLModule) -> Any:
    """GL_GENERATE_MIPMAP builds the levels above the base level, up to GL_TEXTURE_MAX_LEVEL."""
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BASE_LEVEL, 1)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LEVEL, 3)
    data = np.array([0, 64, 128, 255] * 16, dtype=np.uint8)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 1, gl.GL_RGBA, 8, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    out = {"errors": errors(gl)}
    for level in range(5):
        out[f"level{level}"] = {p: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, level, _e(gl, p))
                                for p in ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT")}
    out["image3"] = read_back(gl, "GL_TEXTURE_2D", 3, formats=("GL_RGBA",))
    return out


add_scene("texture_state-generated_mipmaps", generated_mipmaps)


def color_index_images(gl: GLModule) -> Any:
    """Color-index texture data goes through the index shift and offset and the I_TO_* maps."""
    indices = np.array([0, 1, 2, 3], dtype=np.uint8)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_R, 4, [0.0, 1.0, 0.5, 0.25])
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_G, 4, [1.0, 0.0, 0.25, 0.5])
    out: dict[str, Any] = {}
    for internal in ("GL_RGBA", "GL_LUMINANCE"):
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, _e(gl, internal), 2, 2, 0, gl.GL_COLOR_INDEX,
                        gl.GL_UNSIGNED_BYTE, indices)
        out[internal] = {"errors": errors(gl), "image": read_back(gl, "GL_TEXTURE_2D", formats=("GL_RGBA",))}
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 1, 0, gl.GL_COLOR_INDEX, gl.GL_BITMAP,
                    np.array([0xA5], dtype=np.uint8))
    out["bitmap_offset"] = {"errors": errors(gl),
                            "image": read_back(gl, "GL_TEXTURE_2D", formats=("GL_RGBA",))}
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE,
                    indices)
    out["stencil"] = errors(gl)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, 2, 2, 0, gl.GL_COLOR_INDEX,
                    gl.GL_UNSIGNED_BYTE, indices)
    out["into_depth"] = errors(gl)
    out["read_as_index"] = [gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE,
                                             outputType=None), errors(gl)]
    return out


add_scene("texture_state-color_index_images", color_index_images)


def delete_bound_on_units(gl: GLModule) -> Any:
    """glDeleteTextures unbinds the name on every unit that has it bound."""
    for unit in (0, 2, 5):
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 5)
        gl.glBindTexture(gl.GL_TEXTURE_1D, 6)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glDeleteTextures([5])
    return {"errors": errors(gl), "units": all_units(gl),
            "is_texture": [gl.glIsTexture(5), gl.glIsTexture(6)]}


add_scene("texture_state-delete_bound_on_units", delete_bound_on_units)
