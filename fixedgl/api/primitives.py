"""glBegin / glEnd: the primitive bracket and its error rules.

This is the Begin/End state machine the rest of the API checks against (commands that GL forbids
inside a primitive fail with GL_INVALID_OPERATION, and PyOpenGL reports errors recorded inside it
at glEnd). Streaming vertices through the pipeline builds on it.
"""

from __future__ import annotations

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_operation

PRIMITIVES = (
    gl.GL_POINTS, gl.GL_LINES, gl.GL_LINE_LOOP, gl.GL_LINE_STRIP, gl.GL_TRIANGLES,
    gl.GL_TRIANGLE_STRIP, gl.GL_TRIANGLE_FAN, gl.GL_QUADS, gl.GL_QUAD_STRIP, gl.GL_POLYGON,
)


@entry_point()
def glBegin(ctx: Context, mode: int) -> None:
    if mode not in PRIMITIVES:
        raise invalid_enum(f"{mode!r} is not a primitive type")
    ctx.begin_mode = convert.named(mode, PRIMITIVES)


@entry_point(inside_begin=True, reports_pending=True)
def glEnd(ctx: Context) -> None:
    if ctx.begin_mode is None:
        raise invalid_operation("glEnd without glBegin")
    ctx.begin_mode = None
