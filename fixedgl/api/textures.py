"""Texture objects, their parameters and the texture environment: glGenTextures, glBindTexture,
glDeleteTextures, glIsTexture, glPrioritizeTextures, glAreTexturesResident, glTexParameter*,
glGetTexParameter*, glTexEnv*, glGetTexEnv*.

Bindings and the environment belong to the active texture unit (``ctx.texture_units``, selected
by glActiveTexture); :func:`active_unit` and :func:`replace_active_unit` are how entry points
read and change it. Texture images are specified in :mod:`fixedgl.api.texture_images`.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_operation, invalid_value
from fixedgl.raster.state import (
    TARGET_BINDINGS,
    TEXTURE_TARGETS,
    TextureEnvState,
    TextureUnitState,
)
from fixedgl.raster.textures import (
    COMPARE_FUNCS,
    COMPARE_MODES,
    DEPTH_TEXTURE_MODES,
    ENV_MODES,
    MAG_FILTERS,
    MIN_FILTERS,
    WRAP_MODES,
    TextureObject,
)
from fixedgl.state import MAX_TEXTURE_UNITS

__all__ = [
    "glAreTexturesResident", "glBindTexture", "glDeleteTextures", "glGenTextures", "glGetTexEnvfv",
    "glGetTexEnviv", "glGetTexParameterfv", "glGetTexParameteriv", "glIsTexture", "glPrioritizeTextures",
    "glTexEnvf", "glTexEnvfv", "glTexEnvi", "glTexEnviv", "glTexParameterf", "glTexParameterfv",
    "glTexParameteri", "glTexParameteriv",
]

# Texture parameters taking an enum, with the values each accepts.
ENUM_PARAMS: dict[int, tuple[str, tuple[int, ...]]] = {
    gl.GL_TEXTURE_MIN_FILTER: ("min_filter", MIN_FILTERS),
    gl.GL_TEXTURE_MAG_FILTER: ("mag_filter", MAG_FILTERS),
    gl.GL_TEXTURE_WRAP_S: ("wrap_s", WRAP_MODES),
    gl.GL_TEXTURE_WRAP_T: ("wrap_t", WRAP_MODES),
    gl.GL_TEXTURE_WRAP_R: ("wrap_r", WRAP_MODES),
    gl.GL_TEXTURE_COMPARE_MODE: ("compare_mode", COMPARE_MODES),
    gl.GL_TEXTURE_COMPARE_FUNC: ("compare_func", COMPARE_FUNCS),
    gl.GL_DEPTH_TEXTURE_MODE: ("depth_texture_mode", DEPTH_TEXTURE_MODES),
}
NUMBER_PARAMS = {
    gl.GL_TEXTURE_PRIORITY: "priority", gl.GL_TEXTURE_MIN_LOD: "min_lod",
    gl.GL_TEXTURE_MAX_LOD: "max_lod", gl.GL_TEXTURE_BASE_LEVEL: "base_level",
    gl.GL_TEXTURE_MAX_LEVEL: "max_level", gl.GL_GENERATE_MIPMAP: "generate_mipmap",
    gl.GL_TEXTURE_LOD_BIAS: "lod_bias",
}
# How glGetTexParameteriv turns each float parameter into an integer (Mesa 22.3's texparam.c):
# the priority as a color (FLOAT_TO_INT), the others rounded.
PARAM_INT_RULES = {gl.GL_TEXTURE_PRIORITY: "mapped", gl.GL_TEXTURE_BORDER_COLOR: "mapped"}


def _target(call: str, target: int) -> int:
    if target not in TEXTURE_TARGETS:
        raise invalid_enum(f"{call}: {target!r} is not a texture target")
    return int(target)


def active_unit(ctx: Context) -> TextureUnitState:
    """The state of the active texture unit (glActiveTexture)."""
    return ctx.texture_units[ctx.active_texture]


def replace_active_unit(ctx: Context, **changes: Any) -> None:
    """Replace fields of the active unit's record (one state change)."""
    units = list(ctx.texture_units)
    units[ctx.active_texture] = replace(units[ctx.active_texture], **changes)
    ctx.texture_units = tuple(units)


def bound_texture(ctx: Context, target: int, unit: int | None = None) -> TextureObject:
    """The texture object bound to ``target`` on ``unit`` (the active one by default); name 0 is
    the default texture."""
    bindings = ctx.texture_units[ctx.active_texture if unit is None else unit].bindings
    return ctx.textures.get(target, bindings.name(target))


