"""fixedgl: the OpenGL 1.x fixed-function pipeline, in software.

``import fixedgl.GL as gl`` (or ``from fixedgl.GL import *``; likewise ``fixedgl.GLU`` and
``fixedgl.GLUT``) in place of ``OpenGL.GL``; a default context is current from import on.
``fixedgl.light`` evaluates the lighting equation for arrays of vertices with the current state;
``fixedgl.image`` / ``fixedgl.save_png`` give the software framebuffer's frame;
``python -m fixedgl run program.py`` runs an unmodified legacy program.
"""

from __future__ import annotations

from typing import Any

from fixedgl.context import Context, current_context, default_context, make_current
from fixedgl.errors import GLError
from fixedgl.extensions import energy_check
from fixedgl.lighting import PLAN_CACHE_STATS, PRECISIONS, Lit, state_key

__version__ = "0.1.0"

# Raise GLError after a failing call (PyOpenGL's default). False: only record for glGetError.
ERROR_CHECKING = True

__all__ = [
    "Context", "ERROR_CHECKING", "GLError", "energy_check", "Lit", "PLAN_CACHE_STATS", "PRECISIONS",
    "current_context", "default_context", "image", "light", "make_current", "save_png", "state_key",
]


def light(vertices: Any, normals: Any = None, colors: Any = None, *, precision: str = "float32") -> Lit:
    """Light object-space vertices with the current context's state and modelview.

    ``vertices``: (N, 3) or (N, 4); ``normals``: (N, 3), default the current normal; ``colors``:
    (N, 3) or (N, 4), default the current color (they feed GL_COLOR_MATERIAL). Returns a
    :class:`Lit` with ``primary``, ``secondary``, ``back_primary``, ``back_secondary`` (N, 4)
    arrays. ``precision="float64"`` runs the reference evaluator.
    """
    return current_context().light(vertices, normals, colors, precision=precision)


def image(ctx: Context | None = None) -> Any:
    """The current (or given) context's frame: (height, width, 4) uint8 RGBA, top row first."""
    ctx = ctx or current_context()
    raster = ctx.raster
    if raster is None or not hasattr(raster, "image"):
        raise RuntimeError("this fixedgl context has no framebuffer")
    ctx.flush_vertices()
    return raster.image()


def save_png(path: Any, ctx: Context | None = None) -> None:
    """Write the current (or given) context's frame to ``path`` as an RGBA PNG (needs Pillow)."""
    from PIL import Image

    Image.fromarray(image(ctx)).save(path, format="PNG")
