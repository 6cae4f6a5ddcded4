"""glFog{f,i}[v]: the fog parameters (GL 2.1 section 3.10), kept, validated and queryable.

The rasterizer applies fog (:mod:`fixedgl.raster.stages.fog`). As in Mesa, the scalar forms
read the parameter as the first of four (the others zero), glFogiv converts GL_FOG_COLOR with GL's
signed-integer mapping, and every other integer (glFogi's color too) is converted as a plain number.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_value

__all__ = ["glFogf", "glFogfv", "glFogi", "glFogiv"]

FOG_MODES = (gl.GL_LINEAR, gl.GL_EXP, gl.GL_EXP2)
FOG_COORD_SOURCES = (gl.GL_FOG_COORD, gl.GL_FRAGMENT_DEPTH)
# The fields that hold enums: their values, and how errors name them.
ENUM_FIELDS = {
    "mode": (FOG_MODES, "GL_LINEAR, GL_EXP or GL_EXP2"),
    "coord_src": (FOG_COORD_SOURCES, "GL_FOG_COORD or GL_FRAGMENT_DEPTH"),
}
# pname -> the FogState field it sets.
FOG_FIELDS = {
    gl.GL_FOG_MODE: "mode", gl.GL_FOG_DENSITY: "density", gl.GL_FOG_START: "start", gl.GL_FOG_END: "end",
    gl.GL_FOG_INDEX: "index", gl.GL_FOG_COLOR: "color", gl.GL_FOG_COORD_SRC: "coord_src",
}


def _set_fog(ctx: Context, call: str, pname: int, values: tuple[float, ...]) -> None:
    """Validate and store one fog parameter from its four float values."""
    field = FOG_FIELDS.get(pname)
    if field is None:
        raise invalid_enum(f"{call}: {pname!r} is not a fog parameter")
    first = values[0]
    value: Any
    if field in ENUM_FIELDS:
        choices, names = ENUM_FIELDS[field]
        value = convert.enum_from_float(first)
        if value not in choices:
            raise invalid_enum(f"{call}: {first!r} is not {names}")
        value = convert.named(value, choices)
    elif field == "color":
        value = tuple(convert.clamp(v, 0.0, 1.0) for v in values)
    else:
        if field == "density" and convert.as_gl_float(first) < 0:
            raise invalid_value(f"{call}: the fog density {first} is negative")
        value = first
    ctx.fog = replace(ctx.fog, **{field: value})


def _count(pname: int) -> int:
    return 4 if pname == gl.GL_FOG_COLOR else 1


def _padded(values: tuple[float, ...]) -> tuple[float, ...]:
    return values + (0.0,) * (4 - len(values))


@entry_point()
def glFogf(ctx: Context, pname: int, param: float) -> None:
    _set_fog(ctx, "glFogf", pname, _padded((convert.scalar("glFogf", param),)))


@entry_point()
def glFogi(ctx: Context, pname: int, param: int) -> None:
    _set_fog(ctx, "glFogi", pname, _padded((float(convert.integer("glFogi", param)),)))


@entry_point()
def glFogfv(ctx: Context, pname: int, params: Any) -> None:
    _set_fog(ctx, "glFogfv", pname, _padded(convert.vector("glFogfv", params, _count(pname))))


@entry_point()
def glFogiv(ctx: Context, pname: int, params: Any) -> None:
    values = tuple(float(int(v)) for v in convert.vector("glFogiv", params, _count(pname)))
    if pname == gl.GL_FOG_COLOR:
        values = convert.normalized_signed(values, 32)
    _set_fog(ctx, "glFogiv", pname, _padded(values))


QUERIES = {
    gl.GL_FOG_MODE: (lambda c: c.fog.mode, "exact"),
    gl.GL_FOG_DENSITY: (lambda c: c.fog.density, "rounded"),
    gl.GL_FOG_START: (lambda c: c.fog.start, "rounded"),
    gl.GL_FOG_END: (lambda c: c.fog.end, "rounded"),
    gl.GL_FOG_INDEX: (lambda c: c.fog.index, "rounded"),
    gl.GL_FOG_COLOR: (lambda c: c.fog.color, "mapped"),
    gl.GL_FOG_COORD_SRC: (lambda c: c.fog.coord_src, "exact"),
}
