"""Multitexture (GL 1.3): glActiveTexture, glClientActiveTexture, glMultiTexCoord*, and the
per-unit queries.

Each texture unit has its own bindings, environment, coordinate generation, enables, texture
matrix stack and current texture coordinates; glActiveTexture selects the unit that the texture
commands, glEnable of the texture capabilities, glMatrixMode(GL_TEXTURE) and the queries see.
glClientActiveTexture selects the unit of the client texture coordinate array (client state:
it is not compiled into display lists).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.current import to_float
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum
from fixedgl.raster.state import (
    MAX_3D_TEXTURE_SIZE,
    MAX_CUBE_MAP_TEXTURE_SIZE,
    MAX_TEXTURE_LOD_BIAS,
)
from fixedgl.state import MAX_TEXTURE_UNITS

TEXTURE_UNITS = tuple(gl.GL_TEXTURE0 + i for i in range(MAX_TEXTURE_UNITS))
TEXCOORD_DEFAULT = (0.0, 0.0, 0.0, 1.0)


def _unit(call: str, texture: int) -> int:
    """The unit index of GL_TEXTUREi (GL_INVALID_ENUM beyond GL_MAX_TEXTURE_UNITS, as Mesa)."""
    if texture not in TEXTURE_UNITS:
        raise invalid_enum(f"{call}: {texture!r} is not GL_TEXTURE0..GL_TEXTURE{MAX_TEXTURE_UNITS - 1}")
    return int(texture) - gl.GL_TEXTURE0


@entry_point()
def glActiveTexture(ctx: Context, texture: int) -> None:
    """Select the texture unit the server-side texture state commands address."""
    unit = _unit("glActiveTexture", texture)
    ctx.active_texture = unit
    ctx.stacks[gl.GL_TEXTURE] = ctx.texture_stacks[unit]


@entry_point(listable=False)
def glClientActiveTexture(ctx: Context, texture: int) -> None:
    """Select the texture unit of the client texture coordinate array."""
    ctx.client_active_texture = _unit("glClientActiveTexture", texture)


def current_texture_coords(ctx: Context, unit: int) -> tuple[float, float, float, float]:
    current = ctx.current
    return current.texture_coords if unit == 0 else current.other_texture_coords[unit - 1]


def store_texture_coords(ctx: Context, unit: int, coords: tuple[float, ...]) -> None:
    """Make ``coords`` (1 to 4 of s, t, r, q; the rest default to 0, 0, 1) current for ``unit``."""
    full = coords + TEXCOORD_DEFAULT[len(coords):]
    if unit == 0:
        ctx.current = ctx.current._replace(texture_coords=full)
    else:
        others = list(ctx.current.other_texture_coords)
        others[unit - 1] = full
        ctx.current = ctx.current._replace(other_texture_coords=tuple(others))


def _multi_texcoord(name: str, size: int, kind: str, vector_form: bool) -> Callable[..., None]:
    """glMultiTexCoord*: as Mesa's vbo module, the unit is the target's low three bits (any
    target is accepted, without an error)."""

    def impl(ctx: Context, target: int, *args: Any) -> None:
        coords = to_float(name, convert.components(name, args, size, vector_form), kind, False)
        store_texture_coords(ctx, int(target) & (MAX_TEXTURE_UNITS - 1), coords)

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = (f"Set the current texture coordinates of a unit from {size} GL{kind} values"
                    f"{' (a sequence)' * vector_form}.")
    return entry_point(inside_begin=True)(impl)


MULTI_TEXCOORD_FUNCTIONS = {
    f"glMultiTexCoord{size}{kind}{'v' * vector_form}": _multi_texcoord(
        f"glMultiTexCoord{size}{kind}{'v' * vector_form}", size, kind, vector_form)
    for size in (1, 2, 3, 4) for kind in ("s", "i", "f", "d") for vector_form in (False, True)
}
globals().update(MULTI_TEXCOORD_FUNCTIONS)
__all__ = sorted(["glActiveTexture", "glClientActiveTexture", *MULTI_TEXCOORD_FUNCTIONS])


QUERIES = {
    gl.GL_ACTIVE_TEXTURE: (lambda c: gl.GL_TEXTURE0 + c.active_texture, "exact"),
    gl.GL_CLIENT_ACTIVE_TEXTURE: (lambda c: gl.GL_TEXTURE0 + c.client_active_texture, "exact"),
    gl.GL_MAX_TEXTURE_UNITS: (lambda c: MAX_TEXTURE_UNITS, "exact"),
    gl.GL_MAX_TEXTURE_COORDS: (lambda c: MAX_TEXTURE_UNITS, "exact"),
    gl.GL_MAX_3D_TEXTURE_SIZE: (lambda c: MAX_3D_TEXTURE_SIZE, "exact"),
    gl.GL_MAX_CUBE_MAP_TEXTURE_SIZE: (lambda c: MAX_CUBE_MAP_TEXTURE_SIZE, "exact"),
    gl.GL_MAX_TEXTURE_LOD_BIAS: (lambda c: MAX_TEXTURE_LOD_BIAS, "rounded"),
    gl.GL_CURRENT_TEXTURE_COORDS: (lambda c: current_texture_coords(c, c.active_texture), "rounded"),
}