# --- texture objects -----------------------------------------------------------------------------

@entry_point(listable=False)
def glGenTextures(ctx: Context, n: int) -> Any:
    """``n`` unused names: one ``numpy.uint32`` for n = 1, else a uint32 array (as PyOpenGL)."""
    count = convert.integer("glGenTextures", n)
    if count < 0:
        raise invalid_value(f"glGenTextures: negative count {count}")
    names = np.array(ctx.textures.generate(count), dtype=np.uint32)
    return names[0] if count == 1 else names


@entry_point()
def glBindTexture(ctx: Context, target: int, texture: int) -> None:
    key = _target("glBindTexture", target)
    name = convert.integer("glBindTexture", texture)
    existing = ctx.textures.objects.get(name)
    if existing is not None and existing.target not in (None, key):
        raise invalid_operation(f"glBindTexture: texture {name} was created for another target")
    ctx.textures.bind(key, name)
    replace_active_unit(ctx, bindings=active_unit(ctx).bindings.with_binding(key, name))


def _names(call: str, n: Any, textures: Any) -> list[int]:
    """The names of ``call(names)`` or ``call(n, names)`` (PyOpenGL accepts both)."""
    if textures is None:
        values = np.atleast_1d(convert.numeric_array(call, n)).reshape(-1)
    else:
        count = convert.integer(call, n)
        if count < 0:
            raise invalid_value(f"{call}: negative count {count}")
        values = np.atleast_1d(convert.numeric_array(call, textures)).reshape(-1)[:count]
    return [int(v) for v in values]


@entry_point(listable=False)
def glDeleteTextures(ctx: Context, n: Any, textures: Any = None) -> None:
    """``glDeleteTextures(names)`` or ``glDeleteTextures(n, names)``, as PyOpenGL accepts both.
    Textures bound on any unit revert to the default texture."""
    for name in _names("glDeleteTextures", n, textures):
        if name == 0:
            continue
        units = []
        for unit in ctx.texture_units:
            bindings = unit.bindings
            for target, bound in bindings.bound:
                if bound == name:
                    bindings = bindings.with_binding(target, 0)
            units.append(unit if bindings is unit.bindings else replace(unit, bindings=bindings))
        ctx.texture_units = tuple(units)
        ctx.textures.delete(name)


@entry_point(on_error=gl.GL_FALSE, listable=False)
def glIsTexture(ctx: Context, texture: int) -> int:
    """True for names that have been bound (a generated name alone is not yet a texture)."""
    name = convert.integer("glIsTexture", texture)
    return gl.GL_TRUE if name in ctx.textures.objects else gl.GL_FALSE


@entry_point()
def glPrioritizeTextures(ctx: Context, n: Any, textures: Any = None, priorities: Any = None) -> None:
    """``glPrioritizeTextures(names, priorities)`` or ``(n, names, priorities)``: set the
    GL_TEXTURE_PRIORITY of existing objects (clamped to [0, 1]); name 0 and unknown names are
    skipped, as Mesa does."""
    call = "glPrioritizeTextures"
    if priorities is None:
        n, textures, priorities = None, n, textures
    names = _names(call, textures, None) if n is None else _names(call, n, textures)
    values = np.atleast_1d(convert.numeric_array(call, priorities)).reshape(-1)
    if values.size < len(names):
        raise ValueError(f"{call}: {len(names)} names but {values.size} priorities")
    for name, priority in zip(names, values.tolist()):
        texture = ctx.textures.objects.get(name)
        if name != 0 and texture is not None:
            clamped = min(max(convert.as_gl_float(priority), 0.0), 1.0)
            texture.params = replace(texture.params, priority=clamped)


@entry_point(on_error=gl.GL_FALSE, listable=False)
def glAreTexturesResident(ctx: Context, n: Any, textures: Any = None, residences: Any = None) -> Any:
    """Every texture is resident in a software GL. As PyOpenGL: ``glAreTexturesResident(names)``
    (or ``(n, names[, residences])``) returns the residences array, all true; a name that is 0 or
    neither generated nor bound is GL_INVALID_VALUE (Mesa's glGenTextures creates the objects)."""
    names = _names("glAreTexturesResident", n, textures)
    for name in names:
        if name == 0 or name not in ctx.textures.reserved:
            raise invalid_value(f"glAreTexturesResident: {name} is not a texture")
    output = np.ones(len(names), dtype=np.uint8) if residences is None else residences
    if residences is not None:
        np.asarray(output).reshape(-1)[:len(names)] = 1
    return output


