"""Texture objects and 2D texture images: glGenTextures, glBindTexture, glDeleteTextures,
glIsTexture, glTexImage2D, glTexSubImage2D, glTexParameter*, glGetTexParameter*, glTexEnv*,
glGetTexEnv*.

Only 2D texture images exist; the 1D, 3D and cube-map targets can be bound and parameterized
(state only). Texture images are stored as 8-bit components whatever the internal format's size.
With GL_GENERATE_MIPMAP on, glTexImage2D of level 0 builds the other levels by box filtering.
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
from fixedgl.raster import pixels as transfer
from fixedgl.raster.state import MAX_TEXTURE_LEVELS, MAX_TEXTURE_SIZE, TEXTURE_TARGETS, TextureEnvState
from fixedgl.raster.textures import (
    BASE_FORMATS,
    ENV_MODES,
    MAG_FILTERS,
    MIN_FILTERS,
    WRAP_MODES,
    TextureImage,
    TextureObject,
    generate_mipmaps,
    to_internal,
)

__all__ = [
    "glBindTexture", "glDeleteTextures", "glGenTextures", "glGetTexEnvfv", "glGetTexEnviv",
    "glGetTexParameterfv", "glGetTexParameteriv", "glIsTexture", "glTexEnvf", "glTexEnvfv",
    "glTexEnvi", "glTexEnviv", "glTexImage2D", "glTexParameterf", "glTexParameterfv",
    "glTexParameteri", "glTexParameteriv", "glTexSubImage2D",
]

# Texture parameters taking an enum, with the values each accepts.
ENUM_PARAMS: dict[int, tuple[str, tuple[int, ...]]] = {
    gl.GL_TEXTURE_MIN_FILTER: ("min_filter", MIN_FILTERS),
    gl.GL_TEXTURE_MAG_FILTER: ("mag_filter", MAG_FILTERS),
    gl.GL_TEXTURE_WRAP_S: ("wrap_s", WRAP_MODES),
    gl.GL_TEXTURE_WRAP_T: ("wrap_t", WRAP_MODES),
    gl.GL_TEXTURE_WRAP_R: ("wrap_r", WRAP_MODES),
}
NUMBER_PARAMS = {
    gl.GL_TEXTURE_PRIORITY: "priority", gl.GL_TEXTURE_MIN_LOD: "min_lod",
    gl.GL_TEXTURE_MAX_LOD: "max_lod", gl.GL_TEXTURE_BASE_LEVEL: "base_level",
    gl.GL_TEXTURE_MAX_LEVEL: "max_level", gl.GL_GENERATE_MIPMAP: "generate_mipmap",
}


def _target(call: str, target: int) -> int:
    if target not in TEXTURE_TARGETS:
        raise invalid_enum(f"{call}: {target!r} is not a texture target")
    return int(target)


def bound_texture(ctx: Context, target: int) -> TextureObject:
    """The texture object bound to ``target`` (the default texture for name 0)."""
    return ctx.textures.get(target, ctx.texture_bindings.name(target))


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
    ctx.texture_bindings = ctx.texture_bindings.with_binding(key, name)


@entry_point(listable=False)
def glDeleteTextures(ctx: Context, n: Any, textures: Any = None) -> None:
    """``glDeleteTextures(names)`` or ``glDeleteTextures(n, names)``, as PyOpenGL accepts both.
    Bound textures revert to the default texture."""
    if textures is None:
        names = np.atleast_1d(convert.numeric_array("glDeleteTextures", n)).reshape(-1)
    else:
        count = convert.integer("glDeleteTextures", n)
        if count < 0:
            raise invalid_value(f"glDeleteTextures: negative count {count}")
        names = np.atleast_1d(convert.numeric_array("glDeleteTextures", textures)).reshape(-1)[:count]
    for name in (int(v) for v in names):
        if name == 0:
            continue
        for target, bound in ctx.texture_bindings.bound:
            if bound == name:
                ctx.texture_bindings = ctx.texture_bindings.with_binding(target, 0)
        ctx.textures.delete(name)


@entry_point(on_error=gl.GL_FALSE, listable=False)
def glIsTexture(ctx: Context, texture: int) -> int:
    """True for names that have been bound (a generated name alone is not yet a texture)."""
    name = convert.integer("glIsTexture", texture)
    return gl.GL_TRUE if name in ctx.textures.objects else gl.GL_FALSE


# --- images --------------------------------------------------------------------------------------

def _check_pixel_format(call: str, format: int, type: int) -> None:
    if format not in transfer.FORMATS:
        raise invalid_enum(f"{call}: {format!r} is not a texture image format")
    if type not in transfer.TYPES:
        raise invalid_enum(f"{call}: {type!r} is not a supported pixel type")


def _check_level(call: str, level: int) -> None:
    if not 0 <= level < MAX_TEXTURE_LEVELS:
        raise invalid_value(f"{call}: level {level} is outside 0..{MAX_TEXTURE_LEVELS - 1}")


@entry_point()
def glTexImage2D(ctx: Context, target: int, level: int, internalformat: int, width: int, height: int,
                 border: int, format: int, type: int, pixels: Any = None) -> None:
    """Specify level ``level`` of the 2D texture bound to GL_TEXTURE_2D (GL_PROXY_TEXTURE_2D:
    validate only). A border of 1 is accepted and stripped, as Mesa does."""
    call = "glTexImage2D"
    if target not in (gl.GL_TEXTURE_2D, gl.GL_PROXY_TEXTURE_2D):
        raise invalid_enum(f"{call}: {target!r} is not GL_TEXTURE_2D")
    level, internal, width, height, border = (
        convert.integer(call, v) for v in (level, internalformat, width, height, border))
    _check_level(call, level)
    if border not in (0, 1):
        raise invalid_value(f"{call}: border {border} is not 0 or 1")
    limit = (MAX_TEXTURE_SIZE >> level) + 2 * border
    if not (0 <= width <= limit and 0 <= height <= limit):
        raise invalid_value(f"{call}: size {width} x {height} is outside 0..{limit} at level {level}")
    _check_pixel_format(call, format, type)
    base_format = BASE_FORMATS.get(internal)
    if base_format is None:
        raise invalid_value(f"{call}: {internalformat!r} is not a color internal format")
    if target == gl.GL_PROXY_TEXTURE_2D:
        return
    rgba = transfer.unpack(call, pixels, width, height, format, type, ctx.pixel_store)
    if border:
        rgba = rgba[1:-1, 1:-1]
        width, height = max(width - 2, 0), max(height - 2, 0)
    texture = bound_texture(ctx, gl.GL_TEXTURE_2D)
    texture.levels[level] = TextureImage(width, height, internal, base_format, to_internal(rgba, base_format))
    if level == 0 and texture.params.generate_mipmap and width and height:
        generate_mipmaps(texture)


@entry_point()
def glTexSubImage2D(ctx: Context, target: int, level: int, xoffset: int, yoffset: int, width: int,
                    height: int, format: int, type: int, pixels: Any) -> None:
    """Replace a rectangle of an existing level of the bound 2D texture."""
    call = "glTexSubImage2D"
    if target != gl.GL_TEXTURE_2D:
        raise invalid_enum(f"{call}: {target!r} is not GL_TEXTURE_2D")
    level, x, y, width, height = (convert.integer(call, v) for v in (level, xoffset, yoffset, width, height))
    _check_level(call, level)
    _check_pixel_format(call, format, type)
    texture = bound_texture(ctx, gl.GL_TEXTURE_2D)
    image = texture.levels.get(level)
    if image is None:
        raise invalid_operation(f"{call}: level {level} has no image")
    if width < 0 or height < 0 or x < 0 or y < 0 or x + width > image.width or y + height > image.height:
        raise invalid_value(f"{call}: the rectangle ({x}, {y}, {width}, {height}) is outside the "
                            f"{image.width} x {image.height} image")
    rgba = transfer.unpack(call, pixels, width, height, format, type, ctx.pixel_store)
    texels = image.texels.copy()
    texels[y:y + height, x:x + width] = to_internal(rgba, image.base_format)
    texture.levels[level] = replace(image, texels=texels)
    if level == 0 and texture.params.generate_mipmap:
        generate_mipmaps(texture)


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
        value = values[0]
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
        raise invalid_enum(f"{call}: {pname!r} is not a texture parameter fixedgl knows")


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


def _get_parameter(ctx: Context, call: str, target: int, pname: int) -> tuple[np.ndarray, bool]:
    """The parameter's values and whether they are colors (mapped for integer queries)."""
    params = bound_texture(ctx, _target(call, target)).params
    if pname in ENUM_PARAMS:
        return np.array([getattr(params, ENUM_PARAMS[pname][0])], dtype=np.float64), False
    if pname == gl.GL_TEXTURE_BORDER_COLOR:
        return np.array(params.border_color, dtype=np.float64), True
    if pname in NUMBER_PARAMS:
        return np.array([float(getattr(params, NUMBER_PARAMS[pname]))]), False
    if pname == gl.GL_TEXTURE_RESIDENT:
        return np.array([1.0]), False
    raise invalid_enum(f"{call}: {pname!r} is not a texture parameter fixedgl knows")


