"""Immediate mode: glBegin / glEnd, glVertex*, glEdgeFlag, glRect* (GL 2.1 sections 2.6, 2.10).

glVertex records the position with the current attributes; glEnd hands the primitive to the
pipeline as one vectorised batch. Commands GL forbids inside a primitive fail with
GL_INVALID_OPERATION (see :mod:`fixedgl.entry`); PyOpenGL reports errors recorded inside it at
glEnd.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_operation
from fixedgl.pipeline.assembly import POLYGON_MODES
from fixedgl.pipeline.batch import ImmediateBatch
from fixedgl.pipeline.output import draw_batch

DEFER_POLYGONS = True  # False: glEnd draws its primitive at once
PRIMITIVES = (
    gl.GL_POINTS, gl.GL_LINES, gl.GL_LINE_LOOP, gl.GL_LINE_STRIP, gl.GL_TRIANGLES,
    gl.GL_TRIANGLE_STRIP, gl.GL_TRIANGLE_FAN, gl.GL_QUADS, gl.GL_QUAD_STRIP, gl.GL_POLYGON,
)


def primitive_mode(mode: int) -> int:
    if mode not in PRIMITIVES:
        raise invalid_enum(f"{mode!r} is not a primitive type")
    return convert.named(mode, PRIMITIVES)


@entry_point()
def glBegin(ctx: Context, mode: int) -> None:
    ctx.begin_mode = primitive_mode(mode)
    ctx.immediate = ImmediateBatch(ctx.begin_mode)
    ctx.immediate_materials = (ctx.lighting.front, ctx.lighting.back)


@entry_point(inside_begin=True, reports_pending=True)
def glEnd(ctx: Context) -> None:
    if ctx.begin_mode is None or ctx.immediate is None:
        raise invalid_operation("glEnd without glBegin")
    batch = ctx.immediate.to_batch(ctx.immediate_materials)
    ctx.begin_mode, ctx.immediate = None, None
    if ctx.enabled[gl.GL_COLOR_MATERIAL]:
        ctx.apply_color_material()  # tracked terms end up holding the last vertex color
    if DEFER_POLYGONS and batch.mode in POLYGON_MODES and not batch.material_runs:
        ctx.defer_draw(batch)  # drawn with the primitives that follow it, if nothing else does
    else:
        ctx.flush_vertices()
        draw_batch(ctx, batch)


def _vertex_function(name: str, size: int, vector_form: bool) -> Callable[..., None]:
    def impl(ctx: Context, *args: Any) -> None:
        values = convert.components(name, args, size, vector_form)
        position = values + (0.0, 1.0)[size - 2:]  # z = 0, w = 1 where not given
        if ctx.immediate is not None:  # outside glBegin/glEnd a vertex does nothing
            ctx.immediate.add_vertex(position, ctx.current)  # type: ignore[arg-type]

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = f"Specify a vertex from {size} coordinates{' (a sequence)' * vector_form}."
    command = entry_point(inside_begin=True)(impl)
    if name[-1] in "fd":
        command.fast = _fast_vertex(size)
    return command


def _fast_vertex(size: int) -> Callable[[Context, tuple[Any, ...]], bool]:
    """glVertex{size}{f,d} between glBegin and glEnd with Python numbers: record it at once."""
    padding = (0.0, 1.0)[size - 2:]

    def fast(ctx: Context, args: tuple[Any, ...]) -> bool:
        batch = ctx.immediate
        if batch is None or len(args) != size:
            return False
        for a in args:
            if type(a) is not float and type(a) is not int:
                return False
        batch.positions.append(args + padding)
        batch.attributes.append(ctx.current)
        return True

    return fast


VERTEX_FUNCTIONS = {
    f"glVertex{size}{kind}{'v' * vector_form}": _vertex_function(
        f"glVertex{size}{kind}{'v' * vector_form}", size, vector_form)
    for size in (2, 3, 4) for kind in ("s", "i", "f", "d") for vector_form in (False, True)
}
globals().update(VERTEX_FUNCTIONS)


@entry_point(inside_begin=True)
def glEdgeFlag(ctx: Context, flag: Any) -> None:
    """Whether following vertices start boundary edges (for glPolygonMode GL_LINE / GL_POINT)."""
    ctx.current = ctx.current._replace(edge_flag=bool(convert.scalar("glEdgeFlag", flag)))


@entry_point(inside_begin=True)
def glEdgeFlagv(ctx: Context, flag: Any) -> None:
    ctx.current = ctx.current._replace(edge_flag=bool(convert.vector("glEdgeFlagv", flag, 1)[0]))


def _rect_function(name: str, vector_form: bool) -> Callable[..., None]:
    def impl(ctx: Context, *args: Any) -> None:
        if vector_form:
            (x1, y1), (x2, y2) = convert.vector(name, args[0], 2), convert.vector(name, args[1], 2)
        else:
            x1, y1, x2, y2 = (convert.scalar(name, a) for a in args)
        batch = ImmediateBatch(gl.GL_QUADS)  # Mesa draws glRect as one quad
        for x, y in ((x1, y1), (x2, y1), (x2, y2), (x1, y2)):
            batch.add_vertex((x, y, 0.0, 1.0), ctx.current)
        draw_batch(ctx, batch.to_batch((ctx.lighting.front, ctx.lighting.back)))

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = "Draw an axis-aligned rectangle in the z = 0 plane (as Mesa does: one GL_QUADS quad)."
    return entry_point()(impl)


RECT_FUNCTIONS = {
    f"glRect{kind}{'v' * vector_form}": _rect_function(f"glRect{kind}{'v' * vector_form}", vector_form)
    for kind in ("s", "i", "f", "d") for vector_form in (False, True)
}
globals().update(RECT_FUNCTIONS)

__all__ = ["glBegin", "glEnd", "glEdgeFlag", "glEdgeFlagv", *VERTEX_FUNCTIONS, *RECT_FUNCTIONS]

# They leave the primitives glEnd queued as they are (each vertex carries its own attributes).
for _command in (glBegin, glEnd, glEdgeFlag, glEdgeFlagv, *VERTEX_FUNCTIONS.values()):
    _command.flushes_vertices = False