# --- parameters ----------------------------------------------------------------------------------

def _set_parameter(ctx: Context, call: str, target: int, pname: int, values: tuple[float, ...]) -> None:
    key = _target(call, target)
    texture = bound_texture(ctx, key)
    params = texture.params
    if pname in ENUM_PARAMS:
        field, choices = ENUM_PARAMS[pname]
        value = int(values[0])
        if value not in choices:
            raise invalid_enum(f"{call}: {value:#x} is not a valid value for {pname!r}")
        texture.params = replace(params, **{field: convert.named(value, choices)})
    elif pname == gl.GL_TEXTURE_BORDER_COLOR:
        if len(values) < 4:
            raise invalid_enum(f"{call}: GL_TEXTURE_BORDER_COLOR needs the vector form")
        texture.params = replace(params, border_color=tuple(min(max(v, 0.0), 1.0) for v in values[:4]))
    elif pname in NUMBER_PARAMS:
        field = NUMBER_PARAMS[pname]
        value: Any = convert.as_gl_float(values[0])
        if field in ("base_level", "max_level") and value < 0:
            raise invalid_value(f"{call}: {pname!r} must not be negative")
        if field == "priority":
            value = min(max(value, 0.0), 1.0)
        elif field == "generate_mipmap":
            value = bool(value)
        elif field in ("base_level", "max_level"):
            value = int(value)
        texture.params = replace(params, **{field: value})
    else:
        raise invalid_enum(f"{call}: {pname!r} is not a texture parameter")


@entry_point()
def glTexParameteri(ctx: Context, target: int, pname: int, param: int) -> None:
    _set_parameter(ctx, "glTexParameteri", target, pname, (float(convert.integer("glTexParameteri", param)),))


@entry_point()
def glTexParameterf(ctx: Context, target: int, pname: int, param: float) -> None:
    _set_parameter(ctx, "glTexParameterf", target, pname, (convert.scalar("glTexParameterf", param),))


def _vector_params(call: str, pname: int, params: Any, integer: bool) -> tuple[float, ...]:
    count = 4 if pname in (gl.GL_TEXTURE_BORDER_COLOR, gl.GL_TEXTURE_ENV_COLOR) else 1
    values = convert.vector(call, params, count)
    if integer and count == 4:
        values = tuple((2.0 * v + 1.0) / (2.0**32 - 1.0) for v in values)  # GL's int mapping
    return values


@entry_point()
def glTexParameteriv(ctx: Context, target: int, pname: int, params: Any) -> None:
    _set_parameter(ctx, "glTexParameteriv", target, pname,
                   _vector_params("glTexParameteriv", pname, params, True))


@entry_point()
def glTexParameterfv(ctx: Context, target: int, pname: int, params: Any) -> None:
    _set_parameter(ctx, "glTexParameterfv", target, pname,
                   _vector_params("glTexParameterfv", pname, params, False))


def _get_parameter(ctx: Context, call: str, target: int, pname: int) -> tuple[np.ndarray, str]:
    """The parameter's values and their integer rule (see :mod:`fixedgl.api.queries`)."""
    params = bound_texture(ctx, _target(call, target)).params
    rule = PARAM_INT_RULES.get(pname, "rounded")
    if pname in ENUM_PARAMS:
        return np.array([getattr(params, ENUM_PARAMS[pname][0])], dtype=np.float64), "exact"
    if pname == gl.GL_TEXTURE_BORDER_COLOR:
        return np.array(params.border_color, dtype=np.float64), rule
    if pname in NUMBER_PARAMS:
        return np.array([float(getattr(params, NUMBER_PARAMS[pname]))]), rule
    if pname == gl.GL_TEXTURE_RESIDENT:
        return np.array([1.0]), "exact"
    raise invalid_enum(f"{call}: {pname!r} is not a texture parameter")


def query_result(values: np.ndarray, dtype: type) -> Any:
    """PyOpenGL's shape for a query: a numpy scalar for one value, else an array."""
    values = np.asarray(values).astype(dtype)
    return values.reshape(-1)[0] if values.size == 1 else values


def as_integers(values: np.ndarray, rule: str) -> np.ndarray:
    """Float state as an integer query returns it, by the rule of :data:`fixedgl.api.queries.TO_INT`."""
    return {"mapped": convert.float_to_int_mapped, "rounded": convert.float_to_int_rounded,
            "exact": convert.float_to_int_truncated}[rule](values)