def _query_result(values: np.ndarray, dtype: type) -> Any:
    values = values.astype(dtype)
    return values.reshape(-1)[0] if values.size == 1 else values


@entry_point(listable=False)
def glGetTexParameteriv(ctx: Context, target: int, pname: int) -> Any:
    values, color = _get_parameter(ctx, "glGetTexParameteriv", target, pname)
    ints = convert.float_to_int_mapped(values) if color else convert.float_to_int_rounded(values)
    return _query_result(ints, np.int32)


@entry_point(listable=False)
def glGetTexParameterfv(ctx: Context, target: int, pname: int) -> Any:
    values, _ = _get_parameter(ctx, "glGetTexParameterfv", target, pname)
    return _query_result(values, np.float32)


# --- texture environment ---------------------------------------------------------------------

def _set_env(ctx: Context, call: str, target: int, pname: int, values: tuple[float, ...]) -> None:
    if target != gl.GL_TEXTURE_ENV:
        raise invalid_enum(f"{call}: {target!r} is not GL_TEXTURE_ENV")
    if pname == gl.GL_TEXTURE_ENV_MODE:
        mode = int(values[0])
        if mode not in ENV_MODES:
            raise invalid_enum(f"{call}: {mode:#x} is not a texture environment mode fixedgl knows "
                               "(GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD)")
        ctx.texture_env = replace(ctx.texture_env, mode=convert.named(mode, ENV_MODES))
    elif pname == gl.GL_TEXTURE_ENV_COLOR:
        if len(values) < 4:
            raise invalid_enum(f"{call}: GL_TEXTURE_ENV_COLOR needs the vector form")
        ctx.texture_env = replace(ctx.texture_env, color=tuple(min(max(v, 0.0), 1.0) for v in values[:4]))
    else:
        raise invalid_enum(f"{call}: {pname!r} is not a texture environment parameter fixedgl knows")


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


def _get_env(ctx: Context, call: str, target: int, pname: int) -> tuple[np.ndarray, bool]:
    if target != gl.GL_TEXTURE_ENV:
        raise invalid_enum(f"{call}: {target!r} is not GL_TEXTURE_ENV")
    env: TextureEnvState = ctx.texture_env
    if pname == gl.GL_TEXTURE_ENV_MODE:
        return np.array([float(env.mode)]), False
    if pname == gl.GL_TEXTURE_ENV_COLOR:
        return np.array(env.color, dtype=np.float64), True
    raise invalid_enum(f"{call}: {pname!r} is not a texture environment parameter fixedgl knows")


@entry_point(listable=False)
def glGetTexEnviv(ctx: Context, target: int, pname: int) -> Any:
    values, color = _get_env(ctx, "glGetTexEnviv", target, pname)
    ints = convert.float_to_int_mapped(values) if color else convert.float_to_int_rounded(values)
    return _query_result(ints, np.int32)


@entry_point(listable=False)
def glGetTexEnvfv(ctx: Context, target: int, pname: int) -> Any:
    values, _ = _get_env(ctx, "glGetTexEnvfv", target, pname)
    return _query_result(values, np.float32)
