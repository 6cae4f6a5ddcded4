"""The current raster position: glRasterPos* (GL 2.1 section 2.13) and glWindowPos* (GL 1.4).

glRasterPos transforms its point as a vertex is transformed (modelview, projection, viewport),
clips it against the view volume and the enabled user clip planes (a clipped point only clears
GL_CURRENT_RASTER_POSITION_VALID) and gives it the current color, lit when GL_LIGHTING is on,
the texture coordinates (generated where texture coordinate generation is on) through the texture
matrix, and the eye distance (or the fog coordinate
when it is the fog source). glWindowPos sets window coordinates directly, the depth from the depth
range, and the current colors clamped, unlit. Both take their arguments as GLfloat, as Mesa does.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import replace
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.pipeline import texgen
from fixedgl.pipeline.feedback import note_hit
from fixedgl.pipeline.vertices import window_coordinates
from fixedgl.raster.pixel_state import RasterPositionState
from fixedgl.state import MAX_CLIP_PLANES

Vec4 = tuple[float, float, float, float]


def coordinates(name: str, size: int, vector_form: bool, args: tuple[Any, ...]) -> tuple[float, ...]:
    """The ``size`` coordinates of a glRasterPos / glWindowPos call, as float32 values."""
    if vector_form:
        if len(args) != 1:
            raise TypeError(f"{name} takes one sequence of {size} values, got {len(args)} arguments")
        values = convert.vector(name, args[0], size)
    else:
        if len(args) != size:
            raise TypeError(f"{name} takes {size} arguments, got {len(args)}")
        values = tuple(convert.scalar(name, a) for a in args)
    return tuple(convert.as_gl_float(v) for v in values)


def _vec4(values: Iterable[float]) -> Vec4:
    r, g, b, a = (float(v) for v in values)
    return (r, g, b, a)


def _clamped(color: Vec4) -> Vec4:
    return _vec4(min(max(c, 0.0), 1.0) for c in color)


def _inside_clip_planes(ctx: Context, eye: np.ndarray) -> bool:
    for index in range(MAX_CLIP_PLANES):
        if ctx.enabled[gl.GL_CLIP_PLANE0 + index] and float(np.dot(eye, ctx.clip_planes[index])) < 0.0:
            return False
    return True


def _distance(ctx: Context, eye: np.ndarray | None) -> float:
    """GL_CURRENT_RASTER_DISTANCE: the fog coordinate when it is the fog source, else the eye
    distance (0 for glWindowPos)."""
    if ctx.fog.coord_src == gl.GL_FOG_COORD:
        return ctx.current.fog_coord
    return 0.0 if eye is None else float(np.sqrt(np.sum(eye[:3] ** 2)))


def set_raster_position(ctx: Context, position: tuple[float, float, float, float]) -> None:
    """glRasterPos4f's work on an object-space point."""
    obj = np.asarray(position, dtype=np.float64)
    eye = ctx.modelview @ obj
    clip = ctx.projection @ eye
    x, y, z, w = clip
    outside = not (-w <= z <= w and -w <= x <= w and -w <= y <= w)
    if outside or not _inside_clip_planes(ctx, eye):
        ctx.raster_position = replace(ctx.raster_position, valid=False)
        return
    window = window_coordinates(ctx, clip if w != 0 else np.array([x, y, z, 1.0]))
    if ctx.enabled[gl.GL_LIGHTING]:
        lit = ctx.light(obj[None, :])
        color, secondary = _vec4(lit.primary[0]), _vec4(lit.secondary[0])
    else:
        color, secondary = ctx.current.color, ctx.current.secondary_color
    generated = texgen.generate(ctx, np.array([ctx.current.texture_coords]), obj[None, :], eye[None, :],
                                np.array([ctx.current.normal]))[0]
    texture = ctx.stacks[gl.GL_TEXTURE].top @ generated
    ctx.raster_position = RasterPositionState(
        position=_vec4((*window[:3], w)), distance=_distance(ctx, eye), color=color,
        secondary_color=secondary, index=ctx.raster_position.index, texture_coords=_vec4(texture),
        valid=True)
    if ctx.render_mode == gl.GL_SELECT:
        note_hit(ctx, np.array([window[2]]))


def set_window_position(ctx: Context, x: float, y: float, z: float) -> None:
    """glWindowPos3f's work: window coordinates as given, z mapped into the depth range."""
    v = ctx.viewport
    depth = min(max(z, 0.0), 1.0) * (v.far - v.near) + v.near
    ctx.raster_position = RasterPositionState(
        position=(x, y, depth, 1.0), distance=_distance(ctx, None), color=_clamped(ctx.current.color),
        secondary_color=_clamped(ctx.current.secondary_color), index=ctx.raster_position.index,
        texture_coords=ctx.current.texture_coords, valid=True)
    if ctx.render_mode == gl.GL_SELECT:
        note_hit(ctx, np.array([depth]))


def _raster_pos_function(name: str, size: int, vector_form: bool) -> Callable[..., None]:
    def impl(ctx: Context, *args: Any) -> None:
        values = coordinates(name, size, vector_form, args)
        set_raster_position(ctx, _vec4(values + (0.0, 1.0)[size - 2:]))

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = f"Set the raster position from {size} object coordinates{' (a sequence)' * vector_form}."
    return entry_point()(impl)


def _window_pos_function(name: str, size: int, vector_form: bool) -> Callable[..., None]:
    def impl(ctx: Context, *args: Any) -> None:
        values = coordinates(name, size, vector_form, args)
        set_window_position(ctx, *(values + (0.0,))[:3])

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = f"Set the raster position to {size} window coordinates{' (a sequence)' * vector_form}."
    return entry_point()(impl)


def _family(prefix: str, sizes: tuple[int, ...], make: Callable[[str, int, bool], Callable[..., None]]
            ) -> dict[str, Callable[..., None]]:
    return {f"{prefix}{size}{kind}{'v' * vector_form}": make(f"{prefix}{size}{kind}{'v' * vector_form}",
                                                            size, vector_form)
            for size in sizes for kind in ("s", "i", "f", "d") for vector_form in (False, True)}


RASTER_POS_FUNCTIONS = _family("glRasterPos", (2, 3, 4), _raster_pos_function)
WINDOW_POS_FUNCTIONS = _family("glWindowPos", (2, 3), _window_pos_function)
globals().update(RASTER_POS_FUNCTIONS)
globals().update(WINDOW_POS_FUNCTIONS)

__all__ = [*RASTER_POS_FUNCTIONS, *WINDOW_POS_FUNCTIONS]

QUERIES: dict[int, tuple[Callable[[Context], Any], str]] = {
    gl.GL_CURRENT_RASTER_POSITION: (lambda c: c.raster_position.position, "rounded"),
    gl.GL_CURRENT_RASTER_DISTANCE: (lambda c: c.raster_position.distance, "rounded"),
    gl.GL_CURRENT_RASTER_COLOR: (lambda c: c.raster_position.color, "mapped"),
    gl.GL_CURRENT_RASTER_SECONDARY_COLOR: (lambda c: c.raster_position.secondary_color, "mapped"),
    gl.GL_CURRENT_RASTER_INDEX: (lambda c: c.raster_position.index, "rounded"),
    gl.GL_CURRENT_RASTER_TEXTURE_COORDS: (lambda c: c.raster_position.texture_coords, "rounded"),
    gl.GL_CURRENT_RASTER_POSITION_VALID: (lambda c: c.raster_position.valid, "exact"),
}