@entry_point(listable=False)
def glGetTexParameteriv(ctx: Context, target: int, pname: int) -> Any:
    values, rule = _get_parameter(ctx, "glGetTexParameteriv", target, pname)
    return query_result(as_integers(values, rule), np.int32)


@entry_point(listable=False)
def glGetTexParameterfv(ctx: Context, target: int, pname: int) -> Any:
    values, _ = _get_parameter(ctx, "glGetTexParameterfv", target, pname)
    return query_result(values, np.float32)


# --- texture environment ---------------------------------------------------------------------

COMBINE_RGB_FUNCTIONS = (gl.GL_REPLACE, gl.GL_MODULATE, gl.GL_ADD, gl.GL_ADD_SIGNED, gl.GL_INTERPOLATE,
                         gl.GL_SUBTRACT, gl.GL_DOT3_RGB, gl.GL_DOT3_RGBA)
COMBINE_ALPHA_FUNCTIONS = COMBINE_RGB_FUNCTIONS[:6]
COMBINE_SOURCES = (gl.GL_TEXTURE, gl.GL_CONSTANT, gl.GL_PRIMARY_COLOR, gl.GL_PREVIOUS,
                   *(gl.GL_TEXTURE0 + i for i in range(MAX_TEXTURE_UNITS)))  # crossbar: any unit
