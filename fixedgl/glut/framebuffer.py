"""A GLUT window's framebuffer: the fixedgl context made for a new window and its resizing."""

from __future__ import annotations

from fixedgl.context import Context
from fixedgl.glut import constants as glut
from fixedgl.glut.session import Window


def resize_framebuffer(window: Window, width: int, height: int) -> None:
    """The window's framebuffer (its fixedgl context) takes the new size.

    The rasterizer on ``ctx.raster`` is told with ``raster.resize(width, height)`` if it has that
    method; otherwise a raster with a ``framebuffer`` gets a new framebuffer of the new size (its
    contents are undefined after a resize in GL too). The context's ``width``/``height`` follow.
    The viewport is not touched: that is the reshape callback's job (the default one sets it).
    """
    window.width, window.height = width, height
    ctx = window.context
    ctx.flush_vertices()  # into the framebuffer they were drawn for
    ctx.width, ctx.height = width, height
    raster = getattr(ctx, "raster", None)
    resize = getattr(raster, "resize", None)
    if callable(resize):
        resize(width, height)
    elif raster is not None and hasattr(raster, "framebuffer"):
        raster.framebuffer = type(raster.framebuffer)(width, height)


def new_context(width: int, height: int, display_mode: int = 0) -> Context:
    """The framebuffer of a new window: a fresh fixedgl context of the window's size, with the
    stencil and accumulation buffers and the double buffering its display mode asks for."""
    return Context(max(int(width), 1), max(int(height), 1), stencil=bool(display_mode & glut.GLUT_STENCIL),
                   accum=bool(display_mode & glut.GLUT_ACCUM),
                   double_buffered=bool(display_mode & glut.GLUT_DOUBLE))
