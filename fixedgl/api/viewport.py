"""glViewport, glDepthRange, glClipPlane / glGetClipPlane, glPolygonMode."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_value
from fixedgl.pipeline.state import MAX_CLIP_PLANES

__all__ = ["glClipPlane", "glDepthRange", "glGetClipPlane", "glPolygonMode", "glViewport"]

MAX_VIEWPORT_DIMS = (16384, 16384)  # Mesa llvmpipe's limit
POLYGON_MODES = (gl.GL_POINT, gl.GL_LINE, gl.GL_FILL)


@entry_point()
def glViewport(ctx: Context, x: int, y: int, width: int, height: int) -> None:
    x, y, width, height = (convert.integer("glViewport", v) for v in (x, y, width, height))
    if width < 0 or height < 0:
        raise invalid_value(f"glViewport: negative size {width} x {height}")
    width, height = min(width, MAX_VIEWPORT_DIMS[0]), min(height, MAX_VIEWPORT_DIMS[1])
    ctx.viewport = replace(ctx.viewport, x=x, y=y, width=width, height=height)


@entry_point()
def glDepthRange(ctx: Context, near: float, far: float) -> None:
    """Map window z; both values are clamped to [0, 1]."""
    near, far = (min(max(convert.scalar("glDepthRange", v), 0.0), 1.0) for v in (near, far))
    ctx.viewport = replace(ctx.viewport, near=near, far=far)


def _plane_index(plane: int) -> int:
    index = int(plane) - gl.GL_CLIP_PLANE0
    if not 0 <= index < MAX_CLIP_PLANES:
        raise invalid_enum(f"{plane!r} is not GL_CLIP_PLANE0..{MAX_CLIP_PLANES - 1}")
    return index


@entry_point()
def glClipPlane(ctx: Context, plane: int, equation: Any) -> None:
    """Set a user clip plane; it is stored in eye space (times the inverse modelview)."""
    index = _plane_index(plane)
    coefficients = np.array(convert.vector("glClipPlane", equation, 4))
    try:
        eye_plane = coefficients @ np.linalg.inv(ctx.modelview)
    except np.linalg.LinAlgError:
        eye_plane = coefficients
    ctx.clip_planes[index] = tuple(float(c) for c in eye_plane)


@entry_point(listable=False)
def glGetClipPlane(ctx: Context, plane: int) -> np.ndarray:
    return np.array(ctx.clip_planes[_plane_index(plane)], dtype=np.float64)


@entry_point()
def glPolygonMode(ctx: Context, face: int, mode: int) -> None:
    if face not in (gl.GL_FRONT, gl.GL_BACK, gl.GL_FRONT_AND_BACK):
        raise invalid_enum(f"{face!r} is not GL_FRONT, GL_BACK or GL_FRONT_AND_BACK")
    if mode not in POLYGON_MODES:
        raise invalid_enum(f"{mode!r} is not GL_POINT, GL_LINE or GL_FILL")
    named = convert.named(mode, POLYGON_MODES)
    front = named if face != gl.GL_BACK else ctx.polygon.front_mode
    back = named if face != gl.GL_FRONT else ctx.polygon.back_mode
    ctx.polygon = replace(ctx.polygon, front_mode=front, back_mode=back)
