"""glEnable / glDisable / glIsEnabled, glFrontFace, glCullFace."""

from __future__ import annotations

from dataclasses import replace

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum
from fixedgl.state import CAPABILITIES

__all__ = ["glCullFace", "glDisable", "glEnable", "glFrontFace", "glIsEnabled"]


def _capability(cap: int) -> int:
    if cap not in CAPABILITIES:
        raise invalid_enum(f"{cap!r} is not a capability glEnable knows")
    return int(cap)


def _set(ctx: Context, cap: int, value: bool) -> None:
    key = _capability(cap)
    was = ctx.enabled[key]
    ctx.enabled[key] = value
    if value and not was and key == gl.GL_COLOR_MATERIAL:
        ctx.apply_color_material()  # enabling color material copies the current color at once


@entry_point()
def glEnable(ctx: Context, cap: int) -> None:
    _set(ctx, cap, True)


@entry_point()
def glDisable(ctx: Context, cap: int) -> None:
    _set(ctx, cap, False)


@entry_point(on_error=gl.GL_FALSE, listable=False)
def glIsEnabled(ctx: Context, cap: int) -> int:
    """Also answers for the client arrays (GL_VERTEX_ARRAY ...), as GL allows."""
    client_arrays = ctx.arrays.by_capability()
    if cap in client_arrays:
        return gl.GL_TRUE if client_arrays[cap].enabled else gl.GL_FALSE
    return gl.GL_TRUE if ctx.enabled[_capability(cap)] else gl.GL_FALSE


@entry_point()
def glFrontFace(ctx: Context, mode: int) -> None:
    if mode not in (gl.GL_CW, gl.GL_CCW):
        raise invalid_enum(f"{mode!r} is not GL_CW or GL_CCW")
    ctx.polygon = replace(ctx.polygon, front_face=convert.named(mode, (gl.GL_CW, gl.GL_CCW)))


CULL_MODES = (gl.GL_FRONT, gl.GL_BACK, gl.GL_FRONT_AND_BACK)


@entry_point()
def glCullFace(ctx: Context, mode: int) -> None:
    if mode not in CULL_MODES:
        raise invalid_enum(f"{mode!r} is not GL_FRONT, GL_BACK or GL_FRONT_AND_BACK")
    ctx.polygon = replace(ctx.polygon, cull_face_mode=convert.named(mode, CULL_MODES))