RGB_OPERANDS = (gl.GL_SRC_COLOR, gl.GL_ONE_MINUS_SRC_COLOR, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
ALPHA_OPERANDS = (gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
COMBINE_SCALES = (1.0, 2.0, 4.0)
# The per-argument env parameters: pname -> (field, argument index, accepted values).
ARGUMENT_PARAMS: dict[int, tuple[str, int, tuple[int, ...]]] = {
    **{gl.GL_SOURCE0_RGB + i: ("source_rgb", i, COMBINE_SOURCES) for i in range(3)},
    **{gl.GL_SOURCE0_ALPHA + i: ("source_alpha", i, COMBINE_SOURCES) for i in range(3)},
    **{gl.GL_OPERAND0_RGB + i: ("operand_rgb", i, RGB_OPERANDS) for i in range(3)},
    **{gl.GL_OPERAND0_ALPHA + i: ("operand_alpha", i, ALPHA_OPERANDS) for i in range(3)},
}
# The env parameters holding one enum: pname -> (field, accepted values).
ENV_ENUM_PARAMS: dict[int, tuple[str, tuple[int, ...]]] = {
    gl.GL_TEXTURE_ENV_MODE: ("mode", ENV_MODES),
    gl.GL_COMBINE_RGB: ("combine_rgb", COMBINE_RGB_FUNCTIONS),
    gl.GL_COMBINE_ALPHA: ("combine_alpha", COMBINE_ALPHA_FUNCTIONS),
}
ENV_SCALE_PARAMS = {gl.GL_RGB_SCALE: "rgb_scale", gl.GL_ALPHA_SCALE: "alpha_scale"}
ENV_TARGETS = (gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_POINT_SPRITE)


def _env_changes(call: str, target: int, pname: int, values: tuple[float, ...],
                 env: TextureEnvState) -> dict[str, Any]:
    """The TextureEnvState fields glTexEnv changes (validated; Mesa's texenv.c errors)."""
    if target not in ENV_TARGETS:
        raise invalid_enum(f"{call}: {target!r} is not GL_TEXTURE_ENV, GL_TEXTURE_FILTER_CONTROL "
                           "or GL_POINT_SPRITE")
    if target == gl.GL_TEXTURE_FILTER_CONTROL:
        if pname != gl.GL_TEXTURE_LOD_BIAS:
            raise invalid_enum(f"{call}: {pname!r} is not GL_TEXTURE_LOD_BIAS")
        return {"lod_bias": convert.as_gl_float(values[0])}
    if target == gl.GL_POINT_SPRITE:
        if pname != gl.GL_COORD_REPLACE:
            raise invalid_enum(f"{call}: {pname!r} is not GL_COORD_REPLACE")
        if values[0] not in (0.0, 1.0):
            raise invalid_value(f"{call}: GL_COORD_REPLACE must be GL_TRUE or GL_FALSE")
        return {"coord_replace": bool(values[0])}
    if pname in ENV_ENUM_PARAMS:
        field, choices = ENV_ENUM_PARAMS[pname]
        value = int(values[0])
        if value not in choices:
            raise invalid_enum(f"{call}: {value:#x} is not a valid value for {pname!r}")
        return {field: convert.named(value, choices)}
    if pname in ARGUMENT_PARAMS:
        field, index, choices = ARGUMENT_PARAMS[pname]
        value = int(values[0])
        if value not in choices:
            raise invalid_enum(f"{call}: {value:#x} is not a valid value for {pname!r}")
        arguments = list(getattr(env, field))
        arguments[index] = convert.named(value, choices)
        return {field: tuple(arguments)}
    if pname in ENV_SCALE_PARAMS:
        scale = convert.as_gl_float(values[0])
        if scale not in COMBINE_SCALES:
            raise invalid_value(f"{call}: {pname!r} must be 1.0, 2.0 or 4.0, got {scale}")
        return {ENV_SCALE_PARAMS[pname]: scale}
    if pname == gl.GL_TEXTURE_ENV_COLOR:
        if len(values) < 4:
            raise invalid_enum(f"{call}: GL_TEXTURE_ENV_COLOR needs the vector form")
        return {"color": tuple(min(max(convert.as_gl_float(v), 0.0), 1.0) for v in values[:4])}
    raise invalid_enum(f"{call}: {pname!r} is not a texture environment parameter")


def _set_env(ctx: Context, call: str, target: int, pname: int, values: tuple[float, ...]) -> None:
    unit = active_unit(ctx)
    changes = _env_changes(call, target, pname, values, unit.env)
    if "coord_replace" in changes:
        replace_active_unit(ctx, coord_replace=changes["coord_replace"])
    else:
        replace_active_unit(ctx, env=replace(unit.env, **changes))


@entry_point()
def glTexEnvi(ctx: Context, target: int, pname: int, param: int) -> None:
    _set_env(ctx, "glTexEnvi", target, pname, (float(convert.integer("glTexEnvi", param)),))


@entry_point()
def glTexEnvf(ctx: Context, target: int, pname: int, param: float) -> None:
    _set_env(ctx, "glTexEnvf", target, pname, (convert.scalar("glTexEnvf", param),))


@entry_point()
def glTexEnviv(ctx: Context, target: int, pname: int, params: Any) -> None:
    _set_env(ctx, "glTexEnviv", target, pname, _vector_params("glTexEnviv", pname, params, True))


@entry_point()
def glTexEnvfv(ctx: Context, target: int, pname: int, params: Any) -> None:
    _set_env(ctx, "glTexEnvfv", target, pname, _vector_params("glTexEnvfv", pname, params, False))


def _get_env(ctx: Context, call: str, target: int, pname: int) -> tuple[np.ndarray, str]:
    """The env parameter's values and their integer rule."""
    unit = active_unit(ctx)
    env = unit.env
    if target == gl.GL_TEXTURE_FILTER_CONTROL and pname == gl.GL_TEXTURE_LOD_BIAS:
        return np.array([env.lod_bias]), "exact"  # Mesa truncates
    if target == gl.GL_POINT_SPRITE and pname == gl.GL_COORD_REPLACE:
        return np.array([float(unit.coord_replace)]), "exact"
    if target not in ENV_TARGETS:
        raise invalid_enum(f"{call}: {target!r} is not a texture environment target")
    if target == gl.GL_TEXTURE_ENV:
        if pname in ENV_ENUM_PARAMS:
            return np.array([float(getattr(env, ENV_ENUM_PARAMS[pname][0]))]), "exact"
        if pname in ARGUMENT_PARAMS:
            field, index, _ = ARGUMENT_PARAMS[pname]
            return np.array([float(getattr(env, field)[index])]), "exact"
        if pname in ENV_SCALE_PARAMS:
            return np.array([getattr(env, ENV_SCALE_PARAMS[pname])]), "rounded"
        if pname == gl.GL_TEXTURE_ENV_COLOR:
            return np.array(env.color, dtype=np.float64), "mapped"
    raise invalid_enum(f"{call}: {pname!r} is not a parameter of {target!r}")


@entry_point(listable=False)
def glGetTexEnviv(ctx: Context, target: int, pname: int) -> Any:
    values, rule = _get_env(ctx, "glGetTexEnviv", target, pname)
    return query_result(as_integers(values, rule), np.int32)


@entry_point(listable=False)
def glGetTexEnvfv(ctx: Context, target: int, pname: int) -> Any:
    values, _ = _get_env(ctx, "glGetTexEnvfv", target, pname)
    return query_result(values, np.float32)


# Bindings of the active unit, for glGet.
QUERIES = {binding: ((lambda c, target=target: active_unit(c).bindings.name(target)), "exact")
           for target, binding in TARGET_BINDINGS.items()}
