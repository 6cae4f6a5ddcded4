"""glLight*, glMaterial*, glLightModel*, glColorMaterial, glShadeModel and their queries.

Validation happens before any state changes; the tables below are the single description of
which parameters exist, how many values each takes and which are colors (colors given as
integers use GL's normalized mapping, other integer parameters convert directly).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl import extensions as ext
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_value
from fixedgl.state import (
    COLOR_MATERIAL_TERMS,
    FACES,
    MAX_LIGHTS,
    MAX_SHININESS,
    MAX_SPOT_EXPONENT,
    ColorMaterialState,
)

__all__ = ["glColorMaterial", "glGetLightfv", "glGetLightiv", "glGetMaterialfv", "glGetMaterialiv",
    "glLightModelf", "glLightModelfv", "glLightModeli", "glLightModeliv", "glLightf", "glLightfv",
    "glLighti", "glLightiv", "glMaterialf", "glMaterialfv", "glMateriali", "glMaterialiv", "glShadeModel"]


@dataclass(frozen=True)
class Param:
    """One settable parameter: the record field it sets and how its values are read."""

    field: str
    count: int
    is_color: bool = False
    query_int: str = "truncated"  # how glGet*iv converts it: mapped, truncated, rounded


LIGHT_PARAMS: dict[int, Param] = {
    gl.GL_AMBIENT: Param("ambient", 4, True, "mapped"),
    gl.GL_DIFFUSE: Param("diffuse", 4, True, "mapped"),
    gl.GL_SPECULAR: Param("specular", 4, True, "mapped"),
    gl.GL_POSITION: Param("position", 4),
    gl.GL_SPOT_DIRECTION: Param("spot_direction", 3),
    gl.GL_SPOT_EXPONENT: Param("spot_exponent", 1),
    gl.GL_SPOT_CUTOFF: Param("spot_cutoff", 1),
    gl.GL_CONSTANT_ATTENUATION: Param("constant_attenuation", 1),
    gl.GL_LINEAR_ATTENUATION: Param("linear_attenuation", 1),
    gl.GL_QUADRATIC_ATTENUATION: Param("quadratic_attenuation", 1),
    # fixedgl extensions (fixedgl.extensions)
    ext.FIXEDGL_ATTENUATION_MODEL: Param("attenuation_model", 1),
    ext.FIXEDGL_ATTENUATION_RADIUS: Param("attenuation_radius", 1),
}
MATERIAL_PARAMS: dict[int, Param] = {
    gl.GL_AMBIENT: Param("ambient", 4, True, "mapped"),
    gl.GL_DIFFUSE: Param("diffuse", 4, True, "mapped"),
    gl.GL_SPECULAR: Param("specular", 4, True, "mapped"),
    gl.GL_EMISSION: Param("emission", 4, True, "mapped"),
    gl.GL_SHININESS: Param("shininess", 1, query_int="rounded"),
    gl.GL_COLOR_INDEXES: Param("color_indexes", 3, query_int="rounded"),
}
# Settable but not queryable: GL_AMBIENT_AND_DIFFUSE sets both terms.
MATERIAL_SET_PARAMS = MATERIAL_PARAMS | {gl.GL_AMBIENT_AND_DIFFUSE: Param("ambient", 4, True)}
LIGHT_MODEL_PARAMS: dict[int, Param] = {
    gl.GL_LIGHT_MODEL_AMBIENT: Param("ambient", 4, True),
    gl.GL_LIGHT_MODEL_LOCAL_VIEWER: Param("local_viewer", 1),
    gl.GL_LIGHT_MODEL_TWO_SIDE: Param("two_side", 1),
    gl.GL_LIGHT_MODEL_COLOR_CONTROL: Param("color_control", 1),
    ext.FIXEDGL_SPECULAR_MODEL: Param("specular_model", 1),  # a fixedgl extension
}
COLOR_CONTROLS = (gl.GL_SINGLE_COLOR, gl.GL_SEPARATE_SPECULAR_COLOR)
QUERY_INT = {
    "mapped": convert.float_to_int_mapped,
    "truncated": convert.float_to_int_truncated,
    "rounded": convert.float_to_int_rounded,
}


def _lookup(table: dict[int, Param], pname: int, what: str) -> Param:
    param = table.get(pname)
    if param is None:
        raise invalid_enum(f"{pname!r} is not a {what} parameter")
    return param


def _light_index(light: int) -> int:
    index = int(light) - gl.GL_LIGHT0
    if not 0 <= index < MAX_LIGHTS:
        raise invalid_enum(f"{light!r} is not GL_LIGHT0..GL_LIGHT{MAX_LIGHTS - 1}")
    return index


def _read(call: str, param: Param, params: Any, integer: bool) -> tuple[float, ...]:
    values = convert.vector(call, params, param.count)
    if integer:
        values = tuple(float(int(v)) for v in values)
        if param.is_color:
            values = convert.normalized_signed(values, 32)
    return values


# Exponents are stored as GL stores them, as float32: pow is discontinuous at exponent 0, so the
# float32 evaluator and the float64 reference must see the same exponent (a denormal double
# shininess would be 0 for one and not for the other).
EXPONENTS = (gl.GL_SHININESS, gl.GL_SPOT_EXPONENT)


def _as_stored(pname: int, value: float) -> float:
    return float(np.float32(value)) if pname in EXPONENTS else value


def _padded(call: str, param: Any) -> tuple[float, float, float, float]:
    """The scalar forms pass one value; like Mesa, the remaining components are zero."""
    return (convert.scalar(call, param), 0.0, 0.0, 0.0)


def _as_result(values: Sequence[float] | np.ndarray, dtype: type) -> Any:
    """PyOpenGL returns a numpy scalar for one value, an array for several."""
    array = np.asarray(values, dtype=dtype)
    return array[0] if array.size == 1 else array


# --- glLight -----------------------------------------------------------------------------------

ATTENUATION_FACTORS = (gl.GL_CONSTANT_ATTENUATION, gl.GL_LINEAR_ATTENUATION, gl.GL_QUADRATIC_ATTENUATION)


def _set_light(ctx: Context, call: str, light: int, pname: int, params: Any, integer: bool) -> None:
    index = _light_index(light)
    param = _lookup(LIGHT_PARAMS, pname, "light")
    values = _read(call, param, params, integer)
    v = convert.as_gl_float(values[0])  # validated as the float32 GL receives
    if pname == gl.GL_SPOT_EXPONENT and (v < 0 or v > MAX_SPOT_EXPONENT):
        raise invalid_value(f"spot exponent {v} is outside [0, {MAX_SPOT_EXPONENT:g}]")
    if pname == gl.GL_SPOT_CUTOFF and (v < 0 or v > 90) and v != 180:
        raise invalid_value(f"spot cutoff {v} is outside [0, 90] and is not 180")
    if pname in ATTENUATION_FACTORS and v < 0:
        raise invalid_value(f"attenuation factor {v} is negative")
    if pname == ext.FIXEDGL_ATTENUATION_RADIUS and not v > 0:
        raise invalid_value(f"attenuation radius {v} is not > 0")
    if pname == ext.FIXEDGL_ATTENUATION_MODEL:
        if values[0] not in ext.ATTENUATION_MODELS:
            raise invalid_enum(f"{values[0]:g} is not a FIXEDGL_ATTENUATION_* model")
        ctx.lighting = ctx.lighting.with_light(
            index, attenuation_model=convert.named(values[0], ext.ATTENUATION_MODELS))
        return
    modelview = ctx.modelview
    with np.errstate(invalid="ignore", over="ignore"):  # NaN / Inf values are stored as given
        if pname == gl.GL_POSITION:
            values = tuple(float(c) for c in modelview @ np.array(values))
        elif pname == gl.GL_SPOT_DIRECTION:
            values = tuple(float(c) for c in modelview[:3, :3] @ np.array(values))
    ctx.lighting = ctx.lighting.with_light(
        index, **{param.field: values if param.count > 1 else _as_stored(pname, v)})


@entry_point()
def glLightfv(ctx: Context, light: int, pname: int, params: Any) -> None:
    """Set a light parameter; positions and spot directions go through the current modelview."""
    _set_light(ctx, "glLightfv", light, pname, params, integer=False)


@entry_point()
def glLightiv(ctx: Context, light: int, pname: int, params: Any) -> None:
    _set_light(ctx, "glLightiv", light, pname, params, integer=True)


@entry_point()
def glLightf(ctx: Context, light: int, pname: int, param: float) -> None:
    _set_light(ctx, "glLightf", light, pname, _padded("glLightf", param), integer=False)


@entry_point()
def glLighti(ctx: Context, light: int, pname: int, param: int) -> None:
    _set_light(ctx, "glLighti", light, pname, _padded("glLighti", param), integer=True)


def _get_light(ctx: Context, light: int, pname: int, integer: bool) -> Any:
    index = _light_index(light)
    param = _lookup(LIGHT_PARAMS, pname, "light")
    value = getattr(ctx.lighting.lights[index], param.field)
    values = value if param.count > 1 else (value,)
    if integer:
        return _as_result(QUERY_INT[param.query_int](values), np.int32)
    return _as_result(values, np.float32)


@entry_point(listable=False)
def glGetLightfv(ctx: Context, light: int, pname: int) -> Any:
    """A light parameter as GL stores it (positions and directions in eye coordinates)."""
    return _get_light(ctx, light, pname, integer=False)


@entry_point(listable=False)
def glGetLightiv(ctx: Context, light: int, pname: int) -> Any:
    return _get_light(ctx, light, pname, integer=True)


# --- glMaterial --------------------------------------------------------------------------------

def _faces(face: int) -> tuple[str, ...]:
    faces = FACES.get(face)
    if faces is None:
        raise invalid_enum(f"{face!r} is not GL_FRONT, GL_BACK or GL_FRONT_AND_BACK")
    return faces


def _set_material(ctx: Context, call: str, face: int, pname: int, params: Any, integer: bool) -> None:
    faces = _faces(face)
    param = _lookup(MATERIAL_SET_PARAMS, pname, "material")
    values = _read(call, param, params, integer)
    shininess = convert.as_gl_float(values[0])
    if pname == gl.GL_SHININESS and (shininess < 0 or shininess > MAX_SHININESS):
        raise invalid_value(f"shininess {values[0]} is outside [0, {MAX_SHININESS:g}]")
    fields = ("ambient", "diffuse") if pname == gl.GL_AMBIENT_AND_DIFFUSE else (param.field,)
    new_value = values if param.count > 1 else _as_stored(pname, values[0])
    materials = {}
    for name in faces:
        # While GL_COLOR_MATERIAL is on, the terms it tracks ignore glMaterial.
        tracked = ctx.lighting.color_material.tracked(name) if ctx.enabled[gl.GL_COLOR_MATERIAL] else ()
        changes = {f: new_value for f in fields if f not in tracked}
        if changes:
            materials[name] = replace(getattr(ctx.lighting, name), **changes)
    if materials:
        ctx.lighting = replace(ctx.lighting, **materials)
    if ctx.immediate is not None:  # a per-vertex material: applies to the vertices that follow
        ctx.immediate.material_changed(ctx.lighting.front, ctx.lighting.back)


@entry_point(inside_begin=True)
def glMaterialfv(ctx: Context, face: int, pname: int, params: Any) -> None:
    """Set a material parameter of one or both faces (allowed between glBegin and glEnd)."""
    _set_material(ctx, "glMaterialfv", face, pname, params, integer=False)


@entry_point(inside_begin=True)
def glMaterialiv(ctx: Context, face: int, pname: int, params: Any) -> None:
    _set_material(ctx, "glMaterialiv", face, pname, params, integer=True)


@entry_point(inside_begin=True)
def glMaterialf(ctx: Context, face: int, pname: int, param: float) -> None:
    _set_material(ctx, "glMaterialf", face, pname, _padded("glMaterialf", param), integer=False)


@entry_point(inside_begin=True)
def glMateriali(ctx: Context, face: int, pname: int, param: int) -> None:
    _set_material(ctx, "glMateriali", face, pname, _padded("glMateriali", param), integer=True)


def _get_material(ctx: Context, face: int, pname: int, integer: bool) -> Any:
    if face not in (gl.GL_FRONT, gl.GL_BACK):
        raise invalid_enum(f"glGetMaterial takes GL_FRONT or GL_BACK, not {face!r}")
    param = _lookup(MATERIAL_PARAMS, pname, "queryable material")
    value = getattr(ctx.lighting.front if face == gl.GL_FRONT else ctx.lighting.back, param.field)
    values = value if param.count > 1 else (value,)
    if integer:
        return _as_result(QUERY_INT[param.query_int](values), np.int32)
    return _as_result(values, np.float32)


@entry_point(listable=False)
def glGetMaterialfv(ctx: Context, face: int, pname: int) -> Any:
    return _get_material(ctx, face, pname, integer=False)


@entry_point(listable=False)
def glGetMaterialiv(ctx: Context, face: int, pname: int) -> Any:
    return _get_material(ctx, face, pname, integer=True)


# --- glLightModel ------------------------------------------------------------------------------

def _set_light_model(ctx: Context, call: str, pname: int, params: Any, integer: bool) -> None:
    param = _lookup(LIGHT_MODEL_PARAMS, pname, "light model")
    values = _read(call, param, params, integer)
    if pname == gl.GL_LIGHT_MODEL_AMBIENT:
        change: Any = values
    elif pname == gl.GL_LIGHT_MODEL_COLOR_CONTROL:
        if values[0] not in COLOR_CONTROLS:
            raise invalid_enum(f"{values[0]:g} is not GL_SINGLE_COLOR or GL_SEPARATE_SPECULAR_COLOR")
        change = convert.named(values[0], COLOR_CONTROLS)
    elif pname == ext.FIXEDGL_SPECULAR_MODEL:
        if values[0] not in ext.SPECULAR_MODELS:
            raise invalid_enum(f"{values[0]:g} is not FIXEDGL_BLINN_PHONG or FIXEDGL_PHONG")
        change = convert.named(values[0], ext.SPECULAR_MODELS)
    else:
        change = values[0] != 0
    ctx.lighting = replace(ctx.lighting, model=replace(ctx.lighting.model, **{param.field: change}))


@entry_point()
def glLightModelfv(ctx: Context, pname: int, params: Any) -> None:
    _set_light_model(ctx, "glLightModelfv", pname, params, integer=False)


@entry_point()
def glLightModeliv(ctx: Context, pname: int, params: Any) -> None:
    _set_light_model(ctx, "glLightModeliv", pname, params, integer=True)


@entry_point()
def glLightModelf(ctx: Context, pname: int, param: float) -> None:
    _set_light_model(ctx, "glLightModelf", pname, _padded("glLightModelf", param), integer=False)


@entry_point()
def glLightModeli(ctx: Context, pname: int, param: int) -> None:
    _set_light_model(ctx, "glLightModeli", pname, _padded("glLightModeli", param), integer=True)


# --- glColorMaterial, glShadeModel -------------------------------------------------------------

@entry_point()
def glColorMaterial(ctx: Context, face: int, mode: int) -> None:
    """Choose which material terms follow the current color while GL_COLOR_MATERIAL is enabled."""
    _faces(face)
    if mode not in COLOR_MATERIAL_TERMS:
        raise invalid_enum(f"{mode!r} is not a glColorMaterial mode")
    tracking = ColorMaterialState(face=convert.named(face, FACES),
                                  mode=convert.named(mode, COLOR_MATERIAL_TERMS))
    ctx.lighting = replace(ctx.lighting, color_material=tracking)
    if ctx.enabled[gl.GL_COLOR_MATERIAL]:
        ctx.apply_color_material()


@entry_point()
def glShadeModel(ctx: Context, mode: int) -> None:
    if mode not in (gl.GL_FLAT, gl.GL_SMOOTH):
        raise invalid_enum(f"{mode!r} is not GL_FLAT or GL_SMOOTH")
    ctx.lighting = replace(ctx.lighting, shade_model=convert.named(mode, (gl.GL_FLAT, gl.GL_SMOOTH)))
